#include "figure_data.hpp"

#include "atomic_dir.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/version.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace twolink::io {

namespace {

using nlohmann::json;

json pair(const Vec2& v) { return json::array({v[0], v[1]}); }

std::string initial_trajectory_csv(const ArmParams& arm, const JointTrajectory& traj, double rate) {
  const double t0 = traj.knot_times().front();
  std::string csv = std::string(kInitialTrajectoryHeader) + "\n";
  for (double t : sample_times(traj.duration(), rate)) {
    const Vec2 phi = traj.position(t0 + t);
    const Vec2 dphi = traj.velocity(t0 + t);
    const Vec2 ddphi = traj.acceleration(t0 + t);
    const Vec2 tip = forward_kinematics(arm, phi);
    const double speed = tip_velocity(arm, phi, dphi).norm();
    const Vec2 tau = inverse_dynamics(arm, phi, dphi, ddphi);
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", t, phi[0], phi[1], dphi[0],
                       dphi[1], ddphi[0], ddphi[1], tip[0], tip[1], speed, tau[0], tau[1]);
  }
  return csv;
}

std::string iteration_knots_csv(const Plan& plan) {
  std::string csv = std::string(kIterationKnotsHeader) + "\n";
  if (!plan.speed_fit || !plan.input.profile) return csv;
  const SpeedFitResult& fit = *plan.speed_fit;
  for (const auto& it : fit.history) {
    // The fit kept each iteration's knot speeds: only the profile side is new.
    const auto times = fit.knot_times(it.iteration);
    const KnotSpeedError e =
        knot_speed_error(fit.knot_speeds(it.iteration), times, *plan.input.profile);
    for (std::size_t i = 0; i < times.size(); ++i)
      csv += fmt::format("{},{},{},{},{},{}\n", it.iteration, i + 1, times[i] - times.front(),
                         e.speed[i], e.profile_speed[i], e.error[i]);
  }
  return csv;
}

}  // namespace

namespace {

// plan.json for either method; `scaled` and `speed_fit` are null where the
// method has no such stage.
json plan_json_common(const PlanInput& in, double rate, const JointTrajectory& initial,
                      const std::vector<double>& final_knot_times) {
  const auto& a = in.arm;
  json j;
  j["figure_data_version"] = kFigureDataVersion;
  j["twolink_version"] = kVersion;
  j["arm"] = {{"l1", a.l1}, {"l2", a.l2}, {"lc1", a.lc1}, {"lc2", a.lc2}, {"m1", a.m1},
              {"m2", a.m2}, {"ma", a.ma}, {"mb", a.mb},   {"I1", a.I1},   {"I2", a.I2},
              {"g", a.g}};
  j["elbow"] = in.elbow == Elbow::positive ? "positive" : "negative";
  j["knot_count"] = in.knots.size();
  j["rate"] = rate;
  j["limits"] = {{"velocity", pair(in.limits.velocity)},
                 {"acceleration", pair(in.limits.acceleration)},
                 {"torque", in.limits.torque ? pair(*in.limits.torque) : json(nullptr)}};
  const auto relative = [](const std::vector<double>& times) {
    std::vector<double> r;
    for (double t : times) r.push_back(t - times.front());
    return r;
  };
  j["initial"] = {{"tf", initial.duration()}, {"knot_times", relative(initial.knot_times())}};
  j["scaled"] = nullptr;
  j["final"] = {{"tf", final_knot_times.back() - final_knot_times.front()}};
  if (in.profile) {
    json bps = json::array();
    const auto& ti = initial.knot_times();
    const auto& tf = final_knot_times;
    for (const auto& bp : in.profile->breakpoints) {
      const auto k = static_cast<std::size_t>(bp.knot - 1);
      bps.push_back({{"knot", bp.knot},
                     {"speed", bp.speed},
                     {"t_initial", ti[k] - ti.front()},
                     {"t_final", tf[k] - tf.front()}});
    }
    j["profile"] = {{"breakpoints", bps}};
  } else {
    j["profile"] = nullptr;
  }
  j["speed_fit"] = nullptr;
  return j;
}

// The paper's initial trajectory of an optimal plan's input, drawn for comparison.
JointTrajectory initial_of(const OptimalPlan& plan) {
  return JointTrajectory(uniform_knot_times(plan.knot_angles.size(), plan.input.tf),
                         plan.knot_angles);
}

}  // namespace

std::string plan_json(const Plan& plan, double rate) {
  const auto& in = plan.input;
  json j = plan_json_common(in, rate, plan.initial, plan.final.knot_times());
  j["scaled"] = {{"tf", plan.scaled.duration()}, {"lambda", plan.linear.lambda}};
  if (plan.speed_fit)
    j["speed_fit"] = {{"iterations", plan.speed_fit->history.size()},
                      {"best_iteration", plan.speed_fit->best_iteration},
                      {"first_clamp", in.speed_fit.first_clamp},
                      {"clamp", in.speed_fit.clamp},
                      {"plateau", in.speed_fit.plateau}};
  return j.dump(2) + "\n";
}

std::string plan_json(const OptimalPlan& plan, double rate) {
  json j = plan_json_common(plan.input, rate, initial_of(plan), plan.knot_times);
  j["method"] = "optimal";
  return j.dump(2) + "\n";
}

void write_figure_data(const std::filesystem::path& dir, const Plan& plan, double rate) {
  write_text(dir / "initial_trajectory.csv", initial_trajectory_csv(plan.input.arm, plan.initial, rate));
  write_text(dir / "iteration_knots.csv", iteration_knots_csv(plan));
  write_text(dir / "plan.json", plan_json(plan, rate));
}

void write_figure_data(const std::filesystem::path& dir, const OptimalPlan& plan, double rate) {
  write_text(dir / "initial_trajectory.csv",
             initial_trajectory_csv(plan.input.arm, initial_of(plan), rate));
  write_text(dir / "iteration_knots.csv", std::string(kIterationKnotsHeader) + "\n");
  write_text(dir / "plan.json", plan_json(plan, rate));
}

}  // namespace twolink::io
