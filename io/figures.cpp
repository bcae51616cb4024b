#include "figures.hpp"

#include "atomic_dir.hpp"
#include "paper_example.hpp"

#include <twolink/types.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <sstream>

namespace twolink::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// ---------------------------------------------------------------------------
// Reading a plan folder
// ---------------------------------------------------------------------------

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = line.find(sep, start);
    parts.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

/// A CSV file of numbers with a header line; empty fields read as NaN.
struct Table {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  const std::vector<double>& col(std::string_view name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return columns[i];
    throw InputError(file + " has no column '" + std::string(name) + "'");
  }
};

Table read_csv(const fs::path& file, std::initializer_list<std::string_view> required) {
  std::istringstream in(read_text(file));
  Table t;
  t.file = file.string();
  std::string line;
  if (!std::getline(in, line)) throw InputError(t.file + " is empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.header = split(line, ',');
  for (auto name : required)
    if (std::find(t.header.begin(), t.header.end(), name) == t.header.end())
      throw InputError(t.file + " has no column '" + std::string(name) + "'");
  t.columns.resize(t.header.size());
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto fields = split(line, ',');
    if (fields.size() != t.header.size())
      throw InputError(fmt::format("{}:{}: {} fields, the header has {}", t.file, number,
                                   fields.size(), t.header.size()));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!fields[i].empty()) {
        char* end = nullptr;
        v = std::strtod(fields[i].c_str(), &end);
        if (end != fields[i].c_str() + fields[i].size() || !std::isfinite(v))
          throw InputError(fmt::format("{}:{}: '{}' is not a number ({})", t.file, number,
                                       fields[i], t.header[i]));
      }
      t.columns[i].push_back(v);
    }
  }
  return t;
}

json read_json(const fs::path& file) {
  try {
    return json::parse(read_text(file));
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

const json& at(const json& j, const std::string& pointer, const std::string& file) {
  const json::json_pointer p(pointer);
  if (!j.contains(p)) throw InputError(file + " has no " + pointer);
  return j.at(p);
}

double number(const json& j, const std::string& pointer, const std::string& file) {
  const json& v = at(j, pointer, file);
  if (!v.is_number()) throw InputError(file + ": " + pointer + " is not a number");
  return v.get<double>();
}

std::array<double, 2> number_pair(const json& j, const std::string& pointer,
                                  const std::string& file) {
  const json& v = at(j, pointer, file);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw InputError(file + ": " + pointer + " is not a pair of numbers");
  return {v[0].get<double>(), v[1].get<double>()};
}

struct Breakpoint {
  int knot;
  double speed;
  double t_final;
};

/// Everything plot_plan_folder reads, checked.
struct PlanFolder {
  fs::path dir;
  std::string summary_file, plan_file;
  json summary, plan;
  Table trajectory, initial, knots, iterations, iteration_knots;

  double l1 = 0.0, l2 = 0.0;
  std::size_t knot_count = 0;
  double initial_tf = 0.0, final_tf = 0.0;
  std::array<double, 2> velocity_limit{}, acceleration_limit{};
  std::optional<std::array<double, 2>> torque_limit;
  std::vector<Breakpoint> breakpoints;  // empty without a profile
  bool has_profile = false;
  int best_iteration = -1;  // -1 without a speed fit
};

PlanFolder load_plan_folder(const fs::path& dir) {
  const std::string name = dir.string();
  if (!fs::is_directory(dir))
    throw InputError("'" + name + "' is not a plan folder: no such folder");
  for (const char* f : {"summary.json", "trajectory.csv", "knots.csv", "iterations.csv"})
    if (!fs::is_regular_file(dir / f))
      throw InputError("'" + name + "' is not a plan folder (written by twolink plan): it has no " +
                       f);
  for (const char* f : {"plan.json", "initial_trajectory.csv", "iteration_knots.csv"})
    if (!fs::is_regular_file(dir / f))
      throw InputError("plan folder '" + name + "' has no " + f +
                       ": it was written by a twolink without figure data; run twolink plan "
                       "again to write it");
  PlanFolder p;
  p.dir = dir;
  p.summary_file = (dir / "summary.json").string();
  p.plan_file = (dir / "plan.json").string();
  p.summary = read_json(dir / "summary.json");
  p.plan = read_json(dir / "plan.json");
  p.trajectory = read_csv(dir / "trajectory.csv",
                          {"t", "phi1", "phi2", "dphi1", "dphi2", "ddphi1", "ddphi2", "y", "z",
                           "speed", "tau1", "tau2"});
  p.initial = read_csv(dir / "initial_trajectory.csv",
                       {"t", "phi1", "phi2", "dphi1", "dphi2", "ddphi1", "ddphi2", "y", "z",
                        "speed", "tau1", "tau2"});
  p.knots = read_csv(dir / "knots.csv", {"knot", "t", "y", "z", "phi1", "phi2"});
  p.iterations = read_csv(dir / "iterations.csv", {"iteration", "tf", "error_norm", "lambda_norm"});
  p.iteration_knots =
      read_csv(dir / "iteration_knots.csv", {"iteration", "knot", "t", "speed", "profile_speed"});

  const auto& pf = p.plan_file;
  const auto& sf = p.summary_file;
  p.l1 = number(p.plan, "/arm/l1", pf);
  p.l2 = number(p.plan, "/arm/l2", pf);
  if (!(p.l1 > 0.0) || !(p.l2 > 0.0)) throw InputError(pf + ": link lengths must be positive");
  p.knot_count = static_cast<std::size_t>(number(p.plan, "/knot_count", pf));
  p.initial_tf = number(p.plan, "/initial/tf", pf);
  p.final_tf = number(p.summary, "/final/tf", sf);
  p.velocity_limit = number_pair(p.summary, "/limits/velocity", sf);
  p.acceleration_limit = number_pair(p.summary, "/limits/acceleration", sf);
  if (!at(p.plan, "/limits/torque", pf).is_null())
    p.torque_limit = number_pair(p.plan, "/limits/torque", pf);
  const json& profile = at(p.plan, "/profile", pf);
  if (!profile.is_null()) {
    for (const auto& bp : at(profile, "/breakpoints", pf))
      p.breakpoints.push_back({bp.at("knot").get<int>(), bp.at("speed").get<double>(),
                               bp.at("t_final").get<double>()});
    p.has_profile = !p.breakpoints.empty();
  }
  const json& fit = at(p.summary, "/speed_fit", sf);
  if (!fit.is_null()) p.best_iteration = static_cast<int>(number(fit, "/best_iteration", sf));

  if (p.knots.rows() != p.knot_count || p.knot_count < 2)
    throw InputError(fmt::format("{}: knots.csv has {} knots, plan.json says {}", name,
                                 p.knots.rows(), p.knot_count));
  if (p.trajectory.rows() < 2 || p.initial.rows() < 2)
    throw InputError("'" + name + "': trajectory.csv and initial_trajectory.csv need 2 samples");
  // A paper plan with a profile has a speed fit; a time-optimal one never does.
  if (p.best_iteration >= 0 && (p.iterations.rows() == 0 || p.iteration_knots.rows() == 0))
    throw InputError("'" + name + "' has a speed fit but no speed-fit iterations");
  return p;
}

// ---------------------------------------------------------------------------
// Figure data and scripts
// ---------------------------------------------------------------------------

std::string num(double v) { return fmt::format("{}", v); }

/// A gnuplot data file of named blocks: "# [name] columns", separated by two
/// blank lines, selected with `index "[name]"`.
class Data {
 public:
  void begin(std::string_view name, std::string_view columns) {
    if (!text_.empty()) text_ += "\n\n";
    text_ += fmt::format("# [{}] {}\n", name, columns);
  }
  void row(std::initializer_list<double> values) {
    bool first = true;
    for (double v : values) {
      if (!first) text_ += ' ';
      text_ += num(v);
      first = false;
    }
    text_ += '\n';
  }
  void labelled_row(std::initializer_list<double> values, const std::string& label) {
    for (double v : values) text_ += num(v) + ' ';
    text_ += "\"" + label + "\"\n";
  }
  void raw_row(const std::string& line) { text_ += line + '\n'; }
  void gap() { text_ += '\n'; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// Row indices of a series thinned to at most `max_points`, first and last kept.
std::vector<std::size_t> thinned(std::size_t n, std::size_t max_points = 4000) {
  std::vector<std::size_t> idx;
  const std::size_t stride = n <= max_points ? 1 : (n + max_points - 1) / max_points;
  for (std::size_t i = 0; i < n; i += stride) idx.push_back(i);
  if (!idx.empty() && idx.back() != n - 1) idx.push_back(n - 1);
  return idx;
}


/// Columns of a table as one block, thinned.
void series(Data& d, std::string_view name, const Table& t,
            std::initializer_list<std::string_view> cols) {
  std::string header;
  std::vector<const std::vector<double>*> c;
  for (auto col : cols) {
    header += (header.empty() ? "" : " ") + std::string(col);
    c.push_back(&t.col(col));
  }
  d.begin(name, header);
  for (std::size_t i : thinned(t.rows())) {
    std::string line;
    for (std::size_t k = 0; k < c.size(); ++k) line += (k ? " " : "") + num((*c[k])[i]);
    d.raw_row(line);
  }
}

/// A horizontal line at +v and -v over [0, t_end], as two segments.
void limit_lines(Data& d, std::string_view name, double v, double t_end) {
  d.begin(name, "t limit (+ and -)");
  d.row({0.0, v});
  d.row({t_end, v});
  d.gap();
  d.row({0.0, -v});
  d.row({t_end, -v});
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

constexpr const char* kStyle = R"GP(# twolink figure style, loaded by every NAME.gp in this folder. Edit it and rerun
# `gnuplot NAME.gp` here to restyle every figure alike.
set encoding utf8
font_name = "DejaVu Sans"
font_size = 12
# term_cmd(format, width, height): the terminal of one output format, png or svg.
term_cmd(f, w, h) = (f eq "png") \
  ? sprintf("set terminal pngcairo enhanced size %d,%d font '%s,%d' linewidth 1 rounded", w, h, font_name, font_size) \
  : sprintf("set terminal svg enhanced size %d,%d dynamic font '%s,%d' linewidth 1 rounded background rgb 'white'", w, h, font_name, font_size)
set border lw 1 lc rgb "#333333"
set tics nomirror out scale 0.75
set grid xtics ytics back lw 1 lc rgb "#d4d4d4" dt (2,3)
set key opaque box lc rgb "#bbbbbb" samplen 3 spacing 1.3 reverse Left width -1
# Panels share margins so that axes line up across figures; keys sit right of the plot.
set lmargin at screen 0.10
set rmargin at screen 0.70
key_x = 0.715  # figures: set key at screen key_x, graph 1 left top
# Final = saturated, initial = light tint of the same colour; only limits and the
# profile are dashed.
set style line 1  lc rgb "#1f5fa8" lw 2.5                 # shoulder (joint 1), final
set style line 2  lc rgb "#9cc3ea" lw 2                   # shoulder (joint 1), initial
set style line 3  lc rgb "#d35400" lw 2.5                 # elbow (joint 2), final
set style line 4  lc rgb "#f6bb8c" lw 2                   # elbow (joint 2), initial
set style line 5  lc rgb "#6a1b9a" lw 2.5                 # tip, final
set style line 6  lc rgb "#cfb2e0" lw 2                   # tip, initial
set style line 10 lc rgb "#d62728" lw 2 dt (10,6)         # joint limits
set style line 11 lc rgb "#000000" lw 2 dt (8,5)          # tip-speed profile
set style line 12 lc rgb "#808080" lw 1.5 dt (4,4)        # references: reach, lambda-norm 1
set style line 13 lc rgb "#4d4d4d" lw 3 pt 7 ps 0.9       # arm links and joints
set style line 14 lc rgb "#000000" pt 7 ps 0.45           # knots
set style line 15 lc rgb "#1f5fa8" lw 2 pt 7 ps 0.8       # a norm per iteration
set style line 16 lc rgb "#d62728" lw 2 pt 6 ps 2.6       # the selected iteration
set style line 17 lc rgb "#000000" pt 6 ps 1.1 lw 1.5     # profile breakpoints
# Successive speed-fit iterations (Fig. 7); the selected one uses line style 5.
iteration_colors = "#e6ab02 #66a61e #1b9e77 #e7298a #a6761d #666666"
)GP";

struct Figure {
  Figure(std::string name_, std::string description_, int width_ = 1000, int height_ = 560)
      : name(std::move(name_)), description(std::move(description_)), width(width_),
        height(height_) {}
  std::string name;
  std::string description;
  int width;
  int height;
  Data data;
  std::string body;  // run once per output format
};

std::string script_of(const Figure& f) {
  std::string s = fmt::format(
      "# twolink figure {}: {}\n"
      "# Generated by twolink from the plan folder above this one; its data is {}.dat.\n"
      "# Redraw (after editing this file or style.gp): cd to this folder, gnuplot {}.gp\n"
      "load 'style.gp'\n"
      "do for [fmt in \"png svg\"] {{\n"
      "eval term_cmd(fmt, {}, {})\n"
      "set output '{}.'.fmt\n",
      f.name, f.description, f.name, f.name, f.width, f.height, f.name);
  s += f.body;
  s += "set output\n}\n";
  return s;
}

/// gnuplot's double-quoted string for text (enhanced-text markup allowed); a
/// newline becomes gnuplot's \n.
std::string q(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string fixed(double v, int digits) { return fmt::format("{:.{}f}", v, digits); }

/// "N = 61 knots, final t_f = 31.90 s"
std::string context(const PlanFolder& p) {
  return fmt::format("N = {} knots, final t_f = {} s", p.knot_count, fixed(p.final_tf, 2));
}

std::string title(const std::string& what, const std::string& paper_ref, const PlanFolder& p) {
  std::string t = what + "\n{/*0.8 " + context(p);
  if (!paper_ref.empty()) t += " (cf. paper " + paper_ref + ")";
  return "set title " + q(t + "}") + "\n";
}

std::string initial_title(const PlanFolder& p, const std::string& what = "initial") {
  return q(fmt::format("{}, t_f = {} s", what, fixed(p.initial_tf, 2)));
}
std::string final_title(const PlanFolder& p, const std::string& what = "final") {
  return q(fmt::format("{}, t_f = {} s", what, fixed(p.final_tf, 2)));
}

double time_span(const PlanFolder& p) { return std::max(p.initial_tf, p.final_tf); }

std::string time_axis(double t_end) {
  return fmt::format("set xlabel \"time t [s]\"\nset xrange [0:{}]\n", num(t_end));
}

// ---- Fig. 2: the y-z plane ------------------------------------------------
Figure path_figure(const PlanFolder& p) {
  Figure f{"path", "the y-z plane: knots, tip paths, arm poses, reach (paper Fig. 2)", 960, 700};
  const double reach = p.l1 + p.l2;
  const double inner = std::abs(p.l1 - p.l2);
  Data& d = f.data;
  d.begin("reach", "y z (circle of radius l1 + l2)");
  for (int k = 0; k <= 360; k += 2) {
    const double a = k * std::numbers::pi / 180.0;
    d.row({reach * std::cos(a), reach * std::sin(a)});
  }
  if (inner > 1e-9 * reach) {
    d.begin("inner", "y z (circle of radius |l1 - l2|)");
    for (int k = 0; k <= 360; k += 2) {
      const double a = k * std::numbers::pi / 180.0;
      d.row({inner * std::cos(a), inner * std::sin(a)});
    }
  }
  series(d, "initial", p.initial, {"y", "z"});
  series(d, "final", p.trajectory, {"y", "z"});
  series(d, "knots", p.knots, {"y", "z", "knot"});

  // Poses: first and last knot and every profile breakpoint.
  std::vector<int> pose_knots{1, static_cast<int>(p.knot_count)};
  for (const auto& bp : p.breakpoints) pose_knots.push_back(bp.knot);
  std::sort(pose_knots.begin(), pose_knots.end());
  pose_knots.erase(std::unique(pose_knots.begin(), pose_knots.end()), pose_knots.end());
  const auto& phi1 = p.knots.col("phi1");
  const auto& phi2 = p.knots.col("phi2");
  d.begin("arms", "y_elbow z_elbow y_tip z_tip knot (the arm at each marked knot; shoulder at 0 0)");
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

  const double m = 1.06 * reach;
  std::string b = title("Tip path in the y-z plane", "Fig. 2", p);
  b += "set size ratio -1\nset xlabel \"y [m]\"\nset ylabel \"z [m]\"\n";
  b += "set lmargin at screen 0.08\nset rmargin at screen 0.67\n";
  b += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", num(-m), num(m), num(-m), num(m));
  b += "set key at screen 0.68, graph 1 left top\n";
  b += "plot 'path.dat' index '[reach]' using 1:2 with lines ls 12 title " +
       q(fmt::format("reach, l_1 + l_2 = {} m", num(reach))) + ", \\\n";
  if (inner > 1e-9 * reach)
    b += "  '' index '[inner]' using 1:2 with lines ls 12 notitle, \\\n";
  b += "  '' index '[initial]' using 1:2 with lines ls 6 lw 7 title \"tip path, initial\", \\\n"
       "  '' index '[final]' using 1:2 with lines ls 5 lw 1.5 title \"tip path, final\", \\\n"
       "  '' index '[knots]' using 1:2 with points ls 14 title \"knots\", \\\n"
       "  '' index '[arms]' using (0):(0):1:2 with vectors nohead ls 1 lw 1.5 title " +
       q("upper arm (poses at t_i)") +
       ", \\\n"
       "  '' index '[arms]' using 1:2:($3-$1):($4-$2) with vectors nohead ls 3 lw 1.5 title "
       "\"forearm\", \\\n"
       "  '' index '[arms]' using 1:2 with points pt 7 ps 0.8 lc rgb \"#4d4d4d\" title \"elbow\", \\\n"
       "  '' index '[shoulder]' using 1:2 with points pt 5 ps 1.6 lc rgb \"#000000\" title "
       "\"shoulder (origin)\", \\\n"
       "  '' index '[labels]' using 1:2:3 with labels font \",10\" notitle\n";
  f.body = b;
  return f;
}

// ---- Fig. 3: joint angles -------------------------------------------------
Figure angles_figure(const PlanFolder& p) {
  Figure f{"joint_angles", "joint angles against time, initial and final (paper Fig. 3)"};
  series(f.data, "initial", p.initial, {"t", "phi1", "phi2"});
  series(f.data, "final", p.trajectory, {"t", "phi1", "phi2"});
  std::string b = title("Joint angles", "Fig. 3", p);
  b += time_axis(time_span(p));
  b += "set ylabel \"joint angle [rad]\"\nset key at screen key_x, graph 1 left top\n";
  b += "plot 'joint_angles.dat' index '[initial]' using 1:2 with lines ls 2 title "
       "\"φ_1 shoulder, initial\", \\\n"
       "  '' index '[initial]' using 1:3 with lines ls 4 title \"φ_2 elbow, initial\", \\\n"
       "  '' index '[final]' using 1:2 with lines ls 1 title \"φ_1 shoulder, final\", \\\n"
       "  '' index '[final]' using 1:3 with lines ls 3 title \"φ_2 elbow, final\"\n";
  f.body = b;
  return f;
}

// ---- Figs. 4, 5 and likewise: two panels, one per joint, with +-limits ------
struct PanelSpec {
  std::string column[2];       // e.g. dphi1, dphi2
  std::string quantity[2];     // axis label
  std::string unit;            // e.g. rad/s
  std::optional<std::array<double, 2>> limit;
};

Figure two_joint_figure(const PlanFolder& p, const std::string& name, const std::string& what,
                        const std::string& paper_ref, const PanelSpec& spec) {
  Figure f{name, what + " against time, initial and final" +
                     (paper_ref.empty() ? "" : " (paper " + paper_ref + ")"),
           1000, 760};
  series(f.data, "initial", p.initial, {"t", spec.column[0], spec.column[1]});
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
    const double initial_peak = max_abs(p.initial.col(spec.column[j]));
    double top = max_abs(p.trajectory.col(spec.column[j]));
    if (spec.limit) top = std::max(top, (*spec.limit)[ju]);
    const bool clip_initial = initial_peak > 1.5 * top && top > 0.0;
    if (!clip_initial) top = std::max(top, initial_peak);
    top = top > 0.0 ? 1.12 * top : 1.0;
    b += fmt::format("set yrange [{}:{}]\n", num(-top), num(top));
    const std::string initial_key =
        clip_initial ? q(fmt::format("initial (clipped, peak {})", fixed(initial_peak, 2)))
                     : initial_title(p);
    b += time_axis(t_end);
    if (j == 0) b += "unset xlabel\n";
    b += "set ylabel " + q(fmt::format("{} {} [{}]", joint[j], spec.quantity[j], spec.unit)) +
         "\n";
    b += fmt::format("plot '{}.dat' index '[initial]' using 1:{} with lines ls {} title {}, \\\n"
                     "  '' index '[final]' using 1:{} with lines ls {} title {}",
                     name, col, ls_final + 1, initial_key, col, ls_final, final_title(p));
    if (spec.limit)
      b += fmt::format(", \\\n  '' index '[limit{}]' using 1:2 with lines ls 10 title {}", j + 1,
                       q(fmt::format("limit ±{} {}", num((*spec.limit)[ju]), spec.unit)));
    b += "\n";
  }
  b += "unset multiplot\n";
  f.body = b;
  return f;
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
  Figure f{"tip_speed", std::string("tip speed against time, initial and final") +
                            (p.has_profile ? ", and the profile (paper Fig. 6)" : "")};
  series(f.data, "initial", p.initial, {"t", "speed"});
  series(f.data, "final", p.trajectory, {"t", "speed"});
  double top = std::max(max_abs(p.initial.col("speed")), max_abs(p.trajectory.col("speed")));
  for (const auto& bp : p.breakpoints) top = std::max(top, bp.speed);
  if (p.has_profile) profile_blocks(f.data, p, top, time_span(p));
  std::string b = title("Tip speed", "Fig. 6", p);
  b += time_axis(time_span(p));
  b += fmt::format("set yrange [0:{}]\n", num(top > 0.0 ? 1.15 * top : 1.0));
  b += "set ylabel \"tip speed |v_b| [m/s]\"\nset key at screen key_x, graph 1 left top\n";
  b += "plot 'tip_speed.dat' index '[initial]' using 1:2 with lines ls 6 title " + initial_title(p) +
       ", \\\n  '' index '[final]' using 1:2 with lines ls 5 title " + final_title(p);
  if (p.has_profile)
    b += ", \\\n  '' index '[profile]' using 1:2 with lines ls 11 title \"profile v_{bs}\", \\\n"
         "  '' index '[breakpoints]' using 1:2 with points ls 17 title \"profile breakpoints t_i\", \\\n"
         "  '' index '[breakpoint_labels]' using 1:2:3 with labels font \",10\" notitle";
  b += "\n";
  f.body = b;
  return f;
}

// ---- Fig. 7: successive iterations -----------------------------------------
// Two panels: every shown iteration over its whole duration (the first ones are
// long: linear scaling slows the arm down), and a zoom on the final duration.
Figure iterations_figure(const PlanFolder& p) {
  Figure f{"speed_fit_iterations",
           "tip speed at the knots of successive speed-fit iterations and the profile (paper "
           "Fig. 7)",
           1000, 800};
  const auto& it = p.iteration_knots.col("iteration");
  const int last = static_cast<int>(it.back());
  std::vector<int> shown;
  for (int k = 0; k <= std::min(4, last); ++k) shown.push_back(k);
  if (p.best_iteration > 4) shown.push_back(p.best_iteration);
  double t_all = 0.0, top = 0.0;
  std::vector<double> duration;
  for (int k : shown) {
    f.data.begin(fmt::format("iteration {}", k), "t speed profile_speed (at each knot)");
    double t_k = 0.0;
    for (std::size_t i = 0; i < it.size(); ++i)
      if (static_cast<int>(it[i]) == k) {
        const double t = p.iteration_knots.col("t")[i];
        const double v = p.iteration_knots.col("speed")[i];
        f.data.row({t, v, p.iteration_knots.col("profile_speed")[i]});
        t_k = std::max(t_k, t);
        top = std::max(top, v);
      }
    duration.push_back(t_k);
    t_all = std::max(t_all, t_k);
  }
  for (const auto& bp : p.breakpoints) top = std::max(top, bp.speed);
  profile_blocks(f.data, p, top, p.final_tf);
  // The zoom shows the iterations that end within 1.25 final durations.
  double t_zoom = p.final_tf;
  for (double d : duration)
    if (d <= 1.25 * p.final_tf) t_zoom = std::max(t_zoom, d);
  t_zoom *= 1.02;

  std::string b = "set multiplot layout 2,1 title " +
                  q("Tip speed at the knots, successive speed-fit iterations\n{/*0.8 " +
                    context(p) + " (cf. paper Fig. 7)}") +
                  "\n";
  b += fmt::format("set yrange [0:{}]\n", num(top > 0.0 ? 1.15 * top : 1.0));
  b += "set ylabel \"tip speed at the knots [m/s]\"\n";
  for (int panel = 0; panel < 2; ++panel) {
    const bool zoom = panel == 1;
    b += time_axis(zoom ? t_zoom : t_all);
    b += zoom ? "set label 1 \"zoom on the iterations that end within 1.25 t_f\" at graph 0.01, graph 1.04 "
                "left font \",10\"\n"
              : "unset label 1\n";
    b += zoom ? "unset key\n" : "set key at screen key_x, graph 1 left top\n";
    std::string plot = "plot ";
    for (std::size_t s_ = 0; s_ < shown.size(); ++s_) {
      const int k = shown[s_];
      // In the zoom, only iterations that end within it; keys only in the top panel.
      if (zoom && duration[s_] > t_zoom) continue;
      const bool selected = k == p.best_iteration;
      const std::string style =
          selected ? "ls 5 lw 2 pt 7 ps 0.5"
                   : fmt::format("lc rgb word(iteration_colors, {}) lw 2 pt 7 ps 0.45", s_ + 1);
      plot += fmt::format(
          "'speed_fit_iterations.dat' index '[iteration {}]' using 1:2 with linespoints {} {}, "
          "\\\n  ",
          k, style,
          zoom ? std::string("notitle")
               : "title " + q(fmt::format("iteration {}{}", k, selected ? " (selected)" : "")));
    }
    plot += "'speed_fit_iterations.dat' index '[profile]' using 1:2 with lines ls 11 " +
            std::string(zoom ? "notitle" : "title \"profile v_{bs}\"") + "\n";
    b += plot;
  }
  b += "unset label 1\nset key\nunset multiplot\n";
  f.body = b;
  return f;
}

// ---- Figs. 8, 9: norms per iteration ----------------------------------------
/// A y range for a log axis with some room around the positive values.
std::string log_range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (double v : values)
    if (v > 0.0 && std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (!(hi > 0.0)) return "set autoscale y\n";
  return fmt::format("set yrange [{}:{}]\n", num(lo / 2.5), num(hi * 2.5));
}

Figure norm_figure(const PlanFolder& p, bool error) {
  const std::string column = error ? "error_norm" : "lambda_norm";
  Figure f{column,
           error ? "error norm per speed-fit iteration, log scale (paper Fig. 8)"
                 : "lambda norm per speed-fit iteration, and its distance from 1 (paper Fig. 9)",
           1000, error ? 560 : 800};
  series(f.data, "iterations", p.iterations, {"iteration", column});
  const auto& iters = p.iterations.col("iteration");
  const auto& values = p.iterations.col(column);
  std::size_t best = 0;
  for (std::size_t i = 0; i < iters.size(); ++i)
    if (static_cast<int>(iters[i]) == p.best_iteration) best = i;
  f.data.begin("selected", "iteration " + column);
  f.data.row({iters[best], values[best]});
  const double last = iters.back();
  if (!error) {
    f.data.begin("one", "iteration lambda_norm (the reference 1: no rescaling)");
    f.data.row({0.0, 1.0});
    f.data.row({last, 1.0});
  }
  const bool right = iters[best] > 0.6 * last;
  auto selected_label = [&](const std::string& what, double y, double value,
                            const char* dy) {
    return "set label 1 " +
           q(fmt::format("selected: iteration {}\n{} = {}", p.best_iteration, what,
                         fmt::format("{:.6g}", value))) +
           fmt::format(" at first {}, first {} {} offset {},{} font \",11\" front\n",
                       num(iters[best]), num(y), right ? "right" : "left",
                       right ? "-1.5" : "1.5", dy);
  };
  std::string b;
  if (error) {
    b += title("Error norm ||E|| per iteration", "Fig. 8", p);
  } else {
    b += "set multiplot layout 2,1 title " +
         q("λ-norm ||λ|| per iteration\n{/*0.8 " + context(p) + " (cf. paper Fig. 9)}") + "\n";
  }
  b += "set xlabel \"speed-fit iteration\"\n";
  b += fmt::format("set xrange [-0.5:{}]\n", num(last + 0.5));
  b += last <= 12 ? "set xtics 1\n" : "set xtics 5\nset mxtics 5\n";
  b += "set key at screen key_x, graph 1 left top\n";
  if (error) {
    b += "set logscale y\nset format y \"%g\"\nset mytics 10\n";
    b += log_range(values);
    b += "set ylabel \"error norm ||E|| (RMS relative knot-speed error)\"\n";
    b += selected_label("||E||", values[best], values[best], "2.4");
    b += "plot 'error_norm.dat' index '[iterations]' using 1:2 with linespoints ls 15 title "
         "\"||E||\", \\\n"
         "  '' index '[selected]' using 1:2 with points ls 16 title \"selected iteration\"\n";
  } else {
    b += "unset xlabel\n";
    b += "set ylabel \"λ-norm ||λ|| (RMS interval factor)\"\n";
    b += selected_label("||λ||", values[best], values[best], "-2.4");
    b += "plot 'lambda_norm.dat' index '[iterations]' using 1:2 with linespoints ls 15 title "
         "\"||λ||\", \\\n"
         "  '' index '[one]' using 1:2 with lines ls 12 title \"||λ|| = 1 (no rescaling)\", \\\n"
         "  '' index '[selected]' using 1:2 with points ls 16 title \"selected iteration\"\n";
    // The selection rule looks at |1 - ||λ||| among the plateau iterations.
    const double dist = std::abs(1.0 - values[best]);
    b += "set xlabel \"speed-fit iteration\"\n";
    b += "set logscale y\nset format y \"10^{%T}\"\nset mytics 10\n";
    {
      std::vector<double> d;
      for (double v : values) d.push_back(std::abs(1.0 - v));
      b += log_range(d);
    }
    b += "set ylabel \"|1 - ||λ||| (log scale)\"\n";
    b += dist > 0.0 ? selected_label("|1 - ||λ|||", dist, dist, "2.4") : "unset label 1\n";
    b += "plot 'lambda_norm.dat' index '[iterations]' using 1:(abs(1 - $2) > 0 ? abs(1 - $2) : NaN) "
         "with linespoints ls 15 title \"|1 - ||λ|||\", \\\n"
         "  '' index '[selected]' using 1:(abs(1 - $2) > 0 ? abs(1 - $2) : NaN) with points ls 16 "
         "title \"selected iteration\"\n";
    b += "unset logscale y\nset format y \"%g\"\nunset label 1\nunset multiplot\n";
  }
  f.body = b;
  return f;
}

// ---- Fig. 10 (paper example): error norm of N = 61 and N = 121 --------------
Figure comparison_figure(const PlanFolder& p61, const PlanFolder& p121) {
  Figure f{std::string(kPaperComparisonFigure),
           "error norm per iteration for N = 61 and N = 121, log scale (paper Fig. 10)"};
  series(f.data, "N=61", p61.iterations, {"iteration", "error_norm"});
  series(f.data, "N=121", p121.iterations, {"iteration", "error_norm"});
  const double last =
      std::max(p61.iterations.col("iteration").back(), p121.iterations.col("iteration").back());
  const double r61 = paper_reported(61).error_norm_plateau;
  const double r121 = paper_reported(121).error_norm_plateau;
  f.data.begin("paper N=61", "iteration error_norm (the paper's reported plateau)");
  f.data.row({0.0, r61});
  f.data.row({last, r61});
  f.data.begin("paper N=121", "iteration error_norm (the paper's reported plateau)");
  f.data.row({0.0, r121});
  f.data.row({last, r121});
  std::string b = "set title " +
                  q("Error norm ||E|| per iteration, N = 61 and N = 121\n{/*0.8 the paper "
                    "example (cf. paper Fig. 10)}") +
                  "\n";
  b += "set xlabel \"speed-fit iteration\"\n";
  b += fmt::format("set xrange [-0.5:{}]\n", num(last + 0.5));
  b += "set xtics 5\nset mxtics 5\nset logscale y\nset format y \"%g\"\nset mytics 10\n";
  {
    std::vector<double> all = p61.iterations.col("error_norm");
    for (double v : p121.iterations.col("error_norm")) all.push_back(v);
    all.push_back(r61);
    all.push_back(r121);
    b += log_range(all);
  }
  b += "set ylabel \"error norm ||E||\"\nset key at screen key_x, graph 1 left top\n";
  b += fmt::format(
      "plot '{0}.dat' index '[N=61]' using 1:2 with linespoints ls 1 pt 7 ps 0.7 title "
      "\"twolink, N = 61\", \\\n"
      "  '' index '[N=121]' using 1:2 with linespoints ls 3 pt 5 ps 0.6 title "
      "\"twolink, N = 121\", \\\n"
      "  '' index '[paper N=61]' using 1:2 with lines lc rgb \"#1f5fa8\" lw 2 dt (6,4) title "
      "{1}, \\\n"
      "  '' index '[paper N=121]' using 1:2 with lines lc rgb \"#d35400\" lw 2 dt (6,4) title "
      "{2}\n",
      f.name, q(fmt::format("paper, N=61: {}", num(r61))),
      q(fmt::format("paper, N=121: {}", num(r121))));
  f.body = b;
  return f;
}

// ---- joint torques ------------------------------------------------------------
Figure torques_figure(const PlanFolder& p) {
  PanelSpec spec{{"tau1", "tau2"}, {"torque τ_1", "torque τ_2"}, "N m", p.torque_limit};
  return two_joint_figure(p, "joint_torques", "Joint torques", "", spec);
}

// ---- the animation --------------------------------------------------------------
struct Animation {
  Data data;
  std::string script;
};

constexpr double kFps = 10.0;            // frames per second
constexpr int kGifDelay = 10;            // [1/100 s] per frame: 1 / kFps
constexpr std::size_t kMaxFrames = 900;  // 90 s of real time; longer plans play faster

Animation animation(const PlanFolder& p) {
  Animation a;
  const auto& t = p.trajectory.col("t");
  const auto& phi1 = p.trajectory.col("phi1");
  const auto& phi2 = p.trajectory.col("phi2");
  const auto& speed = p.trajectory.col("speed");
  const double tf = t.back();
  // Speed-up only when real time would take more than kMaxFrames frames.
  const double real_frames = tf * kFps;
  const double speedup =
      real_frames > static_cast<double>(kMaxFrames) ? std::ceil(real_frames / kMaxFrames) : 1.0;
  const double dt = speedup / kFps;  // plan time per frame [s]

  // The path as a light band (thinned: gd draws wide lines slowly).
  a.data.begin("path", "y z");
  for (std::size_t i : thinned(p.trajectory.rows(), 400))
    a.data.row({p.trajectory.col("y")[i], p.trajectory.col("z")[i]});
  series(a.data, "knots", p.knots, {"y", "z"});
  a.data.begin("frames", "t y_elbow z_elbow y_tip z_tip speed (one row per frame)");
  double ymin = 0.0, ymax = 0.0, zmin = 0.0, zmax = 0.0;
  auto extend = [&](double y, double z) {
    ymin = std::min(ymin, y);
    ymax = std::max(ymax, y);
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
  };
  std::size_t frames = 0;
  std::size_t j = 0;
  for (std::size_t k = 0;; ++k) {
    // The last frame is tf itself, at least half a frame after the one before.
    double tk = static_cast<double>(k) * dt;
    const bool end = tk >= tf - 0.5 * dt;
    if (end) tk = tf;
    while (j + 1 < t.size() - 1 && t[j + 1] <= tk) ++j;
    const double w = t[j + 1] > t[j] ? std::clamp((tk - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0) : 0.0;
    const double a1 = phi1[j] + w * (phi1[j + 1] - phi1[j]);
    const double a2 = phi2[j] + w * (phi2[j + 1] - phi2[j]);
    const double v = speed[j] + w * (speed[j + 1] - speed[j]);
    const double ye = p.l1 * std::cos(a1), ze = p.l1 * std::sin(a1);
    const double yt = ye + p.l2 * std::cos(a1 + a2), zt = ze + p.l2 * std::sin(a1 + a2);
    extend(ye, ze);
    extend(yt, zt);
    a.data.row({tk, ye, ze, yt, zt, v});
    ++frames;
    if (end) break;
  }

  const double pad = 0.12 * (p.l1 + p.l2);
  ymin -= pad;
  ymax += pad;
  zmin -= pad;
  zmin -= 1.2 * pad;  // room for the clock at the bottom
  zmax += 0.8 * pad;  // and for the key at the top
  const int width = 600;
  const int height = std::clamp(static_cast<int>(std::lround(0.86 * width * (zmax - zmin) / (ymax - ymin))) + 90,
                                320, 720);
  std::string s = fmt::format(
      "# twolink animation: the arm following the final plan{}.\n"
      "# Generated by twolink from the plan folder above this one; data in motion.dat.\n"
      "# Redraw: cd to this folder, gnuplot motion.gp\n"
      "load 'style.gp'\n"
      "set terminal gif animate delay {} optimize loop 0 size {},{} font 'DejaVu Sans,11'\n"
      "set output 'motion.gif'\n"
      "set lmargin 8\nset rmargin 2\nset tmargin 3\nset bmargin 3.5\n"
      "set size ratio -1\n"
      "set xrange [{}:{}]\nset yrange [{}:{}]\n"
      "set xlabel \"y [m]\"\nset ylabel \"z [m]\" offset 1,0\n"
      "set title {}\n"
      "set key top right horizontal samplen 1.5 font ',10' noopaque nobox\n"
      "# Read once into memory: every frame plots from the datablocks.\n"
      "set table $path\nplot 'motion.dat' index '[path]' using 1:2 with table\n"
      "set table $knots\nplot 'motion.dat' index '[knots]' using 1:2 with table\n"
      "set table $frames\nplot 'motion.dat' index '[frames]' using 1:2:3:4:5:6 with table\n"
      "unset table\n"
      "do for [i=0:{}] {{\n"
      "plot $path using 1:2 with lines lc rgb \"#cfb2e0\" lw 5 title \"path\", \\\n"
      "  $knots using 1:2 with points pt 7 ps 0.4 lc rgb \"#9a9a9a\" notitle, \\\n"
      "  $frames every ::0::i using 4:5 with lines lc rgb \"#6a1b9a\" lw 2 title \"tip trace\", \\\n"
      "  $frames every ::i::i using (0):(0):2:3 with vectors nohead lc rgb \"#1f5fa8\" lw 5 notitle, \\\n"
      "  $frames every ::i::i using 2:3:($4-$2):($5-$3) with vectors nohead lc rgb \"#d35400\" lw 5 notitle, \\\n"
      "  $frames every ::i::i using 2:3 with points pt 7 ps 1.6 lc rgb \"#333333\" notitle, \\\n"
      "  $frames every ::i::i using 4:5 with points pt 7 ps 1.3 lc rgb \"#6a1b9a\" notitle, \\\n"
      "  $frames every ::i::i using (0):(0) with points pt 5 ps 2 lc rgb \"#000000\" notitle, \\\n"
      "  $frames every ::i::i using ({}):({}):(sprintf(\"t = %5.1f s of {} s    tip speed %.3f m/s\", $1, $6)) "
      "with labels left font ',11' notitle\n"
      "}}\n"
      "set output\n",
      speedup > 1.0 ? fmt::format(", {}x faster than real time", num(speedup)) : " in real time",
      kGifDelay, width, height, num(ymin), num(ymax), num(zmin), num(zmax),
      q(speedup > 1.0 ? fmt::format("The arm following the plan ({}x real time)", num(speedup))
                      : std::string("The arm following the plan (real time)")),
      frames - 1, num(ymin + 0.03 * (ymax - ymin)), num(zmin + 0.05 * (zmax - zmin)),
      fixed(tf, 1));
  a.script = s;
  return a;
}

// ---------------------------------------------------------------------------
// Running gnuplot
// ---------------------------------------------------------------------------

std::optional<fs::path> find_on_path(const std::string& program) {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/local/bin:/usr/bin:/bin";
  for (const auto& entry : split(path, ':')) {
    if (entry.empty()) continue;
    const fs::path candidate = fs::path(entry) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return std::nullopt;
}

fs::path require_gnuplot() {
  auto g = find_gnuplot();
  if (!g)
    throw InputError(
        "gnuplot not found on PATH: install gnuplot-nox (Debian/Ubuntu: apt-get install "
        "gnuplot-nox) to draw figures");
  return *g;
}

/// Runs `gnuplot -d script` in `cwd` (-d: the user's ~/.gnuplot is not read).
/// Returns what gnuplot printed; throws when it fails.
std::string run_gnuplot(const fs::path& gnuplot, const fs::path& cwd, const std::string& script) {
  const fs::path log = cwd / ".gnuplot.log";
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start gnuplot: ") + std::strerror(errno));
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    ::execl(gnuplot.c_str(), "gnuplot", "-d", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("cannot wait for gnuplot");
  std::string output;
  if (fs::exists(log)) {
    output = read_text(log);
    fs::remove(log);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string tail = output.size() > 2000 ? output.substr(output.size() - 2000) : output;
    throw std::runtime_error(fmt::format(
        "gnuplot failed on {} ({}):\n{}", script,
        WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                          : std::string("killed by a signal"),
        tail));
  }
  // The gif terminal reports "N frames in animation sequence": not a warning.
  std::string kept;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);)
    if (line.find("frames in animation sequence") == std::string::npos) kept += line + "\n";
  return kept;
}

void require_files(const fs::path& dir, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    std::error_code ec;
    const auto size = fs::file_size(dir / n, ec);
    if (ec || size == 0)
      throw std::runtime_error("gnuplot did not write " + (dir / n).string() +
                               (ec ? " (missing)" : " (empty)"));
  }
}

/// Writes one figure's script and data and draws it.
void draw(const fs::path& gnuplot, const fs::path& dir, const Figure& f, PlotResult& result,
          const std::string& prefix) {
  write_text(dir / (f.name + ".dat"), f.data.text());
  write_text(dir / (f.name + ".gp"), script_of(f));
  const std::string out = run_gnuplot(gnuplot, dir, f.name + ".gp");
  if (!out.empty()) result.warnings.push_back(f.name + ".gp: " + out);
  require_files(dir, {f.name + ".png", f.name + ".svg"});
  for (const char* ext : {".png", ".svg", ".gp", ".dat"})
    result.files.push_back(prefix + f.name + ext);
}

std::vector<Figure> plan_figures(const PlanFolder& p) {
  std::vector<Figure> figs;
  figs.push_back(path_figure(p));
  figs.push_back(angles_figure(p));
  figs.push_back(two_joint_figure(
      p, "joint_velocities", "Joint angular velocities", "Figs. 4, 5",
      {{"dphi1", "dphi2"}, {"velocity dφ_1/dt", "velocity dφ_2/dt"}, "rad/s", p.velocity_limit}));
  figs.push_back(two_joint_figure(p, "joint_accelerations", "Joint angular accelerations", "",
                                  {{"ddphi1", "ddphi2"},
                                   {"acceleration d^2φ_1/dt^2", "acceleration d^2φ_2/dt^2"},
                                   "rad/s^2",
                                   p.acceleration_limit}));
  figs.push_back(tip_speed_figure(p));
  if (p.best_iteration >= 0) {
    figs.push_back(iterations_figure(p));
    figs.push_back(norm_figure(p, true));
    figs.push_back(norm_figure(p, false));
  }
  figs.push_back(torques_figure(p));
  return figs;
}

/// Draws every figure of `p` into `out` (an empty folder).
void draw_plan(const fs::path& gnuplot, const PlanFolder& p, const fs::path& out,
               PlotResult& result) {
  write_text(out / "style.gp", kStyle);
  result.files.push_back("figures/style.gp");
  for (const auto& f : plan_figures(p)) draw(gnuplot, out, f, result, "figures/");
  if (p.best_iteration < 0)
    for (auto name : kProfileOnlyFigures)
      result.skipped.push_back(std::string(name) +
                               (p.has_profile ? " (the plan has no speed fit: method optimal)"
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

// ---------------------------------------------------------------------------
// report.md
// ---------------------------------------------------------------------------

int near_convergence(const PlanFolder& p) {
  // First iteration whose error is within 2x of the selected one (as `twolink paper`).
  const auto& it = p.iterations.col("iteration");
  const auto& e = p.iterations.col("error_norm");
  double best = 0.0;
  for (std::size_t i = 0; i < it.size(); ++i)
    if (static_cast<int>(it[i]) == p.best_iteration) best = e[i];
  for (std::size_t i = 0; i < it.size(); ++i)
    if (e[i] <= 2.0 * best) return static_cast<int>(it[i]);
  return p.best_iteration;
}

std::string report_md(const PlanFolder& p61, const PlanFolder& p121) {
  const auto paper = paper_reported(61);
  const auto paper121 = paper_reported(121);
  auto f4 = [](double v) { return fmt::format("{:.4f}", v); };
  auto row = [](const std::string& what, const std::string& a, const std::string& b,
                const std::string& c, const std::string& d) {
    return fmt::format("| {} | {} | {} | {} | {} |\n", what, a, b, c, d);
  };
  auto peak = [](const PlanFolder& p, const char* which, int j) {
    return number_pair(p.summary, std::string("/") + which + "/max_velocity", p.summary_file)
        [static_cast<std::size_t>(j)];
  };
  auto err = [](const PlanFolder& p) {
    return number(p.summary, "/final/error_norm", p.summary_file);
  };
  std::string version = p61.summary.value("twolink_version", std::string("?"));
  std::string s;
  s += "# The paper's example: the paper and twolink side by side\n\n";
  s += fmt::format(
      "Generated by `twolink paper -o DIR` (twolink {}). The paper's values are read off its "
      "text and figures, so they are approximate (`~`); the path is a reconstruction (the "
      "paper shows it only as a figure). Plan folders: [paper-61](paper-61), "
      "[paper-121](paper-121).\n\n",
      version);
  s += "| quantity | paper, N = 61 | twolink, N = 61 | paper, N = 121 | twolink, N = 121 |\n";
  s += "|---|---:|---:|---:|---:|\n";
  s += row("initial t_f [s]", f4(paper.initial_tf), f4(p61.initial_tf), f4(paper121.initial_tf),
           f4(p121.initial_tf));
  s += row("initial peak \\|φ1'\\| [rad/s]", fmt::format("~{:.1f}", paper.initial_peak_velocity[0]),
           f4(peak(p61, "initial", 0)), "–", f4(peak(p121, "initial", 0)));
  s += row("initial peak \\|φ2'\\| [rad/s]", fmt::format("~{:.1f}", paper.initial_peak_velocity[1]),
           f4(peak(p61, "initial", 1)), "–", f4(peak(p121, "initial", 1)));
  s += row("final t_f [s]", fmt::format("{:.1f}", paper.final_tf), f4(p61.final_tf), "–",
           f4(p121.final_tf));
  s += row("final peak \\|φ1'\\| [rad/s]", fmt::format("~{:.1f}", paper.final_shoulder_peak),
           f4(peak(p61, "final", 0)), "–", f4(peak(p121, "final", 0)));
  s += row("error norm ‖E‖ (selected iteration)", fmt::format("~{}", paper.error_norm_plateau),
           fmt::format("{:.6f} (it. {})", err(p61), p61.best_iteration),
           fmt::format("~{}", paper121.error_norm_plateau),
           fmt::format("{:.6f} (it. {})", err(p121), p121.best_iteration));
  s += row("iterations to near convergence¹",
           fmt::format("~{}", paper.iterations_to_near_convergence),
           std::to_string(near_convergence(p61)), "–", std::to_string(near_convergence(p121)));
  s += "\n– : the paper reports this for N = 61 only.  \n"
       "¹ twolink: the first iteration whose error norm is within 2x of the selected one.\n\n";

  struct Entry {
    const char* name;
    const char* heading;
  };
  const Entry entries[] = {
      {"path", "Fig. 2: the path in the y-z plane"},
      {"joint_angles", "Fig. 3: joint angles"},
      {"joint_velocities", "Figs. 4 and 5: joint velocities and their limits"},
      {"joint_accelerations", "Joint accelerations and their limits"},
      {"tip_speed", "Fig. 6: tip speed and the profile"},
      {"speed_fit_iterations", "Fig. 7: successive speed-fit iterations"},
      {"error_norm", "Fig. 8: error norm"},
      {"lambda_norm", "Fig. 9: λ-norm"},
      {"joint_torques", "Joint torques"},
  };
  s += fmt::format("## Fig. 10: error norm, N = 61 and N = 121\n\n![error norm, N = 61 and "
                   "121](figures/{}.png)\n\n",
                   kPaperComparisonFigure);
  s += "## The arm in motion (N = 61, real time)\n\n![the arm following the plan, N = "
       "61](paper-61/figures/motion.gif)\n\n";
  for (const auto& e : entries) {
    s += fmt::format("## {}\n\n| N = 61 | N = 121 |\n|---|---|\n", e.heading);
    s += fmt::format("| ![{0}, N = 61](paper-61/figures/{0}.png) | ![{0}, N = "
                     "121](paper-121/figures/{0}.png) |\n\n",
                     e.name);
  }
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------
// Public functions
// ---------------------------------------------------------------------------

std::optional<fs::path> find_gnuplot() { return find_on_path("gnuplot"); }

PlotResult plot_plan_folder(const fs::path& dir) {
  const PlanFolder p = load_plan_folder(dir);
  const fs::path gnuplot = require_gnuplot();
  PlotResult result;
  write_directory_atomically(dir / "figures", [&](const fs::path& out) {
    draw_plan(gnuplot, p, out, result);
  });
  return result;
}

PlotResult plot_paper_comparison(const fs::path& dir) {
  const PlanFolder p61 = load_plan_folder(dir / "paper-61");
  const PlanFolder p121 = load_plan_folder(dir / "paper-121");
  if (!p61.has_profile || !p121.has_profile)
    throw InputError("'" + dir.string() + "': the paper example plans have a speed profile");
  const fs::path gnuplot = require_gnuplot();
  PlotResult result;
  for (const char* sub : {"paper-61", "paper-121"}) {
    PlotResult r = plot_plan_folder(dir / sub);
    for (auto& f : r.files) result.files.push_back(std::string(sub) + "/" + f);
    for (auto& w : r.warnings) result.warnings.push_back(std::string(sub) + ": " + w);
  }
  write_directory_atomically(dir / "figures", [&](const fs::path& out) {
    write_text(out / "style.gp", kStyle);
    result.files.push_back("figures/style.gp");
    draw(gnuplot, out, comparison_figure(p61, p121), result, "figures/");
  });
  const fs::path tmp = dir / "report.md.tmp";
  write_text(tmp, report_md(p61, p121));
  fs::rename(tmp, dir / "report.md");
  result.files.push_back("report.md");
  return result;
}

}  // namespace twolink::io
