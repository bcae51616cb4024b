// Points for a ROS 2 joint_trajectory_controller (trajectory_msgs/msg/JointTrajectory),
// chosen so that the controller's quintic interpolation between consecutive points
// (position, velocity and acceleration at both ends) holds the plan, for either method.
//
// The rule (docs: README "ROS 2 JointTrajectory"):
// - a point at t = 0 and at the duration, with the motion's own one-sided values there
//   (the acceleration at the start may jump from the rest before it: a point says so);
// - without a bound, a point on every break (knot or grid time) where the acceleration
//   is continuous (the paper's cubic splines: quintics through their knots reproduce
//   them exactly); with a bound (`ros: {rate: HZ}` or `ros: {max_points: N}`), points
//   evenly spaced in time instead;
// - where the acceleration jumps (every grid time of the optimal bang-bang law) and an
//   interval across the jump does not hold, no point ON the jump (one point cannot
//   carry two accelerations), but two at g - d and g + d (d at most 1 ms and a quarter
//   of each neighbouring piece, small enough that the ramp's offset below stays under
//   1/64 of the position tolerance). Between them the quintic ramps the acceleration
//   linearly from one side's value to the other's (a quintic through the exact states
//   would overshoot the step by up to 8 % of it); the right point's position is the
//   ramp's, so the points after it carry the ramp's offset from the plan, |jump| d^2 / 6;
// - every interval is checked densely (and at the exact extremes of the quintic's
//   acceleration) and split, at a jump inside it or in half, until the quintic stays
//   within the position tolerance of the plan itself and within the limits.
// Times are whole nanoseconds (what the message holds).
#pragma once

#include <twolink/result.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace twolink::io {

struct TrajectoryPoint {
  std::int64_t nanoseconds = 0;       // time from start [ns]
  double t = 0.0;                     // [s], nanoseconds * 1e-9
  Vec2 positions = Vec2::Zero();      // [rad]
  Vec2 velocities = Vec2::Zero();     // [rad/s]
  Vec2 accelerations = Vec2::Zero();  // [rad/s^2]
  Vec2 effort = Vec2::Zero();         // [N m] inverse dynamics of the point's state
};

struct PointSelectionOptions {
  // The promise is 5e-5 rad and +0.05 %; the check samples each interval (and the
  // acceleration's exact peaks), so it holds itself to 80 % of both, which covers a
  // position or velocity peak between its samples.
  double position_tolerance = 4e-5;  // [rad] quintic against the plan itself
  double limit_slack = 4e-4;         // relative, over max(1, the plan's own ratio)
  double jump_window = 1e-3;         // [s] largest half-width d of the window around a jump
  int samples_per_interval = 24;     // dense check of each interval
  int max_depth = 40;                // splits per interval
};

/// At most one bound on the points written; neither: the breaks of the motion.
struct PointBound {
  std::optional<std::size_t> max_points;  // at least 2
  std::optional<double> rate;             // [Hz] points evenly spaced at this rate
};

/// The points chosen and what the guarantee cost.
struct SelectedPoints {
  std::vector<TrajectoryPoint> points;  // in the model's frame (phi)
  std::size_t added = 0;                // points beyond the bound the guarantee needed
  bool holds = true;  // every interval within the tolerance and limits (false only
                      // for an interval shorter than 3 ns or deeper than max_depth)
};

/// The points of a result (empty when nothing was planned).
SelectedPoints select_points(const Result& result, const PointBound& bound,
                             const PointSelectionOptions& options = {});
/// The same without a bound.
std::vector<TrajectoryPoint> joint_trajectory_points(const Result& result,
                                                     const PointSelectionOptions& options = {});

/// The controller's quintic between two points at time t in [a.t, b.t]:
/// position, velocity and acceleration of each joint.
struct QuinticState {
  Vec2 p, v, a;
};
QuinticState quintic_at(const TrajectoryPoint& a, const TrajectoryPoint& b, double t);

/// The default joint names.
inline const std::array<std::string, 2> kDefaultJointNames{"joint1", "joint2"};

/// How the real arm's joints relate to the model's angles: its joint angle is
/// q_j = direction_j * phi_j + offset_j (an encoder's zero is rarely the model's
/// phi1 from +y), its velocity, acceleration and effort direction_j times the model's.
struct JointConventions {
  std::array<std::string, 2> names = kDefaultJointNames;
  Vec2 offset = Vec2::Zero();     // [rad]
  Vec2 direction = Vec2::Ones();  // +1 or -1
};

/// The points in the arm's frame, and back (the inverse of the same map).
std::vector<TrajectoryPoint> to_arm_frame(std::vector<TrajectoryPoint> points,
                                          const JointConventions& joints);
std::vector<TrajectoryPoint> to_model_frame(std::vector<TrajectoryPoint> points,
                                            const JointConventions& joints);

/// What a configuration asks of the ROS output.
struct RosOutput {
  JointConventions joints;
  PointBound bound;
};

/// A string as a YAML double-quoted scalar that every YAML reader reads back to
/// the same bytes (control characters, quotes and backslashes escaped; UTF-8 kept).
/// Throws InputError for text that is not UTF-8 (no YAML scalar can hold it).
std::string yaml_quoted(const std::string& text, const std::string& item);

/// trajectory_msgs/msg/JointTrajectory as YAML (what `ros2 topic pub --yaml-file`
/// takes): header with zero stamp and empty frame_id, joint_names, points as given.
std::string joint_trajectory_yaml(const std::vector<TrajectoryPoint>& points,
                                  const std::array<std::string, 2>& joint_names);
/// The same for a result, the points without a bound, in the model's frame.
std::string joint_trajectory_yaml(
    const Result& result, const std::array<std::string, 2>& joint_names = kDefaultJointNames);
/// control_msgs/action/FollowJointTrajectory goal: the trajectory above, no
/// multi-DOF part, empty path and goal tolerances (the controller's own), zero
/// goal time tolerance.
std::string follow_joint_trajectory_goal_yaml(const std::vector<TrajectoryPoint>& points,
                                              const std::array<std::string, 2>& joint_names);

/// waypoints.csv: t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2 of the same points.
std::string waypoints_csv(const std::vector<TrajectoryPoint>& points);

}  // namespace twolink::io
