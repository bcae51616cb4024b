// The plan folder of any result: summary.json, plan.json, trajectory.csv,
// knots.csv, waypoints.csv, and the tables of the method's report (its own
// stages). Every number is written in the shortest form that reads back exactly.
#pragma once

#include <twolink/result.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace twolink::io {

/// The summary of a result as JSON text (the content of summary.json).
std::string summary_json(const Result& result, const std::vector<Sample>& samples, double rate);
/// The same with the method's report made already.
std::string summary_json(const Result& result, const MethodReport& report,
                         const std::vector<Sample>& samples, double rate);

/// A report table as CSV text: its header, then each row's numbers in the
/// shortest form that reads back exactly.
std::string table_csv(const ReportTable& table);

/// The plan files a result with this report writes, in writing order (figures/,
/// ROS files and the other commands' files aside).
std::vector<std::string> plan_file_names(const MethodReport& report);

/// trajectory.csv of the samples.
std::string trajectory_csv(const std::vector<Sample>& samples);

/// Writes every file of the result's plan folder into `dir` (which must exist);
/// returns their names (plan_file_names).
std::vector<std::string> write_plan_files(const std::filesystem::path& dir, const Result& result,
                                          const std::vector<Sample>& samples, double rate);

}  // namespace twolink::io
