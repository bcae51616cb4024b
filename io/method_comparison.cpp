#include "method_comparison.hpp"

#include <twolink/optimal.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>

namespace twolink::io {

namespace {

constexpr int kTimingRuns = 5;
constexpr double kDenseRate = 1000.0;        // [Hz] for profile and path deviations
constexpr int kReferencePointsPerKnot = 100;  // polyline points per knot interval

template <class F>
double best_time_us(F&& f) {
  double best = 1e300;
  for (int k = 0; k < kTimingRuns; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return best;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double w = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + w * ab)).norm();
}

// Largest distance of the points from the polyline. Both run along the path in
// the same direction, so each point is searched near where the previous one was.
double max_distance(const std::vector<Vec2>& points, const std::vector<Vec2>& polyline) {
  constexpr std::size_t kWindow = 400;  // segments either side of the last match
  double worst = 0.0;
  std::size_t cursor = 0;
  for (const Vec2& p : points) {
    const std::size_t lo = cursor > kWindow ? cursor - kWindow : 0;
    const std::size_t hi = std::min(polyline.size() - 1, cursor + kWindow);
    double best = 1e300;
    for (std::size_t i = lo; i < hi; ++i) {
      const double d = distance_to_segment(p, polyline[i], polyline[i + 1]);
      if (d < best) {
        best = d;
        cursor = i;
      }
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The tip path of phi(u) for u over [u0, u1] at `count` evenly spaced points.
std::vector<Vec2> tip_polyline(const ArmParams& arm, const std::function<Vec2(double)>& phi,
                               double u0, double u1, std::size_t count) {
  std::vector<Vec2> out(count);
  for (std::size_t k = 0; k < count; ++k)
    out[k] = forward_kinematics(arm, phi(u0 + (u1 - u0) * static_cast<double>(k) /
                                                  static_cast<double>(count - 1)));
  return out;
}

}  // namespace

PlanInput path_h_input(int knots) {
  PlanInput in;
  for (int k = 0; k < knots; ++k) {
    const double theta = std::numbers::pi * k / (knots - 1);
    in.knots.emplace_back(2.0 * std::cos(theta), 1.0 + std::sin(theta));
  }
  in.limits.velocity = {0.35, 0.5};
  in.limits.acceleration = {0.4, 0.8};
  return in;
}

double path_h_lower_bound() {
  // Joint 1 turns by the angle between the end poses at VL1 with AL1 ramps.
  const PlanInput in = path_h_input(2);
  const auto phi = inverse_kinematics(in.arm, in.knots, in.elbow);
  const double distance = std::abs(phi[1][0] - phi[0][0]);
  const double v = in.limits.velocity[0], a = in.limits.acceleration[0];
  return distance / v + v / a;
}

MethodMetrics measure_paper_method(const PlanInput& input) {
  MethodMetrics m;
  m.method = std::string("paper (") + std::string(to_string(input.linear_scaling)) + ")";
  Plan plan;
  m.planning_time_us = best_time_us([&] { plan = plan_trajectory(input); });
  m.duration = plan.final_peaks.tf;
  m.velocity_ratio = plan.final_peaks.max_velocity.cwiseQuotient(input.limits.velocity);
  m.acceleration_ratio = plan.final_peaks.max_acceleration.cwiseQuotient(input.limits.acceleration);
  const auto samples = sample(plan, kDenseRate);
  m.max_torque = max_abs_torque(samples);
  if (plan.final_speed_error) {
    m.error_norm = plan.final_speed_error->error_norm;
    double worst = 0.0;
    for (const auto& s : samples) worst = std::max(worst, std::abs(s.speed - *s.profile_speed));
    m.max_profile_deviation = worst;
  }
  // Retiming moves the spline between knots: compare with the initial path.
  const auto& t = plan.initial.knot_times();
  const auto reference =
      tip_polyline(input.arm, [&](double u) { return plan.initial.position(u); }, t.front(),
                   t.back(), kReferencePointsPerKnot * (t.size() - 1) + 1);
  std::vector<Vec2> tips;
  for (const auto& s : samples) tips.push_back(s.tip);
  m.max_path_deviation = max_distance(tips, reference);
  return m;
}

MethodMetrics measure_optimal_method(const PlanInput& input) {
  MethodMetrics m;
  m.method = "optimal";
  OptimalPlan plan;
  m.planning_time_us = best_time_us([&] { plan = plan_optimal(input); });
  m.duration = plan.duration;
  m.velocity_ratio = plan.max_velocity.cwiseQuotient(input.limits.velocity);
  m.acceleration_ratio = plan.max_acceleration.cwiseQuotient(input.limits.acceleration);
  m.max_torque = plan.max_torque;
  const auto samples = sample(plan, kDenseRate);
  if (plan.knot_speed_error) {
    m.error_norm = plan.knot_speed_error->error_norm;
    double worst = 0.0;
    for (const auto& s : samples) worst = std::max(worst, std::abs(s.speed - *s.profile_speed));
    m.max_profile_deviation = worst;
  }
  const double s_end = plan.knot_s.back();
  const auto reference = tip_polyline(
      input.arm, [&](double s) { return Vec2(plan.path[0](s), plan.path[1](s)); }, 0.0, s_end,
      kReferencePointsPerKnot * (input.knots.size() - 1) + 1);
  std::vector<Vec2> tips;
  for (const auto& s : samples) tips.push_back(s.tip);
  m.max_path_deviation = max_distance(tips, reference);
  return m;
}

}  // namespace twolink::io
