#include "report_json.hpp"

#include <twolink/io/plan_check.hpp>

#include "config_reader.hpp"

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/plan_folder.hpp>

#include <twolink/arm.hpp>
#include <twolink/dynamics.hpp>
#include <twolink/optimal.hpp>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using detail::Reader;
namespace pf = plan_folder;

YAML::Node pair_node(const Vec2& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(v[0]);
  n.push_back(v[1]);
  return n;
}

// The planned arm and limits as YAML, so that `--set` changes them as it does a
// configuration.
YAML::Node planned_node(const PlannedMotion& m) {
  YAML::Node root(YAML::NodeType::Map);
  const ArmParams& a = m.arm;
  const std::pair<const char*, double> arm[] = {
      {"l1", a.l1}, {"l2", a.l2}, {"lc1", a.lc1}, {"lc2", a.lc2}, {"m1", a.m1}, {"m2", a.m2},
      {"ma", a.ma}, {"mb", a.mb}, {"I1", a.I1},   {"I2", a.I2},   {"g", a.g}};
  for (const auto& [k, v] : arm) root["arm"][k] = v;
  if (m.payload_range) {
    YAML::Node range(YAML::NodeType::Sequence);
    range.push_back((*m.payload_range)[0]);
    range.push_back((*m.payload_range)[1]);
    root["arm"]["mb"] = range;
  }
  root["limits"]["velocity"] = pair_node(m.limits.velocity);
  root["limits"]["acceleration"] = pair_node(m.limits.acceleration);
  if (m.limits.torque) root["limits"]["torque"] = pair_node(*m.limits.torque);
  if (m.limits.position) {
    YAML::Node p(YAML::NodeType::Sequence);
    p.push_back(pair_node((*m.limits.position)[0]));
    p.push_back(pair_node((*m.limits.position)[1]));
    root["limits"]["position"] = p;
  }
  if (m.speed_limit) root["speed_limit"] = *m.speed_limit;
  // JSON is YAML: the cell as summary.json holds it reads as the `cell:` keys.
  if (m.cell) root["cell"] = YAML::Load(*m.cell);
  return root;
}

// Within a limit, as the method's own check judges it (the optimal method's law
// holds its limits to 1e-3, relative; the paper's to round-off).
double tolerance_of(const Method& m) {
  return m == Method::optimal ? kOptimalLimitTolerance : kLimitCheckTolerance;
}

std::string percent(double ratio) { return fmt::format("{:6.2f} %", 100.0 * ratio); }

}  // namespace

PlanCheck check_plan(const PlannedMotion& m, const Overrides& assignments) {
  const double tolerance = tolerance_of(m.method);
  const auto within = [tolerance](double ratio) { return ratio <= 1.0 + tolerance; };
  YAML::Node root = planned_node(m);
  for (const auto& a : assignments) detail::apply_override(root, a);
  const Reader r("--set");
  r.only_keys(root, "", {"arm", "limits", "speed_limit", "cell"});
  r.only_keys(root["arm"], "arm",
              {"l1", "l2", "lc1", "lc2", "m1", "m2", "ma", "mb", "I1", "I2", "g"});
  r.only_keys(root["limits"], "limits", {"velocity", "acceleration", "torque", "position"});
  PlanCheck c;
  ArmParams& a = c.arm;
  const std::pair<const char*, double*> fields[] = {
      {"l1", &a.l1}, {"l2", &a.l2}, {"lc1", &a.lc1}, {"lc2", &a.lc2}, {"m1", &a.m1}, {"m2", &a.m2},
      {"ma", &a.ma}, {"mb", &a.mb}, {"I1", &a.I1},   {"I2", &a.I2},   {"g", &a.g}};
  for (const auto& [key, target] : fields) {
    const YAML::Node value = root["arm"][key];
    if (target == &a.mb && value.IsSequence()) {  // a payload range: both ends are checked
      const auto ends = r.numbers(value, "arm.mb", 2);
      c.payloads = {ends[0], ends[1]};
      a.mb = ends[1];
      continue;
    }
    *target = r.number(value, std::string("arm.") + key);
  }
  if (c.payloads.empty()) c.payloads = {a.mb};
  if (c.payloads.front() < 0.0 || c.payloads.front() > c.payloads.back())
    throw InputError(fmt::format("arm.mb: [{}, {}] must be [lightest, heaviest] kg, 0 <= lightest "
                                 "<= heaviest",
                                 c.payloads.front(), c.payloads.back()));
  const YAML::Node lim = root["limits"];
  c.limits.velocity = r.vec2(lim["velocity"], "limits.velocity");
  c.limits.acceleration = r.vec2(lim["acceleration"], "limits.acceleration");
  if (lim["torque"]) c.limits.torque = r.vec2(lim["torque"], "limits.torque");
  if (lim["position"]) c.limits.position = detail::read_position_limits(r, lim["position"]);
  if (root["speed_limit"]) c.speed_limit = r.number(root["speed_limit"], "speed_limit");
  if (root["cell"]) c.cell = detail::read_cell(r, root["cell"]);
  validate(c.arm);
  validate(c.limits);
  if (c.speed_limit && !(*c.speed_limit > 0.0))
    throw InputError(fmt::format("speed_limit must be positive, got {}", *c.speed_limit));

  // A program's moves each have their own payload: one arm cannot re-play them.
  if (std::ifstream in(m.dir / pf::kTrajectory.name); in) {
    std::string header;
    std::getline(in, header);
    if (header == pf::kProgramTrajectory.header || header == pf::kProgramCellTrajectory.header)
      throw InputError(fmt::format(
          "'{}' is the plan of a program (moves:, a payload per move): twolink check re-plays "
          "one arm and does not check programs",
          m.dir.string()));
  }
  const CsvColumns t = read_csv_columns(m.dir / pf::kTrajectory.name,
                                        pf::trajectory_file(false, m.cell.has_value()).header);
  const bool obstacles = c.cell && !c.cell->obstacles.empty();
  double arc = 0.0;  // [m] the tip's path length over the samples so far
  Vec2 last_tip = Vec2::Zero();
  c.samples = t.rows();
  c.max_torque_at.assign(c.payloads.size(), Vec2::Zero());
  std::array<Vec2, 2> range{Vec2::Constant(1e300), Vec2::Constant(-1e300)};
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const Vec2 phi(t.col("phi1")[i], t.col("phi2")[i]);
    const Vec2 dphi(t.col("dphi1")[i], t.col("dphi2")[i]);
    const Vec2 ddphi(t.col("ddphi1")[i], t.col("ddphi2")[i]);
    c.max_velocity = c.max_velocity.cwiseMax(dphi.cwiseAbs());
    c.max_acceleration = c.max_acceleration.cwiseMax(ddphi.cwiseAbs());
    for (std::size_t e = 0; e < c.payloads.size(); ++e) {
      ArmParams carrying = c.arm;
      carrying.mb = c.payloads[e];
      c.max_torque_at[e] =
          c.max_torque_at[e].cwiseMax(inverse_dynamics(carrying, phi, dphi, ddphi).cwiseAbs());
      c.max_torque = c.max_torque.cwiseMax(c.max_torque_at[e]);
    }
    c.max_tip_speed = std::max(c.max_tip_speed, tip_velocity(c.arm, phi, dphi).norm());
    if (obstacles) {
      const Vec2 tip = forward_kinematics(c.arm, phi);
      if (i > 0) arc += (tip - last_tip).norm();
      last_tip = tip;
      const double time = t.col("t")[i];
      const Clearance near = clearance(c.arm, *c.cell, phi, time);
      if (!c.min_clearance || near.distance < c.min_clearance->distance)
        c.min_clearance = MinClearance{near.distance, near.obstacle, near.body, time, arc};
    }
    range[0] = range[0].cwiseMin(phi);
    range[1] = range[1].cwiseMax(phi);
  }
  c.velocity_ratio = c.max_velocity.cwiseQuotient(c.limits.velocity);
  c.acceleration_ratio = c.max_acceleration.cwiseQuotient(c.limits.acceleration);
  const auto over = [&](const char* what, int j, double ratio) {
    if (within(ratio)) return;
    c.limits_ok = false;
    c.exceeded.push_back(fmt::format("{} of joint {} ({})", what, j + 1, percent(ratio)));
  };
  for (int j = 0; j < 2; ++j) {
    over("velocity", j, c.velocity_ratio[j]);
    over("acceleration", j, c.acceleration_ratio[j]);
  }
  if (c.limits.torque) {
    c.torque_ratio = c.max_torque.cwiseQuotient(*c.limits.torque);
    for (int j = 0; j < 2; ++j) over("torque", j, (*c.torque_ratio)[j]);
  }
  if (c.speed_limit) {
    c.tip_speed_ratio = c.max_tip_speed / *c.speed_limit;
    if (!within(*c.tip_speed_ratio)) {
      c.limits_ok = false;
      c.exceeded.push_back("tip speed (" + percent(*c.tip_speed_ratio) + ")");
    }
  }
  if (c.min_clearance && c.min_clearance->distance < c.cell->clearance) {
    const MinClearance& mc = *c.min_clearance;
    c.limits_ok = false;
    c.exceeded.push_back(
        fmt::format("cell.clearance {} m ({} comes {:.4g} m from obstacle '{}' at t = {:.4f} s)",
                    c.cell->clearance, body_name(mc.body), mc.distance,
                    c.cell->obstacles[mc.obstacle].name, mc.t));
  }
  if (c.limits.position) {
    c.position_range =
        std::array<Vec2, 2>{Vec2(range[0][0], range[1][0]), Vec2(range[0][1], range[1][1])};
    for (int j = 0; j < 2; ++j) {
      const Vec2 lim_j = (*c.limits.position)[j];
      if (range[0][j] < lim_j[0] || range[1][j] > lim_j[1]) {
        c.position_ok = false;
        c.limits_ok = false;
        c.exceeded.push_back(
            fmt::format("position of joint {} ([{:.4f}, {:.4f}] rad, limits [{}, {}])", j + 1,
                        range[0][j], range[1][j], lim_j[0], lim_j[1]));
      }
    }
  }
  return c;
}

std::string plan_check_report(const PlannedMotion& m, const PlanCheck& c) {
  std::string s =
      fmt::format("twolink check {} ({} plan, {:.4f} s; {} samples of trajectory.csv)\n",
                  m.dir.string(), to_string(m.method), m.duration, c.samples);
  const auto line = [&](const char* what, const Vec2& v, const Vec2& lim, const char* unit) {
    s += fmt::format("  {:<13} joint 1 {:.4f} / {:.4f} {} ({}), joint 2 {:.4f} / {:.4f} {} ({})\n",
                     what, v[0], lim[0], unit, percent(v[0] / lim[0]), v[1], lim[1], unit,
                     percent(v[1] / lim[1]));
  };
  const auto payload = [](const std::vector<double>& ends) {
    return ends.size() == 1 ? fmt::format("{}", ends[0])
                            : fmt::format("[{}, {}]", ends.front(), ends.back());
  };
  const std::vector<double> planned =
      m.payload_range ? std::vector<double>{(*m.payload_range)[0], (*m.payload_range)[1]}
                      : std::vector<double>{m.arm.mb};
  if (c.payloads != planned)
    s += fmt::format("  payload       {} kg (planned {} kg)\n", payload(c.payloads),
                     payload(planned));
  line("velocity", c.max_velocity, c.limits.velocity, "rad/s");
  line("acceleration", c.max_acceleration, c.limits.acceleration, "rad/s^2");
  if (c.limits.torque)
    line("torque", c.max_torque, *c.limits.torque, "N m");
  else
    s += fmt::format("  torque        joint 1 {:.3f} N m, joint 2 {:.3f} N m (no torque limits)\n",
                     c.max_torque[0], c.max_torque[1]);
  if (c.speed_limit)
    s += fmt::format("  tip speed     {:.4f} / {:.4f} m/s ({})\n", c.max_tip_speed, *c.speed_limit,
                     percent(*c.tip_speed_ratio));
  if (c.min_clearance)
    s += fmt::format("  clearance     {:.4f} m (cell.clearance {} m): {} to obstacle '{}' at t = "
                     "{:.4f} s\n",
                     c.min_clearance->distance, c.cell->clearance, body_name(c.min_clearance->body),
                     c.cell->obstacles[c.min_clearance->obstacle].name, c.min_clearance->t);
  if (c.limits_ok) return s + "  limits hold\n";
  s += "  limits exceeded:";
  for (const auto& e : c.exceeded) s += " " + e + (&e == &c.exceeded.back() ? "" : ",");
  return s + "\n";
}

std::string plan_check_json(const PlannedMotion& m, const PlanCheck& c) {
  using nlohmann::json;
  json s = json::parse(read_text(m.dir / pf::kSummary.name));
  const auto pair = [](const Vec2& v) { return json::array({v[0], v[1]}); };
  s["limits"]["velocity"] = pair(c.limits.velocity);
  s["limits"]["acceleration"] = pair(c.limits.acceleration);
  s["limits"]["torque"] = c.limits.torque ? pair(*c.limits.torque) : json(nullptr);
  s["speed_limit"] = c.speed_limit ? json(*c.speed_limit) : json(nullptr);
  json& f = s["final"];
  f["max_velocity"] = pair(c.max_velocity);
  f["max_acceleration"] = pair(c.max_acceleration);
  f["max_torque"] = pair(c.max_torque);
  f.erase("max_torque_at_payload");
  s.erase("payload_range");
  if (c.payloads.size() == 2) {
    s["payload_range"] = c.payloads;
    json ends = json::array();
    for (std::size_t e = 0; e < 2; ++e)
      ends.push_back({{"payload", c.payloads[e]}, {"max_torque", pair(c.max_torque_at[e])}});
    f["max_torque_at_payload"] = ends;
  }
  f["velocity_ratio"] = pair(c.velocity_ratio);
  f["acceleration_ratio"] = pair(c.acceleration_ratio);
  f["max_tip_speed"] = c.max_tip_speed;
  f["speed_limit_ok"] =
      c.tip_speed_ratio ? json(*c.tip_speed_ratio <= 1.0 + tolerance_of(m.method)) : json(nullptr);
  if (c.torque_ratio) {
    f["torque_ratio"] = pair(*c.torque_ratio);
    f["torque_limits_ok"] =
        c.limits_ok || std::none_of(c.exceeded.begin(), c.exceeded.end(),
                                    [](const std::string& e) { return e.rfind("torque", 0) == 0; });
  } else {
    f.erase("torque_ratio");
    f.erase("torque_limits_ok");
  }
  if (c.min_clearance) {
    const MinClearance& mc = *c.min_clearance;
    f["min_clearance"] = {{"distance", mc.distance},
                          {"obstacle", c.cell->obstacles[mc.obstacle].name},
                          {"body", std::string(body_name(mc.body))},
                          {"t", mc.t},
                          {"s", mc.s}};
    s["cell"]["clearance"] = c.cell->clearance;
  }
  f["limits_ok"] = c.limits_ok;
  const ArmParams& a = c.arm;
  s["check"] = {
      {"arm", detail::arm_json(a)}, {"samples", c.samples}, {"limits_exceeded", c.exceeded}};
  return s.dump(2) + "\n";
}

}  // namespace twolink::io
