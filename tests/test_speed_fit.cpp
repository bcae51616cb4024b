// The speed profile (method.md section 4) and the nonlinear time scaling
// (section 5): profile evaluation, the error and lambda norms, the interval
// update with its clamps, and the selection rule.
#include <twolink/paper_arm.hpp>
#include <twolink/twolink.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "support/input_error.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace {

using namespace twolink;
using testing::HasSubstr;

// Ramp up over knots 1-3, cruise to knot 5, ramp down to knot 7.
const SpeedProfile kTrapezoid{{{1, 0.0}, {3, 0.2}, {5, 0.2}, {7, 0.0}}};

TEST(SpeedProfile, LinearInTimeBetweenBreakpointKnots) {
  // Uneven knot times: the profile follows the TIMES of knots 1, 3, 5, 7.
  const std::vector<double> t{0.0, 1.0, 4.0, 5.0, 6.0, 6.5, 10.0};
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, -1.0), 0.0);  // before the start
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 1.0), 0.05);  // a quarter up the 4 s ramp
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 4.0), 0.2);   // at knot 3
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 5.5), 0.2);   // cruise
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 8.0), 0.1);   // half way down knots 5-7 (6..10 s)
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(profile_speed(kTrapezoid, t, 11.0), 0.0);  // after the end
  const auto at_knots = profile_speeds_at_knots(kTrapezoid, t);
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(at_knots[i], profile_speed(kTrapezoid, t, t[i]), 1e-15) << "knot " << i + 1;
}

TEST(SpeedProfile, ValidationNamesTheBreakpoint) {
  const auto message = [](const SpeedProfile& p, std::size_t n) {
    return test::input_error_message([&] { validate(p, n); });
  };
  EXPECT_THAT(message({{{2, 0.0}, {7, 0.0}}}, 7), HasSubstr("must start at knot 1"));
  EXPECT_THAT(message({{{1, 0.0}, {6, 0.0}}}, 7), HasSubstr("must end at the last knot 7"));
  EXPECT_THAT(message({{{1, 0.0}, {4, 0.1}, {3, 0.1}, {7, 0.0}}}, 7),
              HasSubstr("strictly increase, but 3 follows 4"));
  EXPECT_THAT(message({{{1, 0.0}, {4, -0.1}, {7, 0.0}}}, 7),
              HasSubstr("(knot 4) speed must be non-negative, got -0.1"));
  EXPECT_THAT(message({{{1, 0.1}, {7, 0.0}}}, 7), HasSubstr("must be 0 (the arm starts and ends"));
  EXPECT_THAT(message({{{1, 0.0}, {4, 0.0}, {7, 0.0}}}, 7),
              HasSubstr("(knot 4): interior breakpoint 1 is 0 m/s: the tip would stop inside "
                        "the path"));
  EXPECT_EQ(message(kTrapezoid, 7), "no error");
}

TEST(SpeedFit, SelectionRulePrefersLambdaNormNearOneOnThePlateau) {
  const auto it = [](int k, double e, double l) { return SpeedFitIteration{k, 1.0, e, l}; };
  // E* = 0.010 at iteration 3; the plateau (<= 0.011) holds 2, 3 and 4; 4 has
  // the lambda norm closest to 1.
  std::vector<SpeedFitIteration> h{it(0, 0.5, 0.4),    it(1, 0.1, 0.9),      it(2, 0.0105, 1.01),
                                   it(3, 0.010, 0.97), it(4, 0.0109, 1.001), it(5, 0.02, 1.0)};
  EXPECT_EQ(select_best_iteration(h, 0.10), 4);
  // A narrower plateau holds iteration 3 alone: the least error wins.
  EXPECT_EQ(select_best_iteration(h, 0.01), 3);
  // Ties in |1 - lambda_norm| go to the earliest iteration.
  std::vector<SpeedFitIteration> tie{it(0, 0.010, 1.02), it(1, 0.010, 0.98), it(2, 0.010, 1.02)};
  EXPECT_EQ(select_best_iteration(tie, 0.10), 0);
}

// A short straight path, four knots.
std::vector<Vec2> line_angles(const ArmParams& arm) {
  return inverse_kinematics(arm, std::vector<Vec2>{{2.0, 0.5}, {2.0, 0.7}, {2.0, 0.9}, {2.0, 1.1}});
}

TEST(SpeedFit, ErrorNormAndLambdaNormFollowTheirDefinitions) {
  const ArmParams arm = paper_arm();
  const auto phi = line_angles(arm);
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0};
  const SpeedProfile profile{{{1, 0.0}, {2, 0.3}, {3, 0.3}, {4, 0.0}}};
  const auto e = knot_speed_error(arm, phi, t, profile);
  // Ends: both speeds 0 (clamped spline, profile at rest): E = 0.
  EXPECT_EQ(e.speed.front(), 0.0);
  EXPECT_EQ(e.error.front(), 0.0);
  EXPECT_EQ(e.error.back(), 0.0);
  for (std::size_t i = 1; i < 3; ++i)
    EXPECT_NEAR(e.error[i], (e.speed[i] - 0.3) / std::max(e.speed[i], 0.3), 1e-15);
  EXPECT_NEAR(e.error_norm, std::sqrt((e.error[1] * e.error[1] + e.error[2] * e.error[2]) / 4.0),
              1e-15);

  SpeedFitOptions none;
  none.iterations = 0;
  const auto fit = fit_speed_profile(arm, phi, t, profile, none);
  ASSERT_EQ(fit.history.size(), 1u);
  // lambda_bar_i = (vb_i + vb_{i+1}) / (vbs_i + vbs_{i+1}) over the 3 intervals.
  double sum = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    const double l = (e.speed[i] + e.speed[i + 1]) / (0.3 * ((i > 0) + (i < 2)));
    sum += l * l;
  }
  EXPECT_NEAR(fit.history[0].lambda_norm, std::sqrt(sum / 3.0), 1e-14);
  EXPECT_NEAR(fit.history[0].error_norm, e.error_norm, 1e-15);
}

TEST(SpeedFit, FirstUpdateIsClampedThenTheWiderClampApplies) {
  const ArmParams arm = paper_arm();
  const auto phi = line_angles(arm);
  // Far too fast: every interval wants to stretch a lot, the first update may
  // only stretch by 1.5, the second by 4.
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  const SpeedProfile profile{{{1, 0.0}, {2, 0.01}, {3, 0.01}, {4, 0.0}}};
  SpeedFitOptions options;
  options.iterations = 2;
  const auto fit = fit_speed_profile(arm, phi, t, profile, options);
  ASSERT_EQ(fit.history.size(), 3u);
  EXPECT_NEAR(fit.history[1].tf, 1.5 * 0.3, 1e-12);
  EXPECT_NEAR(fit.history[2].tf, 4.0 * 1.5 * 0.3, 1e-12);
  // The knot times and speeds of each iteration are recorded, starting from the input.
  const auto t0 = fit.knot_times(0);
  EXPECT_EQ(std::vector<double>(t0.begin(), t0.end()), t);
  for (int k = 0; k < 3; ++k) {
    const auto times = fit.knot_times(k);
    EXPECT_NEAR(times.back() - times.front(), fit.history[static_cast<std::size_t>(k)].tf, 1e-15);
    const auto speeds = fit.knot_speeds(k);
    const auto expected = knot_tip_speeds(arm, phi, {times.begin(), times.end()});
    // The fit solves from its intervals, not from differences of the times: round-off.
    for (std::size_t i = 0; i < expected.size(); ++i)
      EXPECT_NEAR(speeds[i], expected[i], 1e-12 * expected[i])
          << "iteration " << k << ", knot " << i + 1;
  }
}

TEST(SpeedFit, RejectsKnotTimesThatDoNotIncreaseOrDoNotMatch) {
  const ArmParams arm = paper_arm();
  const std::vector<Vec2> phi{{0.1, 1.0}, {0.2, 1.1}, {0.3, 1.0}, {0.4, 0.9}};
  const SpeedProfile profile{{{1, 0.0}, {2, 0.01}, {3, 0.01}, {4, 0.0}}};
  EXPECT_EQ(test::input_error_message([&] {
              fit_speed_profile(arm, phi, {0.0, 0.1, 0.1, 0.3}, profile);
            }),
            "speed fit: knot times must strictly increase, but t[2] = 0.1 <= t[1] = 0.1");
  EXPECT_THAT(test::input_error_message([&] {
                fit_speed_profile(arm, phi, {0.0, 0.1, std::nan(""), 0.3}, profile);
              }),
              HasSubstr("t[2]"));
  EXPECT_EQ(test::input_error_message([&] {
              fit_speed_profile(arm, phi, {0.0, 0.1}, profile);
            }),
            "speed fit: 2 knot times for 4 knot angles");
}

TEST(SpeedFit, ConvergesOnAFinePath) {
  // Many knots on a straight line: the fit brings the knot speeds close to the profile.
  std::vector<Vec2> knots;
  for (int i = 0; i <= 80; ++i) knots.emplace_back(2.0, 0.2 + 0.01 * i);
  Problem input = paper_problem(knots);
  input.profile = SpeedProfile{{{1, 0.0}, {11, 0.05}, {71, 0.05}, {81, 0.0}}};
  MethodOptions options;
  options.paper.tf = 8.0 * std::numbers::pi;
  const Result result = twolink::plan(input, options);
  EXPECT_LT(result.knot_speed_error->error_norm, 0.01);
  EXPECT_LT(result.knot_speed_error->error_norm,
            result.details_as<PaperDetails>()->speed_fit->history[0].error_norm / 10);
}

TEST(SpeedFit, OptionsValidation) {
  SpeedFitOptions o;
  o.iterations = -1;
  EXPECT_THROW(validate(o), InputError);
  o = {};
  o.clamp = {1.5, 4.0};
  EXPECT_EQ(test::input_error_message([&] { validate(o); }),
            "speed_fit.clamp [1.5, 4] must contain 1");
  o = {};
  o.first_clamp = {-0.5, 1.5};
  EXPECT_THROW(validate(o), InputError);
}

}  // namespace

namespace {

// The fit's own two-joint solver must agree with the general spline solve (the one
// checked against scipy) to round-off, also where its continuants need rescaling:
// many knots with short intervals make them grow, long intervals make them shrink.
void expect_knot_speeds_of_general_spline(int knots, double dt) {
  const twolink::ArmParams arm = twolink::paper_arm();
  std::vector<twolink::Vec2> phi;
  std::vector<double> t{0.0};
  for (int i = 0; i < knots; ++i) {
    phi.emplace_back(0.3 * std::sin(0.7 * i), 1.0 + 0.4 * std::cos(0.5 * i));
    if (i > 0) t.push_back(t.back() + dt * (1.0 + 0.5 * (i % 3)));
  }
  std::array<std::vector<double>, 2> slopes;
  for (int j = 0; j < 2; ++j) {
    std::vector<double> angle;
    for (const auto& p : phi) angle.push_back(p[j]);
    slopes[j] = twolink::cubic_spline_slopes(t, angle, twolink::BoundaryCondition::clamped(),
                                             twolink::BoundaryCondition::clamped());
  }
  const auto speeds = twolink::knot_tip_speeds(arm, phi, t);
  const twolink::JointTrajectory trajectory(t, phi);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const twolink::Vec2 dphi{slopes[0][i], slopes[1][i]};
    const double expected = twolink::tip_velocity(arm, phi[i], dphi).norm();
    if (expected < twolink::kZeroSpeed)
      EXPECT_EQ(speeds[i], 0.0) << "knot " << i + 1;
    else
      EXPECT_NEAR(speeds[i], expected, 1e-12 * expected) << "knot " << i + 1;
    for (int j = 0; j < 2; ++j)  // the trajectory's splines use the same solver
      EXPECT_NEAR(trajectory.joint(j).knot_slopes()[i], dphi[j], 1e-12 * dphi.norm() + 1e-300)
          << "knot " << i + 1 << ", joint " << j + 1;
  }
}

TEST(SpeedFit, KnotSpeedsEqualTheGeneralSpline) { expect_knot_speeds_of_general_spline(17, 0.2); }
TEST(SpeedFit, KnotSpeedsEqualTheGeneralSplineOnShortIntervals) {
  expect_knot_speeds_of_general_spline(2001, 1e-3);
}
TEST(SpeedFit, KnotSpeedsEqualTheGeneralSplineOnLongIntervals) {
  expect_knot_speeds_of_general_spline(2001, 50.0);
}
TEST(SpeedFit, KnotSpeedsOfFewKnots) {  // the two ends of the solve meet at every parity
  for (int knots = 2; knots <= 9; ++knots) {
    SCOPED_TRACE(testing::Message() << knots << " knots");
    expect_knot_speeds_of_general_spline(knots, 0.5);
  }
}

}  // namespace
