// One result vocabulary, whatever method computed it: the duration, the knot
// times, the state at any time, the continuous maxima and the limit checks, the
// status, and the method's own details.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/options.hpp>
#include <twolink/paper_method.hpp>
#include <twolink/problem.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/status.hpp>

#include <optional>
#include <span>
#include <variant>
#include <vector>

namespace twolink {

/// The joint state at one time.
struct State {
  Vec2 phi = Vec2::Zero();     // [rad]
  Vec2 dphi = Vec2::Zero();    // [rad/s]
  Vec2 ddphi = Vec2::Zero();   // [rad/s^2]
  Vec2 dddphi = Vec2::Zero();  // [rad/s^3] jerk; where it jumps (at a knot of the
                               // paper's splines, at a grid point of the optimal
                               // law), the value just after
};

/// Largest absolute values over the continuous motion [rad/s, rad/s^2].
struct Maxima {
  Vec2 velocity = Vec2::Zero();
  Vec2 acceleration = Vec2::Zero();
};

/// Which limits the motion holds (each within kLimitCheckTolerance, relative).
struct LimitChecks {
  Vec2 velocity_ratio = Vec2::Zero();      // max |phi_j'| / VL_j
  Vec2 acceleration_ratio = Vec2::Zero();  // max |phi_j''| / AL_j
  std::optional<Vec2> torque_ratio;        // max |tau_j| / TL_j, with torque limits
  std::optional<Vec2> jerk_ratio;          // max |phi_j'''| / JL_j, with jerk limits
  bool velocity_ok = false;
  bool acceleration_ok = false;
  std::optional<bool> torque_ok;          // with torque limits
  std::optional<bool> jerk_ok;            // with jerk limits
  std::optional<double> tip_speed_ratio;  // max tip speed / speed_limit, with a cap
  std::optional<bool> tip_speed_ok;       // with a cap
  bool all_ok() const {
    return velocity_ok && acceleration_ok && torque_ok.value_or(true) && jerk_ok.value_or(true) &&
           tip_speed_ok.value_or(true);
  }
};

class Result {
 public:
  Method method = Method::paper;
  Status status;
  Problem problem;
  std::vector<Vec2> knot_angles;   // IK of the knots [rad], unwrapped
  double duration = 0.0;           // [s]; 0 when status is infeasible
  std::vector<double> knot_times;  // [s] when the tip passes each knot, from 0
  Maxima maxima;
  LimitChecks limits;
  /// Tip speed against the profile at the knots (method.md section 5); present
  /// iff the problem has a profile.
  std::optional<KnotSpeedError> knot_speed_error;
  std::variant<PaperDetails, OptimalDetails> details;
  /// [m] largest distance of the planned tip path from problem.geometry, over
  /// the continuous motion (never below a dense sampling's); nullopt without a
  /// geometry (plain knots: no exact path to measure against).
  std::optional<double> max_path_deviation;
  /// Rounds of "plan, measure, insert knots" the geometry needed (0: none).
  int path_refinements = 0;

  bool limits_ok() const { return limits.all_ok(); }
  /// The method's own part; nullptr for the other method.
  const PaperDetails* paper() const { return std::get_if<PaperDetails>(&details); }
  const OptimalDetails* optimal() const { return std::get_if<OptimalDetails>(&details); }

  /// The state at time t [s]: the motion on [0, duration] (at a break, the piece
  /// that starts there; at duration, the last piece's end). Before 0 and after
  /// duration it is the end position held at rest (zero velocity, acceleration
  /// and jerk). Allocates nothing and never throws, so a control loop may call it
  /// every cycle; a NaN t gives the start state held at rest (check t upstream).
  void at_time(double t, State& out) const;
  /// As at_time; throws InputError for a NaN t (so do torque, tip and tip_speed).
  State state(double t) const;
  Vec2 torque(double t) const;       // [N m] tau = M(phi) phi'' + Q(phi, phi')
  Vec2 tip(double t) const;          // (y, z) [m]
  double tip_speed(double t) const;  // [m/s]
  /// The profile speed at time t [m/s]; nullopt without a profile.
  std::optional<double> profile_speed(double t) const;

  /// Times where the motion's pieces join (a derivative may jump there), from 0
  /// to duration: the knot times (paper) or the grid times (optimal).
  std::span<const double> breaks() const;
  /// max |tau_j| over the continuous motion and the rest states before and after
  /// it [N m], by sampling each piece and refining every local peak: O(pieces).
  /// Stored when the problem has torque limits, computed on each call otherwise.
  Vec2 max_torque() const;
  /// max tip speed over the continuous motion [m/s], by sampling each piece and
  /// refining every local peak, widened so that a dense sampling never finds more.
  double max_tip_speed() const;
  /// max |phi_j'''| over the motion, both sides of every break [rad/s^3].
  /// Stored when the problem has jerk limits, computed on each call otherwise.
  Vec2 max_jerk() const;

  // Internal: set by the planners.
  std::optional<Vec2> stored_max_torque;
  std::optional<Vec2> stored_max_jerk;
};

/// One controller-rate sample of a result.
struct Sample {
  double t;                             // [s]
  Vec2 phi;                             // [rad]
  Vec2 dphi;                            // [rad/s]
  Vec2 ddphi;                           // [rad/s^2]
  Vec2 dddphi;                          // [rad/s^3]
  Vec2 tip;                             // (y, z) [m]
  double speed;                         // tip speed [m/s]
  std::optional<double> profile_speed;  // [m/s], when the problem has a profile
  Vec2 tau;                             // joint torques [N m]
};

/// Sample times: k / rate below duration, then duration itself. rate > 0 [Hz].
std::vector<double> sample_times(double duration, double rate);

/// Samples a result at `rate` [Hz] from 0 to its duration inclusive.
std::vector<Sample> sample(const Result& result, double rate);

}  // namespace twolink
