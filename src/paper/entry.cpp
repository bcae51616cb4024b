// The paper's method in the method table: its limits, its options in the
// configuration (tf, linear_scaling, speed_fit), its report and its profile.
#include <twolink/dynamics.hpp>
#include <twolink/paper_method.hpp>
#include <twolink/profile.hpp>
#include <twolink/result.hpp>

#include "check.hpp"
#include "methods.hpp"

#include <algorithm>
#include <cstdio>

namespace twolink::detail {

namespace {

using Object = ReportValue::Object;

// Four decimals as the CLI report prints them (the core has no formatting library).
std::string fixed(double v, int digits = 4) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

ReportValue pair(const Vec2& v) { return ReportValue::Array{v[0], v[1]}; }

ReportValue peaks(const TrajectoryPeaks& p) {
  return Object{{"tf", p.tf},
                {"max_velocity", pair(p.max_velocity)},
                {"max_acceleration", pair(p.max_acceleration)}};
}

std::vector<double> from_zero(const std::vector<double>& times) {
  std::vector<double> out(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) out[i] = times[i] - times.front();
  return out;
}

// initial_trajectory.csv: the evenly timed splines before scaling, at the output rate.
ReportTable initial_trajectory(const ArmParams& arm, const JointTrajectory& traj, double rate) {
  ReportTable table{
      "initial_trajectory.csv", "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,y,z,speed,tau1,tau2", {}};
  const double t0 = traj.knot_times().front();
  for (double t : sample_times(traj.duration(), rate)) {
    const Vec2 phi = traj.position(t0 + t), dphi = traj.velocity(t0 + t);
    const Vec2 ddphi = traj.acceleration(t0 + t);
    const Vec2 tip = forward_kinematics(arm, phi);
    const Vec2 tau = inverse_dynamics(arm, phi, dphi, ddphi);
    table.rows.push_back({t, phi[0], phi[1], dphi[0], dphi[1], ddphi[0], ddphi[1], tip[0], tip[1],
                          tip_velocity(arm, phi, dphi).norm(), tau[0], tau[1]});
  }
  return table;
}

// iteration_knots.csv: the tip speed at the knots of every speed-fit iteration.
ReportTable iteration_knots(const Problem& problem, const PaperDetails& d) {
  ReportTable table{"iteration_knots.csv", "iteration,knot,t,speed,profile_speed,error", {}};
  if (!d.speed_fit || !problem.profile) return table;
  const SpeedFitResult& fit = *d.speed_fit;
  for (const auto& it : fit.history) {
    // The fit kept each iteration's knot speeds: only the profile side is new.
    const auto times = fit.knot_times(it.iteration);
    const KnotSpeedError e =
        knot_speed_error(fit.knot_speeds(it.iteration), times, *problem.profile);
    for (std::size_t i = 0; i < times.size(); ++i)
      table.rows.push_back({static_cast<double>(it.iteration), static_cast<double>(i + 1),
                            times[i] - times.front(), e.speed[i], e.profile_speed[i], e.error[i]});
  }
  return table;
}

std::vector<std::string> report_lines(const Result& r, const PaperDetails& d) {
  std::vector<std::string> lines;
  lines.push_back("twolink plan: " + std::to_string(r.problem.knots.size()) +
                  " knots, initial tf " + fixed(d.initial_peaks.tf) + " s" +
                  (d.options.tf ? "" : " (tf auto)"));
  lines.push_back("  linear scaling (" + std::string(to_string(d.linear.variant)) + "): lambda1 " +
                  fixed(d.linear.lambda1, 6) + ", lambda2 " + fixed(d.linear.lambda2, 6) +
                  (r.problem.speed_limit ? ", lambda3 " + fixed(d.linear.lambda3, 6) : "") +
                  ", lambda " + fixed(d.linear.lambda, 6) + " -> tf " + fixed(d.scaled.duration()) +
                  " s");
  if (d.speed_fit) {
    const auto& best = d.speed_fit->best();
    lines.push_back("  speed fit: " + std::to_string(d.speed_fit->history.size() - 1) +
                    " iterations, selected " + std::to_string(best.iteration) + " (error norm " +
                    fixed(best.error_norm, 6) + ", lambda norm " + fixed(best.lambda_norm, 6) +
                    ")");
  } else {
    lines.emplace_back("  speed fit: none (no speed_profile)");
  }
  if (d.limit_rescale > 1.0)
    lines.push_back("  the speed fit broke a limit: rescaled by " + fixed(d.limit_rescale, 6) +
                    " (tf " + fixed(d.fitted_peaks.tf) + " -> " + fixed(d.final_peaks.tf) + " s)");
  lines.push_back("  final tf " + fixed(r.duration) + " s");
  return lines;
}

MethodReport report(const Result& r, double rate) {
  MethodReport out;
  const auto* d = r.details_as<PaperDetails>();
  if (d == nullptr || !r.has_motion()) return out;
  out.summary = {{"initial", peaks(d->initial_peaks)},
                 {"linear_scaling", Object{{"variant", std::string(to_string(d->linear.variant))},
                                           {"lambda1", d->linear.lambda1},
                                           {"lambda2", d->linear.lambda2},
                                           {"lambda3", d->linear.lambda3},
                                           {"lambda", d->linear.lambda},
                                           {"tf", d->scaled.duration()}}}};
  ReportValue speed_fit;
  ReportValue figure_fit;
  if (d->speed_fit) {
    ReportValue::Array history;
    for (const auto& it : d->speed_fit->history)
      history.emplace_back(Object{{"iteration", it.iteration},
                                  {"tf", it.tf},
                                  {"error_norm", it.error_norm},
                                  {"lambda_norm", it.lambda_norm}});
    speed_fit = Object{{"history", history}, {"best_iteration", d->speed_fit->best_iteration}};
    const auto& o = d->options.speed_fit;
    figure_fit = Object{{"iterations", d->speed_fit->history.size()},
                        {"best_iteration", d->speed_fit->best_iteration},
                        {"first_clamp", ReportValue::Array{o.first_clamp[0], o.first_clamp[1]}},
                        {"clamp", ReportValue::Array{o.clamp[0], o.clamp[1]}},
                        {"plateau", o.plateau}};
  }
  out.summary.emplace_back("speed_fit", speed_fit);
  out.final = {{"limit_rescale", d->limit_rescale}};

  const auto initial_times = from_zero(d->initial.knot_times());
  out.figures = {{"initial", Object{{"tf", d->initial.duration()},
                                    {"knot_times", ReportValue::numbers(initial_times)}}},
                 {"scaled", Object{{"tf", d->scaled.duration()}, {"lambda", d->linear.lambda}}},
                 {"speed_fit", figure_fit}};
  if (r.problem.profile) {
    ReportValue::Array breakpoints;
    for (const auto& bp : r.problem.profile->breakpoints) {
      const auto k = static_cast<std::size_t>(bp.knot - 1);
      breakpoints.emplace_back(Object{{"knot", bp.knot},
                                      {"speed", bp.speed},
                                      {"t_final", r.knot_times[k]},
                                      {"t_initial", initial_times[k]}});
    }
    out.figures.emplace_back("profile", Object{{"breakpoints", breakpoints}});
  }
  out.lines = report_lines(r, *d);

  ReportTable iterations{"iterations.csv", "iteration,tf,error_norm,lambda_norm", {}};
  if (d->speed_fit)
    for (const auto& it : d->speed_fit->history)
      iterations.rows.push_back(
          {static_cast<double>(it.iteration), it.tf, it.error_norm, it.lambda_norm});
  out.tables.push_back(std::move(iterations));
  out.tables.push_back(initial_trajectory(r.problem.arm, d->initial, rate));
  out.tables.push_back(iteration_knots(r.problem, *d));
  // Retiming the knots moves the spline between them: the initial one is the plan.
  out.planned_path = {d->initial.joint(0), d->initial.joint(1)};
  return out;
}

void read_options(const OptionReader& in, MethodOptions& options) {
  PaperOptions& paper = options.paper;
  // tf absent or `auto`: the initial spline is scaled to meet the binding limit.
  if (in.has("tf")) {
    if (in.is_word("tf", "auto"))
      paper.tf.reset();
    else
      paper.tf = in.number("tf");
  }
  if (in.has("linear_scaling")) {
    const std::string v = in.text("linear_scaling");
    if (v == "paper")
      paper.linear_scaling = LinearScalingVariant::paper;
    else if (v == "tight")
      paper.linear_scaling = LinearScalingVariant::tight;
    else
      in.fail("linear_scaling", "must be 'tight' or 'paper', got '" + v + "'");
  }
  if (in.has("speed_fit")) {
    in.only_keys("speed_fit", {"iterations", "first_clamp", "clamp", "plateau", "enforce_limits"});
    SpeedFitOptions& o = paper.speed_fit;
    if (in.has("speed_fit.iterations")) o.iterations = in.integer("speed_fit.iterations");
    if (in.has("speed_fit.first_clamp")) {
      const auto v = in.numbers("speed_fit.first_clamp", 2);
      o.first_clamp = {v[0], v[1]};
    }
    if (in.has("speed_fit.clamp")) {
      const auto v = in.numbers("speed_fit.clamp", 2);
      o.clamp = {v[0], v[1]};
    }
    if (in.has("speed_fit.plateau")) o.plateau = in.number("speed_fit.plateau");
    if (in.has("speed_fit.enforce_limits"))
      paper.enforce_limits = in.flag("speed_fit.enforce_limits");
  }
}

ReportValue report_options(const MethodOptions& options) {
  const PaperOptions& p = options.paper;
  const SpeedFitOptions& f = p.speed_fit;
  return Object{
      {"tf", p.tf ? ReportValue(*p.tf) : ReportValue("auto")},
      {"linear_scaling", std::string(to_string(p.linear_scaling))},
      {"speed_fit", Object{{"iterations", f.iterations},
                           {"first_clamp", ReportValue::Array{f.first_clamp[0], f.first_clamp[1]}},
                           {"clamp", ReportValue::Array{f.clamp[0], f.clamp[1]}},
                           {"plateau", f.plateau},
                           {"enforce_limits", p.enforce_limits}}}};
}

// The profile as the speed fit follows it: by time, between the knot times.
double profile_speed(const Result& r, double t) {
  const auto& times = r.motion.path[0].x();
  return twolink::profile_speed(*r.problem.profile, times, times.front() + t);
}

}  // namespace

MethodEntry paper_method_entry() {
  MethodEntry e;
  e.method = Method::paper;
  e.summary = "the paper's two phases: linear time scaling, then the iterative speed fit";
  using L = LimitHandling;
  // velocity, acceleration, jerk, torque, position, speed_limit, speed_profile,
  // moving_obstacles
  e.limits = {L::imposes, L::imposes, L::reports, L::reports,
              L::imposes, L::imposes, L::follows, L::refuses};
  e.plan = [](const Problem& problem, const MethodOptions& options, MethodWorkspace* ws,
              Result& result) {
    plan_paper(problem, options.paper, static_cast<PaperWorkspace&>(*ws), result);
  };
  e.make_workspace = [] { return std::make_unique<PaperWorkspace>(); };
  e.validate_options = [](const MethodOptions& options) { validate(options.paper); };
  e.option_keys = {"tf", "linear_scaling", "speed_fit"};
  e.read_options = read_options;
  e.report_options = report_options;
  e.report = report;
  e.profile_speed = profile_speed;
  return e;
}

}  // namespace twolink::detail
