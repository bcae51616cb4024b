// The `twolink` command-line tool: subcommands only, no maths.
//   twolink plan CONFIG.yaml -o DIR    plan and write the plan folder (--ros, --ros-goal)
//   twolink simulate DIR [--set K=V]   the plan on the real arm under a joint controller
//   twolink check DIR [--set K=V]      the plan against changed arm parameters or limits
//   twolink paper [-o DIR]             the paper's example, N = 61 and 121
//   twolink view DIR [-o FILE]         the plan folder's interactive page, viewer.html
// Exit codes: 0 success, 2 invalid input, 3 a plan that exceeds a limit (written),
// 4 limits that admit no motion (nothing written), 5 not converged, 1 an output that
// cannot be written (a full disk, a file size limit), out of memory, anything else.
#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/figures.hpp>
#include <twolink/io/gnuplot.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/paper_report.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_writer.hpp>
#include <twolink/io/viewer.hpp>
#include "arm_commands.hpp"
#include "report.hpp"
#include "report_arm.hpp"

#include <twolink/twolink.hpp>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace {

using namespace twolink;
using app::print_paper_comparison;
using app::print_plan_summary;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInvalidInput = 2;
constexpr int kExitLimitsExceeded = 3;
constexpr int kExitInfeasible = 4;
constexpr int kExitNotConverged = 5;

int exit_code(const Status& status) {
  switch (status.code) {
    case StatusCode::ok: return kExitOk;
    case StatusCode::invalid_input: return kExitInvalidInput;
    case StatusCode::limits_exceeded: return kExitLimitsExceeded;
    case StatusCode::infeasible: return kExitInfeasible;
    case StatusCode::not_converged: return kExitNotConverged;
    case StatusCode::cancelled: return kExitFailure;  // the CLI sets no stop hook
  }
  return kExitFailure;
}

struct PlanCommand {
  std::string config;
  std::string output;
  std::optional<double> rate;
  std::optional<int> iterations;
  bool quiet = false;
  bool plot = false;
  bool json = false;                   // summary.json to standard output, no folder
  std::vector<std::string> overrides;  // --set KEY=VALUE
  bool ros = false;                    // also joint_trajectory.yaml
  bool view = false;                   // also viewer.html
  bool overwrite = false;              // replace the folder whatever it holds
  bool ros_goal = false;               // also follow_joint_trajectory_goal.yaml
};

// The flags are checked here, not by CLI11, so their messages read like the
// configuration's: item and value on one `error:` line.
void validate_flags(const PlanCommand& cmd) {
  if (cmd.rate && !std::isfinite(*cmd.rate))
    throw InputError(fmt::format("--rate must be finite, got {}", *cmd.rate));
  if (cmd.rate && !(*cmd.rate > 0.0))
    throw InputError(fmt::format("--rate must be positive, got {}", *cmd.rate));
  if (cmd.iterations && *cmd.iterations < 0)
    throw InputError(fmt::format("--iterations must be non-negative, got {}", *cmd.iterations));
}

int run_plan(const PlanCommand& cmd) {
  validate_flags(cmd);
  if (cmd.output.empty() && !cmd.json)
    throw InputError("plan: --output DIR is required (the plan folder to write), unless --json "
                     "prints the summary alone");
  if (cmd.json && cmd.plot) throw InputError("--plot needs a plan folder (-o DIR), not --json");
  if (cmd.json && cmd.view) throw InputError("--view needs a plan folder (-o DIR), not --json");
  io::Config config = io::load_config_file(cmd.config, cmd.overrides);
  if (cmd.rate) config.output.rate = *cmd.rate;
  if (cmd.iterations) config.method.paper.speed_fit.iterations = *cmd.iterations;
  if (cmd.plot && !io::find_gnuplot())  // before any work, so nothing is written
    throw InputError("--plot needs gnuplot, which is not on PATH: install gnuplot-nox");
  // A folder we may not replace is refused before planning.
  if (!cmd.output.empty()) io::check_output_folder(cmd.output, cmd.overwrite);
  const Result result = config.program.moves.empty() ? plan(config.problem, config.method)
                                                     : plan(config.program, config.method);
  if (result.status.code == StatusCode::infeasible) {
    std::fprintf(stderr, "error: infeasible: %s\n", result.status.message.c_str());
    return kExitInfeasible;
  }
  if (result.breaks().size() < 2) {  // a solve that returned no law
    std::fprintf(stderr, "error: %s: %s\n", std::string(result.status.name()).c_str(),
                 result.status.message.c_str());
    return exit_code(result.status);
  }
  const auto samples = sample(result, config.output.rate);
  const io::RosOutput ros = config.ros_output();
  // Reading the path's notes go to stderr once a plan is written (never beside an error).
  const auto warn_path = [&] {
    for (const auto& w : config.path_notes.warnings)
      std::fprintf(stderr, "warning: %s\n", w.c_str());
  };
  if (cmd.json) {  // the summary alone, for sweeps and scripts
    const io::SelectedPoints points = io::select_points(result, ros.bound);
    std::fputs(io::summary_json(result, samples, config.output.rate, &points, ros.joints,
                                &config.path_notes)
                   .c_str(),
               stdout);
    if (!cmd.output.empty())
      io::write_directory_atomically(
          cmd.output,
          [&](const std::filesystem::path& dir) {
            io::write_plan_files(dir, result, samples, config.output.rate, ros, &config.path_notes);
            io::write_ros_files(dir, result, ros, cmd.ros, cmd.ros_goal);
            io::keep_figure_style(cmd.output, dir);
          },
          cmd.overwrite);
    warn_path();
    if (!result.status.ok())
      std::fprintf(stderr, "warning: %s: %s\n", std::string(result.status.name()).c_str(),
                   result.status.message.c_str());
    return exit_code(result.status);
  }
  std::vector<std::string> written;
  io::SelectedPoints points;
  io::write_directory_atomically(
      cmd.output,
      [&](const std::filesystem::path& dir) {
        const io::WrittenPlan plan_files =
            io::write_plan_files(dir, result, samples, config.output.rate, ros, &config.path_notes);
        written = plan_files.files;
        points = plan_files.points;
        io::write_ros_files(dir, result, ros, cmd.ros, cmd.ros_goal);
        io::keep_figure_style(cmd.output, dir);  // an edited style survives the re-plan
        if (cmd.plot) io::plot_plan_folder(dir);
        // Named after the folder it becomes, not the temporary it is written in.
        if (cmd.view)
          io::write_viewer(dir, dir / io::plan_folder::kViewer.name, io::viewer_title(cmd.output));
      },
      cmd.overwrite);
  warn_path();
  if (!cmd.quiet) {
    app::print_plan_summary(stdout, result);
    if (const auto& notes = config.path_notes; notes.repeated_points_dropped > 0)
      std::printf("  path: %zu repeated points dropped from %s (each equal to the point before)\n",
                  notes.repeated_points_dropped, notes.source.c_str());
    std::string files;
    for (const auto& f : written) files += (files.empty() ? "" : ",") + f;
    if (cmd.ros) files += "," + std::string(io::plan_folder::kJointTrajectory.name);
    if (cmd.view) files += "," + std::string(io::plan_folder::kViewer.name);
    if (cmd.ros_goal) files += "," + std::string(io::plan_folder::kRosGoal.name);
    app::print_ros_points(stdout, points, ros.bound);
    std::printf("  wrote %s/{%s}%s\n", cmd.output.c_str(), files.c_str(),
                cmd.plot ? " and figures/" : "");
  }
  if (!result.status.ok())
    std::fprintf(stderr, "warning: %s: %s\n", std::string(result.status.name()).c_str(),
                 result.status.message.c_str());
  return exit_code(result.status);
}

int run_plot(const std::string& dir, bool overwrite) {
  const auto result = io::plot_plan_folder(dir, overwrite);
  for (const auto& w : result.warnings) std::fprintf(stderr, "gnuplot: %s", w.c_str());
  for (const auto& s : result.skipped) std::printf("  skipped %s\n", s.c_str());
  std::printf("wrote %s/figures (%zu files)\n", dir.c_str(), result.files.size());
  return kExitOk;
}

int run_view(const std::string& dir, const std::string& output) {
  const auto file = io::write_viewer(
      dir, output.empty() ? std::nullopt : std::optional<std::filesystem::path>(output));
  std::printf("wrote %s\n", file.string().c_str());
  return kExitOk;
}

int run_paper(const std::string& output, bool no_plot, bool overwrite) {
  // Planning never needs gnuplot: without it the figures are skipped with a note.
  const bool draw = !output.empty() && !no_plot && io::find_gnuplot().has_value();
  if (!output.empty() && !no_plot && !draw)
    std::fprintf(stderr, "note: gnuplot not found, figures skipped (install gnuplot-nox)\n");
  struct Run {
    int knots;
    io::Config config;
    Result result;
    std::vector<Sample> samples;
  };
  if (!output.empty()) io::check_output_folder(output, overwrite);
  std::vector<Run> runs;
  for (int n : {61, 121}) {
    io::Config config = io::paper_example_config(n);
    Result result = plan(config.problem, config.method);
    auto samples = sample(result, config.output.rate);
    runs.push_back({n, std::move(config), std::move(result), std::move(samples)});
  }
  // Beyond the paper: the time-optimal method on the same example.
  io::Config optimal_config = io::paper_example_config(61);
  optimal_config.method.method = Method::optimal;
  const Result optimal = plan(optimal_config.problem, optimal_config.method);
  const auto optimal_samples = sample(optimal, optimal_config.output.rate);
  if (!output.empty())
    io::write_directory_atomically(
        output,
        [&](const std::filesystem::path& dir) {
          for (const auto& r : runs) {
            const auto sub = dir / ("paper-" + std::to_string(r.knots));
            std::filesystem::create_directory(sub);
            io::write_plan_files(sub, r.result, r.samples, r.config.output.rate);
          }
          std::filesystem::create_directory(dir / "optimal-61");
          io::write_plan_files(dir / "optimal-61", optimal, optimal_samples,
                               optimal_config.output.rate);
          if (draw) {
            io::plot_paper_comparison(dir);
            io::plot_plan_folder(dir / "optimal-61");
          }
        },
        overwrite);
  for (const auto& r : runs) {
    std::printf("\n");
    print_plan_summary(stdout, r.result);
    print_paper_comparison(stdout, r.knots, r.result);
  }
  std::printf("\nThe path is a reconstruction (the paper shows it only as a figure); see "
              "README.\n");
  app::print_method_comparisons(stdout);
  if (!output.empty())
    std::printf("wrote %s/paper-61, %s/paper-121, %s/optimal-61%s\n", output.c_str(),
                output.c_str(), output.c_str(), draw ? ", report.md and the figures" : "");
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // Beyond `ulimit -f` a write then fails with EFBIG and its message names the file,
  // instead of the process dying of SIGXFSZ in silence.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"twolink: trajectory planning and tip-speed control for two-link planar arms"};
  app.set_version_flag("--version", std::string("twolink ") + twolink::kVersion);
  app.require_subcommand(1);

  PlanCommand plan_cmd;
  auto* plan = app.add_subcommand("plan", "Plan the motion a YAML configuration describes");
  plan->add_option("config", plan_cmd.config, "Configuration file (YAML); - reads standard input")
      ->required();
  plan->add_option("-o,--output", plan_cmd.output,
                   "Output folder, created with its parents; replaced when complete, and only "
                   "if empty or a twolink plan folder");
  plan->add_option("--set", plan_cmd.overrides,
                   "KEY=VALUE: override a key after reading (KEY dotted, e.g. arm.mb; VALUE YAML); "
                   "repeatable")
      ->allow_extra_args(false);
  plan->add_flag("--json", plan_cmd.json,
                 "Print summary.json to standard output; without -o, write no folder");
  plan->add_option("--rate", plan_cmd.rate,
                   "Sampling rate of trajectory.csv [Hz] (overrides output.rate)");
  plan->add_option("--iterations", plan_cmd.iterations,
                   "Speed-fit updates (overrides speed_fit.iterations)");
  plan->add_flag("-q,--quiet", plan_cmd.quiet, "Print nothing on success");
  plan->add_flag(
      "--ros", plan_cmd.ros,
      "Also write OUTPUT/joint_trajectory.yaml (ROS 2 trajectory_msgs/msg/JointTrajectory)");
  plan->add_flag("--ros-goal", plan_cmd.ros_goal,
                 "Also write OUTPUT/follow_joint_trajectory_goal.yaml (ROS 2 "
                 "control_msgs/action/FollowJointTrajectory goal)");
  plan->add_flag("--plot", plan_cmd.plot,
                 "Also draw the figures into OUTPUT/figures (needs gnuplot-nox)");
  plan->add_flag("--view", plan_cmd.view,
                 "Also write OUTPUT/viewer.html, the interactive page (see twolink view)");
  plan->add_flag("--overwrite", plan_cmd.overwrite,
                 "Replace OUTPUT even if it holds files twolink did not write (they are lost)");

  std::string plot_dir;
  auto* plot = app.add_subcommand(
      "plot", "Draw the figures of a plan folder into DIR/figures (needs gnuplot-nox)");
  plot->add_option("dir", plot_dir, "Plan folder written by twolink plan")->required();
  bool plot_overwrite = false;
  plot->add_flag("--overwrite", plot_overwrite,
                 "Replace DIR/figures even if it holds files twolink did not write");

  std::string view_dir;
  std::string view_output;
  auto* view = app.add_subcommand(
      "view", "Write DIR/viewer.html: one self-contained page that plays the plan in a browser");
  view->add_option("dir", view_dir, "Plan folder written by twolink plan")->required();
  view->add_option("-o,--output", view_output, "Write the page here instead of DIR/viewer.html");

  app::SimulateCommand sim_cmd;
  auto* sim = app.add_subcommand(
      "simulate", "Simulate a plan folder's motion on the real arm under a joint controller");
  sim->add_option("dir", sim_cmd.dir, "Plan folder written by twolink plan")->required();
  sim->add_option("--set", sim_cmd.overrides,
                  "KEY=VALUE of the simulate: keys (arm.mb=3, rate=1000, bandwidth=30, kp=[..], "
                  "kd=[..], feedforward=false, encoder_resolution=1e-4); repeatable")
      ->allow_extra_args(false);
  sim->add_option("-o,--output", sim_cmd.output,
                  "Write simulation.csv, simulation.json (and figures/) here instead of into DIR");
  sim->add_flag("--plot", sim_cmd.plot, "Also draw the figures (needs gnuplot-nox)");

  app::CheckCommand check_cmd;
  auto* check = app.add_subcommand(
      "check",
      "Re-evaluate a plan folder against changed arm parameters or limits (no replanning)");
  check->add_option("dir", check_cmd.dir, "Plan folder written by twolink plan")->required();
  check
      ->add_option("--set", check_cmd.overrides,
                   "KEY=VALUE: arm.*, limits.* or speed_limit changed (e.g. arm.mb=4); repeatable")
      ->allow_extra_args(false);
  check->add_flag("--json", check_cmd.json,
                  "Print summary.json with the re-evaluated maxima in final");

  std::string paper_output;
  auto* paper = app.add_subcommand("paper", "Run the paper's example (N = 61 and 121, built in)");
  paper->add_option("-o,--output", paper_output,
                    "Output folder: the plans, their figures and report.md");
  bool paper_no_plot = false;
  paper->add_flag("--no-plot", paper_no_plot, "Write the plans without figures");
  bool paper_overwrite = false;
  paper->add_flag("--overwrite", paper_overwrite,
                  "Replace OUTPUT even if it holds files twolink did not write");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version: CLI11 prints them and they succeed.
    if (e.get_exit_code() == 0) return app.exit(e);
    // CLI11 exits with 100+ on parse errors; users expect 2, and
    // the same single `error:` line as for any other invalid input.
    std::fprintf(stderr, "error: %s (see twolink --help)\n", e.what());
    return kExitInvalidInput;
  }
  try {
    if (plan->parsed()) return run_plan(plan_cmd);
    if (plot->parsed()) return run_plot(plot_dir, plot_overwrite);
    if (view->parsed()) return run_view(view_dir, view_output);
    if (sim->parsed()) return app::run_simulate(sim_cmd);
    if (check->parsed()) return app::run_check(check_cmd);
    return run_paper(paper_output, paper_no_plot, paper_overwrite);
  } catch (const twolink::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitInvalidInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: out of memory: the task needs more memory than the system "
                         "gives (fewer knots, a lower output.rate or fewer speed_fit.iterations "
                         "need less; docs/resources.md)\n");
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
}
