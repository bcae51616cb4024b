// What the paper's method keeps from one plan to the next (the knots' inverse
// kinematics, the speed fit's scratch, the details' storage) never shows in a
// result: a reused Planner, a reused speed-fit workspace and the in-place
// trajectory calls give exactly what fresh ones give, whatever changed between
// the calls.
#include <twolink/io/paper_example.hpp>

#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include "paper/knot_angles.hpp"
#include "support/input_error.hpp"

#include <cmath>
#include <vector>

namespace {

using namespace twolink;

void expect_same_spline(const CubicSpline& a, const CubicSpline& b) {
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.knot_slopes(), b.knot_slopes());
  EXPECT_EQ(a.coefficients(), b.coefficients());
}

void expect_same_trajectory(const JointTrajectory& a, const JointTrajectory& b) {
  for (int j = 0; j < 2; ++j) expect_same_spline(a.joint(j), b.joint(j));
}

// Bitwise the same plan: the reused state must not change a single digit.
void expect_same_plan(const Result& reused, const Result& fresh) {
  ASSERT_EQ(reused.status.code, fresh.status.code) << reused.status.message;
  EXPECT_EQ(reused.knot_angles, fresh.knot_angles);
  EXPECT_EQ(reused.knot_times, fresh.knot_times);
  EXPECT_EQ(reused.duration, fresh.duration);
  for (int j = 0; j < 2; ++j) expect_same_spline(reused.motion.path[j], fresh.motion.path[j]);
  const auto* a = reused.details_as<PaperDetails>();
  const auto* b = fresh.details_as<PaperDetails>();
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  expect_same_trajectory(a->initial, b->initial);
  expect_same_trajectory(a->scaled, b->scaled);
  expect_same_trajectory(a->fitted, b->fitted);
  expect_same_trajectory(a->final, b->final);
  EXPECT_EQ(a->limit_rescale, b->limit_rescale);
  ASSERT_EQ(a->speed_fit.has_value(), b->speed_fit.has_value());
  if (a->speed_fit) {
    EXPECT_EQ(a->speed_fit->best_iteration, b->speed_fit->best_iteration);
    EXPECT_EQ(a->speed_fit->knots, b->speed_fit->knots);
    ASSERT_EQ(a->speed_fit->history.size(), b->speed_fit->history.size());
    for (std::size_t k = 0; k < a->speed_fit->history.size(); ++k)
      EXPECT_EQ(a->speed_fit->history[k].error_norm, b->speed_fit->history[k].error_norm) << k;
  }
}

Result fresh_plan(const Problem& problem, const MethodOptions& options) {
  Planner planner;
  Result result;
  planner.plan(problem, options, result);
  return result;
}

TEST(PaperReuse, APlannerReplanningChangedInputsMatchesAFreshOne) {
  const io::Config config = io::paper_example_config(61);
  const MethodOptions& options = config.method;
  // The same number of knots each time, so that only values tell the plans apart.
  Problem moved = config.problem;
  for (Vec2& knot : moved.knots) knot += Vec2(0.01, -0.02);  // [m]
  Problem longer_forearm = config.problem;
  longer_forearm.arm.l2 += 0.05;  // [m]
  Problem other_elbow = config.problem;
  other_elbow.elbow = config.problem.elbow == Elbow::negative ? Elbow::positive : Elbow::negative;
  Problem no_profile = config.problem;
  no_profile.profile.reset();
  Planner planner;
  Result result;
  const std::vector<const Problem*> sequence{&config.problem, &moved,      &longer_forearm,
                                             &other_elbow,    &no_profile, &config.problem};
  for (const Problem* p : sequence) {
    planner.plan(*p, options, result);
    const Result fresh = fresh_plan(*p, options);
    expect_same_plan(result, fresh);
    if (p == &no_profile) {
      EXPECT_FALSE(result.details_as<PaperDetails>()->speed_fit);
    }
  }
}

TEST(PaperReuse, KnotsThatDifferOnlyInTheSignOfAZeroAreSolvedAgain) {
  // A first knot on the negative y axis: atan2(+0, y) = pi, atan2(-0, y) = -pi.
  Problem problem;
  problem.arm = paper_arm();
  problem.knots = {{-1.5, 0.0}, {-1.4, 0.3}, {-1.2, 0.5}};
  Problem mirrored = problem;
  mirrored.knots[0][1] = -0.0;
  const auto fresh = inverse_kinematics(mirrored.arm, mirrored.knots, mirrored.elbow);
  ASSERT_NE(fresh, inverse_kinematics(problem.arm, problem.knots, problem.elbow));
  detail::KnotAngleCache cache;
  cache.of(problem);
  EXPECT_EQ(cache.of(mirrored), fresh);
}

// Two sets of knot angles with the same count: a workspace kept from the first
// fit must not lend the first set's per-knot terms to the second.
std::vector<Vec2> angles(double phase) {
  std::vector<Vec2> phi;
  for (int i = 0; i < 21; ++i)
    phi.emplace_back(0.3 + 0.05 * i + 0.1 * std::sin(phase + 0.2 * i),
                     1.0 + 0.4 * std::cos(0.15 * i));
  return phi;
}

TEST(PaperReuse, ASpeedFitWorkspaceGivesTheFreeFunctionsFit) {
  const ArmParams arm = paper_arm();
  const SpeedProfile profile{{{1, 0.0}, {6, 0.3}, {15, 0.3}, {21, 0.0}}};
  const std::vector<double> times = uniform_knot_times(21, 4.0);
  SpeedFitWorkspace workspace;
  SpeedFitResult reused;
  for (const double phase : {0.0, 0.7, 0.7, 0.0}) {
    const auto phi = angles(phase);
    fit_speed_profile(arm, phi, times, profile, {}, workspace, reused);
    const SpeedFitResult fresh = fit_speed_profile(arm, phi, times, profile, {});
    EXPECT_EQ(reused.best_iteration, fresh.best_iteration);
    EXPECT_EQ(reused.knots, fresh.knots);
    ASSERT_EQ(reused.history.size(), fresh.history.size());
    for (std::size_t k = 0; k < fresh.history.size(); ++k) {
      EXPECT_EQ(reused.history[k].error_norm, fresh.history[k].error_norm) << k;
      EXPECT_EQ(reused.history[k].lambda_norm, fresh.history[k].lambda_norm) << k;
    }
  }
}

TEST(PaperReuse, InPlaceTrajectoryCallsEqualTheValueReturningOnes) {
  const auto phi = angles(0.3);
  TrajectoryWorkspace workspace;
  const JointTrajectory a(uniform_knot_times(21, 2.0), phi);
  const JointTrajectory b(uniform_knot_times(21, 5.0), angles(1.1));
  // Refitted over b's storage, from a's knot times, then from its own.
  JointTrajectory t = b;
  t.refit(a.knot_times(), phi, workspace);
  expect_same_trajectory(t, a);
  t.refit(t.knot_times(), phi, workspace);
  expect_same_trajectory(t, a);
  // Scaled into another trajectory and into itself.
  JointTrajectory scaled = b;
  a.time_scaled(1.7, scaled);
  expect_same_trajectory(scaled, a.time_scaled(1.7));
  t.time_scaled(1.7, t);
  expect_same_trajectory(t, a.time_scaled(1.7));
  // Both peaks of each joint in one pass: the same numbers as one order at a time.
  const auto [velocity, acceleration] = b.max_abs_rates();
  EXPECT_EQ(velocity, b.max_abs_velocity());
  EXPECT_EQ(acceleration, b.max_abs_acceleration());
  EXPECT_GT(velocity.minCoeff(), 0.0);
}

TEST(PaperReuse, ARefitOnBadInputThrowsAndLeavesTheTrajectoryAsItWas) {
  const auto phi = angles(0.3);
  TrajectoryWorkspace workspace;
  const JointTrajectory original(uniform_knot_times(21, 2.0), phi);
  JointTrajectory t = original;
  std::vector<double> times = uniform_knot_times(21, 3.0);
  times[7] = times[6];  // not increasing
  EXPECT_EQ(test::input_error_message([&] { t.refit(times, phi, workspace); }),
            "spline: x must strictly increase, but x[7] = 0.9 <= x[6] = 0.9");
  expect_same_trajectory(t, original);
  EXPECT_EQ(
      test::input_error_message([&] { t.refit(std::vector<double>(20, 1.0), phi, workspace); }),
      "trajectory: 20 knot times for 21 knot angles");
  expect_same_trajectory(t, original);
}

}  // namespace
