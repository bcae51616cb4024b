// The plan folder of any result: summary.json, plan.json, trajectory.csv,
// knots.csv, waypoints.csv, and the tables of the method's report (its own
// stages). Every number is written in the shortest form that reads back exactly.
#pragma once

#include <twolink/io/joint_trajectory.hpp>

#include <twolink/result.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace twolink::io {

struct PathNotes;  // config.hpp

/// The summary of a result as JSON text (the content of summary.json).
/// `ros` are the points of waypoints.csv (summary `ros: {points, points_added}` and the
/// joint conventions); nullptr: the points without a bound, in the model's frame.
/// `path_notes`: what reading the configuration's points file noticed (summary
/// `path: {file, repeated_points_dropped}`, only where a points file was read).
std::string summary_json(const Result& result, const std::vector<Sample>& samples, double rate,
                         const SelectedPoints* ros = nullptr, const JointConventions& joints = {},
                         const PathNotes* path_notes = nullptr);
/// The same with the method's report made already.
std::string summary_json(const Result& result, const MethodReport& report,
                         const std::vector<Sample>& samples, double rate,
                         const SelectedPoints* ros = nullptr, const JointConventions& joints = {},
                         const PathNotes* path_notes = nullptr);

/// A report table as CSV text: its header, then each row's numbers in the
/// shortest form that reads back exactly.
std::string table_csv(const ReportTable& table);

/// The plan files a result with this report writes, in writing order (figures/,
/// ROS files and the other commands' files aside).
std::vector<std::string> plan_file_names(const MethodReport& report);

/// trajectory.csv of the samples; a program's (`moves:`) has the move column.
std::string trajectory_csv(const std::vector<Sample>& samples, bool program = false);

/// What write_plan_files wrote: the points of waypoints.csv (in the model's
/// frame) and the names of the plan files.
struct WrittenPlan {
  SelectedPoints points;
  std::vector<std::string> files;
};

/// Writes every file of the result's plan folder into `dir` (which must exist).
/// waypoints.csv holds the points `ros` asks for, in the arm's frame.
WrittenPlan write_plan_files(const std::filesystem::path& dir, const Result& result,
                             const std::vector<Sample>& samples, double rate,
                             const RosOutput& ros = {}, const PathNotes* path_notes = nullptr);

/// The ROS files of `plan --ros` / `--ros-goal`, of the same points as waypoints.csv.
void write_ros_files(const std::filesystem::path& dir, const Result& result, const RosOutput& ros,
                     bool message, bool goal);

}  // namespace twolink::io
