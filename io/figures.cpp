#include <twolink/io/figures.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/gnuplot.hpp>
#include <twolink/io/plan_folder_reader.hpp>
#include "figure_script.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace twolink::io {

namespace fs = std::filesystem;

namespace figures {

namespace {

void circle(Data& d, std::string_view name, std::string_view columns, double radius) {
  d.begin(name, columns);
  for (int k = 0; k <= 360; k += 2) {
    const double a = k * std::numbers::pi / 180.0;
    d.row({radius * std::cos(a), radius * std::sin(a)});
  }
}

// A program's moves on a time axis: a dashed line where each move starts, its
// number at the top, and each dwell shaded (tags from kMoveTag, so that a panel
// setting them again replaces them).
constexpr int kMoveTag = 100;
std::string move_marks(const PlanFolder& p) {
  std::string b;
  for (std::size_t k = 0; k < p.moves.size(); ++k) {
    const auto& m = p.moves[k];
    const auto tag = kMoveTag + static_cast<int>(k);
    if (k > 0)
      b += fmt::format(
          "set arrow {} from {}, graph 0 to {}, graph 1 nohead dashtype 2 lc rgb \"#808080\"\n",
          tag, num(m.t_start), num(m.t_start));
    b += fmt::format("set label {} \"move {}\" at {}, graph 0.96 left offset 0.4, 0 "
                     "textcolor rgb \"#606060\"\n",
                     tag, k, num(m.t_start));
    if (m.dwell > 0.0)
      b += fmt::format(
          "set object {} rect from {}, graph 0 to {}, graph 1 behind fillcolor rgb \"#e4e4e4\" "
          "fillstyle solid noborder\n",
          tag, num(m.t_end), num(m.t_end + m.dwell));
  }
  return b;
}

}  // namespace

// ---- Fig. 2: the y-z plane ------------------------------------------------
Figure path_figure(const PlanFolder& p) {
  Figure f{"path",
           p.initial ? "the y-z plane: knots, tip paths, arm poses, reach (paper Fig. 2)"
                     : "the y-z plane: knots, the planned tip path, arm poses, reach",
           960, 700};
  const double reach = p.l1 + p.l2;
  const double inner = std::abs(p.l1 - p.l2);
  const bool has_inner = inner > 1e-9 * reach;
  Data& d = f.data;
  circle(d, "reach", "y z (circle of radius l1 + l2)", reach);
  if (has_inner) circle(d, "inner", "y z (circle of radius |l1 - l2|)", inner);
  if (p.initial) series(d, "initial", *p.initial, {"y", "z"});
  series(d, "final", p.trajectory, {"y", "z"});
  series(d, "knots", p.knots, {"y", "z", "knot"});

  // Poses: first and last knot and every profile breakpoint.
  std::vector<int> pose_knots{1, static_cast<int>(p.knot_count)};
  for (const auto& bp : p.breakpoints) pose_knots.push_back(bp.knot);
  std::sort(pose_knots.begin(), pose_knots.end());
  pose_knots.erase(std::unique(pose_knots.begin(), pose_knots.end()), pose_knots.end());
  const auto& phi1 = p.knots.col("phi1");
  const auto& phi2 = p.knots.col("phi2");
  d.begin("arms",
          "y_elbow z_elbow y_tip z_tip knot (the arm at each marked knot; shoulder at 0 0)");
  for (int k : pose_knots) {
    const auto i = static_cast<std::size_t>(k - 1);
    const double ye = p.l1 * std::cos(phi1[i]), ze = p.l1 * std::sin(phi1[i]);
    const double yt = ye + p.l2 * std::cos(phi1[i] + phi2[i]);
    const double zt = ze + p.l2 * std::sin(phi1[i] + phi2[i]);
    d.row({ye, ze, yt, zt, static_cast<double>(k)});
  }
  d.begin("labels", "y z label (knot number beside each pose's tip)");
  const auto& ky = p.knots.col("y");
  const auto& kz = p.knots.col("z");
  for (int k : pose_knots) {
    const auto i = static_cast<std::size_t>(k - 1);
    const double r = std::hypot(ky[i], kz[i]);
    const double s = r > 0.0 ? (r + 0.09 * reach) / r : 1.0;
    d.labelled_row({ky[i] * s, kz[i] * s}, fmt::format("t_{{{}}}", k));
  }
  d.begin("shoulder", "y z");
  d.row({0.0, 0.0});
  std::vector<std::size_t> pose_rows;
  pose_rows.reserve(pose_knots.size());
  for (int k : pose_knots) pose_rows.push_back(static_cast<std::size_t>(k - 1));
  const std::string cell_lines = cell_path_blocks(d, p, pose_rows);

  const double m = 1.06 * reach;
  std::string b = title("Tip path in the y-z plane", p.initial ? "Fig. 2" : "", p);
  b += "set size ratio -1\nset xlabel \"y [m]\"\nset ylabel \"z [m]\"\n";
  b += "set lmargin at screen 0.08\nset rmargin at screen 0.67\n";
  b += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", num(-m), num(m), num(-m), num(m));
  b += "set key at screen 0.68, graph 1 left top\n";
  b += "plot 'path.dat' index '[reach]' using 1:2 with lines ls 12 title " +
       q(fmt::format("reach, l_1 + l_2 = {:.4g} m", reach)) + ", \\\n";
  if (has_inner) b += "  '' index '[inner]' using 1:2 with lines ls 12 notitle, \\\n";
  if (p.initial)
    b += "  '' index '[initial]' using 1:2 with lines ls 6 lw 7 title \"tip path, initial\", \\\n"
         "  '' index '[final]' using 1:2 with lines ls 5 lw 1.5 title \"tip path, final\", \\\n";
  else
    b += "  '' index '[final]' using 1:2 with lines ls 5 lw 2.5 title " +
         q("tip path, " + p.final_name()) + ", \\\n";
  b += cell_lines;
  b += "  '' index '[knots]' using 1:2 with points ls 14 title \"knots\", \\\n"
       "  '' index '[arms]' using (0):(0):1:2 with vectors nohead ls 1 lw 1.5 title " +
       q("upper arm (poses at t_i)") +
       ", \\\n"
       "  '' index '[arms]' using 1:2:($3-$1):($4-$2) with vectors nohead ls 3 lw 1.5 title "
       "\"forearm\", \\\n"
       "  '' index '[arms]' using 1:2 with points pt 7 ps 0.8 lc rgb \"#4d4d4d\" title \"elbow\", "
       "\\\n"
       "  '' index '[shoulder]' using 1:2 with points pt 5 ps 1.6 lc rgb \"#000000\" title "
       "\"shoulder (origin)\", \\\n"
       "  '' index '[labels]' using 1:2:3 with labels font \",10\" notitle\n";
  f.body = b;
  return f;
}

// ---- Fig. 3: joint angles -------------------------------------------------
Figure angles_figure(const PlanFolder& p) {
  Figure f{"joint_angles", p.initial ? "joint angles against time, initial and final (paper Fig. 3)"
                                     : "joint angles against time"};
  if (p.initial) series(f.data, "initial", *p.initial, {"t", "phi1", "phi2"});
  series(f.data, "final", p.trajectory, {"t", "phi1", "phi2"});
  std::string b = title("Joint angles", p.initial ? "Fig. 3" : "", p);
  b += time_axis(time_span(p));
  b += move_marks(p);
  b += "set ylabel \"joint angle [rad]\"\nset key at screen key_x, graph 1 left top\n";
  b += "plot ";
  if (p.initial)
    b += "'joint_angles.dat' index '[initial]' using 1:2 with lines ls 2 title "
         "\"φ_1 shoulder, initial\", \\\n"
         "  '' index '[initial]' using 1:3 with lines ls 4 title \"φ_2 elbow, initial\", \\\n  ";
  b += "'joint_angles.dat' index '[final]' using 1:2 with lines ls 1 title " +
       q("φ_1 shoulder, " + p.final_name()) + ", \\\n" +
       "  '' index '[final]' using 1:3 with lines ls 3 title " + q("φ_2 elbow, " + p.final_name()) +
       "\n";
  f.body = b;
  return f;
}

// ---- Figs. 4, 5 and likewise: two panels, one per joint, with +-limits ------
namespace {

struct PanelSpec {
  std::string column[2];    // e.g. dphi1, dphi2
  std::string quantity[2];  // axis label
  std::string unit;         // e.g. rad/s
  std::optional<std::array<double, 2>> limit;
  bool with_initial = true;  // when the plan has an initial trajectory
};

Figure two_joint_figure(const PlanFolder& p, const std::string& name, const std::string& what,
                        const std::string& paper_ref, const PanelSpec& spec) {
  const CsvColumns* initial = spec.with_initial && p.initial ? &*p.initial : nullptr;
  Figure f{name,
           what + " against time" + (initial ? ", initial and final" : "") +
               (paper_ref.empty() ? "" : " (paper " + paper_ref + ")"),
           1000, 760};
  if (initial) series(f.data, "initial", *initial, {"t", spec.column[0], spec.column[1]});
  series(f.data, "final", p.trajectory, {"t", spec.column[0], spec.column[1]});
  const double t_end = time_span(p);
  if (spec.limit) {
    limit_lines(f.data, "limit1", (*spec.limit)[0], t_end);
    limit_lines(f.data, "limit2", (*spec.limit)[1], t_end);
  }
  std::string b = "set multiplot layout 2,1 title " +
                  q(what + "\n{/*0.8 " + context(p) +
                    (paper_ref.empty() ? "" : " (cf. paper " + paper_ref + ")") + "}") +
                  "\n";
  b += "set key at screen key_x, graph 1 left top\n";
  const char* joint[2] = {"shoulder", "elbow"};
  for (int j = 0; j < 2; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    const int col = j + 2;
    const int ls_final = j == 0 ? 1 : 3;
    // The range shows the final motion and the limit. The initial trajectory's
    // peaks (before scaling, often far beyond the limits) would squash it: past
    // 1.5 times that range they are clipped, and the legend says how far they go.
    const double initial_peak = initial ? max_abs(initial->col(spec.column[j])) : 0.0;
    double top = max_abs(p.trajectory.col(spec.column[j]));
    if (spec.limit) top = std::max(top, (*spec.limit)[ju]);
    const bool clip_initial = initial_peak > 1.5 * top && top > 0.0;
    if (!clip_initial) top = std::max(top, initial_peak);
    top = top > 0.0 ? 1.12 * top : 1.0;
    b += fmt::format("set yrange [{}:{}]\n", num(-top), num(top));
    b += time_axis(t_end);
    b += move_marks(p);
    if (j == 0) b += "unset xlabel\n";
    b += "set ylabel " + q(fmt::format("{} {} [{}]", joint[j], spec.quantity[j], spec.unit)) + "\n";
    b += fmt::format("plot '{}.dat' ", name);
    if (initial) {
      const std::string initial_key =
          clip_initial ? q(fmt::format("initial (clipped, peak {})", fixed(initial_peak, 2)))
                       : initial_title(p);
      b += fmt::format("index '[initial]' using 1:{} with lines ls {} title {}, \\\n  '' ", col,
                       ls_final + 1, initial_key);
    }
    b += fmt::format("index '[final]' using 1:{} with lines ls {} title {}", col, ls_final,
                     final_title(p));
    if (spec.limit)
      b += fmt::format(", \\\n  '' index '[limit{}]' using 1:2 with lines ls 10 title {}", j + 1,
                       q(fmt::format("limit ±{} {}", num((*spec.limit)[ju]), spec.unit)));
    b += "\n";
  }
  b += "unset multiplot\n";
  f.body = b;
  return f;
}

}  // namespace

Figure velocities_figure(const PlanFolder& p) {
  return two_joint_figure(
      p, "joint_velocities", "Joint angular velocities", p.initial ? "Figs. 4, 5" : "",
      {{"dphi1", "dphi2"}, {"velocity dφ_1/dt", "velocity dφ_2/dt"}, "rad/s", p.velocity_limit});
}

Figure accelerations_figure(const PlanFolder& p) {
  return two_joint_figure(p, "joint_accelerations", "Joint angular accelerations", "",
                          {{"ddphi1", "ddphi2"},
                           {"acceleration d^2φ_1/dt^2", "acceleration d^2φ_2/dt^2"},
                           "rad/s^2",
                           p.acceleration_limit});
}

// The initial trajectory's file has no jerk: the final motion only.
Figure jerks_figure(const PlanFolder& p) {
  return two_joint_figure(p, "joint_jerks", "Joint jerks", "",
                          {{"dddphi1", "dddphi2"},
                           {"jerk d^3φ_1/dt^3", "jerk d^3φ_2/dt^3"},
                           "rad/s^3",
                           p.jerk_limit,
                           false});
}

Figure torques_figure(const PlanFolder& p) {
  return two_joint_figure(p, "joint_torques", "Joint torques", "",
                          {{"tau1", "tau2"}, {"torque τ_1", "torque τ_2"}, "N m", p.torque_limit});
}

// ---- Fig. 6: tip speed ------------------------------------------------------
void profile_blocks(Data& d, const PlanFolder& p, double top, double t_span) {
  d.begin("profile", "t speed (profile breakpoints at the final knot times, linear between)");
  for (const auto& bp : p.breakpoints) d.row({bp.t_final, bp.speed});
  d.begin("breakpoints", "t speed");
  for (const auto& bp : p.breakpoints) d.row({bp.t_final, bp.speed});
  // Labels above a breakpoint, below one lower than both neighbours, beside the ends.
  d.begin("breakpoint_labels", "t speed label (label positions)");
  const std::size_t n = p.breakpoints.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& bp = p.breakpoints[i];
    double t = bp.t_final, v = bp.speed + 0.055 * top;
    if (i == 0) t += 0.02 * t_span;
    if (i + 1 == n) t -= 0.02 * t_span;
    const auto prev = i > 0 ? p.breakpoints[i - 1].speed : 0.0;
    const auto next = i + 1 < n ? p.breakpoints[i + 1].speed : 0.0;
    if (i > 0 && i + 1 < n && bp.speed <= prev && bp.speed <= next &&
        (bp.speed < prev || bp.speed < next))
      v = bp.speed - 0.06 * top;
    d.labelled_row({t, v}, fmt::format("t_{{{}}}", bp.knot));
  }
}

Figure tip_speed_figure(const PlanFolder& p) {
  Figure f{"tip_speed", std::string("tip speed against time") +
                            (p.initial ? ", initial and final" : "") +
                            (p.has_profile ? ", and the profile" : "") +
                            (p.initial && p.has_profile ? " (paper Fig. 6)" : "")};
  if (p.initial) series(f.data, "initial", *p.initial, {"t", "speed"});
  series(f.data, "final", p.trajectory, {"t", "speed"});
  double top = max_abs(p.trajectory.col("speed"));
  if (p.initial) top = std::max(top, max_abs(p.initial->col("speed")));
  for (const auto& bp : p.breakpoints) top = std::max(top, bp.speed);
  if (p.has_profile) profile_blocks(f.data, p, top, time_span(p));
  std::string b = title("Tip speed", p.initial ? "Fig. 6" : "", p);
  b += time_axis(time_span(p));
  b += move_marks(p);
  b += fmt::format("set yrange [0:{}]\n", num(top > 0.0 ? 1.15 * top : 1.0));
  b += "set ylabel \"tip speed |v_b| [m/s]\"\nset key at screen key_x, graph 1 left top\n";
  b += "plot ";
  if (p.initial)
    b += "'tip_speed.dat' index '[initial]' using 1:2 with lines ls 6 title " + initial_title(p) +
         ", \\\n  ";
  b += "'tip_speed.dat' index '[final]' using 1:2 with lines ls 5 title " + final_title(p);
  if (p.has_profile)
    b += ", \\\n  '' index '[profile]' using 1:2 with lines ls 11 title \"profile v_{bs}\", \\\n"
         "  '' index '[breakpoints]' using 1:2 with points ls 17 title \"profile breakpoints "
         "t_i\", \\\n"
         "  '' index '[breakpoint_labels]' using 1:2:3 with labels font \",10\" notitle";
  b += "\n";
  f.body = b;
  return f;
}

namespace {

// In the order of kPlanFigures; the speed fit's only where the plan has one.
std::vector<Figure> plan_figures(const PlanFolder& p) {
  std::vector<Figure> figs;
  figs.push_back(path_figure(p));
  figs.push_back(angles_figure(p));
  figs.push_back(velocities_figure(p));
  figs.push_back(accelerations_figure(p));
  figs.push_back(tip_speed_figure(p));
  if (p.has_speed_fit()) {
    figs.push_back(iterations_figure(p));
    figs.push_back(norm_figure(p, true));
    figs.push_back(norm_figure(p, false));
  }
  figs.push_back(torques_figure(p));
  figs.push_back(jerks_figure(p));
  if (p.cell && !p.cell->obstacles.empty()) figs.push_back(clearance_figure(p));
  return figs;
}

/// Draws every figure of `p` into `out` (an empty folder).
void draw_plan(const fs::path& gnuplot, const PlanFolder& p, const fs::path& out,
               const std::string& style, PlotResult& result) {
  write_text(out / "style.gp", style);
  result.files.push_back("figures/style.gp");
  for (const auto& f : plan_figures(p)) draw(gnuplot, out, f, result, "figures/");
  if (!p.has_speed_fit())
    for (auto name : kProfileOnlyFigures)
      result.skipped.push_back(std::string(name) +
                               (p.has_profile
                                    ? " (the plan has no speed fit: method " + p.method + ")"
                                    : " (the plan has no speed profile)"));

  const Animation a = animation(p);
  write_text(out / "motion.dat", a.data.text());
  write_text(out / "motion.gp", a.script);
  const std::string log = run_gnuplot(gnuplot, out, "motion.gp");
  if (!log.empty()) result.warnings.push_back("motion.gp: " + log);
  require_files(out, {"motion.gif"});
  for (const char* f : {"motion.gif", "motion.gp", "motion.dat"})
    result.files.push_back(std::string("figures/") + f);
}

}  // namespace

}  // namespace figures

namespace {

// The folder's figures/style.gp, the user's edits and all; the built-in one where
// there is none.
std::string style_of(const fs::path& plan_dir) {
  const fs::path file = plan_dir / "figures" / "style.gp";
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return std::string(figures::style_gp());
  return read_text(file, kMaxPlanFileBytes, "figure style");
}

}  // namespace

PlotResult plot_plan_folder(const fs::path& dir, bool overwrite) {
  const PlanFolder p = read_plan_folder(dir);
  const fs::path gnuplot = require_gnuplot();
  const std::string style = style_of(dir);
  PlotResult result;
  write_directory_atomically(
      dir / "figures",
      [&](const fs::path& out) { figures::draw_plan(gnuplot, p, out, style, result); }, overwrite);
  return result;
}

void keep_figure_style(const fs::path& from, const fs::path& to) {
  const std::string style = style_of(from);
  if (style == figures::style_gp()) return;
  fs::create_directories(to / "figures");
  write_text(to / "figures" / "style.gp", style);
}

}  // namespace twolink::io
