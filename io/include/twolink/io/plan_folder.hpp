// The plan folder, defined once: the name and columns of every file. The writer
// (plan_writer), the reader (plan_folder_reader) and the tests all use these.
// Which files a folder holds beyond the common ones is the method's report
// (its tables), listed in summary.json's "files".
#pragma once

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
// A program's plan (`moves:`) has one more column in trajectory.csv, last: the
// move's index from 0 (a dwell's rows carry the move they follow).
inline constexpr std::string_view kMoveColumn = "move";
inline constexpr File kProgramTrajectory{
    "trajectory.csv",
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,dddphi1,dddphi2,y,z,speed,profile_speed,tau1,tau2,move"};
// With a cell that has obstacles, one more column, last: the least distance [m]
// between the arm's bodies and the obstacles at each sample.
inline constexpr std::string_view kClearanceColumn = "clearance";
// summary.json's "cell" holds the `cell:` keys as planned and, beside them, what
// the plan found around moving obstacles under these two keys (the rests
// [{t_start, t_end, s}] and the delay [s]): a reader takes them out before it
// reads the cell.
inline constexpr std::string_view kCellWaits = "waits";
inline constexpr std::string_view kCellDelay = "delay_s";
inline constexpr File kCellTrajectory{
    "trajectory.csv",
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,dddphi1,dddphi2,y,z,speed,profile_speed,tau1,tau2,"
    "clearance"};
inline constexpr File kProgramCellTrajectory{
    "trajectory.csv",
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,dddphi1,dddphi2,y,z,speed,profile_speed,tau1,tau2,move,"
    "clearance"};
/// The trajectory file of a plan: with a move column for a program, a clearance
/// column with obstacles.
inline constexpr const File& trajectory_file(bool program, bool cell) {
  if (cell) return program ? kProgramCellTrajectory : kCellTrajectory;
  return program ? kProgramTrajectory : kTrajectory;
}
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
// With `plan --view` or `twolink view`: the interactive page (io/viewer.hpp).
inline constexpr File kViewer{"viewer.html", ""};

// With `plan --ros-goal` only: a control_msgs/action/FollowJointTrajectory goal.
inline constexpr File kRosGoal{"follow_joint_trajectory_goal.yaml", ""};

/// The files twolink adds to a plan folder only when asked (figures/ aside): they
/// are twolink's own as much as the common ones.
inline std::vector<File> optional_files() { return {kJointTrajectory, kRosGoal, kViewer}; }

/// Marks a folder as twolink's own, so that a later run may replace it.
inline constexpr std::string_view kMarker = ".twolink-plan";

/// Everything else twolink's commands write into a plan folder, beside the plan files
/// and the marker: a folder holding any other entry is twolink's only in part, and
/// is not replaced without --overwrite (atomic_dir.hpp, own_files.cpp). A command
/// that writes a new file into a plan folder adds its name here.
inline constexpr std::array<std::string_view, 5> kOtherOwnFiles = {
    "joint_trajectory.yaml",              // plan --ros
    "follow_joint_trajectory_goal.yaml",  // plan --ros-goal
    "viewer.html",                        // the viewer page
    "simulation.csv",                     // the simulation's results
    "simulation.json"};
/// Folders a command writes into a plan folder: figures/ (plot, plan --plot;
/// checked file by file) and simulation/ (the simulation's own, taken whole).
inline constexpr std::string_view kFiguresFolder = "figures";
inline constexpr std::string_view kSimulationFolder = "simulation";

/// Version of plan.json's layout ("figure_data_version").
inline constexpr int kFigureDataVersion = 2;

/// The files every plan folder holds, whatever the method.
inline std::vector<File> common_files() {
  return {kSummary, kPlan, kTrajectory, kKnots, kWaypoints};
}

}  // namespace twolink::io::plan_folder
