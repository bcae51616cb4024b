#include "report_json.hpp"

#include <twolink/io/simulation_io.hpp>

#include "config_reader.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using detail::Reader;

/// Default PD bandwidth [rad/s]: well below a 1 kHz rate, above a plan's motion.
constexpr double kDefaultBandwidth = 30.0;
/// Default controller rate [Hz].
constexpr double kDefaultRate = 1000.0;

bool flag(const Reader& r, const YAML::Node& node, const std::string& item) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    r.fail(node, item, "must be true or false");
  return value;
}

}  // namespace

SimulationOptions simulation_options(const ArmParams& planned_arm,
                                     const std::optional<Vec2>& torque_limit, double duration,
                                     const Vec2& start, const Overrides& assignments) {
  YAML::Node root(YAML::NodeType::Map);
  for (std::string a : assignments) {
    if (a.rfind("simulate.", 0) == 0) a = a.substr(9);
    detail::apply_override(root, a);
  }
  const Reader r("--set");
  r.only_keys(root, "simulate",
              {"arm", "rate", "bandwidth", "kp", "kd", "feedforward", "encoder_resolution"});
  SimulationOptions o;
  o.planned_arm = planned_arm;
  o.real_arm = planned_arm;
  o.duration = duration;
  o.torque_limit = torque_limit;
  o.rate = kDefaultRate;
  if (const auto arm = root["arm"]) {
    r.require_map(arm, "simulate.arm");
    r.only_keys(arm, "simulate.arm",
                {"l1", "l2", "lc1", "lc2", "m1", "m2", "ma", "mb", "I1", "I2", "g"});
    ArmParams& a = o.real_arm;
    const std::pair<const char*, double*> fields[] = {
        {"l1", &a.l1}, {"l2", &a.l2}, {"lc1", &a.lc1}, {"lc2", &a.lc2},
        {"m1", &a.m1}, {"m2", &a.m2}, {"ma", &a.ma},   {"mb", &a.mb},
        {"I1", &a.I1}, {"I2", &a.I2}, {"g", &a.g}};
    for (const auto& [key, target] : fields)
      if (arm[key]) *target = r.number(arm[key], std::string("simulate.arm.") + key);
  }
  if (root["rate"]) o.rate = r.number(root["rate"], "simulate.rate");
  if (root["feedforward"]) o.feedforward = flag(r, root["feedforward"], "simulate.feedforward");
  if (root["encoder_resolution"])
    o.encoder_resolution = r.number(root["encoder_resolution"], "simulate.encoder_resolution");
  const bool gains = root["kp"] || root["kd"];
  if (gains && root["bandwidth"])
    r.fail(root, "simulate", "takes bandwidth or kp and kd, not both");
  if (gains) {
    if (!root["kp"] || !root["kd"]) r.fail(root, "simulate", "needs both kp and kd");
    o.gains.kp = r.vec2(root["kp"], "simulate.kp");
    o.gains.kd = r.vec2(root["kd"], "simulate.kd");
  } else {
    const double w =
        root["bandwidth"] ? r.number(root["bandwidth"], "simulate.bandwidth") : kDefaultBandwidth;
    o.gains = critically_damped_gains(planned_arm, start, w);
  }
  return o;
}

std::string simulation_csv(const SimulationResult& result) {
  std::string csv = std::string(kSimulationCsvHeader) + "\n";
  for (const auto& s : result.samples)
    csv +=
        fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.phi[0], s.phi[1],
                    s.dphi[0], s.dphi[1], s.tau_cmd[0], s.tau_cmd[1], s.tau_applied[0],
                    s.tau_applied[1], s.tip[0], s.tip[1], s.path_distance, s.error[0], s.error[1]);
  return csv;
}

std::string simulation_json(const SimulationResult& result, const SimulationOptions& o) {
  using nlohmann::json;
  const auto pair = [](const Vec2& v) { return json::array({v[0], v[1]}); };
  const ArmParams& a = o.real_arm;
  json j;
  j["max_path_distance"] = result.max_path_distance;
  j["max_tip_error"] = result.max_tip_error;
  j["max_joint_error"] = pair(result.max_joint_error);
  j["saturated_cycles"] = result.saturated_cycles;
  j["cycles"] = result.cycles;
  j["final_error"] = pair(result.final_error);
  j["final_tip_error"] = result.final_tip_error;
  j["simulate"] = {{"arm", detail::arm_json(a)},
                   {"rate", o.rate},
                   {"kp", pair(o.gains.kp)},
                   {"kd", pair(o.gains.kd)},
                   {"feedforward", o.feedforward},
                   {"encoder_resolution", o.encoder_resolution},
                   {"torque_limit", o.torque_limit ? pair(*o.torque_limit) : json(nullptr)},
                   {"duration", o.duration}};
  return j.dump(2) + "\n";
}

}  // namespace twolink::io
