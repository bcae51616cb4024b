// The task, whatever the method: the arm, the elbow branch, the path of tip
// positions, the joint limits and, optionally, a tip-speed profile, a geometric
// path the tip must follow within a tolerance, and a tip-speed cap. No field has
// a default taken from the paper's example: a missing arm length or limit is an
// error naming it (paper_example.hpp has the paper's values one call away).
#pragma once

#include <twolink/arm.hpp>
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
};

/// The payloads whose torques the plan must keep within limits.torque: arm.mb,
/// or both ends of the payload range.
std::vector<double> payloads_to_check(const Problem& problem);

/// Throws InputError naming the first invalid or missing item.
void validate(const Problem& problem);

}  // namespace twolink
