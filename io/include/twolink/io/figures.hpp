// Figures of a plan folder: the paper's Figs. 2-9 for any plan, the joint jerks,
// and the arm in motion. Rendered by gnuplot (gnuplot.hpp); planning never needs
// it. A figure shows only what the plan's method computed: the paper's method
// adds its initial trajectory and its speed fit, the optimal method has neither.
//
// plot_plan_folder(DIR) reads only DIR's files (plan_folder_reader.hpp) and
// writes DIR/figures/, replacing it when complete:
//   style.gp                     the shared gnuplot style every script loads
//   NAME.png NAME.svg            each figure of kPlanFigures
//   NAME.gp  NAME.dat            its gnuplot script and data (named blocks,
//                                `index "[block]"`); rerun: cd figures && gnuplot NAME.gp
//   motion.gif motion.gp motion.dat   the arm following the plan in real time
// A plan without a speed fit (no profile, or method optimal) skips kProfileOnlyFigures.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace twolink::io {

/// Every figure of a plan, in the order of the paper.
inline constexpr std::array<std::string_view, 10> kPlanFigures = {
    "path",                  // Fig. 2: y-z plane, knots, tip paths, arm poses, reach
    "joint_angles",          // Fig. 3
    "joint_velocities",      // Figs. 4, 5, with the limits
    "joint_accelerations",   // likewise
    "tip_speed",             // Fig. 6: initial, final, profile
    "speed_fit_iterations",  // Fig. 7: knot tip speed of successive iterations
    "error_norm",            // Fig. 8 (log scale)
    "lambda_norm",           // Fig. 9
    "joint_torques",         // with the torque limits, when set
    "joint_jerks"};          // with the jerk limits, when set
/// The figures of the speed fit, which a plan without a profile or of method
/// optimal does not have.
inline constexpr std::array<std::string_view, 3> kProfileOnlyFigures = {
    "speed_fit_iterations", "error_norm", "lambda_norm"};
inline constexpr std::string_view kAnimation = "motion";  // motion.gif
/// The figure of a plan with a cell that has obstacles: the clearance against time.
inline constexpr std::string_view kClearanceFigure = "clearance";

struct PlotResult {
  std::vector<std::string> files;     // written, relative to the folder plotted
  std::vector<std::string> skipped;   // figures left out, with the reason
  std::vector<std::string> warnings;  // what gnuplot printed, if anything
};

/// Draws DIR/figures/. Throws InputError (nothing written) when DIR is not a
/// complete plan folder or gnuplot is not on PATH ("install gnuplot-nox");
/// std::runtime_error when gnuplot fails or leaves a figure missing or empty.
/// An existing DIR/figures/style.gp (edited by the user) is kept and used by every
/// figure; a DIR/figures holding other files than the figures' own is refused
/// (atomic_dir.hpp) unless `overwrite`.
PlotResult plot_plan_folder(const std::filesystem::path& dir, bool overwrite = false);

/// Copies `from`/figures/style.gp into `to`/figures/ when it differs from the
/// built-in style: a re-plan into a fresh folder keeps the user's figure style
/// (and plot_plan_folder then draws with it).
void keep_figure_style(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace twolink::io
