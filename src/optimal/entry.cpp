// The time-optimal method in the method table: its limits, its options in the
// configuration (the `optimal:` mapping), its report and its profile.
#include <twolink/optimal.hpp>
#include <twolink/result.hpp>

#include "methods.hpp"
#include "optimal/solution.hpp"

#include <algorithm>
#include <cstdio>

namespace twolink::detail {

namespace {

using Object = ReportValue::Object;

std::string fixed(double v, int digits = 4) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

std::string general(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::vector<std::string> report_lines(const Result& r, const OptimalDetails& d) {
  std::vector<std::string> lines;
  lines.push_back("twolink plan (optimal): " + std::to_string(r.problem.knots.size()) + " knots, " +
                  std::to_string(r.motion.law.s.size()) + " grid points, " +
                  std::to_string(d.refinements) + " refinement rounds");
  if (d.jerk)
    lines.push_back("  tf " + fixed(r.duration) + " s (time-optimal jerk-limited; " +
                    fixed(d.jerk->jerk_free_duration) + " s without jerk limits; " +
                    std::to_string(d.jerk->stages) + " stages, " +
                    std::to_string(d.jerk->iterations) + " solver iterations; " + d.jerk->solver +
                    ", " + fixed(d.jerk->solve_time_s, 3) + " s)");
  else
    lines.push_back("  tf " + fixed(r.duration) + " s (time-optimal along the fixed path)");
  if (r.knot_speed_error) {
    lines.push_back("  profile: error norm at knots " + general(r.knot_speed_error->error_norm, 3) +
                    ", tip speed at most " + general(std::max(0.0, d.max_profile_excess), 2) +
                    " m/s above it");
    if (d.profile_shortfalls.empty())
      lines.emplace_back("  profile followed everywhere (within 0.001 m/s)");
    for (const auto& f : d.profile_shortfalls)
      lines.push_back("  limits keep the tip below the profile on knots " +
                      std::to_string(f.knot_from) + "-" + std::to_string(f.knot_to) + " (t " +
                      fixed(f.t_from, 2) + "-" + fixed(f.t_to, 2) + " s), by up to " +
                      fixed(f.max_deficit) + " m/s");
  }
  return lines;
}

MethodReport report(const Result& r, double) {
  MethodReport out;
  // The paper method's stages do not exist here.
  out.summary = {{"initial", {}}, {"linear_scaling", {}}, {"speed_fit", {}}};
  out.figures = {
      {"initial", {}}, {"scaled", {}}, {"speed_fit", {}}, {"final_label", "time-optimal"}};
  const auto* d = r.details_as<OptimalDetails>();
  if (d == nullptr) return out;
  Object optimal{{"grid_points", r.motion.law.s.size()},
                 {"refinements", d->refinements},
                 {"path_parameter", "tip chord length [m]"}};
  if (d->jerk)
    optimal.emplace_back("jerk",
                         Object{{"jerk_free_tf", d->jerk->jerk_free_duration},
                                {"iterations", d->jerk->iterations},
                                {"solver", d->jerk->solver},
                                {"interior_point_iterations", d->jerk->interior_point_iterations},
                                {"ipopt_iterations", d->jerk->ipopt_iterations},
                                {"solve_time_s", d->jerk->solve_time_s},
                                {"converged", d->jerk->converged},
                                {"solver_message", d->jerk->solver_message}});
  out.summary.emplace_back("optimal", std::move(optimal));
  out.final = {{"limit_ratio", d->limit_ratio}};
  if (r.problem.profile) {
    ReportValue::Array shortfalls;
    for (const auto& f : d->profile_shortfalls)
      shortfalls.emplace_back(Object{{"s_from", f.s_from},
                                     {"s_to", f.s_to},
                                     {"t_from", f.t_from},
                                     {"t_to", f.t_to},
                                     {"knot_from", f.knot_from},
                                     {"knot_to", f.knot_to},
                                     {"max_deficit", f.max_deficit}});
    out.final.emplace_back("max_profile_excess", d->max_profile_excess);
    out.final.emplace_back("profile_shortfalls", std::move(shortfalls));
  } else {
    out.final.emplace_back("max_profile_excess", ReportValue{});
    out.final.emplace_back("profile_shortfalls", ReportValue{});
  }
  if (r.has_motion()) out.lines = report_lines(r, *d);
  return out;
}

void read_options(const OptionReader& in, MethodOptions& options) {
  if (!in.has("optimal")) return;
  in.only_keys("optimal", {"min_stages", "refine_factor", "max_refinements", "jerk"});
  OptimalOptions& o = options.optimal;
  if (in.has("optimal.jerk")) {
    in.only_keys("optimal.jerk", {"time_limit"});
    if (in.has("optimal.jerk.time_limit")) o.jerk.time_limit = in.number("optimal.jerk.time_limit");
  }
  if (in.has("optimal.min_stages")) o.min_stages = in.integer("optimal.min_stages");
  if (in.has("optimal.refine_factor")) o.refine_factor = in.integer("optimal.refine_factor");
  if (in.has("optimal.max_refinements")) o.max_refinements = in.integer("optimal.max_refinements");
}

ReportValue report_options(const MethodOptions& options) {
  const OptimalOptions& o = options.optimal;
  return Object{{"min_stages", o.min_stages},
                {"refine_factor", o.refine_factor},
                {"max_refinements", o.max_refinements}};
}

// The profile as the optimal method bounds the tip speed: by tip arc length.
double profile_speed(const Result& r, double t) {
  return profile_bound(r.motion.law.s, *r.details_as<OptimalDetails>(), *r.problem.profile,
                       r.motion.law.at(t).s);
}

}  // namespace

MethodEntry optimal_method_entry() {
  MethodEntry e;
  e.method = Method::optimal;
  e.summary = "time-optimal along the fixed path (TOPP-RA), jerk-limited with limits.jerk";
  using L = LimitHandling;
  // velocity, acceleration, jerk, torque, position, speed_limit, speed_profile,
  // moving_obstacles
  e.limits = {L::imposes, L::imposes, L::imposes, L::imposes,
              L::imposes, L::imposes, L::imposes, L::imposes};
  e.moving_ends = true;
  e.plan = [](const Problem& problem, const MethodOptions& options, MethodWorkspace* ws,
              Result& result) {
    // The jerk-limited solve plans a time law of its own, blind to the obstacles.
    if (problem.limits.jerk && problem.cell && problem.cell->has_moving())
      throw InputError("method 'optimal' with limits.jerk (the jerk-limited solve) cannot honour "
                       "moving obstacles: obstacle '" +
                       first_moving(*problem.cell) + "' moves; remove limits.jerk or its motion");
    plan_optimal(problem, options.optimal, static_cast<OptimalMethodWorkspace&>(*ws), result);
  };
  e.plan_path = plan_optimal_path;
  e.make_workspace = [] { return std::make_unique<OptimalMethodWorkspace>(); };
  e.validate_options = [](const MethodOptions& options) { validate(options.optimal); };
  e.option_keys = {"optimal"};
  e.read_options = read_options;
  e.report_options = report_options;
  e.report = report;
  e.profile_speed = profile_speed;
  return e;
}

}  // namespace twolink::detail
