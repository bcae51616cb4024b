// Time-optimal motion along a fixed path (`method: optimal`): the joint path
// phi(s) through the knots never changes; only the time law s(t) is chosen, the
// fastest one under joint velocity, acceleration and (optional) torque limits
// and the tip-speed profile read as an upper bound (docs/method.md, "Beyond the
// paper"). What the method computed beyond the common result is kept in
// OptimalDetails; the algorithm's steps live in src/optimal/.
//
// Algorithm: reachability analysis, TOPP-RA (H. Pham, Q.-C. Pham, "A New Approach
// to Time-Optimal Path Parameterization Based on Reachability Analysis", IEEE
// Trans. Robotics 34(3), 2018), with the first-order-interpolation discretisation
// (every stage constrains both of its ends) and an exact two-variable LP per stage
// (Fourier-Motzkin elimination of u). The result is then checked on the
// continuous trajectory and tightened locally where it exceeds a limit between
// grid points (see OptimalOptions::max_refinements).
#pragma once

#include <twolink/motion.hpp>
#include <twolink/options.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/spline.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace twolink {

/// A stage may exceed a joint limit between its grid points by this much
/// (relative) before it is tightened: four times below the 0.1 % the checks allow.
inline constexpr double kOptimalRefineThreshold = 2.5e-4;
/// ... and the profile by this much [m/s], ten times below kProfileShortfallSpeed.
inline constexpr double kProfileRefineExcess = 1e-4;
/// Relative slack of the limit checks on the continuous maxima: 0.1 %.
inline constexpr double kOptimalLimitTolerance = 1e-3;
/// The tip speed counts as short of the profile where it is this far below it.
inline constexpr double kProfileShortfallSpeed = 1e-3;  // [m/s]

/// The state at one grid time of the law. Not what a controller should be sent
/// where the acceleration jumps: the ROS export (io/joint_trajectory.hpp) places
/// its points so that quintic interpolation between them holds the plan.
struct Waypoint {
  double t;    // [s]
  Vec2 phi;    // [rad]
  Vec2 dphi;   // [rad/s]
  Vec2 ddphi;  // [rad/s^2] without jerk limits the mean of the two one-sided values
               // (sddot jumps at grid points): a convex combination, so still within
               // every limit; with jerk limits the exact value (it is continuous)
};

/// How the jerk-limited solve went (limits.jerk given): the time law is then the
/// solver's, with a constant jerk of s per stage and continuous sddot.
struct JerkSolveReport {
  double jerk_free_duration = 0.0;    // [s] the time-optimal duration without jerk limits
  std::size_t stages = 0;             // stages of the jerk-limited grid
  std::string solver;                 // what produced the law: "interior_point" or "ipopt"
  int iterations = 0;                 // iterations of that solver, over every solve of the plan
  int interior_point_iterations = 0;  // of the dedicated interior point, every attempt
  int ipopt_iterations = 0;           // of the Ipopt fallback (0 where it did not run)
  double solve_time_s = 0.0;          // [s] wall time of the jerk-limited solves (steady clock)
  bool converged = false;             // the last solve reached its tolerance
  std::string solver_message;         // the last solve's outcome, in words
};

/// A stretch of the path where the limits keep the tip more than
/// kProfileShortfallSpeed below the profile.
struct ProfileShortfall {
  double s_from, s_to;     // [m] path parameter
  double t_from, t_to;     // [s]
  int knot_from, knot_to;  // 1-based knots enclosing the stretch
  double max_deficit;      // [m/s] largest (profile - tip speed) in it
};

/// What the optimal method computed. The path parameter s is the cumulative
/// chord length of the tip knots: the profile lives in tip arc length, so with s
/// close to it the path speed |J phi_s| stays near 1 and a grid even in s is even
/// along the tip path. phi_j(s) are not-a-knot cubic splines (scipy's default), so
/// phi_s never vanishes at the ends (a clamped spline's would, and the time law
/// near a zero path speed is singular); rest at the ends is imposed by sdot = 0.
/// The joint path phi(s) and the time law s(t) are the result's motion
/// (Result::motion); these are what the method computed beside them.
struct OptimalDetails {
  OptimalOptions options;
  std::vector<double> knot_s;          // [m] path parameter of each knot
  std::vector<std::size_t> knot_grid;  // grid index of each knot (knots are grid points)

  // Tip arc length and path speed |J phi_s| at the grid points, for the profile.
  std::vector<double> arc_length;       // [m]
  std::vector<double> path_speed;       // [m per unit s]
  std::vector<double> knot_arc_length;  // [m] arc_length at each knot

  double limit_ratio = 0.0;  // largest max/limit over the joint limits (<= 1: all hold)
  int refinements = 0;       // tightening rounds used

  // Present iff the problem has a profile.
  double max_profile_excess = 0.0;  // [m/s] largest (tip speed - profile), >0: above
  std::vector<ProfileShortfall> profile_shortfalls;

  std::vector<Waypoint> waypoints;  // at every grid time

  std::optional<JerkSolveReport> jerk;  // present iff the problem has jerk limits
};

}  // namespace twolink
