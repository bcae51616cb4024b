// Figures of a plan folder (issue 3): the paper's Figs. 2-9 for any plan, the arm
// in motion, and for the paper's example Fig. 10 and a report. Rendered by
// gnuplot (Debian package gnuplot-nox), run as a child process; planning never
// needs it.
//
// plot_plan_folder(DIR) reads only DIR's files (summary.json, plan.json,
// trajectory.csv, initial_trajectory.csv, knots.csv, iterations.csv,
// iteration_knots.csv) and writes DIR/figures/, replacing it when complete:
//   style.gp                     the shared gnuplot style every script loads
//   NAME.png NAME.svg            each figure of kPlanFigures
//   NAME.gp  NAME.dat            its gnuplot script and data (named blocks,
//                                `index "[block]"`); rerun: cd figures && gnuplot NAME.gp
//   motion.gif motion.gp motion.dat   the arm following the final plan in real time
// A plan without a speed profile has no speed fit: kProfileOnlyFigures are skipped.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::io {

/// Every figure of a plan, in the order of the paper.
inline constexpr std::array<std::string_view, 9> kPlanFigures = {
    "path",                  // Fig. 2: y-z plane, knots, tip paths, arm poses, reach
    "joint_angles",          // Fig. 3
    "joint_velocities",      // Figs. 4, 5, with the limits
    "joint_accelerations",   // likewise
    "tip_speed",             // Fig. 6: initial, final, profile
    "speed_fit_iterations",  // Fig. 7: knot tip speed of successive iterations
    "error_norm",            // Fig. 8 (log scale)
    "lambda_norm",           // Fig. 9
    "joint_torques"};
/// The figures a plan without a speed profile does not have.
inline constexpr std::array<std::string_view, 3> kProfileOnlyFigures = {
    "speed_fit_iterations", "error_norm", "lambda_norm"};
inline constexpr std::string_view kAnimation = "motion";  // motion.gif
/// Fig. 10 of plot_paper_comparison, in DIR/figures/.
inline constexpr std::string_view kPaperComparisonFigure = "error_norm_61_121";

struct PlotResult {
  std::vector<std::string> files;    // written, relative to the folder plotted
  std::vector<std::string> skipped;  // figures left out, with the reason
  std::vector<std::string> warnings; // what gnuplot printed, if anything
};

/// The gnuplot executable on PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

/// Draws DIR/figures/. Throws InputError (nothing written) when DIR is not a
/// complete plan folder or gnuplot is not on PATH ("install gnuplot-nox");
/// std::runtime_error when gnuplot fails or leaves a figure missing or empty.
PlotResult plot_plan_folder(const std::filesystem::path& dir);

/// For `twolink paper -o DIR`: DIR holds the plan folders paper-61 and paper-121.
/// Draws both (plot_plan_folder), then DIR/figures/error_norm_61_121.{png,svg,gp,dat}
/// (the paper's Fig. 10) and DIR/report.md: the paper's reported figures beside
/// twolink's, with the figures embedded by relative links. Throws like
/// plot_plan_folder.
PlotResult plot_paper_comparison(const std::filesystem::path& dir);

}  // namespace twolink::io
