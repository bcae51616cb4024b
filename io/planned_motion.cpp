#include <twolink/io/planned_motion.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/plan_folder.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace twolink::io {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
namespace pf = plan_folder;

json read_json(const fs::path& file) {
  try {
    return json::parse(read_text(file));
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

const json& at(const json& j, const std::string& pointer, const fs::path& file) {
  const json::json_pointer p(pointer);
  if (!j.contains(p)) throw InputError(file.string() + " has no " + pointer);
  return j.at(p);
}

double number(const json& j, const std::string& pointer, const fs::path& file) {
  const json& v = at(j, pointer, file);
  if (!v.is_number()) throw InputError(file.string() + ": " + pointer + " is not a number");
  return v.get<double>();
}

Vec2 pair(const json& j, const std::string& pointer, const fs::path& file) {
  const json& v = at(j, pointer, file);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw InputError(file.string() + ": " + pointer + " is not a pair of numbers");
  return {v[0].get<double>(), v[1].get<double>()};
}

std::optional<Vec2> optional_pair(const json& j, const std::string& pointer, const fs::path& file) {
  const json::json_pointer p(pointer);
  if (!j.contains(p) || j.at(p).is_null()) return std::nullopt;
  return pair(j, pointer, file);
}

}  // namespace

JointState PlannedMotion::state(double t) const {
  JointState s;
  if (points.empty()) return s;
  if (!(t > points.front().t)) {
    s.phi = points.front().positions;
    return s;
  }
  if (t >= points.back().t) {
    s.phi = points.back().positions;
    return s;
  }
  const auto it = std::upper_bound(points.begin(), points.end(), t,
                                   [](double v, const TrajectoryPoint& p) { return v < p.t; });
  const QuinticState q = quintic_at(*(it - 1), *it, t);
  s.phi = q.p;
  s.dphi = q.v;
  s.ddphi = q.a;
  return s;
}

PlannedMotion read_planned_motion(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw InputError("'" + dir.string() + "' is not a plan folder (written by twolink plan)");
  PlannedMotion m;
  m.dir = dir;
  const fs::path summary_file = dir / pf::kSummary.name, plan_file = dir / pf::kPlan.name;
  for (const auto& f : {summary_file, plan_file, dir / pf::kWaypoints.name})
    if (!fs::is_regular_file(f))
      throw InputError("'" + dir.string() +
                       "' is not a plan folder (written by twolink plan): it has no " +
                       f.filename().string());
  const json summary = read_json(summary_file);
  const json plan = read_json(plan_file);
  const std::string method = at(summary, "/method", summary_file).get<std::string>();
  m.method = method == "optimal" ? Method::optimal : Method::paper;
  const std::pair<const char*, double*> fields[] = {
      {"l1", &m.arm.l1}, {"l2", &m.arm.l2}, {"lc1", &m.arm.lc1}, {"lc2", &m.arm.lc2},
      {"m1", &m.arm.m1}, {"m2", &m.arm.m2}, {"ma", &m.arm.ma},   {"mb", &m.arm.mb},
      {"I1", &m.arm.I1}, {"I2", &m.arm.I2}, {"g", &m.arm.g}};
  for (const auto& [key, target] : fields)
    *target = number(plan, std::string("/arm/") + key, plan_file);
  m.limits.velocity = pair(summary, "/limits/velocity", summary_file);
  m.limits.acceleration = pair(summary, "/limits/acceleration", summary_file);
  m.limits.torque = optional_pair(summary, "/limits/torque", summary_file);
  m.limits.jerk = optional_pair(summary, "/limits/jerk", summary_file);
  if (summary.contains(json::json_pointer("/limits/position"))) {
    const auto lo = pair(summary, "/limits/position/0", summary_file);
    const auto hi = pair(summary, "/limits/position/1", summary_file);
    m.limits.position = std::array<Vec2, 2>{lo, hi};
  }
  if (const auto& cap = summary.value("speed_limit", json()); cap.is_number())
    m.speed_limit = cap.get<double>();
  if (const auto range = optional_pair(summary, "/payload_range", summary_file))
    m.payload_range = std::array<double, 2>{(*range)[0], (*range)[1]};
  m.duration = number(summary, "/final/tf", summary_file);
  if (auto cell = summary.value("cell", json()); cell.is_object()) {
    // The plan's rests and delay around moving obstacles sit beside the cell's keys.
    cell.erase(pf::kCellWaits);
    cell.erase(pf::kCellDelay);
    m.cell = cell.dump();
  }
  // The joint conventions the waypoints are written in (identity for older folders).
  if (summary.contains(json::json_pointer("/ros/joints"))) {
    for (int j = 0; j < 2; ++j) {
      const std::string base = "/ros/joints/" + std::to_string(j);
      m.joints.names[j] = at(summary, base + "/name", summary_file).get<std::string>();
      m.joints.offset[j] = number(summary, base + "/offset", summary_file);
      m.joints.direction[j] = number(summary, base + "/direction", summary_file);
    }
  }
  const CsvColumns w = read_csv_columns(dir / pf::kWaypoints.name, pf::kWaypoints.header);
  if (w.rows() < 2)
    throw InputError((dir / pf::kWaypoints.name).string() + " has fewer than 2 points");
  for (std::size_t i = 0; i < w.rows(); ++i) {
    TrajectoryPoint p;
    p.t = w.col("t")[i];
    p.nanoseconds = static_cast<std::int64_t>(std::llround(p.t * 1e9));
    p.positions = {w.col("phi1")[i], w.col("phi2")[i]};
    p.velocities = {w.col("dphi1")[i], w.col("dphi2")[i]};
    p.accelerations = {w.col("ddphi1")[i], w.col("ddphi2")[i]};
    if (i > 0 && !(p.t > m.points.back().t))
      throw InputError((dir / pf::kWaypoints.name).string() + ": row " + std::to_string(i + 1) +
                       " is not later than the row before");
    m.points.push_back(p);
  }
  m.points = to_model_frame(std::move(m.points), m.joints);
  return m;
}

}  // namespace twolink::io
