#include "plan_writer.hpp"

#include <twolink/path.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace twolink::io {

namespace {

using nlohmann::json;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

json peaks(const TrajectoryPeaks& p) {
  return {{"tf", p.tf},
          {"max_velocity", pair(p.max_velocity)},
          {"max_acceleration", pair(p.max_acceleration)}};
}

// Empty field for "no value", the shortest round-trip form otherwise.
std::string field(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

std::string summary_json(const Plan& plan, const std::vector<Sample>& samples, double rate) {
  const auto& in = plan.input;
  json s;
  s["twolink_version"] = kVersion;
  s["method"] = "paper";
  s["knot_count"] = in.knots.size();
  s["path_length"] = polyline_length(in.knots);
  s["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  s["limits"] = {{"velocity", pair(in.limits.velocity)},
                 {"acceleration", pair(in.limits.acceleration)}};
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
  final_["max_torque"] = pair(max_abs_torque(samples));
  s["final"] = final_;
  s["output"] = {{"rate", rate}, {"samples", samples.size()}};
  return s.dump(2) + "\n";
}

void write_plan_files(const std::filesystem::path& dir, const Plan& plan,
                      const std::vector<Sample>& samples, double rate) {
  write_text(dir / "summary.json", summary_json(plan, samples, rate));

  std::string csv = std::string(kTrajectoryHeader) + "\n";
  for (const auto& s : samples)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.phi[0], s.phi[1],
                       s.dphi[0], s.dphi[1], s.ddphi[0], s.ddphi[1], s.tip[0], s.tip[1], s.speed,
                       field(s.profile_speed), s.tau[0], s.tau[1]);
  write_text(dir / "trajectory.csv", csv);

  const auto& times = plan.final.knot_times();
  const auto& err = plan.final_speed_error;
  csv = std::string(kKnotsHeader) + "\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Vec2& knot = plan.input.knots[i];
    const Vec2& phi = plan.knot_angles[i];
    const Vec2 dphi{plan.final.joint(0).knot_slopes()[i], plan.final.joint(1).knot_slopes()[i]};
    const double speed = tip_velocity(plan.input.arm, phi, dphi).norm();
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", i + 1, times[i], knot[0], knot[1],
                       phi[0], phi[1], dphi[0], dphi[1], speed,
                       field(err ? std::optional(err->profile_speed[i]) : std::nullopt),
                       field(err ? std::optional(err->error[i]) : std::nullopt));
  }
  write_text(dir / "knots.csv", csv);

  csv = std::string(kIterationsHeader) + "\n";
  if (plan.speed_fit)
    for (const auto& it : plan.speed_fit->history)
      csv += fmt::format("{},{},{},{}\n", it.iteration, it.tf, it.error_norm, it.lambda_norm);
  write_text(dir / "iterations.csv", csv);
}

}  // namespace twolink::io
