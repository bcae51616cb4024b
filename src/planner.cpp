#include <twolink/planner.hpp>

#include "cell/clearance_check.hpp"
#include "methods.hpp"
#include "path_refinement.hpp"
#include "position_limits.hpp"
#include "program/joined.hpp"
#include "program/stop_corners.hpp"
#include "stop.hpp"

#include <algorithm>
#include <cmath>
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
  if (sets(problem, LimitKind::moving_obstacles) &&
      entry.handling(LimitKind::moving_obstacles) == LimitHandling::refuses)
    throw InputError("method '" + entry.method.name() +
                     "' cannot honour moving obstacles: obstacle '" + first_moving(*problem.cell) +
                     "' moves (cell.obstacles motion); remove its motion or choose a method that "
                     "keeps clear of moving obstacles");
  for (LimitKind kind : kLimitKinds)
    if (sets(problem, kind) && entry.handling(kind) == LimitHandling::refuses)
      throw InputError("method '" + entry.method.name() + "' cannot honour " +
                       std::string(config_key(kind)) + ": remove " + std::string(config_key(kind)) +
                       " or choose another method");
  if (problem.moving_ends() && !entry.moving_ends) {
    const char* key = problem.start_state          ? "start_state"
                      : problem.start_speed != 0.0 ? "path.start_speed"
                      : problem.end_speed != 0.0   ? "path.end_speed"
                      : problem.start_acceleration ? "path.start_acceleration"
                                                   : "path.end_acceleration";
    throw InputError("method '" + entry.method.name() +
                     "' plans from rest to rest and cannot honour " + key + ": remove " + key +
                     " or choose method: optimal");
  }
}

// The profile capped by the tip-speed limit: every breakpoint above it is
// lowered to it (the ramps between breakpoints then stay below it too).
Problem capped(Problem p) {
  if (p.profile && p.speed_limit)
    for (auto& b : p.profile->breakpoints) b.speed = std::min(b.speed, *p.speed_limit);
  return p;
}

void plan_branch(const Problem& problem, const MethodOptions& options, const MethodEntry& entry,
                 MethodWorkspace* ws, Result& result);

// A path with stop corners: each part between them planned from rest to rest as
// a problem of its own, then the parts joined. False when there is no corner.
// The fewest base stages of a part between stop corners: a short part keeps a
// grid fine enough for its own rise and fall of speed.
constexpr int kMinPartStages = 25;

// A part's options: optimal.min_stages sets the stage length of the whole path
// (its length / min_stages), so each part gets its share of the stages by length;
// every part with the whole's count would plan the path on a grid as many times
// finer as it has parts, for no accuracy the checks ask for.
MethodOptions part_options(const MethodOptions& options, const Problem& part,
                           const Problem& whole) {
  MethodOptions out = options;
  const double share = part.geometry->length() / whole.geometry->length();
  out.optimal.min_stages =
      std::clamp(static_cast<int>(std::ceil(share * options.optimal.min_stages)),
                 std::min(kMinPartStages, options.optimal.min_stages), options.optimal.min_stages);
  return out;
}

bool plan_stop_corners(const Problem& p, const MethodOptions& options, const MethodEntry& entry,
                       MethodWorkspace* ws, Result& result) {
  std::vector<Problem> pieces = detail::split_at_stop_corners(p);
  if (pieces.empty()) return false;
  std::vector<detail::JoinPart> parts;
  double clock = p.cell_time;  // each part meets the moving obstacles at its own start
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    Result part;
    pieces[k].cell_time = clock;
    plan_branch(pieces[k], part_options(options, pieces[k], p), entry, ws, part);
    clock += part.duration;
    if (!part.has_motion()) {
      result = std::move(part);
      result.status.message = "part " + std::to_string(k + 1) + " of " +
                              std::to_string(pieces.size()) +
                              " (between stop corners): " + result.status.message;
      return true;
    }
    parts.push_back({std::move(part), 0.0});
  }
  detail::join_parts(std::move(parts), p, false, result);
  result.options = options;  // the whole's, not a part's share of the stages
  return true;
}

// One elbow branch: the profile by knot, the geometry's refinement, the
// position limits on the executed path.
void plan_branch(const Problem& problem, const MethodOptions& options, const MethodEntry& entry,
                 MethodWorkspace* ws, Result& result) {
  const detail::PlanMethod method = [&](const Problem& p, Result& r) {
    detail::check_stop("between the refinement rounds of the geometric path");
    entry.plan(p, options, ws, r);
  };
  // Most problems need neither rewrite: those are planned as given, not copied.
  std::optional<Problem> rewritten;
  if (problem.arc_length_profile || (problem.profile && problem.speed_limit))
    rewritten = capped(detail::with_knot_profile(problem));
  const Problem& p = rewritten ? *rewritten : problem;
  if (plan_stop_corners(p, options, entry, ws, result)) return;
  if (p.geometry && entry.plan_path) {
    // The method's tip path does not depend on its time law (the optimal
    // method's phi(s)): the refinement measures the joint path alone, and the
    // time law (up to seconds a plan with jerk limits) is planned once, on the
    // refined knots, not in every round.
    const detail::PlanMethod path_only = [&](const Problem& q, Result& r) {
      detail::check_stop("between the refinement rounds of the geometric path");
      entry.plan_path(q, r);
    };
    // A path beyond the position limits: the planned motion names where and when.
    const auto check_round = [&](const Result& r) {
      try {
        detail::check_position_limits(r);
      } catch (const detail::PositionLimitError&) {
        Result planned;
        method(r.problem, planned);
        detail::check_position_limits(planned);
        throw;
      }
    };
    detail::plan_on_geometry(p, path_only, check_round, result);
    const Problem refined = result.problem;
    const auto deviation = result.max_path_deviation;
    const int rounds = result.path_refinements;
    method(refined, result);
    if (result.status.code == StatusCode::infeasible) return;
    result.max_path_deviation = deviation;
    result.path_refinements = rounds;
    return;
  }
  if (p.geometry) {
    detail::plan_on_geometry(p, method, detail::check_position_limits, result);
    return;
  }
  // A joint path that does not depend on its time law is checked against the
  // fixed obstacles before the time law is planned.
  if (entry.plan_path && p.cell && p.cell->has_static()) {
    Result path;
    entry.plan_path(p, path);
    detail::check_path_clearance(path);
  }
  method(p, result);
  if (result.has_motion()) detail::check_position_limits(result);
}

// One elbow branch with the cell: the knots' poses first (before any timing),
// the planned motion after.
void plan_branch_in_cell(const Problem& problem, const MethodOptions& options,
                         const MethodEntry& entry, MethodWorkspace* ws, Result& result) {
  detail::check_knot_clearance(problem);
  plan_branch(problem, options, entry, ws, result);
  detail::finish_clearance(result);
}

// The result of a branch that comes too close to an obstacle: nothing planned.
void infeasible(const Problem& problem, const MethodOptions& options, const std::string& why,
                Result& result) {
  result = Result{};
  result.method = options.method;
  result.options = options;
  result.problem = problem;
  result.status = {StatusCode::infeasible, why};
}

void plan_elbow(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
                Result& result, bool throw_clearance) {
  validate(problem);
  const MethodEntry& entry = method_entry(options.method);
  entry.validate_options(options);
  require_supported(entry, problem);
  MethodWorkspace* method_ws = ws.of(entry);
  if (problem.elbow != Elbow::automatic) {
    try {
      plan_branch_in_cell(problem, options, entry, method_ws, result);
    } catch (const detail::ClearanceError& e) {
      if (throw_clearance) throw;
      infeasible(problem, options, e.what(), result);
    }
    return;
  }
  // Positive unless only negative keeps the position limits and the clearance.
  // What each branch hits, for the message when neither does.
  struct Hit {
    std::string what;
    bool position = false;  // limits.position (else cell.clearance)
  };
  const auto attempt = [&](Elbow elbow) -> std::optional<Hit> {
    Problem p = problem;
    p.elbow = elbow;
    try {
      plan_branch_in_cell(p, options, entry, method_ws, result);
    } catch (const detail::PositionLimitError& e) {
      return Hit{e.what(), true};
    } catch (const detail::ClearanceError& e) {
      return Hit{e.what(), false};
    }
    return std::nullopt;
  };
  const auto positive = attempt(Elbow::positive);
  if (!positive) return;
  const auto negative = attempt(Elbow::negative);
  if (!negative) {
    result.elbow_choice = "elbow: auto took the negative branch: the positive one " +
                          std::string(positive->position ? "leaves limits.position: "
                                                         : "does not keep cell.clearance: ") +
                          positive->what;
    return;
  }
  if (positive->position && negative->position)
    throw InputError(
        std::string("elbow: auto: neither branch stays within limits.position; positive: ") +
        positive->what + "; negative: " + negative->what);
  infeasible(problem, options,
             "elbow: auto: neither branch keeps cell.clearance and limits.position; positive: " +
                 positive->what + "; negative: " + negative->what,
             result);
}

void run(const Problem& problem, const MethodOptions& options, detail::PlannerWorkspace& ws,
         Result& result, bool throw_clearance = false) {
  if (problem.start_state) {
    validate(problem);
    require_supported(method_entry(options.method), problem);
    plan_elbow(with_start_state(problem), options, ws, result, throw_clearance);
    result.options = options;
    return;
  }
  plan_elbow(problem, options, ws, result, throw_clearance);
  result.options = options;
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
    result.options = options;
    result.problem = problem;
    result.status = {StatusCode::invalid_input, e.what()};
  }
  return result.status;
}

namespace {

Result plan_throwing(const Problem& problem, const MethodOptions& options, bool throw_clearance) {
  const detail::StopScope scope(options.stop_requested);
  detail::PlannerWorkspace ws;
  Result result;
  try {
    run(problem, options, ws, result, throw_clearance);
  } catch (const detail::Cancelled& c) {
    cancelled(problem, options, c, result);
  }
  return result;
}

}  // namespace

Result plan(const Problem& problem, const MethodOptions& options) {
  return plan_throwing(problem, options, false);
}

Result detail::plan_keeping_clearance_errors(const Problem& problem, const MethodOptions& options) {
  return plan_throwing(problem, options, true);
}

}  // namespace twolink
