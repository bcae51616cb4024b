#include <twolink/io/plan_writer.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/figure_data.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/plan_folder.hpp>

#include "report_json.hpp"

#include <twolink/cell.hpp>
#include <twolink/path.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string_view>

namespace twolink::io {

namespace {

using nlohmann::json;
namespace pf = plan_folder;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

json limits_json(const JointLimits& limits) {
  json j = {{"velocity", pair(limits.velocity)}, {"acceleration", pair(limits.acceleration)}};
  j["torque"] = limits.torque ? pair(*limits.torque) : json(nullptr);
  j["jerk"] = limits.jerk ? pair(*limits.jerk) : json(nullptr);
  return j;
}

// Empty field for "no value", the shortest round-trip form otherwise.
std::string field(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

std::string header_line(const pf::File& file) { return std::string(file.header) + "\n"; }

// The obstacles as the configuration gives them (`twolink check` reads them back).
json cell_obstacles_json(const Cell& cell) {
  json list = json::array();
  for (const Obstacle& o : cell.obstacles) {
    json j = {{"name", o.name}};
    if (const auto* circle = std::get_if<CircleShape>(&o.shape)) {
      j["circle"] = {{"center", pair(circle->center)}, {"radius", circle->radius}};
    } else {
      json points = json::array();
      for (const Vec2& p : std::get<PolygonShape>(o.shape)) points.push_back(pair(p));
      j["polygon"] = points;
    }
    if (o.motion && o.motion->velocity) j["motion"] = {{"velocity", pair(*o.motion->velocity)}};
    if (o.motion && !o.motion->velocity) j["motion"] = {{"waypoints", o.motion->waypoints}};
    list.push_back(j);
  }
  return list;
}

// The task's geometry, tip-speed cap and position limits.
void add_task_checks(json& s, json& final_, const Result& r) {
  const Problem& in = r.problem;
  s["path_tolerance"] = in.geometry && in.tolerance ? json(*in.tolerance) : json(nullptr);
  s["path_refinements"] = r.path_refinements;
  s["speed_limit"] = in.speed_limit ? json(*in.speed_limit) : json(nullptr);
  final_["max_path_deviation"] = r.max_path_deviation ? json(*r.max_path_deviation) : json(nullptr);
  const auto chord_deviation = r.max_chord_deviation();
  final_["max_chord_deviation"] = chord_deviation ? json(*chord_deviation) : json(nullptr);
  final_["max_tip_speed"] = r.max_tip_speed();
  final_["speed_limit_ok"] =
      r.checks.tip_speed_ratio ? json(r.checks.holds(LimitKind::speed_limit)) : json(nullptr);
  if (in.cell) {
    const Cell& cell = *in.cell;
    s["cell"]["clearance"] = cell.clearance;
    s["cell"]["link_radius"] = pair(cell.link_radius);
    s["cell"]["tool_radius"] = cell.tool();
    s["cell"]["obstacles"] = cell_obstacles_json(cell);
    const auto& c = r.min_clearance;
    final_["min_clearance"] = c ? json{{"distance", c->distance},
                                       {"obstacle", cell.obstacles[c->obstacle].name},
                                       {"body", std::string(body_name(c->body))},
                                       {"t", c->t},
                                       {"s", c->s}}
                                : json(nullptr);
  }
  if (!r.elbow_choice.empty()) s["elbow_choice"] = r.elbow_choice;
  if (in.limits.position) {
    const auto& pos = *in.limits.position;
    s["limits"]["position"] = json::array({pair(pos[0]), pair(pos[1])});
  }
}

// The points of waypoints.csv and the joints they are written for.
void add_ros(json& s, const SelectedPoints& ros, const JointConventions& joints) {
  json list = json::array();
  for (int j = 0; j < 2; ++j)
    list.push_back({{"name", joints.names[j]},
                    {"offset", joints.offset[j]},
                    {"direction", joints.direction[j]}});
  s["ros"] = {{"points", ros.points.size()},
              {"points_added", ros.added},
              {"guarantee_met", ros.holds},
              {"joints", list}};
}

// A program's moves on the timeline (the dwell follows t_end).
json moves_json(const Result& r) {
  json list = json::array();
  for (const MoveRecord& m : r.moves)
    list.push_back({{"index", m.index},
                    {"t_start", m.t_start},
                    {"t_end", m.t_end},
                    {"dwell", m.dwell},
                    // [lightest, heaviest] where the move takes the arm's payload range
                    {"payload", m.payload_range ? json::array({m.payload_range->lightest,
                                                               m.payload_range->heaviest})
                                                : json(m.arm.mb)},
                    {"duration", m.duration()},
                    {"binding_limit", m.binding_limit},
                    {"max_path_deviation",
                     m.max_path_deviation ? json(*m.max_path_deviation) : json(nullptr)}});
  return list;
}

}  // namespace

std::string summary_json(const Result& r, const std::vector<Sample>& samples, double rate,
                         const SelectedPoints* ros, const JointConventions& joints,
                         const PathNotes* path_notes) {
  return summary_json(r, method_entry(r.method).report(r, rate), samples, rate, ros, joints,
                      path_notes);
}

std::string summary_json(const Result& r, const MethodReport& report,
                         const std::vector<Sample>& samples, double rate, const SelectedPoints* ros,
                         const JointConventions& joints, const PathNotes* path_notes) {
  const Problem& in = r.problem;
  const MethodEntry& entry = method_entry(r.method);
  json s;
  s["twolink_version"] = kVersion;
  s["method"] = std::string(to_string(r.method));
  s["status"] = {{"code", std::string(r.status.name())}, {"message", r.status.message}};
  s["knot_count"] = in.knots.size();
  s["path_length"] = polyline_length(in.knots);
  s["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  s["limits"] = limits_json(in.limits);
  if (in.payload_range)
    s["payload_range"] = {in.payload_range->lightest, in.payload_range->heaviest};
  json final_ = {{"tf", r.duration},
                 {"knot_times", r.knot_times},
                 {"max_velocity", pair(r.maxima.velocity)},
                 {"max_acceleration", pair(r.maxima.acceleration)},
                 {"max_torque", pair(r.max_torque())},
                 {"max_jerk", pair(r.max_jerk())},
                 {"velocity_ratio", pair(r.checks.velocity_ratio)},
                 {"acceleration_ratio", pair(r.checks.acceleration_ratio)},
                 {"limits_ok", r.checks.all_hold()}};
  if (in.payload_range) {
    json ends = json::array();
    for (const double payload : payloads_to_check(in))
      ends.push_back({{"payload", payload}, {"max_torque", pair(r.max_torque_at(payload))}});
    final_["max_torque_at_payload"] = ends;
  }
  final_["error_norm"] = r.knot_speed_error ? json(r.knot_speed_error->error_norm) : json(nullptr);
  if (r.checks.torque_ratio) {
    final_["torque_ratio"] = pair(*r.checks.torque_ratio);
    final_["torque_limits_ok"] = r.checks.holds(LimitKind::torque);
  }
  if (r.checks.jerk_ratio) {
    final_["jerk_ratio"] = pair(*r.checks.jerk_ratio);
    final_["jerk_limits_ok"] = r.checks.holds(LimitKind::jerk);
  }
  s["options"] = detail::to_json(entry.report_options(r.options));
  s["files"] = plan_file_names(report);
  detail::merge(s, report.summary);
  detail::merge(final_, report.final);
  add_task_checks(s, final_, r);
  s["final"] = final_;
  if (in.cell && in.cell->has_moving()) {  // the rests for moving obstacles, program time
    json waits = json::array();
    for (const CellWait& w : r.cell_waits)
      waits.push_back({{"t_start", w.t_start}, {"t_end", w.t_end}, {"s", w.s}});
    s["cell"][pf::kCellWaits] = std::move(waits);
    s["cell"][pf::kCellDelay] = r.cell_delay;
  }
  s["output"] = {{"rate", rate}, {"samples", samples.size()}};
  add_ros(s, ros ? *ros : select_points(r, {}), joints);
  if (!r.moves.empty()) s["moves"] = moves_json(r);
  if (path_notes && !path_notes->source.empty())
    s["path"] = {{"file", path_notes->source},
                 {"repeated_points_dropped", path_notes->repeated_points_dropped}};
  return s.dump(2) + "\n";
}

std::string trajectory_csv(const std::vector<Sample>& samples, bool program) {
  const bool cell = !samples.empty() && samples.front().clearance.has_value();
  std::string csv = header_line(pf::trajectory_file(program, cell));
  for (const auto& s : samples) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", s.t, s.phi[0], s.phi[1],
                       s.dphi[0], s.dphi[1], s.ddphi[0], s.ddphi[1], s.dddphi[0], s.dddphi[1],
                       s.tip[0], s.tip[1], s.speed, field(s.profile_speed), s.tau[0], s.tau[1]);
    if (program) csv += fmt::format(",{}", s.move);
    csv += s.clearance ? fmt::format(",{}\n", *s.clearance) : std::string("\n");
  }
  return csv;
}

namespace {

std::string knots_csv(const Result& r) {
  const auto& err = r.knot_speed_error;
  std::string csv = header_line(pf::kKnots);
  for (std::size_t i = 0; i < r.knot_times.size(); ++i) {
    const double t = r.knot_times[i];
    const Vec2& phi = r.knot_angles[i];
    // The path's own knot slopes (exact) times the law's speed there.
    const double sdot = r.motion.law.at(t).sdot;
    const Vec2 dphi(r.motion.path[0].knot_slopes()[i] * sdot,
                    r.motion.path[1].knot_slopes()[i] * sdot);
    const double speed = tip_velocity(r.problem.arm, phi, dphi).norm();
    const Vec2& knot = r.problem.knots[i];
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", i + 1, t, knot[0], knot[1], phi[0],
                       phi[1], dphi[0], dphi[1], speed,
                       field(err ? std::optional(err->profile_speed[i]) : std::nullopt),
                       field(err ? std::optional(err->error[i]) : std::nullopt));
  }
  return csv;
}

}  // namespace

std::string table_csv(const ReportTable& table) {
  std::string csv = table.header + "\n";
  for (const auto& row : table.rows) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k > 0) csv += ',';
      csv += fmt::format("{}", row[k]);
    }
    csv += "\n";
  }
  return csv;
}

namespace {

// plan.json: the figure data (plan_json), then the whole summary and every sample
// (trajectory.csv's columns and rows), so that one file holds one plan: a reader
// of several files by path during a re-plan may get two plans' files. Written as
// text: a million samples as a JSON tree would take gigabytes.
std::string whole_plan_json(const std::string& figure_data, const std::string& summary,
                            const std::vector<Sample>& samples, bool program) {
  std::string out = figure_data.substr(0, figure_data.rfind('}'));
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  out += ",\n  \"summary\": ";
  for (std::size_t i = 0; i + 1 < summary.size(); ++i)  // without its final newline
    out += summary[i] == '\n' ? std::string("\n  ") : std::string(1, summary[i]);
  out += ",\n  \"trajectory\": {\n    \"columns\": [";
  const bool cell = !samples.empty() && samples.front().clearance.has_value();
  const std::string_view header = pf::trajectory_file(program, cell).header;
  for (std::size_t start = 0; start <= header.size();) {
    const std::size_t comma = std::min(header.find(',', start), header.size());
    out += fmt::format("{}\"{}\"", start == 0 ? "" : ", ", header.substr(start, comma - start));
    start = comma + 1;
  }
  out += "],\n    \"rows\": [";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& q = samples[i];
    out += fmt::format("{}\n      [{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}{}]",
                       i == 0 ? "" : ",", q.t, q.phi[0], q.phi[1], q.dphi[0], q.dphi[1], q.ddphi[0],
                       q.ddphi[1], q.dddphi[0], q.dddphi[1], q.tip[0], q.tip[1], q.speed,
                       q.profile_speed ? fmt::format("{}", *q.profile_speed) : "null", q.tau[0],
                       q.tau[1],
                       (program ? fmt::format(",{}", q.move) : std::string()) +
                           (q.clearance ? fmt::format(",{}", *q.clearance) : std::string()));
  }
  out += "\n    ]\n  }\n}\n";
  return out;
}

}  // namespace

std::vector<std::string> plan_file_names(const MethodReport& report) {
  std::vector<std::string> names;
  for (const auto* f : {&pf::kSummary, &pf::kPlan, &pf::kTrajectory, &pf::kKnots})
    names.emplace_back(f->name);
  for (const auto& table : report.tables) names.push_back(table.file);
  names.emplace_back(pf::kWaypoints.name);
  return names;
}

WrittenPlan write_plan_files(const std::filesystem::path& dir, const Result& r,
                             const std::vector<Sample>& samples, double rate, const RosOutput& ros,
                             const PathNotes* path_notes) {
  const MethodReport report = method_entry(r.method).report(r, rate);
  SelectedPoints points = select_points(r, ros.bound);
  const std::string summary =
      summary_json(r, report, samples, rate, &points, ros.joints, path_notes);
  write_text(dir / pf::kSummary.name, summary);
  write_text(dir / pf::kTrajectory.name, trajectory_csv(samples, !r.moves.empty()));
  write_text(dir / pf::kKnots.name, knots_csv(r));
  for (const auto& table : report.tables) write_text(dir / table.file, table_csv(table));
  write_text(dir / pf::kWaypoints.name, waypoints_csv(to_arm_frame(points.points, ros.joints)));
  write_text(dir / pf::kPlan.name,
             whole_plan_json(plan_json(r, report, rate), summary, samples, !r.moves.empty()));
  write_text(dir / pf::kMarker, std::string("twolink ") + kVersion + "\n");
  return {std::move(points), plan_file_names(report)};
}

void write_ros_files(const std::filesystem::path& dir, const Result& r, const RosOutput& ros,
                     bool message, bool goal) {
  if (!message && !goal) return;
  const auto points = to_arm_frame(select_points(r, ros.bound).points, ros.joints);
  if (message)
    write_text(dir / pf::kJointTrajectory.name, joint_trajectory_yaml(points, ros.joints.names));
  if (goal)
    write_text(dir / pf::kRosGoal.name,
               follow_joint_trajectory_goal_yaml(points, ros.joints.names));
}

}  // namespace twolink::io
