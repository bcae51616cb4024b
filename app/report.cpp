#include "report.hpp"

#include <twolink/io/method_comparison.hpp>
#include <twolink/io/paper_example.hpp>

#include <fmt/format.h>

#include <twolink/planner.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

namespace twolink::app {

namespace {

// The output rate of the method's report tables: the CLI report reads no table.
constexpr double kReportRate = 100.0;

std::string ratio_line(const char* what, const Vec2& peak, const Vec2& limit, const char* unit) {
  return fmt::format(
      "  {:<13} joint 1 {:.4f} / {:.4f} {} ({:5.1f} %), joint 2 {:.4f} / {:.4f} {} ({:5.1f} %)\n",
      what, peak[0], limit[0], unit, 100.0 * peak[0] / limit[0], peak[1], limit[1], unit,
      100.0 * peak[1] / limit[1]);
}

}  // namespace

namespace {

// The geometry's deviation and the tip-speed cap.
void task_lines(std::string& s, const Result& r) {
  if (r.max_path_deviation)
    s += fmt::format(
        "  path: {} knots ({} refinement rounds), tip at most {:.3g} m from the geometric path{}\n",
        r.problem.knots.size(), r.path_refinements, *r.max_path_deviation,
        r.problem.tolerance ? fmt::format(" (tolerance {:.3g} m)", *r.problem.tolerance) : "");
  if (const auto& c = r.min_clearance; c && r.problem.cell)
    s += fmt::format(
        "  clearance     {:.4f} m (cell.clearance {:.4f} m): {} to obstacle '{}' at t = "
        "{:.4f} s, s = {:.4f} m\n",
        c->distance, r.problem.cell->clearance, body_name(c->body),
        r.problem.cell->obstacles[c->obstacle].name, c->t, c->s);
  if (!r.elbow_choice.empty()) s += "  " + r.elbow_choice + "\n";
  if (r.problem.speed_limit)
    s += fmt::format("  tip speed     {:.4f} / {:.4f} m/s ({:5.1f} %)\n", r.max_tip_speed(),
                     *r.problem.speed_limit, 100.0 * r.max_tip_speed() / *r.problem.speed_limit);
}

}  // namespace

void print_plan_summary(std::FILE* out, const Result& r) {
  const auto& lim = r.problem.limits;
  std::string s;
  if (r.status.code == StatusCode::infeasible) {
    s += fmt::format("twolink plan ({}): infeasible: {}\n", to_string(r.method), r.status.message);
    std::fputs(s.c_str(), out);
    return;
  }
  for (const auto& line : method_entry(r.method).report(r, kReportRate).lines) s += line + "\n";
  s += ratio_line("velocity", r.maxima.velocity, lim.velocity, "rad/s");
  s += ratio_line("acceleration", r.maxima.acceleration, lim.acceleration, "rad/s^2");
  const Vec2 tau = r.max_torque();
  if (lim.torque)
    s += ratio_line("torque", tau, *lim.torque, "N m");
  else
    s += fmt::format("  torque        joint 1 {:.3f} N m, joint 2 {:.3f} N m (no torque limits)\n",
                     tau[0], tau[1]);
  if (r.problem.payload_range)  // the torque line above is the larger of the two ends
    for (const double payload : payloads_to_check(r.problem)) {
      const Vec2 at = r.max_torque_at(payload);
      s += fmt::format("    at {:g} kg   joint 1 {:.3f} N m, joint 2 {:.3f} N m\n", payload, at[0],
                       at[1]);
    }
  const Vec2 jerk = r.max_jerk();
  if (lim.jerk)
    s += ratio_line("jerk", jerk, *lim.jerk, "rad/s^3");
  else
    s += fmt::format(
        "  jerk          joint 1 {:.3f} rad/s^3, joint 2 {:.3f} rad/s^3 (no jerk limits)\n",
        jerk[0], jerk[1]);
  task_lines(s, r);
  for (const MoveRecord& m : r.moves)
    s += fmt::format("move {}: t {:.4f} to {:.4f} s ({:.4f} s), dwell {:.4f} s, payload {:.3f} kg, "
                     "binding {}{}\n",
                     m.index, m.t_start, m.t_end, m.duration(), m.dwell, m.arm.mb, m.binding_limit,
                     m.max_path_deviation
                         ? fmt::format(", path deviation {:.3g} m", *m.max_path_deviation)
                         : std::string());
  if (r.checks.all_hold())
    s += "  limits hold\n";
  else
    s += fmt::format("  LIMITS EXCEEDED ({}): {}\n", r.status.name(), r.status.message);
  std::fputs(s.c_str(), out);
}

void print_paper_comparison(std::FILE* out, int knot_count, const Result& result) {
  const auto paper = io::paper_reported(knot_count);
  // The paper method's report: its initial stage and its speed fit.
  const MethodReport report = method_entry(result.method).report(result, kReportRate);
  const ReportValue* initial = find(report.summary, "initial");
  const ReportValue* fit = find(report.summary, "speed_fit");
  if (initial == nullptr || fit == nullptr || fit->find("history") == nullptr)
    throw InputError("the paper comparison needs a plan of method paper with a speed profile");
  const auto& history = std::get<ReportValue::Array>(fit->find("history")->value);
  const int best = static_cast<int>(fit->find("best_iteration")->number());
  const double best_error = history[static_cast<std::size_t>(best)].find("error_norm")->number();
  const auto& initial_velocity = std::get<ReportValue::Array>(initial->find("max_velocity")->value);
  // First iteration whose error is within 2x of the final one: "nearly converged".
  int near = 0;
  for (const auto& it : history)
    if (it.find("error_norm")->number() <= 2.0 * best_error) {
      near = static_cast<int>(it.find("iteration")->number());
      break;
    }
  std::string s;
  s += fmt::format("\nPaper example, N = {}          paper        twolink\n", knot_count);
  s += fmt::format("  initial tf [s]               {:<12.4f} {:.4f}\n", paper.initial_tf,
                   initial->find("tf")->number());
  s += fmt::format("  initial peak |phi1'| [rad/s] ~{:<11.1f} {:.4f}\n",
                   paper.initial_peak_velocity[0], initial_velocity[0].number());
  s += fmt::format("  initial peak |phi2'| [rad/s] ~{:<11.1f} {:.4f}\n",
                   paper.initial_peak_velocity[1], initial_velocity[1].number());
  s += fmt::format("  final tf [s]                 {:<12.1f} {:.4f}\n", paper.final_tf,
                   result.duration);
  s += fmt::format("  final peak |phi1'| [rad/s]   ~{:<11.1f} {:.4f}\n", paper.final_shoulder_peak,
                   result.maxima.velocity[0]);
  s += fmt::format("  error norm (selected)        ~{:<11.4f} {:.6f} (iteration {})\n",
                   paper.error_norm_plateau, best_error, best);
  s += fmt::format("  iterations to near converg.  ~{:<11d} {} (error within 2x of final)\n",
                   paper.iterations_to_near_convergence, near);
  std::fputs(s.c_str(), out);
}

namespace {

std::string cell(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
}

void print_comparison(std::FILE* out, const std::string& title,
                      const std::vector<io::MethodMetrics>& rows) {
  std::string s = fmt::format("\n{}\n  {:<34}", title, "");
  for (const auto& r : rows) s += fmt::format("{:>17}", r.method);
  s += "\n";
  const auto line = [&](const char* name, auto value) {
    s += fmt::format("  {:<34}", name);
    for (const auto& r : rows) s += fmt::format("{:>17}", value(r));
    s += "\n";
  };
  line("duration [s]", [](const auto& r) { return fmt::format("{:.4f}", r.duration); });
  line("max |phi'| / VL (joint 1, 2)", [](const auto& r) {
    return fmt::format("{:.4f}, {:.4f}", r.velocity_ratio[0], r.velocity_ratio[1]);
  });
  line("max |phi''| / AL (joint 1, 2)", [](const auto& r) {
    return fmt::format("{:.4f}, {:.4f}", r.acceleration_ratio[0], r.acceleration_ratio[1]);
  });
  line("max |tau| [N m]", [](const auto& r) {
    return fmt::format("{:.1f}, {:.1f}", r.max_torque[0], r.max_torque[1]);
  });
  line("error norm at knots", [](const auto& r) { return cell(r.error_norm, "{:.3g}"); });
  line("max |v - profile|, 1 kHz [m/s]",
       [](const auto& r) { return cell(r.max_profile_deviation, "{:.4f}"); });
  line("max tip path deviation [mm]",
       [](const auto& r) { return fmt::format("{:.4f}", 1e3 * r.max_path_deviation); });
  line("planning time [us]",
       [](const auto& r) { return fmt::format("{:.0f}", r.planning_time_us); });
  std::fputs(s.c_str(), out);
}

}  // namespace

namespace {

constexpr int kTimingRuns = 5;

// Plans the case with the given method and options, best of kTimingRuns, then
// measures the result.
io::MethodMetrics timed(const Problem& problem, const MethodOptions& options) {
  Planner planner;
  Result result;
  double best = 1e300;
  for (int k = 0; k < kTimingRuns; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    planner.plan(problem, options, result);
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  io::MethodMetrics m = io::measure(result);
  m.planning_time_us = best;
  return m;
}

}  // namespace

void print_method_comparisons(std::FILE* out) {
  const io::Config example = io::paper_example_config(61);
  MethodOptions options = example.method;
  std::vector<io::MethodMetrics> rows{timed(example.problem, options)};
  options.paper.linear_scaling = LinearScalingVariant::tight;
  rows.push_back(timed(example.problem, options));
  options.method = Method::optimal;
  rows.push_back(timed(example.problem, options));
  print_comparison(out, "Paper example, N = 61, with its profile: paper vs optimal", rows);

  // Path H with the paper's initial duration, 8 pi.
  const Problem h = io::path_h_problem(61);
  MethodOptions h_options;
  h_options.paper.tf = 8.0 * std::numbers::pi;
  h_options.paper.linear_scaling = LinearScalingVariant::paper;
  rows = {timed(h, h_options)};
  h_options.paper.linear_scaling = LinearScalingVariant::tight;
  rows.push_back(timed(h, h_options));
  h_options.method = Method::optimal;
  rows.push_back(timed(h, h_options));
  print_comparison(
      out,
      fmt::format("Path H, N = 61, no profile (lower bound {:.4f} s)", io::path_h_lower_bound()),
      rows);
  std::fputs(
      "  (tip path deviation: of the executed path from the method's planned one; the\n"
      "   paper method's retiming moves the spline between knots, the optimal one's cannot)\n",
      out);
}

}  // namespace twolink::app
