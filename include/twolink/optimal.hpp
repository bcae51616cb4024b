// Time-optimal motion along a fixed path (`method: optimal`, issue 4): the joint
// path phi(s) through the knots never changes; only the time law s(t) is chosen,
// the fastest one under joint velocity, acceleration and (optional) torque limits
// and the tip-speed profile read as an upper bound (method.md "Beyond the paper").
//
// Algorithm: reachability analysis, TOPP-RA (H. Pham, Q.-C. Pham, "A New Approach
// to Time-Optimal Path Parameterization Based on Reachability Analysis", IEEE
// Trans. Robotics 34(3), 2018), with the first-order-interpolation discretisation
// (every stage constrains both of its ends) and an exact two-variable LP per stage
// (Fourier-Motzkin elimination of u). The result is then checked on the
// continuous trajectory and tightened locally where it exceeds a limit between
// grid points (see OptimalOptions::max_refinements).
#pragma once

#include <twolink/plan.hpp>
#include <twolink/spline.hpp>
#include <twolink/speed_fit.hpp>

#include <array>
#include <optional>
#include <vector>

namespace twolink {

struct OptimalOptions {
  /// Grid stages over the whole path, at least; the path length divided by this
  /// is the largest stage, and every knot interval gets at least one stage, so
  /// the grid grows linearly with the number of knots.
  int min_stages = 250;
  /// Stages where an acceleration or torque limit binds are split into this
  /// many and solved again: there a constant sddot per stage loses time in
  /// proportion to the stage length (elsewhere in proportion to its square).
  int refine_factor = 8;
  /// Rounds of "check the continuous result, tighten the stages that exceed a
  /// limit between grid points by more than kOptimalRefineThreshold, solve
  /// again". Bounded, so it never loops forever; limits_ok tells the outcome.
  int max_refinements = 4;
};

/// Throws InputError unless min_stages >= 1, refine_factor >= 1 and max_refinements >= 0.
void validate(const OptimalOptions& options);

/// A stage may exceed a joint limit between its grid points by this much
/// (relative) before it is tightened: four times below the 0.1 % the issue allows.
inline constexpr double kOptimalRefineThreshold = 2.5e-4;
/// ... and the profile by this much [m/s], ten times below the 0.001 m/s.
inline constexpr double kProfileRefineExcess = 1e-4;
/// Relative slack of OptimalPlan::limits_ok on the continuous maxima: the 0.1 %.
inline constexpr double kOptimalLimitTolerance = 1e-3;
/// The tip speed counts as short of the profile where it is this far below it.
inline constexpr double kProfileShortfallSpeed = 1e-3;  // [m/s]

/// The time law on the grid. Between grid points sddot is constant, so s(t) is a
/// quadratic in t and sdot^2 is linear in s on each stage.
struct TimeLaw {
  std::vector<double> s;      // [m] grid, s[0] = 0, s.back() = path length parameter
  std::vector<double> t;      // [s] time at each grid point, t[0] = 0
  std::vector<double> sdot;   // [m/s] ds/dt at each grid point; 0 at both ends (rest)
  std::vector<double> sddot;  // [m/s^2] on stage i, [t_i, t_{i+1}]; one fewer than s
};

/// One waypoint for a ROS joint_trajectory_controller (quintic interpolation
/// between waypoints needs position, velocity and acceleration).
struct Waypoint {
  double t;     // [s]
  Vec2 phi;     // [rad]
  Vec2 dphi;    // [rad/s]
  Vec2 ddphi;   // [rad/s^2] mean of the two one-sided values (sddot jumps at grid
                // points): a convex combination, so still within every limit
};

/// A stretch of the path where the limits keep the tip more than
/// kProfileShortfallSpeed below the profile.
struct ProfileShortfall {
  double s_from, s_to;     // [m] path parameter
  double t_from, t_to;     // [s]
  int knot_from, knot_to;  // 1-based knots enclosing the stretch
  double max_deficit;      // [m/s] largest (profile - tip speed) in it
};

/// The result. The path parameter s is the cumulative chord length of the tip
/// knots: the profile lives in tip arc length, so with s close to it the path
/// speed |J phi_s| stays near 1 and a grid even in s is even along the tip path.
/// phi_j(s) are not-a-knot cubic splines (scipy's default), so phi_s never
/// vanishes at the ends (a clamped spline's would, and the time law near a zero
/// path speed is singular); rest at the ends is imposed by sdot = 0.
struct OptimalPlan {
  PlanInput input;
  OptimalOptions options;
  std::vector<Vec2> knot_angles;       // IK of the knots [rad], unwrapped
  std::vector<double> knot_s;          // [m] path parameter of each knot
  std::array<CubicSpline, 2> path;     // phi_j(s) [rad]
  std::vector<std::size_t> knot_grid;  // grid index of each knot (knots are grid points)

  TimeLaw law;
  double duration = 0.0;            // [s]
  std::vector<double> knot_times;   // [s] when the tip passes each knot

  // Tip arc length and path speed |J phi_s| at the grid points, for the profile.
  std::vector<double> arc_length;   // [m]
  std::vector<double> path_speed;   // [m per unit s]

  // Maxima over the continuous result: exact per stage for velocity and
  // acceleration; torque and tip speed at 9 points per stage, from quadratics
  // through the exact values at the stage's ends and middle.
  Vec2 max_velocity = Vec2::Zero();      // [rad/s]
  Vec2 max_acceleration = Vec2::Zero();  // [rad/s^2]
  Vec2 max_torque = Vec2::Zero();        // [N m]
  double limit_ratio = 0.0;  // largest max/limit over the joint limits (<= 1: all hold)
  bool limits_ok = false;    // limit_ratio <= 1 + kOptimalLimitTolerance
  int refinements = 0;       // tightening rounds used

  // Present iff input.profile is.
  std::optional<KnotSpeedError> knot_speed_error;  // method.md section 5 at the knots,
                                                   // profile_speed = the bound there
  double max_profile_excess = 0.0;  // [m/s] largest (tip speed - profile), >0: above
  std::vector<ProfileShortfall> profile_shortfalls;

  std::vector<Waypoint> waypoints;  // at every grid time

  // The continuous result at time t in [0, duration] (clamped outside).
  double path_parameter(double t) const;    // s(t) [m]
  Vec2 position(double t) const;            // [rad]
  Vec2 velocity(double t) const;            // [rad/s]
  Vec2 acceleration(double t) const;        // [rad/s^2]
  Vec2 torque(double t) const;              // [N m], inverse dynamics
  double tip_speed(double t) const;         // [m/s]
  /// The profile's bound on the tip speed at time t; nullopt without a profile.
  std::optional<double> profile_speed(double t) const;
  /// The same at path parameter s.
  std::optional<double> profile_bound(double s) const;
};

/// Plans the time-optimal motion. Uses input.knots, arm, elbow, limits (torque
/// optional) and profile; ignores tf, linear_scaling and speed_fit. Throws
/// InputError on invalid input and on limits that admit no motion (naming the
/// place and the limit).
OptimalPlan plan_optimal(const PlanInput& input, const OptimalOptions& options = {});

/// Samples at t = 0, 1/rate, ... and at duration (as sample() of plan.hpp).
std::vector<Sample> sample(const OptimalPlan& plan, double rate);

}  // namespace twolink
