// Reading a plan folder back: the files plan_folder.hpp defines, checked. The
// folder must hold every file summary.json lists ("files": the common ones and
// the method's report tables), each with its header; the method's own stages
// are read where it has them. The figures and report.md draw from this alone.
#pragma once

#include <twolink/io/csv.hpp>

#include <twolink/cell.hpp>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace twolink::io {

struct ProfileBreakpoint {
  int knot;        // 1-based knot number
  double speed;    // [m/s]
  double t_final;  // [s] the knot's time in the plan
};

/// Everything read from a plan folder.
struct PlanFolder {
  std::filesystem::path dir;
  std::string method;           // the method's name, as summary.json gives it
  std::string twolink_version;  // of the twolink that wrote it

  CsvColumns trajectory;  // trajectory.csv
  CsvColumns knots;       // knots.csv
  // A method's stages before the final motion, where it has them (the paper's).
  std::optional<CsvColumns> initial;          // initial_trajectory.csv
  std::optional<CsvColumns> iterations;       // iterations.csv
  std::optional<CsvColumns> iteration_knots;  // iteration_knots.csv
  std::optional<CsvColumns> waypoints;        // waypoints.csv (absent in folders of 0.1.0)

  double l1 = 0.0, l2 = 0.0;  // [m]
  std::size_t knot_count = 0;
  double final_tf = 0.0;             // [s] summary final.tf
  std::optional<double> initial_tf;  // [s] the paper's method
  std::array<double, 2> velocity_limit{}, acceleration_limit{};
  std::optional<std::array<double, 2>> torque_limit;
  std::optional<std::array<double, 2>> jerk_limit;  // summary limits.jerk, when present
  std::array<double, 2> final_max_velocity{};
  std::optional<std::array<double, 2>> initial_max_velocity;  // the paper's method
  std::optional<double> error_norm;            // summary final.error_norm, with a profile
  std::vector<ProfileBreakpoint> breakpoints;  // empty without a profile
  bool has_profile = false;
  int best_iteration = -1;  // -1 without a speed fit

  bool has_speed_fit() const { return best_iteration >= 0; }
  /// summary.json's "cell" (the `cell:` keys as planned); nullopt without a cell.
  std::optional<Cell> cell;
  std::string final_label = "final";  // plan.json final_label: the name of the plan's curve
  /// A program's moves (summary.json `moves`): motion from t_start to t_end [s],
  /// then the dwell [s]; empty for a single move.
  struct MoveSpan {
    double t_start = 0.0, t_end = 0.0, dwell = 0.0;
  };
  std::vector<MoveSpan> moves;
  /// The key of the plan's own curve: "final" (paper) or "time-optimal".
  std::string final_name() const;
};

/// Reads and checks the plan folder `dir`. Throws InputError naming the folder
/// and the missing or wrong file.
PlanFolder read_plan_folder(const std::filesystem::path& dir);

}  // namespace twolink::io
