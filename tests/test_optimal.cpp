// The time-optimal method: limits on the densely sampled continuous
// result, path H against its lower bound, closed-form single-joint motions,
// torques against the inverse dynamics, the paper example's profile tracking,
// every degenerate input, and seeded random paths, limits and profiles.
#include <twolink/io/paper_example.hpp>
#include <twolink/optimal.hpp>

#include <twolink/dynamics.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include "support/dense.hpp"
#include "support/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using std::numbers::pi;

constexpr double kLimitSlack = 1e-3;    // relative: 0.1 % on the continuous result
constexpr double kProfileSlack = 1e-3;  // [m/s]: the bound on the profile deviation
constexpr double kKnotMatch = 1e-9;     // [rad]: the path passes through every knot
constexpr int kDenseSamples = 20000;    // uniform samples of a result, plus every grid time

// Path H: a half circle of radius 2 about (0, 1), the paper's arm and limits.
Problem path_h(int knots = 61) {
  std::vector<Vec2> tips;
  for (int k = 0; k < knots; ++k) {
    const double theta = pi * k / (knots - 1);
    tips.push_back({2.0 * std::cos(theta), 1.0 + std::sin(theta)});
  }
  return paper_problem(tips);
}

Result plan_optimal(const Problem& problem, const OptimalOptions& optimal = {}) {
  MethodOptions options;
  options.method = Method::optimal;
  options.optimal = optimal;
  return twolink::plan(problem, options);
}

// Largest values of a result over dense samples in time.
struct Dense : test::DenseMaxima {
  double profile_excess = -1.0;    // [m/s] max (tip speed - profile)
  double profile_deviation = 0.0;  // [m/s] max |tip speed - profile|, outside shortfalls
};

bool in_shortfall(const Result& plan, double t) {
  return std::any_of(plan.details_as<OptimalDetails>()->profile_shortfalls.begin(),
                     plan.details_as<OptimalDetails>()->profile_shortfalls.end(),
                     [t](const ProfileShortfall& f) { return t >= f.t_from && t <= f.t_to; });
}

// Every grid time, then `samples` + 1 evenly spaced ones.
Dense dense(const Result& plan, int samples = kDenseSamples) {
  std::vector<double> times(plan.motion.law.t);
  for (double t : test::evenly_spaced_times(plan.duration, samples)) times.push_back(t);
  Dense d;
  static_cast<test::DenseMaxima&>(d) =
      test::dense_maxima(plan, times, [&](std::size_t, double t, const JointState& s) {
        if (!plan.problem.profile) return;
        const double speed = tip_velocity(plan.problem.arm, s.phi, s.dphi).norm();
        const double bound = *plan.profile_speed(t);
        d.profile_excess = std::max(d.profile_excess, speed - bound);
        if (!in_shortfall(plan, t))
          d.profile_deviation = std::max(d.profile_deviation, std::abs(speed - bound));
      });
  return d;
}

// Every limit holds on the dense samples, and the plan's own maxima agree.
void expect_within_limits(const Result& plan) {
  const auto& lim = plan.problem.limits;
  const Dense d = dense(plan);
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_LE(d.velocity[j], lim.velocity[j] * (1.0 + kLimitSlack));
    EXPECT_LE(d.acceleration[j], lim.acceleration[j] * (1.0 + kLimitSlack));
    if (lim.torque) {
      EXPECT_LE(d.torque[j], (*lim.torque)[j] * (1.0 + kLimitSlack));
    }
    // The reported maxima bound every sample: exact per stage for velocity and
    // acceleration, refined peaks for torque.
    EXPECT_LE(d.velocity[j], plan.maxima.velocity[j] * (1.0 + 1e-9) + 1e-12);
    EXPECT_LE(d.acceleration[j], plan.maxima.acceleration[j] * (1.0 + 1e-9) + 1e-12);
    EXPECT_LE(d.torque[j], plan.max_torque()[j]);
  }
  EXPECT_TRUE(plan.checks.all_hold())
      << "limit ratio " << plan.details_as<OptimalDetails>()->limit_ratio;
  EXPECT_EQ(plan.status.code, StatusCode::ok) << plan.status.message;
  if (plan.problem.profile) {
    EXPECT_LE(d.profile_excess, kProfileSlack);
  }
  for (std::size_t k = 0; k < plan.knot_angles.size(); ++k)
    EXPECT_LT((plan.state(plan.knot_times[k]).phi - plan.knot_angles[k]).norm(), kKnotMatch)
        << "knot " << k + 1;
  EXPECT_NEAR(plan.state(0.0).dphi.norm(), 0.0, 1e-12);
  EXPECT_NEAR(plan.state(plan.duration).dphi.norm(), 0.0, 1e-12);
}

TEST(Optimal, PathHReachesTheJoint1LowerBound) {
  // Joint 1 alone: 2.2143 rad at 0.35 rad/s with 0.4 rad/s^2 ramps.
  const Result plan = plan_optimal(path_h());
  const double travel = std::abs(plan.knot_angles.back()[0] - plan.knot_angles.front()[0]);
  const double bound = travel / 0.35 + 0.35 / 0.4;
  EXPECT_NEAR(bound, 7.2016, 1e-4);
  EXPECT_GE(plan.duration, bound * (1.0 - 1e-6));
  EXPECT_LE(plan.duration, bound * 1.002);
  expect_within_limits(plan);
}

TEST(Optimal, PathHWithBindingTorqueLimitsIsSlowerAndStaysWithinThem) {
  Problem input = path_h();
  input.limits.torque = Vec2(130.0, 75.0);
  const Result plan = plan_optimal(input);
  EXPECT_NEAR(plan.duration, 7.265, 0.002 * 7.265);
  expect_within_limits(plan);
  // The torque limit binds somewhere: the motion is slower than without it.
  EXPECT_GT(plan.details_as<OptimalDetails>()->limit_ratio, 1.0 - 1e-6);
  EXPECT_GT(plan.duration, plan_optimal(path_h()).duration);
}

TEST(Optimal, PathH1001KnotsConverges) {
  const Result plan = plan_optimal(path_h(1001));
  EXPECT_NEAR(plan.duration, 7.2016, 0.002 * 7.2016);
  expect_within_limits(plan);
}

// Tip on an arc about the shoulder: the elbow angle stays fixed and only joint 1
// moves, at a constant rate per unit of arc length (the knots are evenly spaced).
Problem shoulder_arc(double radius, double from_deg, double to_deg, int knots) {
  Problem input = paper_problem({});
  for (int k = 0; k < knots; ++k) {
    const double a = (from_deg + (to_deg - from_deg) * k / (knots - 1)) * pi / 180.0;
    input.knots.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return input;
}

TEST(Optimal, SingleJointBangBangWithCruise) {
  // 90 degrees of shoulder at VL = 0.35, AL = 0.4: the ramps cover
  // VL^2 / AL = 0.306 rad < pi / 2, so T = dist / VL + VL / AL = 5.3631 s.
  const Result plan = plan_optimal(shoulder_arc(2.5, 10.0, 100.0, 31));
  const double dist = pi / 2.0;
  EXPECT_NEAR(plan.duration, dist / 0.35 + 0.35 / 0.4, 1e-4 * plan.duration);
  EXPECT_NEAR(plan.maxima.velocity[0], 0.35, 1e-9);
  EXPECT_NEAR(plan.maxima.acceleration[0], 0.4, 1e-9);
  EXPECT_LT(plan.maxima.velocity[1], 1e-9);  // the elbow never moves
  expect_within_limits(plan);
}

TEST(Optimal, SingleJointShortMoveHasNoCruise) {
  // 10 degrees: 0.1745 rad < 0.306 rad, so it never reaches VL: T = 2 sqrt(dist / AL).
  const Result plan = plan_optimal(shoulder_arc(2.0, 30.0, 40.0, 5));
  const double dist = 10.0 * pi / 180.0;
  EXPECT_NEAR(plan.duration, 2.0 * std::sqrt(dist / 0.4), 1e-4 * plan.duration);
  EXPECT_NEAR(plan.maxima.velocity[0], std::sqrt(dist * 0.4), 1e-4);
  expect_within_limits(plan);
}

TEST(Optimal, PaperExampleFollowsItsProfile) {
  const Problem input = io::paper_example_config(61).problem;
  const Result plan = plan_optimal(input);
  ASSERT_TRUE(plan.knot_speed_error.has_value());
  EXPECT_LE(plan.knot_speed_error->error_norm, 1e-6);
  EXPECT_TRUE(plan.details_as<OptimalDetails>()
                  ->profile_shortfalls.empty());  // the limits allow the profile everywhere
  const Dense d = dense(plan);
  EXPECT_LE(d.profile_excess, kProfileSlack);
  EXPECT_LE(d.profile_deviation, kProfileSlack);
  EXPECT_LE(plan.details_as<OptimalDetails>()->max_profile_excess, kProfileSlack);
  expect_within_limits(plan);
  // The profile's cruise at 0.3 m/s: at knot 16 the tip moves at it.
  EXPECT_NEAR(plan.knot_speed_error->speed[15], 0.3, 1e-9);
}

TEST(Optimal, ProfileShortfallIsReportedWhereLimitsBind) {
  // A profile at 2 m/s on path H: joint 1 (0.35 rad/s) holds the tip far below it.
  Problem input = path_h();
  input.profile = SpeedProfile{{{1, 0.0}, {11, 2.0}, {51, 2.0}, {61, 0.0}}};
  const Result plan = plan_optimal(input);
  ASSERT_FALSE(plan.details_as<OptimalDetails>()->profile_shortfalls.empty());
  const auto& f = plan.details_as<OptimalDetails>()->profile_shortfalls.front();
  EXPECT_LT(f.s_from, f.s_to);
  EXPECT_GE(f.knot_from, 1);
  EXPECT_LE(f.knot_to, 61);
  EXPECT_GT(f.max_deficit, 1.0);
  expect_within_limits(plan);
  // Without the shortfall the duration equals the unprofiled one: the limits rule.
  EXPECT_NEAR(plan.duration, plan_optimal(path_h()).duration, 1e-3 * plan.duration);
}

TEST(Optimal, WaypointsMatchTheContinuousResult) {
  const Result plan = plan_optimal(io::paper_example_config(61).problem);
  ASSERT_EQ(plan.details_as<OptimalDetails>()->waypoints.size(), plan.motion.law.t.size());
  for (const auto& w : plan.details_as<OptimalDetails>()->waypoints) {
    EXPECT_LT((w.phi - plan.state(w.t).phi).norm(), 1e-9);
    EXPECT_LT((w.dphi - plan.state(w.t).dphi).norm(), 1e-9);
    for (int j = 0; j < 2; ++j)
      EXPECT_LE(std::abs(w.ddphi[j]), plan.problem.limits.acceleration[j] * (1.0 + kLimitSlack));
  }
  EXPECT_EQ(plan.details_as<OptimalDetails>()->waypoints.front().t, 0.0);
  EXPECT_EQ(plan.details_as<OptimalDetails>()->waypoints.back().t, plan.duration);
  const auto samples = sample(plan, 100.0);
  EXPECT_EQ(samples.back().t, plan.duration);
  EXPECT_TRUE(samples.front().profile_speed.has_value());
}

// --- Degenerate input: a correct result or a clear InputError -----------------

// The message of an InputError or of an infeasible status; "" for a plan.
std::string error_of(const Problem& input, const OptimalOptions& options = {}) {
  try {
    const Result result = plan_optimal(input, options);
    if (result.status.code == StatusCode::infeasible) return result.status.message;
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OptimalDegenerate, ZeroSpeedBoundsAreInputErrors) {
  Problem input = path_h(11);
  input.limits.velocity[0] = 0.0;
  EXPECT_NE(error_of(input).find("velocity"), std::string::npos) << error_of(input);
  input = path_h(11);
  input.limits.acceleration[1] = 0.0;
  EXPECT_NE(error_of(input), "");
  input = path_h(11);
  input.profile = SpeedProfile{{{1, 0.0}, {6, 0.0}, {11, 0.0}}};
  EXPECT_NE(error_of(input).find("knot 6"), std::string::npos) << error_of(input);
}

TEST(OptimalDegenerate, GravityAboveTheTorqueLimitAtRest) {
  Problem input = path_h(11);
  input.limits.torque = Vec2(30.0, 75.0);  // the shoulder needs about 97 N m at knot 1
  const std::string what = error_of(input);
  EXPECT_NE(what.find("knot 1"), std::string::npos) << what;
  EXPECT_NE(what.find("gravity"), std::string::npos) << what;
  EXPECT_NE(what.find("joint 1"), std::string::npos) << what;
}

TEST(OptimalDegenerate, TorqueLimitsThatAdmitNoMotionInside) {
  // Enough to hold the arm at both ends (the tip low, near the shoulder's
  // height), not where the path reaches out horizontally.
  Problem input = paper_problem({});
  input.knots = {{0.0, -3.0}, {2.2, -2.2}, {3.0, 0.0}, {2.2, 2.2}, {0.0, 3.0}};
  const auto a = dynamics_coefficients(input.arm, inverse_kinematics(input.arm, input.knots[0]));
  input.limits.torque = Vec2(std::abs(a.a14 * 9.81) + 5.0, 200.0);
  const std::string what = error_of(input);
  EXPECT_NE(what.find("admit no motion"), std::string::npos) << what;
  EXPECT_NE(what.find("limits.torque"), std::string::npos) << what;
}

TEST(OptimalDegenerate, PathThatReversesStopsAtTheTurn) {
  // Out and back along the same line: the joint path speed vanishes at the turn,
  // where the arm must stop; the result is finite and within every limit.
  Problem input = paper_problem({});
  input.knots = {{2.0, 0.5}, {2.5, 0.5}, {2.0, 0.5}};
  const Result plan = plan_optimal(input);
  EXPECT_TRUE(std::isfinite(plan.duration));
  EXPECT_GT(plan.duration, 0.0);
  EXPECT_LT(plan.state(plan.knot_times[1]).dphi.norm(), 1e-6);
  expect_within_limits(plan);
}

TEST(OptimalDegenerate, TwoKnotsAndInvalidOptions) {
  Problem input = paper_problem({});
  input.knots = {{2.0, 0.0}, {2.0, 1.0}};
  expect_within_limits(plan_optimal(input));
  OptimalOptions options;
  options.min_stages = 0;
  EXPECT_NE(error_of(input, options).find("min_stages"), std::string::npos);
  options = {};
  options.refine_factor = 0;
  EXPECT_NE(error_of(input, options).find("refine_factor"), std::string::npos);
  input.knots = {{2.0, 0.0}, {4.0, 0.0}};
  EXPECT_NE(error_of(input).find("out of reach"), std::string::npos);
}

// --- Seeded random paths, limits and profiles ----------------------------------

// A random walk of the tip inside the annulus 0.8 m < r < 3.0 m.
Problem random_input(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  Problem input = paper_problem({});
  input.elbow = unit(rng) < 0.5 ? Elbow::positive : Elbow::negative;
  const int knots = 2 + static_cast<int>(unit(rng) * 24.0);
  double r = uniform(1.0, 2.9), a = uniform(-pi / 2.0, pi), heading = uniform(-pi, pi);
  Vec2 p(r * std::cos(a), r * std::sin(a));
  input.knots.push_back(p);
  while (static_cast<int>(input.knots.size()) < knots) {
    heading += std::normal_distribution<double>(0.0, 0.6)(rng);
    const Vec2 next = p + uniform(0.05, 0.4) * Vec2(std::cos(heading), std::sin(heading));
    if (next.norm() < 0.8 || next.norm() > 3.0) {
      heading += pi / 2.0;  // turn away from the edge
      continue;
    }
    input.knots.push_back(p = next);
  }
  input.limits.velocity = Vec2(uniform(0.1, 2.0), uniform(0.1, 2.0));
  input.limits.acceleration = Vec2(uniform(0.1, 3.0), uniform(0.1, 3.0));
  if (unit(rng) < 0.4) {
    // Torque limits above the gravity torque at every knot, by a random margin.
    Vec2 g = Vec2::Zero();
    for (const Vec2& phi : inverse_kinematics(input.arm, input.knots, input.elbow)) {
      const auto c = dynamics_coefficients(input.arm, phi);
      g = g.cwiseMax(Vec2(std::abs(c.a14), std::abs(c.a24)) * input.arm.g);
    }
    input.limits.torque = Vec2(g[0] * uniform(1.05, 2.0) + uniform(1.0, 20.0),
                               g[1] * uniform(1.05, 2.0) + uniform(1.0, 20.0));
  }
  if (unit(rng) < 0.5 && knots >= 3) {
    SpeedProfile profile;
    profile.breakpoints.push_back({1, 0.0});
    for (int k = 2; k < knots; ++k)
      if (unit(rng) < 0.3) profile.breakpoints.push_back({k, uniform(0.05, 1.0)});
    profile.breakpoints.push_back({knots, 0.0});
    if (profile.breakpoints.size() > 2) input.profile = profile;
  }
  return input;
}

TEST(OptimalRandom, LimitsHoldOnTheDenseResult) {
  const std::uint64_t seed = test::seed();
  const std::uint64_t cases = test::cases(std::uint64_t{150});
  int rejected = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    std::mt19937_64 rng(seed + c);
    const Problem input = random_input(rng);
    SCOPED_TRACE(test::reproduce(seed + c));
    const Result plan = plan_optimal(input);
    if (plan.status.code == StatusCode::infeasible) {
      // Only torque limits can make a valid path infeasible.
      EXPECT_TRUE(input.limits.torque.has_value()) << plan.status.message;
      ++rejected;
    } else {
      ASSERT_TRUE(std::isfinite(plan.duration));
      ASSERT_GT(plan.duration, 0.0);
      expect_within_limits(plan);
    }
    if (testing::Test::HasFatalFailure()) return;
  }
  EXPECT_LT(rejected, static_cast<int>(cases / 4 + 1));
}

// The profile from rest: speed and bound both grow as sqrt of the distance from
// the start, and the excess peaked between the first stage's first two samples
// while both lay on the bound (1.6 mm/s above the profile, with 0.08 mm/s
// reported). The problem is the random case that found it.
TEST(Optimal, ProfileExcessBetweenTheFirstSamplesFromRestIsFound) {
  std::mt19937_64 rng(20262081);
  const Problem input = random_input(rng);
  ASSERT_TRUE(input.profile.has_value());
  const Result plan = plan_optimal(input);
  ASSERT_EQ(plan.status.code, StatusCode::ok) << plan.status.message;
  const double t1 = plan.motion.law.t[1];  // the first stage, densely
  double excess = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = t1 * k / 10000;
    excess = std::max(excess, plan.tip_speed(t) - *plan.profile_speed(t));
  }
  EXPECT_LE(excess, 2.0 * kProfileRefineExcess);
  EXPECT_LE(dense(plan).profile_excess, 2.0 * kProfileRefineExcess);
}

}  // namespace
