#include <twolink/paper_example.hpp>
#include <twolink/path.hpp>
#include <twolink/planner.hpp>

#include "check.hpp"
#include "methods.hpp"
#include "path_refinement.hpp"
#include "position_limits.hpp"
#include "stop.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace twolink {

std::string_view to_string(Method method) {
  switch (method) {
    case Method::paper: return "paper";
    case Method::optimal: return "optimal";
  }
  return "unknown";
}

std::optional<Method> method_from_string(std::string_view name) {
  if (name == "paper") return Method::paper;
  if (name == "optimal") return Method::optimal;
  return std::nullopt;
}

std::string_view to_string(StatusCode code) {
  switch (code) {
    case StatusCode::ok: return "ok";
    case StatusCode::invalid_input: return "invalid_input";
    case StatusCode::limits_exceeded: return "limits_exceeded";
    case StatusCode::infeasible: return "infeasible";
    case StatusCode::not_converged: return "not_converged";
    case StatusCode::cancelled: return "cancelled";
  }
  return "unknown";
}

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

ArmParams paper_arm() {
  ArmParams arm;
  arm.l1 = arm.l2 = 1.6;
  arm.lc1 = arm.lc2 = 0.8;
  arm.m1 = arm.m2 = 1.0;
  arm.ma = 1.0;
  arm.mb = 4.0;
  arm.I1 = arm.I2 = 0.0;
  arm.g = 9.81;
  return arm;
}

JointLimits paper_limits() {
  JointLimits limits;
  limits.velocity = {0.35, 0.5};
  limits.acceleration = {0.4, 0.8};
  return limits;
}

Problem paper_problem(std::vector<Vec2> knots) {
  Problem p;
  p.arm = paper_arm();
  p.limits = paper_limits();
  p.knots = std::move(knots);
  return p;
}

Planner::Planner() : workspace_(std::make_unique<detail::PlannerWorkspace>()) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

namespace {

// The profile capped by the tip-speed limit: every breakpoint above it is
// lowered to it (the ramps between breakpoints then stay below it too).
Problem capped(Problem p) {
  if (p.profile && p.speed_limit)
    for (auto& b : p.profile->breakpoints) b.speed = std::min(b.speed, *p.speed_limit);
  return p;
}

// One elbow branch: the profile by knot, the geometry's refinement, the
// position limits on the executed path.
void plan_branch(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
                 Result& result) {
  const detail::PlanMethod method = [&](const Problem& p, Result& r) {
    detail::check_stop("between the refinement rounds of the geometric path");
    switch (options.method) {
      case Method::paper: detail::plan_paper(p, options.paper, ws, r); return;
      case Method::optimal: detail::plan_optimal(p, options.optimal, ws, r); return;
    }
    throw InputError("method: unknown method " + std::to_string(static_cast<int>(options.method)));
  };
  // Most problems need neither rewrite: those are planned as given, not copied.
  std::optional<Problem> rewritten;
  if (problem.arc_length_profile || (problem.profile && problem.speed_limit))
    rewritten = capped(detail::with_knot_profile(problem));
  const Problem& p = rewritten ? *rewritten : problem;
  if (p.geometry) {
    // The optimal method's tip path is phi(s), which no time law changes: the
    // refinement needs the time-optimal law alone, and the jerk-limited solve (up
    // to seconds a plan) runs once, on the refined knots, not in every round.
    const bool jerk_once = options.method == Method::optimal && p.limits.jerk;
    const detail::PlanMethod jerk_free = [&](const Problem& q, Result& r) {
      Problem free = q;
      free.limits.jerk.reset();
      method(free, r);
    };
    detail::plan_on_geometry(p, jerk_once ? jerk_free : method, detail::check_position_limits,
                             result);
    if (!jerk_once || result.status.code == StatusCode::infeasible) return;
    Problem refined = result.problem;
    refined.limits.jerk = p.limits.jerk;
    const auto deviation = result.max_path_deviation;
    const int rounds = result.path_refinements;
    method(refined, result);
    result.max_path_deviation = deviation;
    result.path_refinements = rounds;
    return;
  }
  method(p, result);
  if (result.status.code != StatusCode::infeasible) detail::check_position_limits(result);
}

void run(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
         Result& result) {
  validate(problem);
  if (problem.elbow != Elbow::automatic) {
    plan_branch(problem, options, ws, result);
    return;
  }
  // Positive unless only negative keeps the position limits.
  Problem p = problem;
  p.elbow = Elbow::positive;
  try {
    plan_branch(p, options, ws, result);
    return;
  } catch (const detail::PositionLimitError& positive) {
    p.elbow = Elbow::negative;
    try {
      plan_branch(p, options, ws, result);
    } catch (const detail::PositionLimitError& negative) {
      throw InputError(
          std::string("elbow: auto: neither branch stays within limits.position; positive: ") +
          positive.what() + "; negative: " + negative.what());
    }
  }
}

// The result of a plan whose stop_requested hook ended it.
void cancelled(const Problem& problem, const MethodOptions& options, const detail::Cancelled& c,
               Result& result) {
  result = Result{};
  result.method = options.method;
  result.problem = problem;
  result.status = {StatusCode::cancelled,
                   "stopped: stop_requested returned true " + c.where + "; nothing planned"};
}

}  // namespace

Status Planner::plan(const Problem& problem, const MethodOptions& options, Result& result) {
  const detail::StopScope scope(options.stop_requested);
  try {
    run(problem, options, *workspace_, result);
  } catch (const detail::Cancelled& c) {
    cancelled(problem, options, c, result);
  } catch (const InputError& e) {
    result = Result{};
    result.method = options.method;
    result.problem = problem;
    result.status = {StatusCode::invalid_input, e.what()};
  }
  return result.status;
}

Result plan(const Problem& problem, const MethodOptions& options) {
  const detail::StopScope scope(options.stop_requested);
  detail::PlannerWorkspace ws;
  Result result;
  try {
    run(problem, options, ws, result);
  } catch (const detail::Cancelled& c) {
    cancelled(problem, options, c, result);
  }
  return result;
}

}  // namespace twolink
