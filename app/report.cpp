#include "report.hpp"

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

}  // namespace twolink::app
