#include "report.hpp"

#include "method_comparison.hpp"
#include "paper_example.hpp"

#include <fmt/format.h>

#include <cmath>

namespace twolink::app {

namespace {

std::string ratio_line(const char* what, const Vec2& peak, const Vec2& limit, const char* unit) {
  return fmt::format("  {:<13} joint 1 {:.4f} / {:.4f} {} ({:5.1f} %), joint 2 {:.4f} / {:.4f} {} ({:5.1f} %)\n",
                     what, peak[0], limit[0], unit, 100.0 * peak[0] / limit[0], peak[1], limit[1],
                     unit, 100.0 * peak[1] / limit[1]);
}

}  // namespace

void print_plan_summary(std::FILE* out, const Plan& plan, const std::vector<Sample>& samples) {
  const auto& lim = plan.input.limits;
  std::string s;
  s += fmt::format("twolink plan: {} knots, initial tf {:.4f} s\n", plan.input.knots.size(),
                   plan.initial_peaks.tf);
  s += fmt::format("  linear scaling ({}): lambda1 {:.6f}, lambda2 {:.6f}, lambda {:.6f} -> tf {:.4f} s\n",
                   to_string(plan.linear.variant), plan.linear.lambda1, plan.linear.lambda2,
                   plan.linear.lambda, plan.scaled.duration());
  if (plan.speed_fit) {
    const auto& best = plan.speed_fit->best();
    s += fmt::format("  speed fit: {} iterations, selected {} (error norm {:.6f}, lambda norm {:.6f})\n",
                     plan.speed_fit->history.size() - 1, best.iteration, best.error_norm,
                     best.lambda_norm);
  } else {
    s += "  speed fit: none (no speed_profile)\n";
  }
  s += fmt::format("  final tf {:.4f} s\n", plan.final_peaks.tf);
  s += ratio_line("velocity", plan.final_peaks.max_velocity, lim.velocity, "rad/s");
  s += ratio_line("acceleration", plan.final_peaks.max_acceleration, lim.acceleration, "rad/s^2");
  const Vec2 tau = max_abs_torque(samples);
  s += fmt::format("  torque        joint 1 {:.3f} N m, joint 2 {:.3f} N m (peak over samples)\n",
                   tau[0], tau[1]);
  s += fmt::format("  limits {}\n", plan.limits_ok ? "hold" : "EXCEEDED (the speed fit does not re-impose them)");
  std::fputs(s.c_str(), out);
}

void print_paper_comparison(std::FILE* out, int knot_count, const Plan& plan) {
  const auto paper = io::paper_reported(knot_count);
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

void print_plan_summary(std::FILE* out, const OptimalPlan& plan) {
  const auto& lim = plan.input.limits;
  std::string s;
  s += fmt::format("twolink plan (optimal): {} knots, {} grid points, {} refinement rounds\n",
                   plan.input.knots.size(), plan.law.s.size(), plan.refinements);
  s += fmt::format("  tf {:.4f} s (time-optimal along the fixed path)\n", plan.duration);
  s += ratio_line("velocity", plan.max_velocity, lim.velocity, "rad/s");
  s += ratio_line("acceleration", plan.max_acceleration, lim.acceleration, "rad/s^2");
  if (lim.torque)
    s += ratio_line("torque", plan.max_torque, *lim.torque, "N m");
  else
    s += fmt::format("  torque        joint 1 {:.3f} N m, joint 2 {:.3f} N m (no torque limits)\n",
                     plan.max_torque[0], plan.max_torque[1]);
  if (plan.knot_speed_error) {
    s += fmt::format("  profile: error norm at knots {:.3g}, tip speed at most {:.2g} m/s above it\n",
                     plan.knot_speed_error->error_norm, std::max(0.0, plan.max_profile_excess));
    if (plan.profile_shortfalls.empty())
      s += "  profile followed everywhere (within 0.001 m/s)\n";
    for (const auto& f : plan.profile_shortfalls)
      s += fmt::format("  limits keep the tip below the profile on knots {}-{} (t {:.2f}-{:.2f} s), by up to {:.4f} m/s\n",
                       f.knot_from, f.knot_to, f.t_from, f.t_to, f.max_deficit);
  }
  s += fmt::format("  limits {}\n", plan.limits_ok ? "hold" : "EXCEEDED");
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
    return fmt::format("{:.4f}, {:.4f}", r.velocity_ratio[0], r.velocity_ratio[1]); });
  line("max |phi''| / AL (joint 1, 2)", [](const auto& r) {
    return fmt::format("{:.4f}, {:.4f}", r.acceleration_ratio[0], r.acceleration_ratio[1]); });
  line("max |tau| [N m]", [](const auto& r) {
    return fmt::format("{:.1f}, {:.1f}", r.max_torque[0], r.max_torque[1]); });
  line("error norm at knots", [](const auto& r) { return cell(r.error_norm, "{:.3g}"); });
  line("max |v - profile|, 1 kHz [m/s]",
       [](const auto& r) { return cell(r.max_profile_deviation, "{:.4f}"); });
  line("max tip path deviation [mm]",
       [](const auto& r) { return fmt::format("{:.4f}", 1e3 * r.max_path_deviation); });
  line("planning time [us]", [](const auto& r) { return fmt::format("{:.0f}", r.planning_time_us); });
  std::fputs(s.c_str(), out);
}

}  // namespace

void print_method_comparisons(std::FILE* out) {
  auto paper = io::paper_example_config(61).plan;
  std::vector<io::MethodMetrics> rows{io::measure_paper_method(paper)};
  paper.linear_scaling = LinearScalingVariant::tight;
  rows.push_back(io::measure_paper_method(paper));
  rows.push_back(io::measure_optimal_method(paper));
  print_comparison(out, "Paper example, N = 61, with its profile: paper vs optimal", rows);

  auto h = io::path_h_input(61);
  h.linear_scaling = LinearScalingVariant::paper;
  rows = {io::measure_paper_method(h)};
  h.linear_scaling = LinearScalingVariant::tight;
  rows.push_back(io::measure_paper_method(h));
  rows.push_back(io::measure_optimal_method(h));
  print_comparison(out, fmt::format("Path H, N = 61, no profile (lower bound {:.4f} s)",
                                    io::path_h_lower_bound()),
                   rows);
  std::fputs("  (tip path deviation: of the executed path from the method's planned one; the\n"
             "   paper method's retiming moves the spline between knots, the optimal one's cannot)\n",
             out);
}

}  // namespace twolink::app
