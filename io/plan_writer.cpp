#include <twolink/io/plan_writer.hpp>

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/figure_data.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/plan_folder.hpp>

#include <twolink/path.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using nlohmann::json;
namespace pf = plan_folder;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

json peaks(const TrajectoryPeaks& p) {
  return {{"tf", p.tf},
          {"max_velocity", pair(p.max_velocity)},
          {"max_acceleration", pair(p.max_acceleration)}};
}

json limits_json(const JointLimits& limits) {
  json j = {{"velocity", pair(limits.velocity)}, {"acceleration", pair(limits.acceleration)}};
  j["torque"] = limits.torque ? pair(*limits.torque) : json(nullptr);
  j["jerk"] = limits.jerk ? pair(*limits.jerk) : json(nullptr);
  return j;
}

// Empty field for "no value", the shortest round-trip form otherwise.
std::string field(const std::optional<double>& v) { return v ? fmt::format("{}", *v) : ""; }

std::string header_line(const pf::File& file) { return std::string(file.header) + "\n"; }

// The paper method's stages before the final motion.
void add_paper_stages(json& s, const PaperDetails& d) {
  s["initial"] = peaks(d.initial_peaks);
  s["linear_scaling"] = {{"variant", std::string(to_string(d.linear.variant))},
                         {"lambda1", d.linear.lambda1},
                         {"lambda2", d.linear.lambda2},
                         {"lambda3", d.linear.lambda3},
                         {"lambda", d.linear.lambda},
                         {"tf", d.scaled.duration()}};
  if (d.speed_fit) {
    json history = json::array();
    for (const auto& it : d.speed_fit->history)
      history.push_back({{"iteration", it.iteration},
                         {"tf", it.tf},
                         {"error_norm", it.error_norm},
                         {"lambda_norm", it.lambda_norm}});
    s["speed_fit"] = {{"history", history}, {"best_iteration", d.speed_fit->best_iteration}};
  } else {
    s["speed_fit"] = nullptr;
  }
}

void add_optimal_stages(json& s, json& final_, const Result& r, const OptimalDetails& d) {
  // The paper method's stages do not exist here.
  s["initial"] = nullptr;
  s["linear_scaling"] = nullptr;
  s["speed_fit"] = nullptr;
  final_["limit_ratio"] = d.limit_ratio;
  if (r.problem.profile) {
    final_["max_profile_excess"] = d.max_profile_excess;
    json shortfalls = json::array();
    for (const auto& f : d.profile_shortfalls)
      shortfalls.push_back({{"s_from", f.s_from},
                            {"s_to", f.s_to},
                            {"t_from", f.t_from},
                            {"t_to", f.t_to},
                            {"knot_from", f.knot_from},
                            {"knot_to", f.knot_to},
                            {"max_deficit", f.max_deficit}});
    final_["profile_shortfalls"] = shortfalls;
  } else {
    final_["max_profile_excess"] = nullptr;
    final_["profile_shortfalls"] = nullptr;
  }
  s["optimal"] = {{"grid_points", d.law.s.size()},
                  {"refinements", d.refinements},
                  {"path_parameter", "tip chord length [m]"}};
  if (d.jerk)
    s["optimal"]["jerk"] = {{"jerk_free_tf", d.jerk->jerk_free_duration},
                            {"iterations", d.jerk->iterations},
                            {"converged", d.jerk->converged},
                            {"solver_message", d.jerk->solver_message}};
}

// The task's geometry, tip-speed cap and position limits.
void add_task_checks(json& s, json& final_, const Result& r) {
  const Problem& in = r.problem;
  s["path_tolerance"] = in.geometry && in.tolerance ? json(*in.tolerance) : json(nullptr);
  s["path_refinements"] = r.path_refinements;
  s["speed_limit"] = in.speed_limit ? json(*in.speed_limit) : json(nullptr);
  final_["max_path_deviation"] = r.max_path_deviation ? json(*r.max_path_deviation) : json(nullptr);
  final_["max_tip_speed"] = r.max_tip_speed();
  final_["speed_limit_ok"] = r.limits.tip_speed_ok ? json(*r.limits.tip_speed_ok) : json(nullptr);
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

}  // namespace

std::string summary_json(const Result& r, const std::vector<Sample>& samples, double rate,
                         const SelectedPoints* ros, const JointConventions& joints) {
  const Problem& in = r.problem;
  json s;
  s["twolink_version"] = kVersion;
  s["method"] = std::string(to_string(r.method));
  s["status"] = {{"code", std::string(r.status.name())}, {"message", r.status.message}};
  s["knot_count"] = in.knots.size();
  s["path_length"] = polyline_length(in.knots);
  s["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  s["limits"] = limits_json(in.limits);
  json final_ = {{"tf", r.duration},
                 {"knot_times", r.knot_times},
                 {"max_velocity", pair(r.maxima.velocity)},
                 {"max_acceleration", pair(r.maxima.acceleration)},
                 {"max_torque", pair(r.max_torque())},
                 {"max_jerk", pair(r.max_jerk())},
                 {"velocity_ratio", pair(r.limits.velocity_ratio)},
                 {"acceleration_ratio", pair(r.limits.acceleration_ratio)},
                 {"limits_ok", r.limits_ok()}};
  final_["error_norm"] = r.knot_speed_error ? json(r.knot_speed_error->error_norm) : json(nullptr);
  if (r.limits.torque_ok) {
    final_["torque_ratio"] = pair(*r.limits.torque_ratio);
    final_["torque_limits_ok"] = *r.limits.torque_ok;
  }
  if (r.limits.jerk_ok) {
    final_["jerk_ratio"] = pair(*r.limits.jerk_ratio);
    final_["jerk_limits_ok"] = *r.limits.jerk_ok;
  }
  if (const auto* d = r.paper()) {
    add_paper_stages(s, *d);
    final_["limit_rescale"] = d->limit_rescale;
  } else {
    add_optimal_stages(s, final_, r, *r.optimal());
  }
  add_task_checks(s, final_, r);
  s["final"] = final_;
  s["output"] = {{"rate", rate}, {"samples", samples.size()}};
  add_ros(s, ros ? *ros : select_points(r, {}), joints);
  return s.dump(2) + "\n";
}

std::string trajectory_csv(const std::vector<Sample>& samples) {
  std::string csv = header_line(pf::kTrajectory);
  for (const auto& s : samples)
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.t, s.phi[0], s.phi[1],
                       s.dphi[0], s.dphi[1], s.ddphi[0], s.ddphi[1], s.dddphi[0], s.dddphi[1],
                       s.tip[0], s.tip[1], s.speed, field(s.profile_speed), s.tau[0], s.tau[1]);
  return csv;
}

namespace {

std::string knots_csv(const Result& r) {
  const auto& err = r.knot_speed_error;
  std::string csv = header_line(pf::kKnots);
  for (std::size_t i = 0; i < r.knot_times.size(); ++i) {
    const double t = r.knot_times[i];
    const Vec2& phi = r.knot_angles[i];
    Vec2 dphi;
    if (const auto* d = r.paper()) {  // the spline's own knot slopes, exact
      dphi = {d->final.joint(0).knot_slopes()[i], d->final.joint(1).knot_slopes()[i]};
    } else {
      dphi = r.state(t).dphi;
    }
    const double speed = tip_velocity(r.problem.arm, phi, dphi).norm();
    const Vec2& knot = r.problem.knots[i];
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", i + 1, t, knot[0], knot[1], phi[0],
                       phi[1], dphi[0], dphi[1], speed,
                       field(err ? std::optional(err->profile_speed[i]) : std::nullopt),
                       field(err ? std::optional(err->error[i]) : std::nullopt));
  }
  return csv;
}

std::string iterations_csv(const PaperDetails& d) {
  std::string csv = header_line(pf::kIterations);
  if (d.speed_fit)
    for (const auto& it : d.speed_fit->history)
      csv += fmt::format("{},{},{},{}\n", it.iteration, it.tf, it.error_norm, it.lambda_norm);
  return csv;
}

}  // namespace

SelectedPoints write_plan_files(const std::filesystem::path& dir, const Result& r,
                                const std::vector<Sample>& samples, double rate,
                                const RosOutput& ros) {
  SelectedPoints points = select_points(r, ros.bound);
  write_text(dir / pf::kSummary.name, summary_json(r, samples, rate, &points, ros.joints));
  write_text(dir / pf::kTrajectory.name, trajectory_csv(samples));
  write_text(dir / pf::kKnots.name, knots_csv(r));
  if (const auto* d = r.paper()) write_text(dir / pf::kIterations.name, iterations_csv(*d));
  write_text(dir / pf::kWaypoints.name, waypoints_csv(to_arm_frame(points.points, ros.joints)));
  write_figure_data(dir, r, rate);
  write_text(dir / pf::kMarker, std::string("twolink ") + kVersion + "\n");
  return points;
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
