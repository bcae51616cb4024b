#include <twolink/path.hpp>
#include <twolink/problem.hpp>

#include "check.hpp"
#include "path_refinement.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace twolink {

namespace {

// The fields without a default are NaN until set: name the first one missing.
void require_set(const Problem& problem) {
  const ArmParams& a = problem.arm;
  const std::pair<const char*, double> arm[] = {
      {"arm.l1", a.l1}, {"arm.l2", a.l2}, {"arm.lc1", a.lc1}, {"arm.lc2", a.lc2},
      {"arm.m1", a.m1}, {"arm.m2", a.m2}, {"arm.g", a.g}};
  for (const auto& [name, value] : arm)
    if (std::isnan(value))
      throw InputError(std::string(name) + " must be finite, got nan (unset: it has no default)");
  for (int j = 0; j < 2; ++j) {
    const auto unset = [j](const char* limit) {  // built only for a message
      return InputError(std::string(limit) + "[" + std::to_string(j) + "] (joint " +
                        std::to_string(j + 1) +
                        ") must be finite, got nan (unset: it has no default)");
    };
    if (std::isnan(problem.limits.velocity[j])) throw unset("limits.velocity");
    if (std::isnan(problem.limits.acceleration[j])) throw unset("limits.acceleration");
  }
}

void validate_payload_range(const Problem& problem) {
  const PayloadRange& range = *problem.payload_range;
  for (const auto& [end, value] :
       {std::pair{"[0] (lightest)", range.lightest}, std::pair{"[1] (heaviest)", range.heaviest}})
    if (!std::isfinite(value) || value < 0.0 || value > kMaxArmMass)
      throw InputError(std::string("arm.mb") + end + " must be a payload in [0, " +
                       detail::num(kMaxArmMass) + "] kg, got " + detail::num(value));
  if (range.lightest > range.heaviest)
    throw InputError("arm.mb: [" + detail::num(range.lightest) + ", " +
                     detail::num(range.heaviest) +
                     "] must be [lightest, heaviest] with lightest <= heaviest");
  const double mb = problem.arm.mb;
  if (mb < range.lightest || mb > range.heaviest)
    throw InputError("arm.mb = " + detail::num(mb) + " kg must lie within the payload range [" +
                     detail::num(range.lightest) + ", " + detail::num(range.heaviest) + "] kg");
}

void validate_ends(const Problem& problem) {
  detail::require_non_negative("path.start_speed", problem.start_speed);
  detail::require_non_negative("path.end_speed", problem.end_speed);
  if (problem.start_acceleration)
    detail::require_finite("path.start_acceleration", *problem.start_acceleration);
  if (problem.end_acceleration)
    detail::require_finite("path.end_acceleration", *problem.end_acceleration);
  if (problem.start_acceleration && problem.start_speed == 0.0 && !problem.start_state)
    throw InputError("path.start_acceleration needs path.start_speed > 0 or start_state: a plan "
                     "from rest starts with zero path acceleration");
  if (problem.end_acceleration && problem.end_speed == 0.0)
    throw InputError("path.end_acceleration needs path.end_speed > 0: a plan to rest ends with "
                     "zero path acceleration");
  if (problem.start_state) {
    const auto& st = *problem.start_state;
    for (int j = 0; j < 2; ++j) {
      detail::require_finite("start_state.phi[" + std::to_string(j) + "]", st.phi[j]);
      detail::require_finite("start_state.dphi[" + std::to_string(j) + "]", st.dphi[j]);
    }
  }
}

}  // namespace

std::vector<double> payloads_to_check(const Problem& problem) {
  if (!problem.payload_range) return {problem.arm.mb};
  return {problem.payload_range->lightest, problem.payload_range->heaviest};
}

Problem with_start_state(const Problem& problem) {
  if (!problem.start_state) return problem;
  using detail::num;
  const StartState& st = *problem.start_state;
  Problem p = problem;
  const Vec2 tip = forward_kinematics(p.arm, st.phi);
  const Vec2& first = p.knots.front();
  const double gap = (tip - first).norm();
  if (gap > kStartOnPath)
    throw InputError("start_state.phi puts the tip at (y=" + num(tip[0]) + ", z=" + num(tip[1]) +
                     "), " + num(gap) + " m from the path's start (y=" + num(first[0]) +
                     ", z=" + num(first[1]) + "): start the path there");
  const Elbow branch = st.phi[1] >= 0.0 ? Elbow::positive : Elbow::negative;
  if (p.elbow == Elbow::automatic) p.elbow = branch;
  const Vec2 own = inverse_kinematics(p.arm, first, p.elbow);
  if ((own - st.phi).norm() > kStartOnPathAngle)
    throw InputError("start_state.phi (" + num(st.phi[0]) + ", " + num(st.phi[1]) +
                     " rad) is not the elbow branch's pose at the path's start (" + num(own[0]) +
                     ", " + num(own[1]) + " rad): set elbow to the state's branch (" +
                     (branch == Elbow::positive ? "positive" : "negative") + ")");
  const Vec2 velocity = jacobian(p.arm, st.phi) * st.dphi;  // [m/s] of the tip
  const double speed = velocity.norm();
  if (speed > 0.0) {
    const Vec2 tangent = p.geometry ? p.geometry->segments().front().tangent(0.0)
                                    : Vec2((p.knots[1] - first).normalized());
    const double angle = std::atan2(std::abs(tangent[0] * velocity[1] - tangent[1] * velocity[0]),
                                    tangent.dot(velocity));
    if (angle > kStartTangentAngle)
      throw InputError("start_state.dphi moves the tip at " + num(speed) + " m/s in a direction " +
                       num(angle) + " rad (" + num(angle * 180.0 / std::numbers::pi) +
                       " deg) from the path's tangent at its start (at most " +
                       num(kStartTangentAngle) + " rad): the tip must move along the path");
  }
  // The state sets the speed; a start_speed beside it must be the same (a
  // resolved problem planned again).
  constexpr double kSameSpeed = 1e-12;  // relative: round-off of J dphi
  if (problem.start_speed != 0.0 && std::abs(problem.start_speed - speed) > kSameSpeed * speed)
    throw InputError("path.start_speed (" + num(problem.start_speed) + " m/s) and start_state (" +
                     num(speed) +
                     " m/s along the path) both set the start speed: give one of them");
  p.start_speed = speed;
  return p;
}

void validate(const Problem& problem) {
  require_set(problem);
  validate(problem.arm);
  if (problem.payload_range) validate_payload_range(problem);
  validate_knots(problem.knots);
  validate(problem.limits);
  if (problem.profile) validate(*problem.profile, problem.knots.size());
  if (problem.profile && problem.arc_length_profile)
    throw InputError("speed_profile: give it by knot or by arc_length, not both");
  if (problem.tolerance) detail::require_positive("path.tolerance", *problem.tolerance);
  detail::validate_tolerance(problem);
  if (problem.speed_limit) detail::require_positive("speed_limit", *problem.speed_limit);
  validate_ends(problem);
  if (problem.cell) validate(*problem.cell);
  if (problem.geometry) {
    // The knots must be the geometry's own (the planner refines them together).
    constexpr double kOnGeometry = 1e-9;  // [m]
    const auto& own = problem.geometry->knots();
    if (own.size() != problem.knots.size())
      throw InputError("path: " + std::to_string(problem.knots.size()) +
                       " knots but the geometric path has " + std::to_string(own.size()));
    for (std::size_t i = 0; i < own.size(); ++i)
      if ((own[i] - problem.knots[i]).norm() > kOnGeometry)
        throw InputError("knot " + std::to_string(i + 1) +
                         " (y=" + detail::num(problem.knots[i][0]) +
                         ", z=" + detail::num(problem.knots[i][1]) +
                         ") is not the geometric path's knot (y=" + detail::num(own[i][0]) +
                         ", z=" + detail::num(own[i][1]) + ")");
  }
}

}  // namespace twolink
