#include "limit_checks.hpp"

#include "check.hpp"

#include <twolink/dynamics.hpp>

namespace twolink::detail {

LimitChecks check_limits(const Maxima& maxima, const JointLimits& limits, double tolerance) {
  LimitChecks c;
  c.tolerance = tolerance;
  c.velocity_ratio = maxima.velocity.cwiseQuotient(limits.velocity);
  c.acceleration_ratio = maxima.acceleration.cwiseQuotient(limits.acceleration);
  if (limits.torque && maxima.torque) c.torque_ratio = maxima.torque->cwiseQuotient(*limits.torque);
  if (limits.jerk && maxima.jerk) c.jerk_ratio = maxima.jerk->cwiseQuotient(*limits.jerk);
  return c;
}

std::string exceeded_limits(const LimitChecks& checks, const Maxima& maxima,
                            const JointLimits& limits) {
  std::string out;
  const auto add = [&](const char* what, const Vec2& ratio, const Vec2& peak, const Vec2& limit,
                       const char* unit, bool ok) {
    if (ok) return;
    for (int j = 0; j < 2; ++j) {
      if (ratio[j] <= 1.0) continue;
      if (!out.empty()) out += "; ";
      out += "joint " + std::to_string(j + 1) + " " + what + " " + num(peak[j]) + " " + unit +
             " is " + num(100.0 * ratio[j]) + " % of its limit " + num(limit[j]) + " " + unit;
    }
  };
  add("velocity", checks.velocity_ratio, maxima.velocity, limits.velocity, "rad/s",
      checks.holds(LimitKind::velocity));
  add("acceleration", checks.acceleration_ratio, maxima.acceleration, limits.acceleration,
      "rad/s^2", checks.holds(LimitKind::acceleration));
  if (checks.torque_ratio)
    add("torque", *checks.torque_ratio, *maxima.torque, *limits.torque, "N m",
        checks.holds(LimitKind::torque));
  if (checks.jerk_ratio)
    add("jerk", *checks.jerk_ratio, *maxima.jerk, *limits.jerk, "rad/s^3",
        checks.holds(LimitKind::jerk));
  return out;
}

void finish_limit_checks(Result& result, double tolerance) {
  const JointLimits& limits = result.problem.limits;
  if (limits.torque) result.maxima.torque = result.max_torque();
  if (limits.jerk) result.maxima.jerk = result.max_jerk();
  result.checks = check_limits(result.maxima, limits, tolerance);
  std::string exceeded = exceeded_limits(result.checks, result.maxima, limits);
  if (const auto& cap = result.problem.speed_limit) {
    const double speed = result.max_tip_speed();
    result.checks.tip_speed_ratio = speed / *cap;
    if (!result.checks.holds(LimitKind::speed_limit))
      exceeded += std::string(exceeded.empty() ? "" : "; ") + "tip speed " + num(speed) +
                  " m/s is " + num(100.0 * *result.checks.tip_speed_ratio) + " % of speed_limit " +
                  num(*cap) + " m/s";
  }
  if (result.checks.all_hold()) {
    result.status = {};
  } else {
    result.status = {StatusCode::limits_exceeded, "limits exceeded: " + exceeded};
  }
}

std::optional<std::string> gravity_at_rest_excess(const Problem& problem, const Vec2& phi,
                                                  std::size_t knot) {
  if (!problem.limits.torque) return std::nullopt;
  const auto a = dynamics_coefficients(problem.arm, phi);
  const Vec2 g(a.a14 * problem.arm.g, a.a24 * problem.arm.g);
  for (int j = 0; j < 2; ++j) {
    if (std::abs(g[j]) <= (*problem.limits.torque)[j]) continue;
    const Vec2 tip = forward_kinematics(problem.arm, phi);
    return "limits.torque of joint " + std::to_string(j + 1) + " (" +
           num((*problem.limits.torque)[j]) + " N m) cannot hold the arm at rest at knot " +
           std::to_string(knot + 1) + " (y=" + num(tip[0]) + ", z=" + num(tip[1]) +
           "): gravity needs " + num(std::abs(g[j])) + " N m";
  }
  return std::nullopt;
}

}  // namespace twolink::detail
