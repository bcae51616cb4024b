#include <twolink/scaling.hpp>

#include "check.hpp"

#include <algorithm>
#include <cmath>

namespace twolink {

std::string_view to_string(LinearScalingVariant variant) {
  return variant == LinearScalingVariant::paper ? "paper" : "tight";
}

LinearScaling linear_scaling(const JointTrajectory& trajectory, const JointLimits& limits,
                             LinearScalingVariant variant) {
  return linear_scaling(trajectory.max_abs_velocity(), trajectory.max_abs_acceleration(), limits,
                        variant);
}

LinearScaling linear_scaling(const Vec2& max_velocity, const Vec2& max_acceleration,
                             const JointLimits& limits, LinearScalingVariant variant) {
  const Vec2 velocity_ratio = max_velocity.cwiseQuotient(limits.velocity);
  const Vec2 acceleration_ratio = max_acceleration.cwiseQuotient(limits.acceleration);
  LinearScaling s;
  s.variant = variant;
  s.lambda1 = velocity_ratio.maxCoeff();
  // Velocities scale with 1/lambda and accelerations with 1/lambda^2: the square
  // root meets the binding acceleration limit exactly (method.md section 3).
  s.lambda2 = variant == LinearScalingVariant::paper ? acceleration_ratio.maxCoeff()
                                                     : std::sqrt(acceleration_ratio.maxCoeff());
  s.lambda = std::max({1.0, s.lambda1, s.lambda2});
  return s;
}

std::vector<double> scale_times(const std::vector<double>& knot_times, double lambda) {
  std::vector<double> out(knot_times.size());
  std::transform(knot_times.begin(), knot_times.end(), out.begin(),
                 [lambda](double t) { return lambda * t; });
  return out;
}

}  // namespace twolink
