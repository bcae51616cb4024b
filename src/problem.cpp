#include <twolink/path.hpp>
#include <twolink/problem.hpp>

#include "check.hpp"
#include "path_refinement.hpp"

#include <cmath>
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

}  // namespace

std::vector<double> payloads_to_check(const Problem& problem) {
  if (!problem.payload_range) return {problem.arm.mb};
  return {problem.payload_range->lightest, problem.payload_range->heaviest};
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
