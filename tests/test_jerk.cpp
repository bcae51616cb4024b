// The jerk-limited time-optimal method (Method::optimal with limits.jerk):
// every limit on a dense sampling of the continuous result (result.state(t),
// whose phi''' is also recomputed here from the law and the path), continuity
// of the accelerations, rest at both ends, the lower bounds (the jerk-free
// optimum, each joint's 7-segment time), the exact 7-segment time on a
// single-joint straight line, a finer-grid optimality estimate, torque limits
// with a profile, and degenerate input. TWOLINK_SLOW_TESTS=1 adds the
// four-times-finer grid comparison.
#include "support/dense.hpp"
#include "support/input_error.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/jerk.hpp>
#include <twolink/optimal.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>
#include <twolink/version.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <string>

namespace {

using namespace twolink;
using std::numbers::pi;

constexpr double kLimitSlack = 1e-3;  // relative: 0.1 % on the dense sampling
constexpr double kRate = 1e4;         // [Hz] dense sampling
constexpr double kEps = 1e-7;         // [s] one-sided offset at stage boundaries
constexpr double kBoundSlack = 1e-6;  // relative: reported maxima vs the dense samples
constexpr double kChainRule = 1e-9;   // state(t) against the chain rule recomputed here
// Relative: two plans of nested problems may differ in the wrong order by their
// distance from the optimum: with a profile that is zero at the ends the
// tightening rounds cost up to 1.3 % (measured; docs/method.md, jerk-limited, known limitations).
constexpr double kNestedSlack = 1e-2;
// A coarser grid for the torque and profile test: it checks the limits, not the optimum.
constexpr int kCoarseStages = 120;

bool slow_tests() {
  const char* v = std::getenv("TWOLINK_SLOW_TESTS");
  return v && std::string(v) == "1";
}

Problem path_h(int knots = 61) {
  std::vector<Vec2> tips;
  for (int k = 0; k < knots; ++k) {
    const double theta = pi * k / (knots - 1);
    tips.push_back({2.0 * std::cos(theta), 1.0 + std::sin(theta)});
  }
  return paper_problem(std::move(tips));
}

// The cases with a speed profile or torque limits need the Ipopt fallback,
// which takes seconds here (2-4 s CPU under a loaded build machine): past the
// default optimal.jerk.time_limit. What these tests check is the limits and the
// convergence, so they give the solve time; the corpus test
// (test_jerk_corpus.cpp) keeps the default.
constexpr double kFallbackTimeLimit = 120.0;  // [s]

MethodOptions optimal(int min_stages = OptimalOptions{}.min_stages) {
  MethodOptions o;
  o.method = Method::optimal;
  o.optimal.min_stages = min_stages;
  o.optimal.jerk.time_limit = kFallbackTimeLimit;
  return o;
}

Result plan_jerk(Problem problem, const Vec2& jerk, int min_stages = OptimalOptions{}.min_stages) {
  problem.limits.jerk = jerk;
  return plan(problem, optimal(min_stages));
}

// Path H plans on the default grid, each planned once for all the tests here.
const Result& path_h_plan(const Vec2& jerk) {
  static std::map<std::pair<double, double>, Result> plans;
  const auto key = std::make_pair(jerk[0], jerk[1]);
  auto it = plans.find(key);
  if (it == plans.end()) it = plans.emplace(key, plan_jerk(path_h(), jerk)).first;
  return it->second;
}

// phi''' from the law and the path by the chain rule, independently of Result.
Vec2 chain_rule_jerk(const Result& r, double t) {
  const auto q = r.motion.law.at(t);
  if (!(t > 0.0) || t >= r.duration) return Vec2::Zero();
  Vec2 out;
  for (int j = 0; j < 2; ++j) {
    const auto& p = r.motion.path[static_cast<std::size_t>(j)];
    out[j] = p(q.s, 1) * q.sdddot + 3.0 * p(q.s, 2) * q.sdot * q.sddot +
             p(q.s, 3) * q.sdot * q.sdot * q.sdot;
  }
  return out;
}

using Dense = test::DenseMaxima;

// The maxima at kRate, and on a spread subset the Result's jerk is the chain rule's.
Dense dense(const Result& r) {
  return test::dense_maxima(
      r, test::times_at_rate(r.duration, kRate), [&](std::size_t i, double t, const JointState& s) {
        if (i % 97 != 1) return;
        const Vec2 c = chain_rule_jerk(r, t);
        for (int j = 0; j < 2; ++j)
          EXPECT_NEAR(s.dddphi[j], c[j], kChainRule * (1.0 + std::abs(c[j]))) << "t " << t;
      });
}

// The 7-segment rest-to-rest time, written independently of the library: the
// peak speed w found by bisection on the distance a rest-to-w-to-rest ramp covers.
double seven_segment_reference(double D, double V, double A, double J) {
  if (D <= 0.0) return 0.0;
  const auto ramp_time = [&](double w) {  // rest to w under A and J
    const double tj = std::min(A / J, std::sqrt(w / J));
    return 2.0 * tj + std::max(0.0, w / A - A / J) * (w * J >= A * A ? 1.0 : 0.0);
  };
  const auto ramp_distance = [&](double w) { return w * ramp_time(w); };  // up and down
  if (ramp_distance(V) <= D) return 2.0 * ramp_time(V) + (D - ramp_distance(V)) / V;
  double lo = 0.0, hi = V;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (ramp_distance(mid) < D ? lo : hi) = mid;
  }
  return 2.0 * ramp_time(0.5 * (lo + hi));
}

// Each joint's 7-segment time over its net displacement: a lower bound whether
// or not the joint moves monotonically (monotone knots alone do not make the
// spline between them monotone, so the total displacement is not used).
double joint_lower_bound(const Result& r, const Vec2& jerk, int j) {
  const double D = std::abs(r.knot_angles.back()[j] - r.knot_angles.front()[j]);
  const auto& lim = r.problem.limits;
  return seven_segment_reference(D, lim.velocity[j], lim.acceleration[j], jerk[j]);
}

void expect_valid(const Result& r, const Vec2& jerk) {
  ASSERT_TRUE(r.details_as<OptimalDetails>() && r.details_as<OptimalDetails>()->jerk)
      << r.status.message;
  const auto& report = *r.details_as<OptimalDetails>()->jerk;
  const auto& lim = r.problem.limits;
  EXPECT_TRUE(r.checks.all_hold())
      << r.status.message << " ratio " << r.details_as<OptimalDetails>()->limit_ratio;
  EXPECT_TRUE(r.status.ok()) << r.status.name() << ": " << r.status.message;
  EXPECT_TRUE(report.converged) << report.solver_message;
  ASSERT_TRUE(r.checks.jerk_ratio);
  const Dense d = dense(r);
  const Vec2 max_jerk = r.max_jerk(), max_torque = r.max_torque();
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_LE(d.velocity[j], lim.velocity[j] * (1.0 + kLimitSlack));
    EXPECT_LE(d.acceleration[j], lim.acceleration[j] * (1.0 + kLimitSlack));
    EXPECT_LE(d.jerk[j], jerk[j] * (1.0 + kLimitSlack));
    // The reported continuous maxima bound the dense sampling.
    EXPECT_GE(r.maxima.velocity[j], d.velocity[j] * (1.0 - kBoundSlack));
    EXPECT_GE(r.maxima.acceleration[j], d.acceleration[j] * (1.0 - kBoundSlack));
    EXPECT_GE(max_jerk[j], d.jerk[j] * (1.0 - kBoundSlack));
    EXPECT_GE(max_torque[j], d.torque[j] * (1.0 - kBoundSlack));
    EXPECT_NEAR((*r.checks.jerk_ratio)[j], max_jerk[j] / jerk[j], 1e-12);
  }
  // Rest with zero acceleration at both ends.
  for (double t : {0.0, r.duration}) {
    const JointState s = r.state(t);
    EXPECT_LT(s.dphi.norm(), 1e-9);
    EXPECT_LT(s.ddphi.norm(), 1e-9);
  }
  // Continuous accelerations: across every stage boundary the change is O(J eps),
  // and the waypoints carry the exact value there.
  const auto& law = r.motion.law;
  const auto& wp = r.details_as<OptimalDetails>()->waypoints;
  ASSERT_EQ(wp.size(), law.t.size());
  for (std::size_t k = 1; k + 1 < law.t.size(); ++k) {
    const Vec2 after = r.state(law.t[k] + kEps).ddphi, before = r.state(law.t[k] - kEps).ddphi;
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(after[j] - before[j]), 2.0 * kEps * jerk[j] * 1.01 + 1e-9)
          << "boundary " << k;
      ASSERT_NEAR(wp[k].ddphi[j], r.state(law.t[k]).ddphi[j], 1e-9) << "waypoint " << k;
    }
  }
  // Lower bounds: the jerk-free optimum and each joint's 7-segment time.
  EXPECT_GE(r.duration, report.jerk_free_duration * (1.0 - 1e-4));
  for (int j = 0; j < 2; ++j) EXPECT_GE(r.duration, joint_lower_bound(r, jerk, j) * (1.0 - 1e-9));
  EXPECT_EQ(r.knot_times.size(), r.problem.knots.size());
  EXPECT_DOUBLE_EQ(r.knot_times.back(), r.duration);
}

class PathH : public ::testing::TestWithParam<double> {};

TEST_P(PathH, LimitsHoldOnTheContinuousLaw) {
  const Vec2 jerk = Vec2(1.0, 2.0) * GetParam();
  const Result& r = path_h_plan(jerk);
  const auto& rep = *r.details_as<OptimalDetails>()->jerk;
  const Vec2 ratio = r.checks.jerk_ratio.value_or(Vec2::Zero());
  std::printf("path H, jerk (%g, %g): %.5f s (jerk-free %.5f s), limit ratio %.6f, jerk ratio "
              "(%.6f, %.6f), %zu stages, %d iterations, %d rounds\n",
              jerk[0], jerk[1], r.duration, rep.jerk_free_duration,
              r.details_as<OptimalDetails>()->limit_ratio, ratio[0], ratio[1], rep.stages,
              rep.iterations, r.details_as<OptimalDetails>()->refinements);
  expect_valid(r, jerk);
}

INSTANTIATE_TEST_SUITE_P(Jerk, PathH, ::testing::Values(0.1, 0.5, 2.0));

TEST(Jerk, DurationFallsWithTheJerkLimitTowardsTheJerkFreeOne) {
  double last = std::numeric_limits<double>::infinity(), jerk_free = 0.0;
  for (double f : {0.1, 0.5, 2.0, 20.0}) {
    const Result& r = path_h_plan(Vec2(f, 2.0 * f));
    if (!kWithIpopt && r.status.code == StatusCode::not_converged)
      GTEST_SKIP() << "jerk factor " << f
                   << " needs the Ipopt fallback, not built in: " << r.status.message;
    EXPECT_LT(r.duration, last) << "jerk factor " << f;
    last = r.duration;
    jerk_free = r.details_as<OptimalDetails>()->jerk->jerk_free_duration;
  }
  EXPECT_LT(last, jerk_free * 1.01);  // jerk (20, 40): within 1 % of the jerk-free optimum
}

TEST(Jerk, SingleJointStraightLineIsTheSevenSegmentProfile) {
  // Tip knots on a circle of radius 2.5 m about the shoulder: phi2 stays
  // constant, phi1 moves linearly in the chord-length parameter.
  std::vector<Vec2> tips;
  const double from = pi / 6.0, to = 2.0 * pi / 3.0;
  for (int k = 0; k <= 30; ++k) {
    const double th = from + (to - from) * k / 30.0;
    tips.push_back({2.5 * std::cos(th), 2.5 * std::sin(th)});
  }
  const Problem problem = paper_problem(tips);
  const auto& lim = problem.limits;
  for (const Vec2& jerk : {Vec2(0.1, 0.2), Vec2(0.5, 1.0), Vec2(2.0, 4.0)}) {
    const Result r = plan_jerk(problem, jerk);
    const double expected =
        seven_segment_reference(to - from, lim.velocity[0], lim.acceleration[0], jerk[0]);
    std::printf("straight line, J1 = %g: %.5f s, 7-segment %.5f s\n", jerk[0], r.duration,
                expected);
    EXPECT_NEAR(r.duration, expected, 5e-3 * expected);
    EXPECT_NEAR(seven_segment_time(to - from, lim.velocity[0], lim.acceleration[0], jerk[0]),
                expected, 1e-9 * expected);
    expect_valid(r, jerk);
  }
}

TEST(Jerk, DefaultGridWithinOnePercentOfAFinerOne) {
  // Twice finer always; four times finer with TWOLINK_SLOW_TESTS=1.
  const Vec2 jerk(0.5, 1.0);
  const Result& coarse = path_h_plan(jerk);
  const int fine_stages = slow_tests() ? 1000 : 500;
  const Result fine = plan_jerk(path_h(), jerk, fine_stages);
  std::printf("path H, jerk (0.5, 1): default %.5f s (%zu stages), fine %.5f s (%zu stages)\n",
              coarse.duration, coarse.details_as<OptimalDetails>()->jerk->stages, fine.duration,
              fine.details_as<OptimalDetails>()->jerk->stages);
  EXPECT_TRUE(fine.checks.all_hold()) << fine.status.message;
  EXPECT_LE(coarse.duration, fine.duration * 1.01);
  EXPECT_GE(coarse.duration, fine.duration * (1.0 - 1e-3));
}

TEST(Jerk, TorqueLimitsAndProfileHold) {
  Problem problem = path_h();
  SpeedProfile profile;
  // Rest at both ends, about 0.6 m/s in between.
  profile.breakpoints.push_back({1, 0.0});
  for (int k = 11; k <= 51; k += 10)
    profile.breakpoints.push_back({k, 0.6 + 0.05 * std::sin(0.1 * k)});
  profile.breakpoints.push_back({61, 0.0});
  problem.profile = profile;
  const Vec2 jerk(0.5, 1.0);
  // Torque limits 3 % below what the motion without them needs (they bind),
  // but above what holding the arm still anywhere on the path needs.
  const Result free = plan_jerk(problem, jerk, kCoarseStages);
  if (!kWithIpopt && free.status.code == StatusCode::not_converged)
    GTEST_SKIP() << "the profile needs the Ipopt fallback, not built in: " << free.status.message;
  ASSERT_TRUE(free.checks.all_hold()) << free.status.message;
  Vec2 gravity = Vec2::Zero();
  for (const Vec2& phi : free.knot_angles)
    gravity =
        gravity.cwiseMax(inverse_dynamics(problem.arm, phi, Vec2::Zero(), Vec2::Zero()).cwiseAbs());
  problem.limits.torque = (free.max_torque() * 0.97).cwiseMax(gravity * 1.02);
  const Result r = plan_jerk(problem, jerk, kCoarseStages);
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.checks.torque_ratio);
  EXPECT_GE(r.duration, free.duration * (1.0 - kNestedSlack));
  std::printf("profile: %.5f s (%d iterations, %d rounds); with torque limits (%g, %g) N m (free "
              "needs %g, %g): %.5f s (%d iterations, %d rounds)\n",
              free.duration, free.details_as<OptimalDetails>()->jerk->iterations,
              free.details_as<OptimalDetails>()->refinements, (*problem.limits.torque)[0],
              (*problem.limits.torque)[1], free.max_torque()[0], free.max_torque()[1], r.duration,
              r.details_as<OptimalDetails>()->jerk->iterations,
              r.details_as<OptimalDetails>()->refinements);
  ASSERT_TRUE(r.knot_speed_error);
  const Dense d = dense(r);
  for (int j = 0; j < 2; ++j)
    EXPECT_LE(d.torque[j], (*problem.limits.torque)[j] * (1.0 + kLimitSlack));
  // The tip stays under the profile: relative where the profile moves, absolute
  // (at rest) where it is zero, at both ends.
  double excess = 0.0;
  for (double t = 0.0; t <= r.duration; t += 1.0 / kRate) {
    const double bound = *r.profile_speed(t);
    const double speed = r.tip_speed(t);
    excess = std::max(excess, bound > 0.0 ? speed / bound - 1.0 : speed);
  }
  EXPECT_LE(excess, kLimitSlack);
}

TEST(Jerk, DegenerateJerkLimitsAreInputErrors) {
  const auto message = [&](const Vec2& jerk) {
    return test::input_error_message([&] { plan_jerk(path_h(), jerk); });
  };
  EXPECT_NE(message({0.0, 1.0}).find("limits.jerk[0] (joint 1)"), std::string::npos)
      << message({0.0, 1.0});
  EXPECT_NE(message({1.0, -2.0}).find("limits.jerk[1] (joint 2)"), std::string::npos);
  EXPECT_NE(message({1.0, -2.0}).find("-2"), std::string::npos);
  EXPECT_NE(message({std::nan(""), 1.0}).find("limits.jerk[0] (joint 1)"), std::string::npos);
  EXPECT_NE(message({std::numeric_limits<double>::infinity(), 1.0}).find("limits.jerk"),
            std::string::npos);
  const std::string tiny = message({1e-18, 1.0});
  EXPECT_NE(tiny.find("limits.jerk[0] (joint 1)"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("too small"), std::string::npos) << tiny;
  // The non-throwing entry point names it as invalid input.
  Problem p = path_h();
  p.limits.jerk = Vec2(0.0, 1.0);
  Planner planner;
  Result r;
  EXPECT_EQ(planner.plan(p, optimal(), r).code, StatusCode::invalid_input);
}

TEST(Jerk, PaperMethodReportsItsJerkAgainstTheLimit) {
  Problem p = path_h();
  p.limits.jerk = Vec2(0.5, 1.0);
  const Result r = plan(p);  // paper method: ignores the jerk limit, reports it
  ASSERT_TRUE(r.checks.jerk_ratio);
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR((*r.checks.jerk_ratio)[j], r.max_jerk()[j] / (*p.limits.jerk)[j], 1e-12);
  EXPECT_EQ(r.checks.holds(LimitKind::jerk),
            (r.checks.jerk_ratio->array() <= 1.0 + kLimitCheckTolerance).all());
  if (!r.checks.holds(LimitKind::jerk)) {
    EXPECT_FALSE(r.checks.all_hold());
  }
}

TEST(Jerk, SevenSegmentTimeMatchesTheReference) {
  for (double D : {1e-4, 0.01, 0.3, 1.0, 3.0, 30.0})
    for (double J : {0.05, 1.0, 50.0})
      EXPECT_NEAR(seven_segment_time(D, 0.35, 0.4, J), seven_segment_reference(D, 0.35, 0.4, J),
                  1e-9 * seven_segment_reference(D, 0.35, 0.4, J))
          << D << " " << J;
}

}  // namespace
