// Numeric guards of the core: input that would make the dynamics or the speed fit
// overflow, divide by zero or print misleading numbers is rejected with a message
// naming the key and the value, or computed finitely.
#include <twolink/paper_arm.hpp>
#include <twolink/twolink.hpp>

#include "../src/check.hpp"
#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using test::input_error_message;
using ::testing::AllOf;
using ::testing::HasSubstr;

Problem small_input() {
  return paper_problem({{1.0, 1.0}, {1.2, 1.2}, {1.4, 1.4}, {1.6, 1.4}, {1.8, 1.2}, {2.0, 1.0}});
}

// The paper's method with the paper's initial duration.
Result plan_paper(const Problem& problem) {
  MethodOptions options;
  options.paper.tf = 8.0 * std::numbers::pi;
  return twolink::plan(problem, options);
}

bool all_finite(const Result& plan, double rate) {
  for (const Sample& s : sample(plan, rate))
    if (!s.phi.allFinite() || !s.dphi.allFinite() || !s.ddphi.allFinite() || !s.tau.allFinite() ||
        !std::isfinite(s.speed))
      return false;
  return true;
}

TEST(Guards, HugePayloadMassIsRejectedNotNaN) {
  Problem input = small_input();
  input.arm.mb = 1e300;
  EXPECT_EQ(input_error_message([&] { plan_paper(input); }),
            "arm.mb = 1e+300 kg is too large for the dynamics to be computed (at most 1e+12 kg)");
  input.arm.mb = kMaxArmMass;  // the bound itself is computed, finitely
  EXPECT_TRUE(all_finite(plan_paper(input), 10.0));
}

TEST(Guards, HugeLengthsInertiasAndGravityAreRejected) {
  const auto message = [](auto change) {
    ArmParams arm = paper_arm();
    change(arm);
    return input_error_message([&] { validate(arm); });
  };
  EXPECT_EQ(message([](ArmParams& a) { a.l1 = 1e200; }),
            "arm.l1 = 1e+200 m is too large for the dynamics to be computed (at most 1e+06 m)");
  EXPECT_THAT(message([](ArmParams& a) { a.lc2 = 2e6; }), HasSubstr("arm.lc2 = 2e+06 m"));
  EXPECT_EQ(message([](ArmParams& a) { a.I2 = 1e16; }),
            "arm.I2 = 1e+16 kg m^2 is too large for the dynamics to be computed (at most 1e+15 "
            "kg m^2)");
  EXPECT_EQ(message([](ArmParams& a) { a.g = -1e7; }),
            "arm.g = -1e+07 m/s^2 is too large for the dynamics to be computed (at most 1e+06 "
            "m/s^2)");
  EXPECT_EQ(message([](ArmParams&) {}), "no error");
}

TEST(Guards, ProfileSpeedAboveTheBoundIsRejected) {
  const SpeedProfile profile{{{1, 0.0}, {3, 2e6}, {6, 0.0}}};
  EXPECT_EQ(input_error_message([&] { validate(profile, 6); }),
            "speed_profile[1] (knot 3) speed 2e+06 m/s is above 1e+06 m/s, more than any arm's "
            "tip moves");
}

TEST(Guards, TinyInteriorProfileSpeedNextToAFastOneIsRejected) {
  const SpeedProfile profile{{{1, 0.0}, {2, 1e-6}, {3, 10.0}, {4, 10.0}, {5, 0.3}, {6, 0.0}}};
  EXPECT_EQ(input_error_message([&] { validate(profile, 6); }),
            "speed_profile[1] (knot 2) speed 1e-06 m/s is less than 1e-06 of the 10 m/s of "
            "speed_profile[2] (knot 3): the tip would all but stop inside the path and the "
            "speed fit cannot follow it");
}

TEST(Guards, InteriorZeroProfileSpeedSaysTheTipWouldStop) {
  const SpeedProfile zeros{{{1, 0.0}, {3, 0.0}, {6, 0.0}}};
  EXPECT_EQ(input_error_message([&] { validate(zeros, 6); }),
            "speed_profile[1] (knot 3): interior breakpoint 1 is 0 m/s: the tip would stop "
            "inside the path and never arrive");
}

// A profile the splines cannot follow: the fit's factors shrink some intervals
// every iteration. The knot times must stay strictly increasing (no division by
// zero between breakpoints that share a time) and every output finite.
TEST(Guards, UnfollowableProfileKeepsTheFitFinite) {
  Problem input = small_input();
  input.profile = SpeedProfile{{{1, 0.0}, {2, 1e-3}, {3, 10.0}, {4, 10.0}, {5, 1e-3}, {6, 0.0}}};
  // The fit itself stays finite; a selected motion that would last longer than
  // kMaxTf is refused as a profile the fit cannot follow.
  const std::vector<Vec2> angles = inverse_kinematics(input.arm, input.knots);
  const SpeedFitResult fit = fit_speed_profile(
      input.arm, angles, uniform_knot_times(angles.size(), 100.0), *input.profile);
  const auto check_fit = [&](const SpeedFitResult& f) {
    for (int k = 0; k <= SpeedFitOptions{}.iterations; ++k) {
      const auto t = f.knot_times(k);
      for (std::size_t i = 1; i < t.size(); ++i)
        ASSERT_GT(t[i] - t[i - 1], 0.0) << "iteration " << k << " knot " << i + 1;
      for (double v : f.knot_speeds(k)) ASSERT_TRUE(std::isfinite(v));
      ASSERT_TRUE(std::isfinite(f.history[static_cast<std::size_t>(k)].error_norm));
    }
  };
  check_fit(fit);
  try {
    const Result result = plan_paper(input);
    EXPECT_TRUE(result.maxima.velocity.allFinite());
    EXPECT_TRUE(result.maxima.acceleration.allFinite());
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot follow speed_profile"));
  }
}

TEST(Guards, ProfileSpeedsBetweenBreakpointsThatShareATimeAreFinite) {
  const SpeedProfile profile{{{1, 0.0}, {2, 1.0}, {3, 0.0}}};
  const std::vector<double> times{0.0, 1.0, 1.0};  // collapsed: no slope, no division by zero
  for (double v : profile_speeds_at_knots(profile, times)) EXPECT_TRUE(std::isfinite(v));
  EXPECT_TRUE(std::isfinite(profile_speed(profile, times, 1.0)));
}

TEST(Guards, KnotOnTheReachCircleUpToRoundOffShowsTheDifference) {
  const ArmParams arm = paper_arm();  // l1 + l2 = 3.2 m
  const double y = std::nextafter(3.2, 4.0);
  const std::vector<Vec2> knots{{1.0, 1.0}, {y, 0.0}};
  const auto message = input_error_message([&] { inverse_kinematics(arm, knots); });
  EXPECT_THAT(message, AllOf(HasSubstr("knot 2"), HasSubstr("out of reach"),
                             HasSubstr("distance 3.200000000000001 m > l1+l2 = 3.2 m"),
                             HasSubstr("(by 4.44089e-16 m)")));
  // Far out, 6 digits tell them apart.
  EXPECT_THAT(input_error_message([&] {
                inverse_kinematics(arm, Vec2{5.0, 5.0});
              }),
              HasSubstr("distance 7.07107 m > l1+l2 = 3.2 m (by 3.87107 m)"));
}

TEST(Guards, TinyKnotIsPrintedAsItsValueNotAsZero) {
  ArmParams arm = paper_arm();
  arm.l2 = 1.0;  // |l1 - l2| = 0.6 m
  EXPECT_THAT(input_error_message([&] {
                inverse_kinematics(arm, Vec2{1e-300, 0.0});
              }),
              AllOf(HasSubstr("point (y=1e-300, z=0)"), HasSubstr("distance 1e-300 m < |l1-l2|")));
  EXPECT_THAT(input_error_message([&] {
                inverse_kinematics(arm, Vec2{0.0, 0.0});
              }),
              HasSubstr("point (y=0, z=0) is at the shoulder"));
  // With l1 = l2 the folded arm reaches the shoulder: a finite pose.
  EXPECT_TRUE(inverse_kinematics(paper_arm(), Vec2{1e-300, 0.0}).allFinite());
}

TEST(Guards, TfOutsideItsRangeIsRejectedByRequireInRange) {
  for (const double tf : {1e308, 1e-300, 5e-324, 1e10, 1e-7, std::nan("")}) {
    const auto message =
        input_error_message([&] { detail::require_in_range("tf", tf, kMinTf, kMaxTf, "s"); });
    EXPECT_EQ(message, "tf must be between 1e-06 and 1e+09 s, got " + detail::num(tf) + " s");
  }
  EXPECT_NO_THROW(detail::require_in_range("tf", 8.0, kMinTf, kMaxTf, "s"));
  EXPECT_NO_THROW(detail::require_in_range("tf", kMaxTf, kMinTf, kMaxTf, "s"));
}

}  // namespace
