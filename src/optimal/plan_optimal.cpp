// The time-optimal method, step by step: the path and its grid (path.hpp), the
// stage constraints (constraints.hpp), TOPP-RA's passes (reachability.hpp) with
// the exact LP per stage (lp.hpp), refinement and tightening from the continuous
// check (continuous_check.hpp), then the time law and what it reports (time_law.hpp).
// With jerk limits the jerk-limited solver (src/jerk/) then replaces the time law.
#include <twolink/optimal.hpp>

#include <twolink/dynamics.hpp>

#include "check.hpp"
#include "jerk/plan_jerk.hpp"
#include "limit_checks.hpp"
#include "methods.hpp"
#include "optimal/constraints.hpp"
#include "optimal/continuous_check.hpp"
#include "optimal/path.hpp"
#include "optimal/reachability.hpp"
#include "optimal/time_law.hpp"
#include "optimal/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace twolink {

void validate(const OptimalOptions& options) {
  if (options.min_stages < 1)
    throw InputError("optimal.min_stages must be at least 1, got " +
                     std::to_string(options.min_stages));
  if (options.refine_factor < 1)
    throw InputError("optimal.refine_factor must be at least 1, got " +
                     std::to_string(options.refine_factor));
  if (options.min_stages > kMaxOptimalStages)
    throw InputError("optimal.min_stages must be at most " + std::to_string(kMaxOptimalStages) +
                     ", got " + std::to_string(options.min_stages));
  if (static_cast<double>(options.min_stages) * options.refine_factor > kMaxRefinedStages)
    throw InputError(
        "optimal.min_stages x optimal.refine_factor = " + std::to_string(options.min_stages) +
        " x " + std::to_string(options.refine_factor) + " must be at most " +
        detail::num(kMaxRefinedStages) + " (the finest grid a refinement may build)");
  if (options.max_refinements < 0)
    throw InputError("optimal.max_refinements must be non-negative, got " +
                     std::to_string(options.max_refinements));
}

namespace detail {

namespace {

// Holding still at an end knot needs the gravity torque alone.
void check_rest(const Problem& input, const Vec2& phi, std::size_t knot) {
  if (!input.limits.torque) return;
  const auto a = dynamics_coefficients(input.arm, phi);
  const Vec2 g(a.a14 * input.arm.g, a.a24 * input.arm.g);
  for (int j = 0; j < 2; ++j) {
    if (std::abs(g[j]) > (*input.limits.torque)[j])
      throw Infeasible{"limits.torque of joint " + std::to_string(j + 1) + " (" +
                       num((*input.limits.torque)[j]) +
                       " N m) cannot hold the arm at rest at knot " + std::to_string(knot + 1) +
                       " " + tip_at(input.arm, phi) + ": gravity needs " + num(std::abs(g[j])) +
                       " N m"};
  }
}

void solve_optimal(const Problem& input, const OptimalOptions& options, OptimalWorkspace& ws,
                   Result& result, OptimalDetails& plan) {
  const auto& arm = input.arm;
  const std::size_t n_knots = input.knots.size();
  plan.options = options;
  result.knot_angles = inverse_kinematics(arm, input.knots, input.elbow);
  check_rest(input, result.knot_angles.front(), 0);
  check_rest(input, result.knot_angles.back(), n_knots - 1);

  build_path(input.knots, result.knot_angles, plan.knot_s, plan.path);
  const double max_step = plan.knot_s.back() / options.min_stages;
  base_grid(arm, plan.path, plan.knot_s, max_step, ws.points);
  find_knots(ws.points, n_knots, plan.knot_grid);

  std::optional<StageConstraints> stages;
  const auto solve_grid = [&] {
    stages.emplace(input, plan.path, plan.knot_grid, ws);
    if (const auto stuck = solve(*stages, ws))
      throw Infeasible{"the limits admit no motion " +
                       where(arm, plan.knot_s, stages->grid(*stuck)) +
                       (input.limits.torque ? ": check limits.torque against gravity there" : "")};
  };
  solve_grid();

  // Refine the stages where an acceleration or torque limit binds to stages
  // of at most max_step / refine_factor, and solve again.
  if (options.refine_factor > 1) {
    const auto binding = [&](std::size_t i) { return acceleration_bound(*stages, ws, i); };
    if (refine_grid(arm, plan.path, max_step / options.refine_factor, binding, ws.points,
                    ws.refined)) {
      find_knots(ws.points, n_knots, plan.knot_grid);
      solve_grid();
    }
  }
  double worst = 0.0;
  for (plan.refinements = 0;; ++plan.refinements) {
    worst = check(*stages, ws);
    if (plan.refinements == options.max_refinements || !tighten(stages->stages(), ws)) break;
    // A tightened problem that admits no motion keeps the last result (and its
    // limit_ratio says by how much it exceeds a limit).
    const auto x_last = ws.x, u_last = ws.u;
    if (solve(*stages, ws)) {
      ws.x = x_last;
      ws.u = u_last;
      worst = check(*stages, ws);
      break;
    }
  }

  build_time_law(*stages, ws, plan, result);
  for (const auto& c : ws.checks) {
    result.maxima.velocity = result.maxima.velocity.cwiseMax(c.velocity);
    result.maxima.acceleration = result.maxima.acceleration.cwiseMax(c.acceleration);
    if (input.profile)
      plan.max_profile_excess = std::max(plan.max_profile_excess, c.profile_excess);
  }
  plan.limit_ratio = worst;
  report_profile(*stages, ws, plan, result);
  build_waypoints(*stages, ws, plan);
}

// A result without a plan, with its status.
void nothing_planned(const Problem& problem, const OptimalOptions& options, Status status,
                     Result& result) {
  result = Result{};
  result.method = Method::optimal;
  result.problem = problem;
  OptimalDetails details;
  details.options = options;
  result.details = std::move(details);
  result.status = std::move(status);
}

}  // namespace

void plan_optimal(const Problem& problem, const OptimalOptions& options, PlannerWorkspace& ws,
                  Result& result) {
  validate(options);
  result = Result{};
  result.method = Method::optimal;
  result.problem = problem;
  OptimalDetails details;
  std::optional<JerkStageMaxima> jerk_maxima;
  try {
    solve_optimal(problem, options, ws.optimal, result, details);
    if (problem.limits.jerk)
      jerk_maxima = solve_jerk_limited(problem, options, ws.jerk, details, result);
  } catch (const Infeasible& e) {
    nothing_planned(problem, options, {StatusCode::infeasible, e.message}, result);
    return;
  } catch (const NotConverged& e) {
    nothing_planned(problem, options, {StatusCode::not_converged, e.message}, result);
    return;
  }
  result.details = std::move(details);
  if (jerk_maxima) {
    // The solver's stage maxima and the Result's sampled and refined ones: the larger.
    result.stored_max_jerk = result.max_jerk().cwiseMax(jerk_maxima->jerk);
    if (problem.limits.torque)
      result.stored_max_torque = result.max_torque().cwiseMax(jerk_maxima->torque);
  }
  finish_limit_checks(result, kOptimalLimitTolerance);
  const auto& jerk = result.optimal()->jerk;
  const bool stuck = jerk_maxima && jerk_maxima->round_stopped && !result.limits_ok();
  if (jerk && (!jerk->converged || stuck)) {
    std::string message = "jerk-limited solve not converged: " + jerk->solver_message;
    if (stuck) message += ", and that law exceeds a limit";
    if (!result.status.ok()) message += "; " + result.status.message;
    result.status = {StatusCode::not_converged, std::move(message)};
  }
}

}  // namespace detail

}  // namespace twolink
