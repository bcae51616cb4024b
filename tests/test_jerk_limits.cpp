// Every limit kind against the jerk-limited solve (Method::optimal with
// limits.jerk): velocity, acceleration, jerk, torque, position, the tip-speed cap
// speed_limit and the speed profile, each set so that it binds (the sampled peak
// within 1 % of the limit) and checked on a 10 kHz sampling of Result::state. A
// limit the solve does not impose shows here as a peak above its limit (the cap
// did: the tip at 1.026 m/s under speed_limit 0.3 on path H).
#include "support/dense.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/optimal.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>
#include <twolink/version.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace twolink;

constexpr double kRate = 1e4;         // [Hz] dense sampling
constexpr double kLimitSlack = 1e-3;  // relative: 0.1 % over a limit on the dense sampling
constexpr double kBinds = 0.99;       // a binding limit: the peak within 1 % of it
// Limits set below what the motion without them reaches, so that they bind.
constexpr double kBelowFree = 0.9;

Problem path_h() {
  std::vector<Vec2> tips;
  for (int k = 0; k <= 60; ++k) {
    const double theta = std::numbers::pi * k / 60.0;
    tips.push_back({2.0 * std::cos(theta), 1.0 + std::sin(theta)});
  }
  Problem p = paper_problem(std::move(tips));
  p.limits.jerk = Vec2(0.5, 1.0);
  return p;
}

// The cases with a speed profile or torque limits need the Ipopt fallback,
// which takes seconds here (2-4 s CPU under a loaded build machine): past the
// default optimal.jerk.time_limit. What these tests check is the limits and the
// convergence, so they give the solve time; the corpus test
// (test_jerk_corpus.cpp) keeps the default.
constexpr double kFallbackTimeLimit = 120.0;  // [s]

Result plan_optimal(const Problem& p) {
  MethodOptions o;
  o.method = Method::optimal;
  o.optimal.jerk.time_limit = kFallbackTimeLimit;
  return plan(p, o);
}

// The plan must be ok, jerk-limited and converged.
void expect_planned(const Result& r) {
  ASSERT_TRUE(r.status.ok()) << r.status.name() << ": " << r.status.message;
  ASSERT_TRUE(r.details_as<OptimalDetails>() && r.details_as<OptimalDetails>()->jerk);
  EXPECT_TRUE(r.details_as<OptimalDetails>()->jerk->converged)
      << r.details_as<OptimalDetails>()->jerk->solver_message;
}

// The largest ratio over the joints of `peak` to `limit`: within the slack, and binding.
void expect_binds(const char* kind, const Vec2& peak, const Vec2& limit) {
  const double ratio = std::max(peak[0] / limit[0], peak[1] / limit[1]);
  std::printf("%-13s peak / limit %.6f (joint peaks %g, %g; limits %g, %g)\n", kind, ratio, peak[0],
              peak[1], limit[0], limit[1]);
  EXPECT_LE(peak[0], limit[0] * (1.0 + kLimitSlack)) << kind << " joint 1";
  EXPECT_LE(peak[1], limit[1] * (1.0 + kLimitSlack)) << kind << " joint 2";
  EXPECT_GE(ratio, kBinds) << kind << " does not bind";
}

test::DenseMaxima dense(const Result& r) {
  return test::dense_maxima(r, test::times_at_rate(r.duration, kRate),
                            [](std::size_t, double, const JointState&) {});
}

// The motion without further limits than path H's own (velocity, acceleration,
// jerk (0.5, 1)).
const Result& free_plan() {
  static const Result r = plan_optimal(path_h());
  return r;
}

TEST(JerkLimits, JerkBinds) {
  const Result& r = free_plan();
  expect_planned(r);
  expect_binds("jerk", dense(r).jerk, *r.problem.limits.jerk);
}

TEST(JerkLimits, VelocityBinds) {
  Problem p = path_h();
  p.limits.velocity = dense(free_plan()).velocity * kBelowFree;
  const Result r = plan_optimal(p);
  expect_planned(r);
  expect_binds("velocity", dense(r).velocity, p.limits.velocity);
}

TEST(JerkLimits, AccelerationBinds) {
  Problem p = path_h();
  p.limits.acceleration = dense(free_plan()).acceleration * kBelowFree;
  const Result r = plan_optimal(p);
  expect_planned(r);
  expect_binds("acceleration", dense(r).acceleration, p.limits.acceleration);
}

TEST(JerkLimits, TorqueBinds) {
  Problem p = path_h();
  // Below what the motion needs, above what holding the arm still anywhere needs.
  Vec2 gravity = Vec2::Zero();
  for (const Vec2& phi : free_plan().knot_angles)
    gravity = gravity.cwiseMax(inverse_dynamics(p.arm, phi, Vec2::Zero(), Vec2::Zero()).cwiseAbs());
  p.limits.torque = (dense(free_plan()).torque * 0.97).cwiseMax(gravity * 1.02);
  const Result r = plan_optimal(p);
  if (!kWithIpopt && r.status.code == StatusCode::not_converged)
    GTEST_SKIP() << "needs the Ipopt fallback, not built in: " << r.status.message;
  expect_planned(r);
  expect_binds("torque", dense(r).torque, *p.limits.torque);
}

// Position limits are the path's: the time law cannot leave them, and a path
// that leaves them is an input error. Set 0.2 % of each joint's range outside
// it, the plan holds them and every joint comes within 1 % of a limit.
TEST(JerkLimits, PositionBinds) {
  Problem p = path_h();
  const Result& free = free_plan();
  Vec2 lo = Vec2::Constant(1e9), hi = Vec2::Constant(-1e9);
  for (const double t : test::times_at_rate(free.duration, kRate)) {
    const Vec2 phi = free.state(t).phi;
    lo = lo.cwiseMin(phi);
    hi = hi.cwiseMax(phi);
  }
  const Vec2 margin = (hi - lo) * 2e-3;
  p.limits.position = std::array<Vec2, 2>{Vec2(lo[0] - margin[0], hi[0] + margin[0]),
                                          Vec2(lo[1] - margin[1], hi[1] + margin[1])};
  const Result r = plan_optimal(p);
  expect_planned(r);
  Vec2 reach = Vec2::Zero();  // largest (distance from the middle) / (half the range)
  for (const double t : test::times_at_rate(r.duration, kRate)) {
    const Vec2 phi = r.state(t).phi;
    for (int j = 0; j < 2; ++j) {
      const Vec2& range = (*p.limits.position)[static_cast<std::size_t>(j)];
      const double middle = 0.5 * (range[0] + range[1]), half = 0.5 * (range[1] - range[0]);
      reach[j] = std::max(reach[j], std::abs(phi[j] - middle) / half);
    }
  }
  expect_binds("position", reach, Vec2::Ones());
}

// speed_limit reached the jerk-limited solve only after a fix: before it, path H
// at 0.3 m/s ended with the tip at 1.026 m/s (exit 3).
TEST(JerkLimits, SpeedLimitBinds) {
  Problem p = path_h();
  p.speed_limit = 0.3;
  const Result r = plan_optimal(p);
  expect_planned(r);
  double peak = 0.0;
  for (const double t : test::times_at_rate(r.duration, kRate))
    peak = std::max(peak, r.tip_speed(t));
  expect_binds("speed_limit", Vec2::Constant(peak), Vec2::Constant(*p.speed_limit));
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

// A profile below the free motion's tip speed, at rest at both ends: the tip
// stays under it (relative where it moves, absolute where it is zero) and
// reaches it.
TEST(JerkLimits, SpeedProfileBinds) {
  Problem p = path_h();
  SpeedProfile profile;
  profile.breakpoints.push_back({1, 0.0});
  for (int k = 11; k <= 51; k += 10) profile.breakpoints.push_back({k, 0.5});
  profile.breakpoints.push_back({61, 0.0});
  p.profile = profile;
  const Result r = plan_optimal(p);
  if (!kWithIpopt && r.status.code == StatusCode::not_converged)
    GTEST_SKIP() << "needs the Ipopt fallback, not built in: " << r.status.message;
  expect_planned(r);
  double excess = 0.0, ratio = 0.0;
  for (const double t : test::times_at_rate(r.duration, kRate)) {
    const double bound = *r.profile_speed(t), speed = r.tip_speed(t);
    excess = std::max(excess, bound > 0.0 ? speed / bound - 1.0 : speed);
    if (bound > 0.1) ratio = std::max(ratio, speed / bound);
  }
  std::printf("speed profile peak / profile %.6f, largest excess %.2e\n", ratio, excess);
  EXPECT_LE(excess, kLimitSlack);
  EXPECT_GE(ratio, kBinds);
}

}  // namespace
