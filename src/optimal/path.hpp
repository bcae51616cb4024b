// The geometric path of the time-optimal method: phi(s) through the knots, with
// s the cumulative tip chord length and not-a-knot joint splines, the kinematics
// and dynamics the constraints need at one s (PathPoint), and the grid of s.
// Shared with the jerk-limited solve (src/jerk/), which plans along the same path.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/spline.hpp>
#include <twolink/types.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace twolink::detail {

using JointPath = std::array<CubicSpline, 2>;

// What the constraints need at one value of s. x = sdot^2, u = sddot.
struct PathPoint {
  double s;           // [m]
  std::size_t piece;  // spline piece (= knot interval) holding s
  Vec2 phi;           // phi(s) [rad]
  Vec2 d1, d2;        // phi_s, phi_ss
  double w;           // |J phi_s|: tip speed per unit sdot
  Vec2 A, B, g;       // joint torque tau = A u + B x + g [N m]
  // Torque per kg of tip payload: with the payload arm.mb + dm the torque is
  // tau + dm (Ap u + Bp x + gp), since the dynamics are linear in the masses.
  // Zero from path_point; add_payload_coefficients sets them.
  Vec2 Ap, Bp, gp;
};

/// The path point at s, which lies in spline piece `piece`.
PathPoint path_point(const ArmParams& arm, const JointPath& path, std::size_t piece, double s);

/// Sets p.Ap, p.Bp and p.gp (only a payload range needs them).
void add_payload_coefficients(const ArmParams& arm, PathPoint& p);

/// phi_s at the start and end of the path where it is given (a moving end).
using EndSlopes = std::array<std::optional<Vec2>, 2>;

/// s of every knot (cumulative tip chord length) and phi_j(s) through the knot
/// angles: not-a-knot ends, or clamped to `slopes` where given.
void build_path(const std::vector<Vec2>& knots, const std::vector<Vec2>& knot_angles,
                std::vector<double>& knot_s, JointPath& path, const EndSlopes& slopes = {});

/// The base grid: every knot interval split evenly into stages no longer than max_step.
void base_grid(const ArmParams& arm, const JointPath& path, const std::vector<double>& knot_s,
               double max_step, std::vector<PathPoint>& points);

/// The grid index of each knot (knots are grid points).
void find_knots(const std::vector<PathPoint>& points, std::size_t n_knots,
                std::vector<std::size_t>& knot_grid);

/// Splits every stage i with binding(i) into stages of at most fine_step; returns
/// whether the grid grew. `scratch` is swapped with `points` when it does.
bool refine_grid(const ArmParams& arm, const JointPath& path, double fine_step,
                 const std::function<bool(std::size_t)>& binding, std::vector<PathPoint>& points,
                 std::vector<PathPoint>& scratch);

/// The tip arc length at the end of a stage of length `step` from `sigma0` at its
/// start, by Simpson's rule on the path speeds at its start, middle and end.
inline double simpson_arc_step(double sigma0, double step, double w0, double wm, double w1) {
  return sigma0 + step * (w0 + 4.0 * wm + w1) / 6.0;
}

/// Path speed at the stage midpoints and tip arc length at the grid points, by
/// Simpson's rule on each stage.
void tip_arc_length(const ArmParams& arm, const JointPath& path,
                    const std::vector<PathPoint>& points, std::vector<double>& mid_w,
                    std::vector<double>& sigma);

/// Knot k (0-based) with knot_s[k] <= s < knot_s[k+1], within [0, N-2].
std::size_t knot_interval(const std::vector<double>& knot_s, double s);

/// "(y=..., z=...)": the tip at phi, for messages.
std::string tip_at(const ArmParams& arm, const Vec2& phi);

/// "at s = ... m (between knots ... and ..., tip (...))", for messages.
std::string where(const ArmParams& arm, const std::vector<double>& knot_s, const PathPoint& p);

}  // namespace twolink::detail
