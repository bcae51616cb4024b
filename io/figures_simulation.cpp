// The figures of a tracking simulation: planned and executed tip path, the
// tracking errors, the torques with their saturation.
#include <twolink/io/simulation_io.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/gnuplot.hpp>

#include "figure_script.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace twolink::io {

namespace {

using figures::Figure;
using figures::num;
using figures::q;
namespace fs = std::filesystem;

std::string context(const SimulationResult& r, const SimulationOptions& o) {
  return fmt::format("real payload {} kg (planned {} kg), {}, max tip error {} mm",
                     num(o.real_arm.mb), num(o.planned_arm.mb),
                     o.rate > 0.0 ? fmt::format("{} Hz", num(o.rate)) : std::string("continuous"),
                     figures::fixed(r.max_tip_error * 1e3, 3));
}

Figure path_figure(const SimulationResult& r, const std::vector<Vec2>& planned,
                   const SimulationOptions& o) {
  Figure f{"simulation_path", "planned and executed tip path in the y-z plane", 1000, 760};
  f.data.begin("planned", "y z");
  for (const auto i : figures::thinned(planned.size())) f.data.row({planned[i][0], planned[i][1]});
  f.data.begin("executed", "y z");
  for (const auto i : figures::thinned(r.samples.size()))
    f.data.row({r.samples[i].tip[0], r.samples[i].tip[1]});
  f.body =
      "set title " + q("Tip path, planned and executed\n{/*0.8 " + context(r, o) + "}") +
      "\nset size ratio -1\nset xlabel \"y [m]\"\nset ylabel \"z [m]\"\n"
      "set key at screen key_x, graph 1 left top\n"
      "plot 'simulation_path.dat' index '[planned]' using 1:2 with lines ls 12 title "
      "\"planned\", \\\n  '' index '[executed]' using 1:2 with lines ls 5 title \"executed\"\n";
  return f;
}

Figure errors_figure(const SimulationResult& r, const SimulationOptions& o) {
  Figure f{"simulation_errors", "joint tracking errors and the tip's distance from the plan", 1000,
           760};
  f.data.begin("errors", "t e1 e2 tip_error_mm path_distance_mm");
  for (const auto i : figures::thinned(r.samples.size())) {
    const auto& s = r.samples[i];
    f.data.row({s.t, s.error[0], s.error[1], s.tip_error * 1e3, s.path_distance * 1e3});
  }
  f.body = "set multiplot layout 2,1 title " + q("Tracking errors\n{/*0.8 " + context(r, o) + "}") +
           "\nset key at screen key_x, graph 1 left top\n" + figures::time_axis(o.duration) +
           "unset xlabel\nset ylabel \"plan - executed [rad]\"\n"
           "plot 'simulation_errors.dat' index '[errors]' using 1:2 with lines ls 1 title "
           "\"shoulder e_1\", \\\n  '' index '[errors]' using 1:3 with lines ls 3 title "
           "\"elbow e_2\"\nset xlabel \"time t [s]\"\nset ylabel \"tip [mm]\"\n"
           "plot 'simulation_errors.dat' index '[errors]' using 1:4 with lines ls 5 title "
           "\"from the planned tip\", \\\n  '' index '[errors]' using 1:5 with lines ls 6 title "
           "\"from the planned path\"\nunset multiplot\n";
  return f;
}

Figure torques_figure(const SimulationResult& r, const SimulationOptions& o) {
  Figure f{"simulation_torques", "commanded and applied joint torques with the limits", 1000, 760};
  f.data.begin("torques", "t tau1_cmd tau2_cmd tau1_applied tau2_applied");
  for (const auto i : figures::thinned(r.samples.size())) {
    const auto& s = r.samples[i];
    f.data.row({s.t, s.tau_cmd[0], s.tau_cmd[1], s.tau_applied[0], s.tau_applied[1]});
  }
  if (o.torque_limit) {
    figures::limit_lines(f.data, "limit1", (*o.torque_limit)[0], o.duration);
    figures::limit_lines(f.data, "limit2", (*o.torque_limit)[1], o.duration);
  }
  std::string b = "set multiplot layout 2,1 title " +
                  q(fmt::format("Joint torques, {} saturated cycles of {}\n{{/*0.8 {}}}",
                                r.saturated_cycles, r.cycles, context(r, o))) +
                  "\nset key at screen key_x, graph 1 left top\n" + figures::time_axis(o.duration);
  const char* joint[2] = {"shoulder", "elbow"};
  for (int j = 0; j < 2; ++j) {
    b += j == 0 ? "unset xlabel\n" : "set xlabel \"time t [s]\"\n";
    b += fmt::format("set ylabel \"{} torque [N m]\"\n", joint[j]);
    b += fmt::format(
        "plot 'simulation_torques.dat' index '[torques]' using 1:{} with lines ls {} title "
        "\"commanded\", \\\n  '' index '[torques]' using 1:{} with lines ls {} title \"applied\"",
        j + 2, j == 0 ? 2 : 4, j + 4, j == 0 ? 1 : 3);
    if (o.torque_limit)
      b += fmt::format(", \\\n  '' index '[limit{}]' using 1:2 with lines ls 10 title \"limit\"",
                       j + 1);
    b += "\n";
  }
  f.body = b + "unset multiplot\n";
  return f;
}

}  // namespace

PlotResult plot_simulation(const fs::path& figures_dir, const SimulationResult& r,
                           const std::vector<Vec2>& planned_tip, const SimulationOptions& o) {
  const fs::path gnuplot = require_gnuplot();
  fs::create_directories(figures_dir);
  PlotResult result;
  // The shared style: kept when present (it may be the user's restyled one).
  if (!fs::exists(figures_dir / "style.gp")) {
    write_text(figures_dir / "style.gp", std::string(figures::style_gp()));
    result.files.push_back("figures/style.gp");
  }
  for (const Figure& f :
       {path_figure(r, planned_tip, o), errors_figure(r, o), torques_figure(r, o)})
    figures::draw(gnuplot, figures_dir, f, result, "figures/");
  return result;
}

}  // namespace twolink::io
