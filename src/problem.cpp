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

}  // namespace

void validate(const Problem& problem) {
  require_set(problem);
  validate(problem.arm);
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
