// Joint trajectory of the paper (eq. 8): each joint angle a clamped cubic spline
// through the knot angles at the knot times, so the arm starts and ends at rest.
#pragma once

#include <twolink/spline.hpp>
#include <twolink/types.hpp>

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace twolink {

namespace detail {
class RestSplineSolver;
}

/// Scratch space of the rest-to-rest spline solve, reused across trajectories.
class TrajectoryWorkspace {
 public:
  TrajectoryWorkspace();
  ~TrajectoryWorkspace();
  TrajectoryWorkspace(TrajectoryWorkspace&&) noexcept;
  TrajectoryWorkspace& operator=(TrajectoryWorkspace&&) noexcept;

 private:
  friend class JointTrajectory;
  std::unique_ptr<detail::RestSplineSolver> solver_;
  std::vector<Vec2> velocities_;
  // Checked copies of the knot times and of each joint's angles, swapped into
  // the splines by JointTrajectory::refit.
  std::vector<double> times_;
  std::array<std::vector<double>, 2> angles_;
};

class JointTrajectory {
 public:
  JointTrajectory() = default;
  /// knot_times strictly increasing, one per knot angle. Fits both splines.
  JointTrajectory(std::vector<double> knot_times, const std::vector<Vec2>& knot_angles);
  /// The same with caller-owned scratch space.
  JointTrajectory(std::vector<double> knot_times, const std::vector<Vec2>& knot_angles,
                  TrajectoryWorkspace& workspace);

  /// Fits both splines again, as the constructor does, reusing their storage (no
  /// allocation once they have held N knots). On bad input it throws and this
  /// trajectory stays as it was.
  void refit(std::span<const double> knot_times, const std::vector<Vec2>& knot_angles,
             TrajectoryWorkspace& workspace);

  /// The same motion, `lambda` times slower: phi(t / lambda) (paper eq. 15).
  JointTrajectory time_scaled(double lambda) const;
  /// The same into `out` (which may be this trajectory), its storage reused.
  void time_scaled(double lambda, JointTrajectory& out) const;

  Vec2 position(double t) const;      // [rad]
  Vec2 velocity(double t) const;      // [rad/s]
  Vec2 acceleration(double t) const;  // [rad/s^2]

  double duration() const { return knot_times().back() - knot_times().front(); }  // [s]
  const std::vector<double>& knot_times() const { return splines_[0].x(); }
  const CubicSpline& joint(int j) const { return splines_[static_cast<std::size_t>(j)]; }

  /// max over the continuous trajectory of |phi_j'| and |phi_j''|, per joint.
  Vec2 max_abs_velocity() const;
  Vec2 max_abs_acceleration() const;
  /// {max_abs_velocity(), max_abs_acceleration()} in one pass over each spline.
  std::array<Vec2, 2> max_abs_rates() const;

 private:
  std::array<CubicSpline, 2> splines_;  // both over the same knot times
};

/// Evenly spaced knot times t_i = (i-1) tf/(N-1) (method.md section 2).
std::vector<double> uniform_knot_times(std::size_t knot_count, double tf);
/// The same into `t`, its storage reused.
void uniform_knot_times(std::size_t knot_count, double tf, std::vector<double>& t);

}  // namespace twolink
