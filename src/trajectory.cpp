#include <twolink/trajectory.hpp>

#include "check.hpp"

#include <string>

namespace twolink {

JointTrajectory::JointTrajectory(std::vector<double> knot_times,
                                 const std::vector<Vec2>& knot_angles)
    : knot_times_(std::move(knot_times)) {
  if (knot_times_.size() != knot_angles.size())
    throw InputError("trajectory: " + std::to_string(knot_times_.size()) + " knot times for " +
                     std::to_string(knot_angles.size()) + " knot angles");
  for (int j = 0; j < 2; ++j) {
    std::vector<double> angle(knot_angles.size());
    for (std::size_t i = 0; i < angle.size(); ++i) angle[i] = knot_angles[i][j];
    // Clamped ends: the arm starts and ends at rest.
    splines_[static_cast<std::size_t>(j)] =
        CubicSpline(knot_times_, std::move(angle), BoundaryCondition::clamped(),
                    BoundaryCondition::clamped());
  }
}

JointTrajectory JointTrajectory::time_scaled(double lambda) const {
  JointTrajectory out;
  for (std::size_t j = 0; j < 2; ++j) out.splines_[j] = splines_[j].scaled_in_x(lambda);
  out.knot_times_ = out.splines_[0].x();
  return out;
}

Vec2 JointTrajectory::position(double t) const { return {splines_[0](t, 0), splines_[1](t, 0)}; }
Vec2 JointTrajectory::velocity(double t) const { return {splines_[0](t, 1), splines_[1](t, 1)}; }
Vec2 JointTrajectory::acceleration(double t) const {
  return {splines_[0](t, 2), splines_[1](t, 2)};
}

Vec2 JointTrajectory::max_abs_velocity() const {
  return {splines_[0].max_abs_derivative(1), splines_[1].max_abs_derivative(1)};
}

Vec2 JointTrajectory::max_abs_acceleration() const {
  return {splines_[0].max_abs_derivative(2), splines_[1].max_abs_derivative(2)};
}

std::vector<double> uniform_knot_times(std::size_t knot_count, double tf) {
  if (knot_count < 2)
    throw InputError("need at least 2 knots, got " + std::to_string(knot_count));
  detail::require_positive("tf", tf);
  std::vector<double> t(knot_count);
  const double n1 = static_cast<double>(knot_count - 1);
  for (std::size_t i = 0; i < knot_count; ++i) t[i] = static_cast<double>(i) * tf / n1;
  return t;
}

}  // namespace twolink
