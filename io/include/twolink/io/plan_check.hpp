// `twolink check DIR`: a written plan re-evaluated against changed arm parameters
// or limits, without replanning. The plan's own states (trajectory.csv: phi, phi',
// phi'' at output.rate, exact) give the velocities and accelerations; the torques and
// the tip speed are recomputed for the changed arm at every sample.
#pragma once

#include <twolink/io/config.hpp>
#include <twolink/io/planned_motion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace twolink::io {

struct PlanCheck {
  ArmParams arm;                      // as checked (planned, with the --set changes)
  JointLimits limits;                 // as checked
  std::optional<double> speed_limit;  // [m/s]
  std::vector<double> payloads;       // [kg] arm.mb, or both ends of a payload range
  std::size_t samples = 0;            // states of trajectory.csv evaluated
  Vec2 max_velocity = Vec2::Zero(), max_acceleration = Vec2::Zero(), max_torque = Vec2::Zero();
  std::vector<Vec2> max_torque_at;  // [N m] per entry of `payloads`
  double max_tip_speed = 0.0;
  Vec2 velocity_ratio = Vec2::Zero(), acceleration_ratio = Vec2::Zero();
  std::optional<Vec2> torque_ratio;
  std::optional<double> tip_speed_ratio;
  std::optional<std::array<Vec2, 2>> position_range;  // [min, max] per joint, with limits
  bool position_ok = true;
  bool limits_ok = true;
  std::vector<std::string> exceeded;  // "torque of joint 2 (122.0 %)"
  /// With a cell (as planned, with the --set changes): its obstacles and the least
  /// distance over the samples.
  std::optional<Cell> cell;
  std::optional<MinClearance> min_clearance;
};

/// Re-evaluates the plan of `motion` with `assignments` (`KEY=VALUE` of arm.*,
/// limits.*, speed_limit and, for a plan with a cell, cell.*, as for `plan --set`).
/// A clearance not kept at a sample is a limit exceeded. Throws InputError naming
/// the key.
PlanCheck check_plan(const PlannedMotion& motion, const Overrides& assignments);

/// The terminal report (percentages of each limit).
std::string plan_check_report(const PlannedMotion& motion, const PlanCheck& check);
/// summary.json of the plan with `final` holding the re-evaluated maxima, `limits`
/// the limits checked, and `check: {arm, samples}`.
std::string plan_check_json(const PlannedMotion& motion, const PlanCheck& check);

}  // namespace twolink::io
