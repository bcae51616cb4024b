// The task, whatever the method: the arm, the elbow branch, the path of tip
// positions, the joint limits and, optionally, a tip-speed profile, a geometric
// path the tip must follow within a tolerance, and a tip-speed cap. No field has
// a default taken from the paper's example: a missing arm length or limit is an
// error naming it (paper_example.hpp has the paper's values one call away).
#pragma once

#include <twolink/arm.hpp>
#include <twolink/cell.hpp>
#include <twolink/geometric_path.hpp>
#include <twolink/limits.hpp>
#include <twolink/profile.hpp>

#include <optional>
#include <vector>

namespace twolink {

/// Largest tip distance from a geometric path, unless the problem says otherwise.
inline constexpr double kDefaultPathTolerance = 1e-4;  // [m]

/// A tip payload known only within bounds [kg] (`arm.mb: [lightest, heaviest]`):
/// the plan keeps every limit for every payload between. Each joint torque is
/// affine in the tip mass (the dynamics are linear in the masses), so a limit
/// that holds at both ends holds for every payload between them.
struct PayloadRange {
  double lightest = 0.0;  // [kg]
  double heaviest = 0.0;  // [kg]
};

/// A moving arm a plan starts from (`start_state: {phi: [..], dphi: [..]}`).
struct StartState {
  Vec2 phi = Vec2::Zero();   // [rad]
  Vec2 dphi = Vec2::Zero();  // [rad/s]
};

struct Problem {
  ArmParams arm;  // every length, mass and g must be set
  /// Unset: the payload is arm.mb. Set: arm.mb lies within it and is the payload
  /// of the written torques (the configuration reader takes the heaviest).
  std::optional<PayloadRange> payload_range;
  Elbow elbow = Elbow::positive;        // automatic: the branch within limits.position
  std::vector<Vec2> knots;              // tip positions (y, z) [m], at least 2
  JointLimits limits;                   // velocity and acceleration must be set
  std::optional<SpeedProfile> profile;  // tip speed along the path [m/s], by knot
  /// The same by tip arc length; converted to `profile` by the planner (with a
  /// geometry, knots are inserted at its arc lengths; without, each breakpoint
  /// goes to the knot nearest in chord length). At most one of the two.
  std::optional<ArcLengthProfile> arc_length_profile;

  /// The exact path the knots lie on (knots == geometry->knots()). With it the
  /// planner inserts knots until the planned tip path stays within `tolerance`.
  std::optional<GeometricPath> geometry;
  /// [m] largest tip distance from `geometry`; unset: no knots are inserted and
  /// the deviation is only reported.
  std::optional<double> tolerance = kDefaultPathTolerance;
  /// [m/s] the tip speed never exceeds this.
  std::optional<double> speed_limit;

  /// [m/s] the tip's speed along the path at its first and last knot (0: at rest).
  /// A method that plans only from rest to rest refuses a moving end.
  double start_speed = 0.0;
  double end_speed = 0.0;
  /// [m/s^2] the tip's acceleration along the path at a moving end; unset: free.
  std::optional<double> start_acceleration;
  std::optional<double> end_acceleration;
  /// The arm's state at the start: the path must start at its tip, its tip
  /// velocity must point along the path, and start_speed (left at 0, or the same)
  /// follows from it (with_start_state, which the planner calls).
  std::optional<StartState> start_state;
  /// [s] the moving obstacles' clock when this plan starts: a program's move (or
  /// a part between stop corners) meets them at its start time on the whole timeline.
  double cell_time = 0.0;
  /// The obstacles around the arm and the arm's body radii (empty: no cell key).
  std::optional<Cell> cell;

  /// Whether the motion starts or ends moving, or a start state is given.
  bool moving_ends() const {
    return start_speed != 0.0 || end_speed != 0.0 || start_acceleration || end_acceleration ||
           start_state;
  }
};

/// The payloads whose torques the plan must keep within limits.torque: arm.mb,
/// or both ends of the payload range.
std::vector<double> payloads_to_check(const Problem& problem);

/// The problem with start_speed set from start_state (and the elbow branch of
/// the state where it was automatic). Throws InputError when the path does not
/// start at the state's tip (within kStartOnPath), the branch differs, or the tip
/// velocity leaves the path's tangent by more than kStartTangentAngle (naming the
/// angle). A problem without start_state is returned as it is.
Problem with_start_state(const Problem& problem);

/// [m] the largest distance of the path's start from the start state's tip: the
/// round-off of the forward kinematics, far below any intended gap.
inline constexpr double kStartOnPath = 1e-9;
/// [rad] the largest difference of the start state's angles from the pose at the
/// path's start: the same round-off, through the inverse kinematics.
inline constexpr double kStartOnPathAngle = 1e-6;
/// [rad] the largest angle between the start state's tip velocity and the path's
/// tangent: a plan sampled from a path within path.tolerance (1e-4 m over
/// centimetres) points along it to a few milliradians.
inline constexpr double kStartTangentAngle = 0.02;

/// Throws InputError naming the first invalid or missing item.
void validate(const Problem& problem);

}  // namespace twolink
