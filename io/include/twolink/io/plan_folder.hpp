// The plan folder, defined once: the name and columns of every file, and which
// files a result of each method has. The writer (plan_writer), the reader
// (plan_folder_reader) and the tests all use these.
#pragma once

#include <twolink/options.hpp>

#include <array>
#include <string_view>
#include <vector>

namespace twolink::io::plan_folder {

struct File {
  std::string_view name;
  std::string_view header;  // CSV column names; empty for JSON files
};

inline constexpr File kSummary{"summary.json", ""};
inline constexpr File kPlan{"plan.json", ""};
inline constexpr File kTrajectory{
    "trajectory.csv",
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,dddphi1,dddphi2,y,z,speed,profile_speed,tau1,tau2"};
inline constexpr File kKnots{"knots.csv",
                             "knot,t,y,z,phi1,phi2,dphi1,dphi2,speed,profile_speed,error"};
// The paper's method only: its stages before the final motion.
inline constexpr File kIterations{"iterations.csv", "iteration,tf,error_norm,lambda_norm"};
inline constexpr File kInitialTrajectory{
    "initial_trajectory.csv", "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,y,z,speed,tau1,tau2"};
inline constexpr File kIterationKnots{"iteration_knots.csv",
                                      "iteration,knot,t,speed,profile_speed,error"};
// Both methods: the points of joint_trajectory.yaml (io/joint_trajectory.hpp).
inline constexpr File kWaypoints{"waypoints.csv", "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2"};
// With `plan --ros` only: trajectory_msgs/msg/JointTrajectory.
inline constexpr File kJointTrajectory{"joint_trajectory.yaml", ""};
// With `plan --ros-goal` only: a control_msgs/action/FollowJointTrajectory goal.
inline constexpr File kRosGoal{"follow_joint_trajectory_goal.yaml", ""};

/// Marks a folder as twolink's own, so that a later run may replace it.
inline constexpr std::string_view kMarker = ".twolink-plan";

/// Version of plan.json's layout ("figure_data_version").
inline constexpr int kFigureDataVersion = 2;

/// The files a plan folder of `method` holds (figures/ aside), in writing order.
inline std::vector<File> files_of(Method method) {
  if (method == Method::paper)
    return {kSummary,           kPlan,           kTrajectory, kKnots, kIterations,
            kInitialTrajectory, kIterationKnots, kWaypoints};
  return {kSummary, kPlan, kTrajectory, kKnots, kWaypoints};
}

}  // namespace twolink::io::plan_folder
