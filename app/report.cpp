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

std::string ratio_line(const char* what, const Vec2& peak, const Vec2& limit, const char* unit) {
  return fmt::format(
      "  {:<13} joint 1 {:.4f} / {:.4f} {} ({:5.1f} %), joint 2 {:.4f} / {:.4f} {} ({:5.1f} %)\n",
      what, peak[0], limit[0], unit, 100.0 * peak[0] / limit[0], peak[1], limit[1], unit,
      100.0 * peak[1] / limit[1]);
}

}  // namespace

namespace {

void paper_lines(std::string& s, const Result& r, const PaperDetails& d) {
  s += fmt::format("twolink plan: {} knots, initial tf {:.4f} s{}\n", r.problem.knots.size(),
                   d.initial_peaks.tf, d.options.tf ? "" : " (tf auto)");
  s += fmt::format(
      "  linear scaling ({}): lambda1 {:.6f}, lambda2 {:.6f}{}, lambda {:.6f} -> tf {:.4f} s\n",
      to_string(d.linear.variant), d.linear.lambda1, d.linear.lambda2,
      r.problem.speed_limit ? fmt::format(", lambda3 {:.6f}", d.linear.lambda3) : "",
      d.linear.lambda, d.scaled.duration());
  if (d.speed_fit) {
    const auto& best = d.speed_fit->best();
    s += fmt::format(
        "  speed fit: {} iterations, selected {} (error norm {:.6f}, lambda norm {:.6f})\n",
        d.speed_fit->history.size() - 1, best.iteration, best.error_norm, best.lambda_norm);
  } else {
    s += "  speed fit: none (no speed_profile)\n";
  }
  if (d.limit_rescale > 1.0)
    s += fmt::format("  the speed fit broke a limit: rescaled by {:.6f} (tf {:.4f} -> {:.4f} s)\n",
                     d.limit_rescale, d.fitted_peaks.tf, d.final_peaks.tf);
  s += fmt::format("  final tf {:.4f} s\n", r.duration);
}

void optimal_lines(std::string& s, const Result& r, const OptimalDetails& d) {
  s += fmt::format("twolink plan (optimal): {} knots, {} grid points, {} refinement rounds\n",
                   r.problem.knots.size(), d.law.s.size(), d.refinements);
  if (d.jerk)
    s += fmt::format(
        "  tf {:.4f} s (time-optimal jerk-limited; {:.4f} s without jerk limits; {} stages, "
        "{} solver iterations; {}, {:.3f} s)\n",
        r.duration, d.jerk->jerk_free_duration, d.jerk->stages, d.jerk->iterations, d.jerk->solver,
        d.jerk->solve_time_s);
  else
    s += fmt::format("  tf {:.4f} s (time-optimal along the fixed path)\n", r.duration);
}

void profile_lines(std::string& s, const Result& r) {
  const auto* d = r.optimal();
  if (!d || !r.knot_speed_error) return;
  s += fmt::format("  profile: error norm at knots {:.3g}, tip speed at most {:.2g} m/s above it\n",
                   r.knot_speed_error->error_norm, std::max(0.0, d->max_profile_excess));
  if (d->profile_shortfalls.empty()) s += "  profile followed everywhere (within 0.001 m/s)\n";
  for (const auto& f : d->profile_shortfalls)
    s += fmt::format("  limits keep the tip below the profile on knots {}-{} (t {:.2f}-{:.2f} s), "
                     "by up to {:.4f} m/s\n",
                     f.knot_from, f.knot_to, f.t_from, f.t_to, f.max_deficit);
}

// The geometry's deviation and the tip-speed cap.
void task_lines(std::string& s, const Result& r) {
  if (r.max_path_deviation)
    s += fmt::format(
        "  path: {} knots ({} refinement rounds), tip at most {:.3g} m from the geometric path{}\n",
        r.problem.knots.size(), r.path_refinements, *r.max_path_deviation,
        r.problem.tolerance ? fmt::format(" (tolerance {:.3g} m)", *r.problem.tolerance) : "");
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
  if (const auto* d = r.paper())
    paper_lines(s, r, *d);
  else
    optimal_lines(s, r, *r.optimal());
  s += ratio_line("velocity", r.maxima.velocity, lim.velocity, "rad/s");
  s += ratio_line("acceleration", r.maxima.acceleration, lim.acceleration, "rad/s^2");
  const Vec2 tau = r.max_torque();
  if (lim.torque)
    s += ratio_line("torque", tau, *lim.torque, "N m");
  else
    s += fmt::format("  torque        joint 1 {:.3f} N m, joint 2 {:.3f} N m (no torque limits)\n",
                     tau[0], tau[1]);
  const Vec2 jerk = r.max_jerk();
  if (lim.jerk)
    s += ratio_line("jerk", jerk, *lim.jerk, "rad/s^3");
  else
    s += fmt::format(
        "  jerk          joint 1 {:.3f} rad/s^3, joint 2 {:.3f} rad/s^3 (no jerk limits)\n",
        jerk[0], jerk[1]);
  profile_lines(s, r);
  task_lines(s, r);
  if (r.limits_ok())
    s += "  limits hold\n";
  else
    s += fmt::format("  LIMITS EXCEEDED ({}): {}\n", r.status.name(), r.status.message);
  std::fputs(s.c_str(), out);
}

void print_paper_comparison(std::FILE* out, int knot_count, const Result& result) {
  const auto paper = io::paper_reported(knot_count);
  const PaperDetails& plan = *result.paper();
  const auto& fit = *plan.speed_fit;
  // First iteration whose error is within 2x of the final one: "nearly converged".
  int near = 0;
  for (const auto& it : fit.history)
    if (it.error_norm <= 2.0 * fit.best().error_norm) {
      near = it.iteration;
      break;
    }
  std::string s;
  s += fmt::format("\nPaper example, N = {}          paper        twolink\n", knot_count);
  s += fmt::format("  initial tf [s]               {:<12.4f} {:.4f}\n", paper.initial_tf,
                   plan.initial_peaks.tf);
  s += fmt::format("  initial peak |phi1'| [rad/s] ~{:<11.1f} {:.4f}\n",
                   paper.initial_peak_velocity[0], plan.initial_peaks.max_velocity[0]);
  s += fmt::format("  initial peak |phi2'| [rad/s] ~{:<11.1f} {:.4f}\n",
                   paper.initial_peak_velocity[1], plan.initial_peaks.max_velocity[1]);
  s += fmt::format("  final tf [s]                 {:<12.1f} {:.4f}\n", paper.final_tf,
                   plan.final_peaks.tf);
  s += fmt::format("  final peak |phi1'| [rad/s]   ~{:<11.1f} {:.4f}\n", paper.final_shoulder_peak,
                   plan.final_peaks.max_velocity[0]);
  s += fmt::format("  error norm (selected)        ~{:<11.4f} {:.6f} (iteration {})\n",
                   paper.error_norm_plateau, fit.best().error_norm, fit.best_iteration);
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
