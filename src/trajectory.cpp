#include <twolink/trajectory.hpp>

#include "check.hpp"
#include "rest_spline.hpp"

#include <cmath>
#include <string>

namespace twolink {

TrajectoryWorkspace::TrajectoryWorkspace()
    : solver_(std::make_unique<detail::RestSplineSolver>()) {}
TrajectoryWorkspace::~TrajectoryWorkspace() = default;
TrajectoryWorkspace::TrajectoryWorkspace(TrajectoryWorkspace&&) noexcept = default;
TrajectoryWorkspace& TrajectoryWorkspace::operator=(TrajectoryWorkspace&&) noexcept = default;

JointTrajectory::JointTrajectory(std::vector<double> knot_times,
                                 const std::vector<Vec2>& knot_angles) {
  TrajectoryWorkspace workspace;
  *this = JointTrajectory(std::move(knot_times), knot_angles, workspace);
}

JointTrajectory::JointTrajectory(std::vector<double> knot_times,
                                 const std::vector<Vec2>& knot_angles,
                                 TrajectoryWorkspace& workspace) {
  refit(knot_times, knot_angles, workspace);
}

void JointTrajectory::refit(std::span<const double> knot_times,
                            const std::vector<Vec2>& knot_angles, TrajectoryWorkspace& workspace) {
  const std::size_t n = knot_angles.size();
  if (knot_times.size() != n)
    throw InputError("trajectory: " + std::to_string(knot_times.size()) + " knot times for " +
                     std::to_string(n) + " knot angles");
  // Copies first: `knot_times` may be this trajectory's own, and a throw below
  // leaves the splines untouched.
  std::vector<double>& times = workspace.times_;
  times.assign(knot_times.begin(), knot_times.end());
  auto& angle = workspace.angles_;
  for (std::size_t j = 0; j < 2; ++j) {
    angle[j].resize(n);
    for (std::size_t i = 0; i < n; ++i) angle[j][i] = knot_angles[i][static_cast<Eigen::Index>(j)];
  }
  // The solve below divides by the knot intervals: check the data first.
  detail::check_spline_data(times, angle[0]);
  detail::check_spline_data(times, angle[1]);
  // Clamped ends, both joints in one solve: the arm starts and ends at rest.
  auto& solver = *workspace.solver_;
  auto& velocities = workspace.velocities_;
  solver.reset(knot_angles);
  solver.knot_velocities(times, velocities);
  bool finite = true;
  for (const Vec2& v : velocities) finite &= std::isfinite(v[0]) && std::isfinite(v[1]);
  for (std::size_t i = 0; !finite && i < n; ++i)
    for (const double v : {velocities[i][0], velocities[i][1]})
      detail::require_finite([i] { return "spline slope[" + std::to_string(i) + "]"; }, v);
  // The checked copies become the splines' data; the old data is the next call's scratch.
  splines_[0].x_.swap(times);
  splines_[1].x_ = splines_[0].x_;
  for (std::size_t j = 0; j < 2; ++j) {
    CubicSpline& s = splines_[j];
    s.y_.swap(angle[j]);
    s.slopes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) s.slopes_[i] = velocities[i][static_cast<Eigen::Index>(j)];
    s.build_coefficients();
  }
}

JointTrajectory JointTrajectory::time_scaled(double lambda) const {
  JointTrajectory out;
  time_scaled(lambda, out);
  return out;
}

void JointTrajectory::time_scaled(double lambda, JointTrajectory& out) const {
  for (std::size_t j = 0; j < 2; ++j) splines_[j].scaled_in_x(lambda, out.splines_[j]);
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

std::array<Vec2, 2> JointTrajectory::max_abs_rates() const {
  const auto first = splines_[0].max_abs_derivatives();
  const auto second = splines_[1].max_abs_derivatives();
  return {Vec2(first[0], second[0]), Vec2(first[1], second[1])};
}

std::vector<double> uniform_knot_times(std::size_t knot_count, double tf) {
  std::vector<double> t;
  uniform_knot_times(knot_count, tf, t);
  return t;
}

void uniform_knot_times(std::size_t knot_count, double tf, std::vector<double>& t) {
  if (knot_count < 2) throw InputError("need at least 2 knots, got " + std::to_string(knot_count));
  detail::require_positive("tf", tf);
  t.resize(knot_count);
  const double n1 = static_cast<double>(knot_count - 1);
  for (std::size_t i = 0; i < knot_count; ++i) t[i] = static_cast<double>(i) * tf / n1;
}

}  // namespace twolink
