// The motion, whatever method planned it: a joint path phi(s) and a time law
// s(t), both piecewise cubic (the form of toppra's parametrizers). The paper's
// method fills it with its splines in time (s = t); the optimal method with its
// path through the knots and the time law it found. Every reader (sampling,
// the continuous limit checks, the writers, figures, ROS export, Python) reads
// this form only.
#pragma once

#include <twolink/spline.hpp>
#include <twolink/types.hpp>

#include <array>
#include <span>
#include <vector>

namespace twolink {

/// The joint state at one time.
struct JointState {
  Vec2 phi = Vec2::Zero();     // [rad]
  Vec2 dphi = Vec2::Zero();    // [rad/s]
  Vec2 ddphi = Vec2::Zero();   // [rad/s^2]
  Vec2 dddphi = Vec2::Zero();  // [rad/s^3] jerk; where it jumps (at a break of the
                               // motion), the value just after
};

/// The time law s(t) on a grid of stages. On stage i, [t_i, t_{i+1}], the jerk
/// of s is constant: s(t) is a cubic in t (a quadratic for the bang-bang law of
/// TOPP-RA, a line for a path already in time).
struct TimeLaw {
  std::vector<double> s;       // path parameter at each grid point, increasing
  std::vector<double> t;       // [s] time at each grid point, t[0] = 0
  std::vector<double> sdot;    // ds/dt at each grid point [per s]
  std::vector<double> sddot;   // [per s^2] at the start of stage i; one fewer than s
  std::vector<double> sdddot;  // [per s^3] on stage i; one fewer than s

  struct Point {
    double s, sdot, sddot, sdddot;
  };
  /// s and its derivatives at time t, clamped to the end states outside [0, t.back()].
  Point at(double time) const;
};

class Motion {
 public:
  /// phi_j(s) [rad]: piecewise cubic, its breakpoints at the knots (knot i at
  /// path[j].x()[i]), so a stage of the law never crosses a knot.
  std::array<CubicSpline, 2> path;
  /// s(t): the grid's stages are the motion's pieces.
  TimeLaw law;

  /// A joint trajectory already in time (s = t - t0): the paper's splines.
  static Motion in_time(const std::array<CubicSpline, 2>& splines);
  /// The same into `out`, reusing its memory (a planner that plans into one
  /// Result again and again allocates nothing here).
  static void in_time(const CubicSpline& joint0, const CubicSpline& joint1, Motion& out);

  /// No motion (nothing was planned).
  bool empty() const { return law.t.size() < 2; }
  double duration() const { return empty() ? 0.0 : law.t.back(); }  // [s]
  /// Times where the pieces join (a derivative may jump there), 0 to duration.
  std::span<const double> breaks() const { return law.t; }
  std::size_t piece_count() const { return empty() ? 0 : law.t.size() - 1; }
  /// Index of the piece holding t in [0, duration] (the earlier one at a break).
  std::size_t piece_at(double t) const;

  /// The state at time t [s]: the motion on [0, duration] (at a break, the piece
  /// that starts there; at duration, the last piece's end); before 0 and after
  /// duration the end position held at rest. A NaN t gives a NaN state. No
  /// allocation: a control loop may call it every cycle.
  void at_time(double t, JointState& out) const;
  /// The state from piece (stage) `stage`'s own polynomials at t (one-sided at its ends).
  void on_piece(std::size_t stage, double t, JointState& out) const;
  /// A bound on max |phi_j'| on piece `stage` [rad/s]: the path piece's largest
  /// slope times the stage's largest sdot.
  double piece_speed_bound(std::size_t stage) const;
  /// The time [s] at which the law reaches path parameter s (clamped to the path).
  double time_at(double s) const;
};

}  // namespace twolink
