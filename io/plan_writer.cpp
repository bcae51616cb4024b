#include "plan_writer.hpp"

#include "atomic_dir.hpp"
#include "figure_data.hpp"

#include <twolink/path.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using nlohmann::json;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

json peaks(const TrajectoryPeaks& p) {
  return {{"tf", p.tf},
          {"max_velocity", pair(p.max_velocity)},
          {"max_acceleration", pair(p.max_acceleration)}};
}

json limits_json(const JointLimits& limits) {
  json j = {{"velocity", pair(limits.velocity)}, {"acceleration", pair(limits.acceleration)}};
  j["torque"] = limits.torque ? pair(*limits.torque) : json(nullptr);
  return j;
}

// Keys every summary starts with, whatever the method.
json summary_head(const PlanInput& in, const char* method) {
  json s;
  s["twolink_version"] = kVersion;
  s["method"] = method;
  s["knot_count"] = in.knots.size();
  s["path_length"] = polyline_length(in.knots);
  s["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  s["limits"] = limits_json(in.limits);
  return s;
}

// Empty field for "no value", the shortest round-trip form otherwise.
std::string field(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

std::string trajectory_csv(const std::vector<Sample>& samples) {
  std::string csv = std::string(kTrajectoryHeader) + "\n";
  for (const auto& s : samples)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.phi[0], s.phi[1],
                       s.dphi[0], s.dphi[1], s.ddphi[0], s.ddphi[1], s.tip[0], s.tip[1], s.speed,
                       field(s.profile_speed), s.tau[0], s.tau[1]);
  return csv;
}

std::string knot_row(std::size_t i, double t, const Vec2& knot, const Vec2& phi, const Vec2& dphi,
                     double speed, const std::optional<KnotSpeedError>& err) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", i + 1, t, knot[0], knot[1], phi[0],
                     phi[1], dphi[0], dphi[1], speed,
                     field(err ? std::optional(err->profile_speed[i]) : std::nullopt),
                     field(err ? std::optional(err->error[i]) : std::nullopt));
}

}  // namespace

std::string summary_json(const Plan& plan, const std::vector<Sample>& samples, double rate) {
  const auto& in = plan.input;
  json s = summary_head(in, "paper");
  s["initial"] = peaks(plan.initial_peaks);
  s["linear_scaling"] = {{"variant", std::string(to_string(plan.linear.variant))},
                         {"lambda1", plan.linear.lambda1},
                         {"lambda2", plan.linear.lambda2},
                         {"lambda", plan.linear.lambda},
                         {"tf", plan.scaled.duration()}};
  if (plan.speed_fit) {
    json history = json::array();
    for (const auto& it : plan.speed_fit->history)
      history.push_back({{"iteration", it.iteration},
                         {"tf", it.tf},
                         {"error_norm", it.error_norm},
                         {"lambda_norm", it.lambda_norm}});
    s["speed_fit"] = {{"history", history}, {"best_iteration", plan.speed_fit->best_iteration}};
  } else {
    s["speed_fit"] = nullptr;
  }
  json final_ = peaks(plan.final_peaks);
  final_["knot_times"] = plan.final.knot_times();
  final_["limits_ok"] = plan.limits_ok;
  final_["error_norm"] =
      plan.final_speed_error ? json(plan.final_speed_error->error_norm) : json(nullptr);
  const Vec2 torque = max_abs_torque(samples);
  final_["max_torque"] = pair(torque);
  // The paper's method does not use torque limits; it reports whether they hold.
  if (in.limits.torque)
    final_["torque_limits_ok"] =
        (torque.array() <= in.limits.torque->array() * (1.0 + kLimitCheckTolerance)).all();
  s["final"] = final_;
  s["output"] = {{"rate", rate}, {"samples", samples.size()}};
  return s.dump(2) + "\n";
}

void write_plan_files(const std::filesystem::path& dir, const Plan& plan,
                      const std::vector<Sample>& samples, double rate) {
  write_text(dir / "summary.json", summary_json(plan, samples, rate));
  write_text(dir / "trajectory.csv", trajectory_csv(samples));

  const auto& times = plan.final.knot_times();
  std::string csv = std::string(kKnotsHeader) + "\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Vec2& phi = plan.knot_angles[i];
    const Vec2 dphi{plan.final.joint(0).knot_slopes()[i], plan.final.joint(1).knot_slopes()[i]};
    csv += knot_row(i, times[i], plan.input.knots[i], phi, dphi,
                    tip_velocity(plan.input.arm, phi, dphi).norm(), plan.final_speed_error);
  }
  write_text(dir / "knots.csv", csv);

  csv = std::string(kIterationsHeader) + "\n";
  if (plan.speed_fit)
    for (const auto& it : plan.speed_fit->history)
      csv += fmt::format("{},{},{},{}\n", it.iteration, it.tf, it.error_norm, it.lambda_norm);
  write_text(dir / "iterations.csv", csv);
  // What `twolink plot` needs beyond these: the initial trajectory, every
  // iteration's knots, and plan.json.
  write_figure_data(dir, plan, rate);
}

std::string summary_json(const OptimalPlan& plan, double rate, std::size_t sample_count) {
  const auto& in = plan.input;
  json s = summary_head(in, "optimal");
  // The paper method's stages do not exist here.
  s["initial"] = nullptr;
  s["linear_scaling"] = nullptr;
  s["speed_fit"] = nullptr;
  json final_ = {{"tf", plan.duration},
                 {"knot_times", plan.knot_times},
                 {"max_velocity", pair(plan.max_velocity)},
                 {"max_acceleration", pair(plan.max_acceleration)},
                 {"max_torque", pair(plan.max_torque)},
                 {"limit_ratio", plan.limit_ratio},
                 {"limits_ok", plan.limits_ok}};
  final_["error_norm"] =
      plan.knot_speed_error ? json(plan.knot_speed_error->error_norm) : json(nullptr);
  if (in.profile) {
    final_["max_profile_excess"] = plan.max_profile_excess;
    json shortfalls = json::array();
    for (const auto& f : plan.profile_shortfalls)
      shortfalls.push_back({{"s_from", f.s_from}, {"s_to", f.s_to}, {"t_from", f.t_from},
                            {"t_to", f.t_to}, {"knot_from", f.knot_from}, {"knot_to", f.knot_to},
                            {"max_deficit", f.max_deficit}});
    final_["profile_shortfalls"] = shortfalls;
  } else {
    final_["max_profile_excess"] = nullptr;
    final_["profile_shortfalls"] = nullptr;
  }
  s["final"] = final_;
  s["optimal"] = {{"grid_points", plan.law.s.size()},
                  {"refinements", plan.refinements},
                  {"path_parameter", "tip chord length [m]"}};
  s["output"] = {{"rate", rate}, {"samples", sample_count}};
  return s.dump(2) + "\n";
}

void write_plan_files(const std::filesystem::path& dir, const OptimalPlan& plan,
                      const std::vector<Sample>& samples, double rate) {
  write_text(dir / "summary.json", summary_json(plan, rate, samples.size()));
  write_text(dir / "trajectory.csv", trajectory_csv(samples));

  std::string csv = std::string(kKnotsHeader) + "\n";
  for (std::size_t i = 0; i < plan.knot_times.size(); ++i) {
    const double t = plan.knot_times[i];
    csv += knot_row(i, t, plan.input.knots[i], plan.knot_angles[i], plan.velocity(t),
                    plan.tip_speed(t), plan.knot_speed_error);
  }
  write_text(dir / "knots.csv", csv);
  write_text(dir / "iterations.csv", std::string(kIterationsHeader) + "\n");

  csv = std::string(kWaypointsHeader) + "\n";
  for (const auto& w : plan.waypoints)
    csv += fmt::format("{},{},{},{},{},{},{}\n", w.t, w.phi[0], w.phi[1], w.dphi[0], w.dphi[1],
                       w.ddphi[0], w.ddphi[1]);
  write_text(dir / "waypoints.csv", csv);
  write_figure_data(dir, plan, rate);
}

}  // namespace twolink::io
