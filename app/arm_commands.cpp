#include "arm_commands.hpp"

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/gnuplot.hpp>
#include <twolink/io/plan_check.hpp>
#include <twolink/io/planned_motion.hpp>
#include <twolink/io/simulation_io.hpp>

#include <twolink/twolink.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

namespace twolink::app {

namespace fs = std::filesystem;

int run_simulate(const SimulateCommand& cmd) {
  const io::PlannedMotion motion = io::read_planned_motion(cmd.dir);
  const SimulationOptions options = io::simulation_options(
      motion.arm, motion.limits.torque, motion.duration, motion.state(0.0).phi, cmd.overrides);
  if (cmd.plot) io::require_gnuplot();  // before any work, so nothing is written
  if (!cmd.output.empty()) io::check_output_folder(cmd.output);
  const SimulationResult r = simulate([&motion](double t) { return motion.state(t); }, options);
  std::vector<Vec2> planned;
  for (const auto& s : r.samples)
    planned.push_back(forward_kinematics(motion.arm, motion.state(s.t).phi));
  const auto write = [&](const fs::path& dir) {
    io::write_text(dir / "simulation.csv", io::simulation_csv(r));
    io::write_text(dir / "simulation.json", io::simulation_json(r, options));
    if (cmd.plot) io::plot_simulation(dir / "figures", r, planned, options);
  };
  const std::string out = cmd.output.empty() ? cmd.dir : cmd.output;
  if (cmd.output.empty())
    write(cmd.dir);  // beside the plan: simulation files are the plan folder's own
  else
    io::write_directory_atomically(cmd.output, write);
  fmt::print("twolink simulate {}: real payload {} kg (planned {} kg), {}\n", cmd.dir,
             options.real_arm.mb, options.planned_arm.mb,
             options.rate > 0.0 ? fmt::format("{} Hz zero-order hold", options.rate)
                                : std::string("continuous controller"));
  fmt::print("  tip: at most {:.3f} mm from the planned path, {:.3f} mm from the planned tip\n",
             r.max_path_distance * 1e3, r.max_tip_error * 1e3);
  fmt::print(
      "  joints: at most {:.3e} / {:.3e} rad from the plan; at the end {:.3e} / {:.3e} rad\n",
      r.max_joint_error[0], r.max_joint_error[1], r.final_error[0], r.final_error[1]);
  fmt::print("  torque saturated in {} of {} cycles\n", r.saturated_cycles, r.cycles);
  fmt::print("  wrote {}/{{simulation.csv,simulation.json}}{}\n", out,
             cmd.plot ? " and figures/" : "");
  return 0;
}

int run_check(const CheckCommand& cmd) {
  const io::PlannedMotion motion = io::read_planned_motion(cmd.dir);
  const io::PlanCheck c = io::check_plan(motion, cmd.overrides);
  if (cmd.json)
    std::fputs(io::plan_check_json(motion, c).c_str(), stdout);
  else
    std::fputs(io::plan_check_report(motion, c).c_str(), stdout);
  return c.limits_ok ? 0 : 3;
}

}  // namespace twolink::app
