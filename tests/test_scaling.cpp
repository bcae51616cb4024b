// Linear time scaling (method.md section 3): every limit holds on the continuous
// scaled spline; with `tight` the binding limit holds with equality.
#include <twolink/paper_arm.hpp>
#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include "support/input_error.hpp"

#include <cmath>
#include <numbers>

namespace {

using namespace twolink;

// Peaks found by brute force, independent of the spline's exact extrema.
Vec2 dense_peak(const JointTrajectory& traj, int order) {
  Vec2 peak = Vec2::Zero();
  const auto& t = traj.knot_times();
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    for (int k = 0; k <= 200; ++k) {
      const double tk = t[i] + (t[i + 1] - t[i]) * k / 200.0;
      const Vec2 v = order == 1 ? traj.velocity(tk) : traj.acceleration(tk);
      peak = peak.cwiseMax(v.cwiseAbs());
    }
  return peak;
}

// A wavy path, fast enough that both limits bind before scaling.
std::vector<Vec2> wavy_angles() {
  std::vector<Vec2> phi;
  for (int i = 0; i < 25; ++i) phi.emplace_back(0.8 * std::sin(0.4 * i), 1.2 * std::cos(0.3 * i));
  return phi;
}

JointTrajectory fast_trajectory(double tf) {
  return JointTrajectory(uniform_knot_times(25, tf), wavy_angles());
}

constexpr double kRoundOff = 1e-12;

TEST(LinearScaling, EveryLimitHoldsAfterScalingBothVariants) {
  const JointLimits limits{{0.35, 0.5}, {0.4, 0.8}, std::nullopt, std::nullopt, std::nullopt};
  for (auto variant : {LinearScalingVariant::paper, LinearScalingVariant::tight}) {
    const auto initial = fast_trajectory(3.0);
    const auto s = linear_scaling(initial, limits, variant);
    ASSERT_GT(s.lambda, 1.0);
    const JointTrajectory scaled(scale_times(initial.knot_times(), s.lambda), wavy_angles());
    const Vec2 v = dense_peak(scaled, 1), a = dense_peak(scaled, 2);
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(v[j], limits.velocity[j] * (1 + kRoundOff)) << to_string(variant);
      EXPECT_LE(a[j], limits.acceleration[j] * (1 + kRoundOff)) << to_string(variant);
    }
  }
}

TEST(LinearScaling, TightMeetsTheBindingLimitWithEquality) {
  const JointLimits limits{{0.35, 0.5}, {0.4, 0.8}, std::nullopt, std::nullopt, std::nullopt};
  const auto initial = fast_trajectory(3.0);
  const auto s = linear_scaling(initial, limits, LinearScalingVariant::tight);
  const JointTrajectory scaled(scale_times(initial.knot_times(), s.lambda), wavy_angles());
  const Vec2 v = scaled.max_abs_velocity().cwiseQuotient(limits.velocity);
  const Vec2 a = scaled.max_abs_acceleration().cwiseQuotient(limits.acceleration);
  const double binding = std::max(v.maxCoeff(), a.maxCoeff());
  EXPECT_NEAR(binding, 1.0, 1e-12);
  // The printed variant over-scales when acceleration binds: lambda2 = ratio, not sqrt.
  const auto paper = linear_scaling(initial, limits, LinearScalingVariant::paper);
  EXPECT_NEAR(paper.lambda2, s.lambda2 * s.lambda2, 1e-12 * paper.lambda2);
  EXPECT_GT(paper.lambda, s.lambda);
}

TEST(LinearScaling, VelocityBoundCase) {
  // Slow accelerations, fast cruise: lambda = lambda1 and the velocity limit is met exactly.
  const JointLimits limits{{0.1, 0.1}, {100.0, 100.0}, std::nullopt, std::nullopt, std::nullopt};
  const auto initial = fast_trajectory(10.0);
  const auto s = linear_scaling(initial, limits, LinearScalingVariant::tight);
  EXPECT_EQ(s.lambda, s.lambda1);
  const JointTrajectory scaled(scale_times(initial.knot_times(), s.lambda), wavy_angles());
  EXPECT_NEAR(scaled.max_abs_velocity().cwiseQuotient(limits.velocity).maxCoeff(), 1.0, 1e-12);
}

TEST(LinearScaling, NeverSpeedsUp) {
  // Far inside the limits: lambda = 1 (eq. 14), the motion keeps its duration.
  const JointLimits limits{
      {100.0, 100.0}, {100.0, 100.0}, std::nullopt, std::nullopt, std::nullopt};
  const auto s = linear_scaling(fast_trajectory(50.0), limits, LinearScalingVariant::tight);
  EXPECT_LT(s.lambda1, 1.0);
  EXPECT_LT(s.lambda2, 1.0);
  EXPECT_EQ(s.lambda, 1.0);
}

TEST(LinearScaling, RefittedSplineEqualsTheOldOneInScaledTime) {
  // phi_scaled(lambda t) = phi(t), phi_scaled' = phi'/lambda, phi_scaled'' = phi''/lambda^2.
  const auto initial = fast_trajectory(3.0);
  constexpr double lambda = 2.7;
  const JointTrajectory scaled(scale_times(initial.knot_times(), lambda), wavy_angles());
  for (double t : {0.0, 0.013, 0.77, 1.5, 2.2222, 3.0}) {
    EXPECT_LT((scaled.position(lambda * t) - initial.position(t)).norm(), 1e-12);
    EXPECT_LT((scaled.velocity(lambda * t) - initial.velocity(t) / lambda).norm(), 1e-12);
    EXPECT_LT(
        (scaled.acceleration(lambda * t) - initial.acceleration(t) / (lambda * lambda)).norm(),
        1e-12);
  }
}

TEST(LinearScaling, TimeScaledTrajectoryEqualsTheRefit) {
  // The plan scales the initial spline instead of fitting again: the two agree.
  const auto initial = fast_trajectory(3.0);
  constexpr double lambda = 4.7;
  const JointTrajectory refit(scale_times(initial.knot_times(), lambda), wavy_angles());
  const JointTrajectory scaled = initial.time_scaled(lambda);
  ASSERT_EQ(scaled.knot_times().size(), refit.knot_times().size());
  for (std::size_t i = 0; i < refit.knot_times().size(); ++i)
    EXPECT_NEAR(scaled.knot_times()[i], refit.knot_times()[i], 1e-13 * lambda * 3.0);
  for (double t = 0.0; t <= lambda * 3.0; t += 0.37) {
    EXPECT_LT((scaled.position(t) - refit.position(t)).norm(), 1e-12) << t;
    EXPECT_LT((scaled.velocity(t) - refit.velocity(t)).norm(), 1e-12) << t;
    EXPECT_LT((scaled.acceleration(t) - refit.acceleration(t)).norm(), 1e-12) << t;
  }
  EXPECT_NEAR(scaled.max_abs_acceleration()[0], refit.max_abs_acceleration()[0], 1e-12);
  EXPECT_THROW(initial.time_scaled(0.0), InputError);
}

TEST(JointLimits, NonPositiveLimitIsAnError) {
  JointLimits limits = paper_limits();
  limits.acceleration[1] = 0.0;
  EXPECT_EQ(test::input_error_message([&] { validate(limits); }),
            "limits.acceleration[1] (joint 2) must be positive, got 0");
  limits = {};
  limits.velocity[0] = std::nan("");
  EXPECT_THROW(validate(limits), InputError);
}

}  // namespace
