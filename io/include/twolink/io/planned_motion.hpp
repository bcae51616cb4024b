// A written plan folder as the motion a controller executes, without replanning:
// the arm and limits it was planned for (plan.json, summary.json) and the quintic
// through its ROS points (waypoints.csv, taken back to the model's frame with the
// joint conventions of summary.json). The tracking simulation and `twolink check`
// read plans through this.
#pragma once

#include <twolink/io/joint_trajectory.hpp>

#include <twolink/limits.hpp>
#include <twolink/result.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace twolink::io {

struct PlannedMotion {
  std::filesystem::path dir;
  Method method = Method::paper;
  ArmParams arm;                      // as planned
  JointLimits limits;                 // as planned (torque, jerk, position when given)
  std::optional<double> speed_limit;  // [m/s]
  std::optional<std::array<double, 2>> payload_range;  // [kg] arm.mb range, when planned so
  /// summary.json's "cell" (the `cell:` keys as planned), as JSON text; nullopt
  /// for a plan without a cell.
  std::optional<std::string> cell;
  double duration = 0.0;  // [s]
  JointConventions joints;
  std::vector<TrajectoryPoint> points;  // model frame

  /// The controller's state at t [s]: the quintic through the points, rest outside.
  JointState state(double t) const;
};

/// Reads DIR's plan.json, summary.json and waypoints.csv. Throws InputError naming
/// the folder and the file or item that is missing or wrong.
PlannedMotion read_planned_motion(const std::filesystem::path& dir);

}  // namespace twolink::io
