#include <twolink/planner.hpp>

#include "methods.hpp"
#include "path_refinement.hpp"
#include "position_limits.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace twolink {

namespace detail {

// Each method's workspace, made the first time the method plans.
struct PlannerWorkspace {
  std::map<std::string, std::unique_ptr<MethodWorkspace>, std::less<>> methods;

  MethodWorkspace* of(const MethodEntry& entry) {
    auto it = methods.find(entry.method.name());
    if (it == methods.end())
      it =
          methods
              .emplace(entry.method.name(), entry.make_workspace ? entry.make_workspace() : nullptr)
              .first;
    return it->second.get();
  }
};

}  // namespace detail

Planner::Planner() : workspace_(std::make_unique<detail::PlannerWorkspace>()) {}
Planner::~Planner() = default;
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;

namespace {

// A kind the method refuses is invalid input naming the method and the key.
void require_supported(const MethodEntry& entry, const Problem& problem) {
  for (LimitKind kind : kLimitKinds)
    if (sets(problem, kind) && entry.handling(kind) == LimitHandling::refuses)
      throw InputError("method '" + entry.method.name() + "' cannot honour " +
                       std::string(config_key(kind)) + ": remove " + std::string(config_key(kind)) +
                       " or choose another method");
}

// The profile capped by the tip-speed limit: every breakpoint above it is
// lowered to it (the ramps between breakpoints then stay below it too).
Problem capped(Problem p) {
  if (p.profile && p.speed_limit)
    for (auto& b : p.profile->breakpoints) b.speed = std::min(b.speed, *p.speed_limit);
  return p;
}

// One elbow branch: the profile by knot, the geometry's refinement, the
// position limits on the executed path.
void plan_branch(const Problem& problem, const MethodOptions& options, const MethodEntry& entry,
                 MethodWorkspace* ws, Result& result) {
  const detail::PlanMethod method = [&](const Problem& p, Result& r) {
    entry.plan(p, options, ws, r);
  };
  // Most problems need neither rewrite: those are planned as given, not copied.
  std::optional<Problem> rewritten;
  if (problem.arc_length_profile || (problem.profile && problem.speed_limit))
    rewritten = capped(detail::with_knot_profile(problem));
  const Problem& p = rewritten ? *rewritten : problem;
  if (p.geometry) {
    detail::plan_on_geometry(p, method, detail::check_position_limits, result);
    return;
  }
  method(p, result);
  if (result.has_motion()) detail::check_position_limits(result);
}

void plan_elbow(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
                Result& result) {
  validate(problem);
  const MethodEntry& entry = method_entry(options.method);
  entry.validate_options(options);
  require_supported(entry, problem);
  MethodWorkspace* method_ws = ws.of(entry);
  if (problem.elbow != Elbow::automatic) {
    plan_branch(problem, options, entry, method_ws, result);
    return;
  }
  // Positive unless only negative keeps the position limits.
  Problem p = problem;
  p.elbow = Elbow::positive;
  try {
    plan_branch(p, options, entry, method_ws, result);
    return;
  } catch (const detail::PositionLimitError& positive) {
    p.elbow = Elbow::negative;
    try {
      plan_branch(p, options, entry, method_ws, result);
    } catch (const detail::PositionLimitError& negative) {
      throw InputError(
          std::string("elbow: auto: neither branch stays within limits.position; positive: ") +
          positive.what() + "; negative: " + negative.what());
    }
  }
}

void run(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
         Result& result) {
  plan_elbow(problem, options, ws, result);
  result.options = options;
}

}  // namespace

Status Planner::plan(const Problem& problem, const MethodOptions& options, Result& result) {
  try {
    run(problem, options, *workspace_, result);
  } catch (const InputError& e) {
    result = Result{};
    result.method = options.method;
    result.options = options;
    result.problem = problem;
    result.status = {StatusCode::invalid_input, e.what()};
  }
  return result.status;
}

Result plan(const Problem& problem, const MethodOptions& options) {
  detail::PlannerWorkspace ws;
  Result result;
  run(problem, options, ws, result);
  return result;
}

}  // namespace twolink
