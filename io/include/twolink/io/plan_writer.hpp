// The plan folder of any result: summary.json, plan.json, trajectory.csv,
// knots.csv, and the files of the method's own stages (plan_folder.hpp lists
// them). Every number is written in the shortest form that reads back exactly.
#pragma once

#include <twolink/io/joint_trajectory.hpp>

#include <twolink/result.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace twolink::io {

/// The summary of a result as JSON text (the content of summary.json).
/// `ros` are the points of waypoints.csv (summary `ros: {points, points_added}` and the
/// joint conventions); nullptr: the points without a bound, in the model's frame.
std::string summary_json(const Result& result, const std::vector<Sample>& samples, double rate,
                         const SelectedPoints* ros = nullptr, const JointConventions& joints = {});

/// trajectory.csv of the samples.
std::string trajectory_csv(const std::vector<Sample>& samples);

/// Writes every file of the result's plan folder into `dir` (which must exist).
/// waypoints.csv holds the points `ros` asks for, in the arm's frame; returns them
/// (in the model's frame).
SelectedPoints write_plan_files(const std::filesystem::path& dir, const Result& result,
                                const std::vector<Sample>& samples, double rate,
                                const RosOutput& ros = {});

/// The ROS files of `plan --ros` / `--ros-goal`, of the same points as waypoints.csv.
void write_ros_files(const std::filesystem::path& dir, const Result& result, const RosOutput& ros,
                     bool message, bool goal);

}  // namespace twolink::io
