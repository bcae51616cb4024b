// The knot velocities of the paper's joint splines (eq. 8): clamped cubic splines
// with zero end slopes, so the arm starts and ends at rest. Both joints are solved
// together, and fast, because the speed fit solves this system once per iteration.
#pragma once

#include <twolink/types.hpp>

#include <span>
#include <vector>

namespace twolink::detail {

class RestSplineSolver {
 public:
  RestSplineSolver() = default;
  explicit RestSplineSolver(const std::vector<Vec2>& knot_angles) { reset(knot_angles); }

  /// New knot angles; the buffers keep their capacity.
  void reset(const std::vector<Vec2>& knot_angles);

  /// phi'_i at every knot (resized to N; phi'_0 = phi'_{N-1} = 0). knot_times
  /// must hold N strictly increasing values, N as in reset(): callers have
  /// validated them.
  void knot_velocities(std::span<const double> t, std::vector<Vec2>& velocities);
  /// The same from the N-1 knot intervals t_{i+1} - t_i (positive): the speed fit
  /// has them before it has the knot times, which are their running sum.
  void knot_velocities_from_intervals(std::span<const double> dt, std::vector<Vec2>& velocities);

 private:
  void solve(std::vector<Vec2>& velocities);  // from inverse_dt_

  std::vector<Vec2> steps_;         // 3 (phi_{i+1} - phi_i)
  std::vector<double> inverse_dt_;  // 1 / (t_{i+1} - t_i)
  std::vector<double> pivot_;       // each row's continuant theta_i or phi_i, then its inverse
  // Back substitution, outwards from the row where the two eliminations meet:
  // s_i = back_rhs_i - back_factor_i s_j, j the neighbour of i nearer that row.
  std::vector<double> back_factor_;
  std::vector<Vec2> back_rhs_;
};

}  // namespace twolink::detail
