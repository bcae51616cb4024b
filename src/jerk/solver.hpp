// Internal: the jerk-limited solver behind Method::optimal with limits.jerk.
// Time-optimal jerk-limited motion along a fixed joint path phi(s): the fastest
// time law s(t) under joint velocity, acceleration and jerk limits, optional
// torque limits and an optional upper bound on the tip speed as a function of s,
// at rest with zero acceleration at both ends (docs/method.md, "Beyond the paper: jerk-limited").
//
// Method: direct transcription on a grid in s whose points include every knot of
// the path. Stage k joins grid points k and k+1 with a constant path jerk
// s''' = v_k over a free duration h_k, so s(t) is a cubic in t on each stage and
// the law is exactly what the solver optimised. Per grid point the unknowns are
// sdot and sddot; the stage equations (exact integration of constant jerk), the
// one-sided joint jerks at both ends of every stage, the joint accelerations and
// torques at the grid points are the constraints of a sparse NLP with exact
// derivatives, started from a feasible 7-segment profile and solved by a
// primal-dual interior point written for this transcription (ipm.cpp: O(n) per
// iteration), with Ipopt (coinor-libipopt-dev) as the fallback where it fails.
// The result is then checked on the continuous trajectory; stages that exceed a
// limit between grid points are tightened and the NLP solved again (bounded).
// The time law, the options, the tolerances and the stage checks are the optimal
// method's (include/twolink/optimal.hpp, src/stage_check.hpp).
#pragma once

#include <twolink/arm.hpp>
#include <twolink/jerk.hpp>
#include <twolink/limits.hpp>
#include <twolink/optimal.hpp>
#include <twolink/spline.hpp>

#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace twolink::jerk {

struct JerkWorkspace;

/// The solver's own knobs; the grid size and the tightening rounds come from
/// OptimalOptions (min_stages, max_refinements).
struct JerkSolverSettings {
  /// The first and last stage are split geometrically (halving) this many
  /// times: near rest a stage of fixed length takes long, and the jerk phases
  /// there are short when the jerk limit is large.
  int end_grading = 8;
  /// Iteration limit per solve (the interior point stops at 150 and hands over to Ipopt).
  int max_iterations = 3000;
  /// Relative convergence tolerance (Ipopt's `tol`, the same scaled KKT error in
  /// the interior point): 1e-7 moves the path H durations by
  /// under 3e-5 relative from 1e-9 (measured) with 10-55 % fewer iterations.
  double tolerance = 1e-7;
  /// Solve with the dedicated interior point (src/jerk/ipm.cpp) and use Ipopt
  /// only where it does not converge; false: Ipopt alone.
  bool interior_point = true;
  /// Every solve stops (not converged) once the steady clock passes this; the
  /// default, the clock's largest time, never.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  bool past_deadline() const { return std::chrono::steady_clock::now() > deadline; }
};

/// Solver outcome, never silent: limits_ok says whether the continuous result
/// keeps every limit; status whether the solver (interior point or Ipopt) converged.
enum class JerkSolverStatus {
  converged,      // the solver reached its tolerance
  acceptable,     // Ipopt stopped at its "acceptable" tolerance level
  not_converged,  // iteration limit or another failure of Ipopt (the fallback); the result is its
                  // last iterate
};

/// Which solver an outcome is from.
enum class JerkSolver { interior_point, ipopt };

struct JerkLimitedResult {
  /// Stages k = 0..n-1 on [t[k], t[k+1]], each with constant jerk of s; sddot
  /// continuous (TimeLaw::sddot holds its value at each stage's start).
  TimeLaw law;
  // Maxima over the continuous trajectory (every stage sampled, the largest
  // sample refined; one-sided values at stage boundaries and knots included).
  Vec2 max_velocity = Vec2::Zero();      // [rad/s]
  Vec2 max_acceleration = Vec2::Zero();  // [rad/s^2]
  Vec2 max_jerk = Vec2::Zero();          // [rad/s^3]
  Vec2 max_torque = Vec2::Zero();        // [N m] (always computed from the arm)
  double max_profile_ratio = 0.0;        // tip speed / bound, 0 without a bound
  double limit_ratio = 0.0;              // largest max / limit over every given limit
  bool limits_ok = false;                // limit_ratio <= 1 + kOptimalLimitTolerance
  JerkSolverStatus status = JerkSolverStatus::not_converged;
  std::string
      solver_message;  // the last solve's status, in words ("interior point: ..." or "Ipopt: ...")
  JerkSolver solver = JerkSolver::interior_point;  // the one whose solution is the law
  int iterations = 0;                              // iterations of that solver, every solve
  int interior_point_iterations = 0;               // every attempt of the interior point
  int ipopt_iterations = 0;                        // every solve of the Ipopt fallback
  double solve_time_s = 0.0;                       // [s] wall time of every solve (steady clock)
  int refinements = 0;                             // tightening rounds used
  bool round_stopped = false;       // a tightening round failed: the law is the round's before
  bool timed_out = false;           // the deadline ended the solves (solver_message says where)
  std::size_t stages = 0;           // grid stages
  double jerk_free_estimate = 0.0;  // [s] duration of the internal jerk-free bound
};

/// The law at the path's two ends ([0] start, [1] end): the speed of s [m/s]
/// (0: at rest there) and, at a moving end, its acceleration [m/s^2] (unset:
/// free, the solver chooses it within the limits).
struct EndConditions {
  std::array<double, 2> sdot{0.0, 0.0};
  std::array<std::optional<double>, 2> sddot{};
  bool moving(std::size_t end) const { return sdot[end] > 0.0; }
  bool moving() const { return moving(0) || moving(1); }
};

/// Plans the time-optimal jerk-limited motion along `path` (phi_j(s), the knots
/// of path[0] are stage boundaries) into ws.result (ws.grid its grid).
/// limits.velocity, limits.acceleration and jerk are required (finite, > 0);
/// limits.torque is used when present; profile_bound_of_s, when not null, bounds
/// the tip speed [m/s] at s. options: min_stages and max_refinements. Throws
/// InputError on invalid input (a jerk limit <= 0 or NaN names `limits.jerk`,
/// the joint and the value), on limits that admit no motion, and when the motion
/// would take longer than kMaxJerkDuration. Repeated calls on one problem size
/// allocate nothing but Ipopt's (the fallback's) memory. `ends`: rest to rest
/// by default; a moving end is solved by Ipopt alone (the interior point's
/// transcription fixes both ends at rest), at its stated speed and acceleration,
/// with the acceleration and torque limits kept at that end too.
const JerkLimitedResult& plan_jerk_limited(const ArmParams& arm,
                                           const std::array<CubicSpline, 2>& path,
                                           const JointLimits& limits, const Vec2& jerk,
                                           const std::function<double(double)>* profile_bound_of_s,
                                           const OptimalOptions& options,
                                           const JerkSolverSettings& settings, JerkWorkspace& ws,
                                           const EndConditions& ends = {});

}  // namespace twolink::jerk
