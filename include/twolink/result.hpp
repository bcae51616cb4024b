// One result, whatever method computed it: the motion (motion.hpp), the knot
// times, the continuous maxima and how they compare with the limits, the status,
// and the method's own details beside it (read with details_as<T>(); writers use the
// method's report, method.hpp).
#pragma once

#include <twolink/method.hpp>
#include <twolink/motion.hpp>
#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/status.hpp>

#include <any>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace twolink {

/// Largest absolute values over the continuous motion.
struct Maxima {
  Vec2 velocity = Vec2::Zero();      // [rad/s]
  Vec2 acceleration = Vec2::Zero();  // [rad/s^2]
  /// [N m] and [rad/s^3]: set by the planner when the problem limits them (a
  /// bound from the method itself may be folded in); otherwise computed on
  /// each call of Result::max_torque() / max_jerk().
  std::optional<Vec2> torque;
  std::optional<Vec2> jerk;
};

/// The maxima against the limits, as ratios (max / limit, per joint). A ratio
/// is present where its limit is; a limit holds while its ratio is at most
/// 1 + tolerance. Whether the plan keeps them all is its status (ok or
/// limits_exceeded): these say which and by how much.
struct LimitChecks {
  double tolerance = 0.0;                  // relative slack of the method's checks
  Vec2 velocity_ratio = Vec2::Zero();      // max |phi_j'| / VL_j
  Vec2 acceleration_ratio = Vec2::Zero();  // max |phi_j''| / AL_j
  std::optional<Vec2> torque_ratio;        // max |tau_j| / TL_j
  std::optional<Vec2> jerk_ratio;          // max |phi_j'''| / JL_j
  std::optional<double> tip_speed_ratio;   // max tip speed / speed_limit

  /// Whether the limit of this kind holds (true for a kind without a ratio).
  bool holds(LimitKind kind) const;
  bool all_hold() const;
};

/// One move of a program (program.hpp) on the result's timeline: its motion runs
/// from t_start to t_end, then the arm rests for `dwell`; the next move starts
/// after that (or at t_end, inside the blend, when the two are blended).
struct MoveRecord {
  std::size_t index = 0;  // from 0
  double t_start = 0.0;   // [s]
  double t_end = 0.0;     // [s]
  double dwell = 0.0;     // [s] at rest after t_end
  ArmParams arm;          // the arm during the move: arm.mb is its payload [kg]
  /// The arm's payload range when the move has no payload of its own (arm.mb is
  /// then its heaviest end); nullopt otherwise.
  std::optional<PayloadRange> payload_range;
  /// The limit the move comes nearest to, as its configuration key ("limits.velocity",
  /// "speed_limit", ...) with the joint where it has one: "limits.torque[1]".
  std::string binding_limit;
  /// [m] the move's tip distance from its geometric path; nullopt without one.
  std::optional<double> max_path_deviation;

  double duration() const { return t_end - t_start; }  // [s]
};

/// A rest the optimal method takes to let a moving obstacle pass (cell.waits).
struct CellWait {
  double t_start = 0.0;  // [s] on the obstacles' clock (a program's time)
  double t_end = 0.0;    // [s]
  double s = 0.0;        // [m] the tip's arc length along the motion where it rests
};

/// The least distance between the arm's bodies and the cell's obstacles over
/// the whole motion: a lower bound between samples, never above what a dense
/// sampling finds.
struct MinClearance {
  double distance = 0.0;     // [m] surface to surface; <= 0 contact or overlap
  std::size_t obstacle = 0;  // index into problem.cell->obstacles
  Body body = Body::link1;
  double t = 0.0;  // [s] where it is least
  double s = 0.0;  // [m] the tip's arc length along the motion at t
};

class Result {
 public:
  Method method = Method::paper;
  MethodOptions options;  // the options it was planned with
  Status status;
  Problem problem;                 // the problem as planned (knots refined, profile by knot)
  Motion motion;                   // empty when nothing was planned
  std::vector<Vec2> knot_angles;   // IK of the knots [rad], unwrapped
  double duration = 0.0;           // [s]; 0 when nothing was planned
  std::vector<double> knot_times;  // [s] when the tip passes each knot, from 0
  Maxima maxima;
  LimitChecks checks;
  /// Tip speed against the profile at the knots; present iff the problem has a profile.
  std::optional<KnotSpeedError> knot_speed_error;
  /// [m] largest distance of the planned tip path from problem.geometry over
  /// the continuous motion (never below a dense sampling's); nullopt without a
  /// geometry (plain knots: no exact path to measure against).
  std::optional<double> max_path_deviation;
  /// The rests for moving obstacles in time order, and how much longer the plan
  /// takes than the same plan without moving obstacles [s] (cell.delay_s);
  /// empty and 0 without moving obstacles.
  std::vector<CellWait> cell_waits;
  double cell_delay = 0.0;
  /// Rounds of "plan, measure, insert knots" the geometry needed (0: none).
  int path_refinements = 0;
  /// With a cell that has obstacles, over the planned motion; nullopt otherwise.
  std::optional<MinClearance> min_clearance;
  /// elbow: auto: why the positive branch was passed over ("" when it was taken
  /// or the elbow was given).
  std::string elbow_choice;
  /// A program's moves in time order (program.hpp); empty for a single move.
  std::vector<MoveRecord> moves;
  /// What the method computed beyond the common result (PaperDetails for the
  /// paper's method, OptimalDetails for the optimal one): details<T>().
  std::any details;

  bool has_motion() const { return !motion.empty(); }
  /// The arm at time t [s]: problem.arm, or in a program the arm (payload) of the
  /// move under way or resting at t (the later one at a boundary).
  const ArmParams& arm_at(double t) const;
  /// Index into `moves` of the move under way or resting at t; 0 for a single move.
  std::size_t move_at(double t) const;
  /// The method's own details, or nullptr when they are of another type.
  template <class T>
  const T* details_as() const {
    return std::any_cast<T>(&details);
  }

  /// The state at time t [s] (Motion::at_time): no allocation, NaN in gives NaN out.
  void at_time(double t, JointState& out) const { motion.at_time(t, out); }
  /// The same; throws InputError for a NaN t.
  JointState state(double t) const;
  Vec2 torque(double t) const;       // [N m] tau = M(phi) phi'' + Q(phi, phi')
  Vec2 tip(double t) const;          // (y, z) [m]
  double tip_speed(double t) const;  // [m/s]
  /// The profile speed at time t [m/s], as the method follows it; nullopt
  /// without a profile or a motion.
  std::optional<double> profile_speed(double t) const;

  /// Times where the motion's pieces join (a derivative may jump there).
  std::span<const double> breaks() const { return motion.breaks(); }
  /// [m] largest distance of the planned tip path from the straight chords
  /// between consecutive knots, for a path of plain knots (no geometry): how far
  /// the splines round the knots' corners off; nullopt with a geometry or without
  /// a motion. Computed when asked (a continuous search on every knot interval,
  /// more than a plan of path H costs), as the writers do.
  std::optional<double> max_chord_deviation() const;
  /// max |tau_j| over the continuous motion and the rest states before and after
  /// it [N m], by sampling each piece and refining every local peak: O(pieces).
  /// With a payload range, the larger of its two ends (which bound every
  /// payload between).
  Vec2 max_torque() const;
  /// The same with the tip payload `payload` [kg] instead of arm.mb (computed,
  /// never the planner's stored maxima).
  Vec2 max_torque_at(double payload) const;
  /// max tip speed over the continuous motion [m/s], refined and widened so that
  /// a dense sampling never finds more.
  double max_tip_speed() const;
  /// max |phi_j'''| over the motion, both sides of every break [rad/s^3].
  Vec2 max_jerk() const;
};

/// For a method's plan entry (method.hpp): the motion's velocity and acceleration
/// maxima by the continuous search (each piece sampled, every peak that can reach
/// the largest refined), the torque and jerk maxima where the problem limits them,
/// the checks with `tolerance` (relative) and the status (ok or limits_exceeded,
/// naming every limit exceeded).
void finish_plan(Result& result, double tolerance);

/// One controller-rate sample of a result: the joint state, the tip, its speed
/// and the joint torques.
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
  std::size_t move = 0;                 // a program's move at t (Result::move_at); 0 otherwise
  std::optional<double> clearance;      // [m] least distance to the cell's obstacles, with a cell
};

/// Sample times: k / rate below duration, then duration itself. rate > 0 [Hz].
std::vector<double> sample_times(double duration, double rate);

/// Samples a result at `rate` [Hz] from 0 to its duration inclusive.
std::vector<Sample> sample(const Result& result, double rate);

}  // namespace twolink
