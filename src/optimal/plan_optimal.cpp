// The time-optimal method, step by step: the path and its grid (path.hpp), the
// stage constraints (constraints.hpp), TOPP-RA's passes (reachability.hpp) with
// the exact LP per stage (lp.hpp), refinement and tightening from the continuous
// check (continuous_check.hpp), then the time law and what it reports (time_law.hpp).
// With jerk limits the jerk-limited solver (src/jerk/) then replaces the time law.
#include <twolink/optimal.hpp>

#include <twolink/dynamics.hpp>

#include "cell/clearance_check.hpp"
#include "check.hpp"
#include "jerk/plan_jerk.hpp"
#include "limit_checks.hpp"
#include "methods.hpp"
#include "optimal/constraints.hpp"
#include "optimal/continuous_check.hpp"
#include "optimal/path.hpp"
#include "optimal/reachability.hpp"
#include "optimal/st_moving.hpp"
#include "optimal/time_law.hpp"
#include "optimal/workspace.hpp"
#include "stop.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

namespace twolink {

namespace detail {

namespace {

// Holding still at an end knot needs the gravity torque alone.
void check_rest(const Problem& input, const Vec2& phi, std::size_t knot) {
  if (auto why = gravity_at_rest_excess(input, phi, knot)) throw Infeasible{std::move(*why)};
}

// A profile at rest between two breakpoints holds the tip still there: no motion
// reaches the end (the reachability would blame the limits).
void check_profile_moves(const Problem& input) {
  if (!input.profile) return;
  const auto& bp = input.profile->breakpoints;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i)
    if (bp[i].speed == 0.0 && bp[i + 1].speed == 0.0)
      throw Infeasible{"speed_profile is 0 m/s from knot " + std::to_string(bp[i].knot) +
                       " to knot " + std::to_string(bp[i + 1].knot) + " (speed_profile[" +
                       std::to_string(i) + "] and [" + std::to_string(i + 1) +
                       "]): the tip may not move there; give the profile a positive speed "
                       "between them"};
}

// The quadratic interpolation of A, B and g over a stage errs by the cube of
// the joint motion on it (about 1e-8 relative on the tests' grids, where a
// stage turns a joint by a few milliradians): the stage maxima are widened by
// this much so that a dense sampling of the motion never finds more.
constexpr double kStageTorqueMargin = 1e-5;  // relative

// Why no motion starts or ends at a moving end's speed, for the message.
std::string moving_end_note(const Problem& input, std::size_t stuck, std::size_t stages) {
  if (stuck == 0 && input.start_speed > 0.0)
    return ": path.start_speed " + num(input.start_speed) +
           " m/s is beyond the limits there or too fast to reach the end";
  if (stuck == stages && input.end_speed > 0.0)
    return ": path.end_speed " + num(input.end_speed) + " m/s is beyond the limits there";
  return "";
}

// phi_s at a moving end: the joint path leaves (or enters) along the start
// state's tip velocity or the geometry's tangent at unit tip speed per unit s, so
// that plans meeting there at one speed meet with one joint velocity.
EndSlopes end_slopes(const Problem& input, const std::vector<Vec2>& angles) {
  EndSlopes out;
  const auto slope = [&](const Vec2& phi, const Vec2& tangent, const char* key) {
    const Mat2 jac = jacobian(input.arm, phi);
    // Below this |det J| / (l1 l2) the tip cannot move along every direction.
    constexpr double kSingular = 1e-9;
    if (std::abs(jac.determinant()) < kSingular * input.arm.l1 * input.arm.l2)
      throw InputError(std::string(key) + ": the arm is stretched out or folded at that end " +
                       tip_at(input.arm, phi) +
                       ": a moving end needs a pose that can move the tip");
    return Vec2(jac.inverse() * tangent.normalized());
  };
  if (input.start_speed > 0.0 && (input.start_state || input.geometry)) {
    const Vec2 t = input.start_state
                       ? Vec2(jacobian(input.arm, input.start_state->phi) * input.start_state->dphi)
                       : input.geometry->segments().front().tangent(0.0);
    out[0] = slope(angles.front(), t, "path.start_speed");
  }
  if (input.end_speed > 0.0 && input.geometry) {
    const Segment& last = input.geometry->segments().back();
    out[1] = slope(angles.back(), last.tangent(last.length), "path.end_speed");
  }
  return out;
}

void solve_optimal(const Problem& input, const OptimalOptions& options, OptimalWorkspace& ws,
                   Result& result, OptimalSolution& plan, const MovingObstacles& moving) {
  const auto& arm = input.arm;
  check_profile_moves(input);
  const std::size_t n_knots = input.knots.size();
  plan.options = options;
  result.knot_angles = inverse_kinematics(arm, input.knots, input.elbow);
  if (input.start_speed == 0.0) check_rest(input, result.knot_angles.front(), 0);
  if (input.end_speed == 0.0) check_rest(input, result.knot_angles.back(), n_knots - 1);

  build_path(input.knots, result.knot_angles, plan.knot_s, plan.path,
             end_slopes(input, result.knot_angles));
  const double max_step = plan.knot_s.back() / options.min_stages;
  base_grid(arm, plan.path, plan.knot_s, max_step, ws.points);
  find_knots(ws.points, n_knots, plan.knot_grid);

  std::optional<StageConstraints> stages;
  const auto solve_grid = [&] {
    stages.emplace(input, plan.path, plan.knot_grid, ws);
    if (const auto stuck = solve(*stages, ws))
      throw Infeasible{"the limits admit no motion " +
                       where(arm, plan.knot_s, stages->grid(*stuck)) +
                       moving_end_note(input, *stuck, stages->stages()) +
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
    check_stop("between the refinements of the time-optimal grid");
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

  // Around moving obstacles: the free law's grid and sets, a law that keeps
  // the clearance in its place, checked between grid points as the free one.
  std::optional<StLaw> moving_law;
  double free_duration = 0.0;
  if (moving) {
    bool changed = false;
    moving_law = replace_by_moving_law(*stages, ws, moving(*stages), free_duration, changed);
    if (changed) worst = check(*stages, ws);
  }
  build_time_law(*stages, ws, plan, result);
  for (const auto& c : ws.checks) {
    result.maxima.velocity = result.maxima.velocity.cwiseMax(c.velocity);
    result.maxima.acceleration = result.maxima.acceleration.cwiseMax(c.acceleration);
    if (input.profile)
      plan.max_profile_excess = std::max(plan.max_profile_excess, c.profile_excess);
  }
  if (input.limits.torque) {
    // The torque maxima from the stage checks, which interpolate A, B and g
    // between exact path points a stage apart, and gravity alone at rest before
    // the start and after the end: a dense sampling of the motion's torque
    // (nine inverse dynamics a stage) would cost five times the whole plan.
    Vec2 torque =
        stages->grid(0).g.cwiseAbs().cwiseMax(stages->grid(stages->stages()).g.cwiseAbs());
    for (const auto& c : ws.checks) torque = torque.cwiseMax(c.torque);
    result.maxima.torque = torque * (1.0 + kStageTorqueMargin);
  }
  plan.limit_ratio = worst;
  report_profile(*stages, ws, plan, result);
  build_waypoints(*stages, ws, plan);
  if (moving_law) add_waits(*moving_law, input.cell_time, free_duration, plan, result);
}

// A longer time limit is none: past about 290 years the steady clock's
// nanoseconds overflow, so the deadline is capped at a year.
constexpr double kLongestTimeLimit = 3.2e7;  // [s]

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

void plan_optimal_path(const Problem& problem, Result& result) {
  result = Result{};
  result.method = Method::optimal;
  result.problem = problem;
  result.knot_angles = inverse_kinematics(problem.arm, problem.knots, problem.elbow);
  std::vector<double> knot_s;
  JointPath path;
  build_path(problem.knots, result.knot_angles, knot_s, path);
  result.motion = Motion::in_time(path);
  result.duration = result.motion.duration();
}

void plan_optimal(const Problem& problem, const OptimalOptions& options, OptimalMethodWorkspace& ws,
                  Result& result) {
  plan_optimal_with(problem, options, ws, result, cell_moving_obstacles(problem));
}

void plan_optimal_with(const Problem& problem, const OptimalOptions& options,
                       OptimalMethodWorkspace& ws, Result& result, const MovingObstacles& moving) {
  validate(options);
  // The jerk-limited solve bounds the torque of one payload only.
  if (problem.limits.jerk && problem.limits.torque && problem.payload_range)
    throw InputError(
        "arm.mb: a payload range with limits.torque is not kept by the jerk-limited solve "
        "(limits.jerk): give one payload, or remove limits.jerk");
  // Without a jerk limit the path acceleration is constant on each stage and
  // jumps between stages: a stated end acceleration would hold on one stage of a
  // grid the user does not choose, and the plans it joins would still meet with
  // a jump in acceleration one stage later. The jerk-limited solve keeps the
  // acceleration continuous and honours it.
  if (!problem.limits.jerk && (problem.start_acceleration || problem.end_acceleration))
    throw InputError(std::string(problem.start_acceleration ? "path.start_acceleration"
                                                            : "path.end_acceleration") +
                     ": the time-optimal law without a jerk limit jumps in acceleration at "
                     "every stage, so an end acceleration would hold for no time: remove it, or "
                     "give limits.jerk (the jerk-limited solve honours it)");
  result = Result{};
  result.method = Method::optimal;
  result.problem = problem;
  OptimalSolution solution;
  std::optional<JerkStageMaxima> jerk_maxima;
  // The jerk-limited plan's time limit counts from here: the jerk-free pass too.
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(std::min(options.jerk.time_limit, kLongestTimeLimit)));
  try {
    solve_optimal(problem, options, ws.optimal, result, solution, moving);
    if (problem.limits.jerk)
      jerk_maxima = solve_jerk_limited(problem, options, deadline, ws.jerk, solution, result);
  } catch (const Infeasible& e) {
    nothing_planned(problem, options, {StatusCode::infeasible, e.message}, result);
    return;
  } catch (const NotConverged& e) {
    nothing_planned(problem, options, {StatusCode::not_converged, e.message}, result);
    return;
  }
  result.motion.path = std::move(solution.path);
  result.motion.law = std::move(solution.law);
  // A rest's place as the cell's outputs give it: the tip's arc length.
  for (CellWait& w : result.cell_waits)
    w.s = tip_arc_length(problem.arm, result.motion, w.t_start - problem.cell_time);
  const std::optional<JerkSolveReport> jerk = solution.jerk;
  result.details = static_cast<OptimalDetails&&>(std::move(solution));
  if (jerk_maxima) {
    // The solver's stage maxima and the Result's sampled and refined ones: the larger.
    result.maxima.jerk = result.max_jerk().cwiseMax(jerk_maxima->jerk);
    if (problem.limits.torque)
      result.maxima.torque = result.max_torque().cwiseMax(jerk_maxima->torque);
  }
  finish_limit_checks(result, kOptimalLimitTolerance);
  const bool stuck = jerk_maxima && jerk_maxima->round_stopped && !result.checks.all_hold();
  const bool timed_out = jerk_maxima && jerk_maxima->timed_out;
  if (jerk && (!jerk->converged || stuck || timed_out)) {
    std::string message = "jerk-limited solve not converged: " + jerk->solver_message;
    if (timed_out)
      message += "; the motion returned takes " + num(result.duration) + " s (" +
                 num(jerk->jerk_free_duration) + " s without jerk limits) and " +
                 (result.checks.all_hold() ? "keeps every limit" : "exceeds a limit");
    else if (stuck)
      message += ", and that law exceeds a limit";
    if (!result.status.ok()) message += "; " + result.status.message;
    result.status = {StatusCode::not_converged, std::move(message)};
  }
}

}  // namespace detail

}  // namespace twolink
