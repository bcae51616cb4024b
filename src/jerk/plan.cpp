// plan_jerk_limited: validation, the grid, the NLP, the continuous check and
// the bounded tightening rounds.
#include "jerk/detail.hpp"

#include "check.hpp"
#include "optimal/workspace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace twolink::jerk {

using detail::num;

void validate(const JerkLimitedOptions& o) {
  if (o.min_stages < 1)
    throw InputError("jerk.min_stages must be at least 1, got " + std::to_string(o.min_stages));
  if (o.end_grading < 0 || o.end_grading > 30)
    throw InputError("jerk.end_grading must be in [0, 30], got " + std::to_string(o.end_grading));
  if (o.max_refinements < 0)
    throw InputError("jerk.max_refinements must be non-negative, got " +
                     std::to_string(o.max_refinements));
  if (o.max_iterations < 1)
    throw InputError("jerk.max_iterations must be at least 1, got " +
                     std::to_string(o.max_iterations));
  if (!(o.tolerance > 0.0 && o.tolerance <= 1e-3))
    throw InputError("jerk.tolerance must be in (0, 1e-3], got " + num(o.tolerance));
}

namespace {

// Tightening aims this far inside the limit, so one round normally suffices.
constexpr double kTightenMargin = 2e-5;
// Largest mismatch [relative to the path length] between a stage's integrated
// end position and its grid point that still counts as a consistent law.
constexpr double kStateDefect = 1e-7;
// A warm-started round that needs more iterations than this has stalled (they
// take 10-70 on the test paths): restart it without the multipliers.
constexpr int kWarmIterations = 200;

// Every NLP solve of one plan: the iterations of each solver and the wall time.
struct SolveLog {
  int interior_point = 0, ipopt = 0;
  double seconds = 0.0;  // [s]
  template <class Solve>
  NlpOutcome run(Solve&& solve) {
    const auto start = std::chrono::steady_clock::now();
    NlpOutcome out = solve();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    (out.solver == JerkSolver::ipopt ? ipopt : interior_point) += out.iterations;
    return out;
  }
};

// Tightens, on every stage whose continuous maxima exceed a limit by more than
// kJerkRefineThreshold, that limit there (the jerk on the stage; acceleration,
// torque and speed at both its grid points).
void tighten(const Problem& problem, const std::vector<StageMaxima>& checks, Tightening& tight) {
  const auto& limits = problem.limits;
  const auto shrink = [](double ratio) { return 1.0 / (ratio * (1.0 + kTightenMargin)); };
  for (std::size_t k = 0; k < checks.size(); ++k) {
    const StageMaxima& m = checks[k];
    if (!(m.worst() > 1.0 + kJerkRefineThreshold)) continue;
    for (int j = 0; j < 2; ++j) {
      const double jr = m.jerk[j] / problem.jerk[j],
                   ar = m.acceleration[j] / limits.acceleration[j];
      if (jr > 1.0 + kJerkRefineThreshold) tight.jerk[k][j] *= shrink(jr);
      for (const std::size_t i : {k, k + 1}) {
        if (ar > 1.0 + kJerkRefineThreshold) tight.acceleration[i][j] *= shrink(ar);
        if (limits.torque) {
          const double tr = m.torque[j] / (*limits.torque)[j];
          if (tr > 1.0 + kJerkRefineThreshold) tight.torque[i][j] *= shrink(tr);
        }
      }
    }
    const double speed = std::max(m.velocity_ratio, m.profile_ratio);
    if (speed > 1.0 + kJerkRefineThreshold)
      for (const std::size_t i : {k, k + 1}) tight.cap[i] *= shrink(speed);
  }
}

void validate_problem(const Problem& p) {
  validate(p.arm);
  validate(p.limits);
  for (int j = 0; j < 2; ++j) {
    const double J = p.jerk[j];
    if (!std::isfinite(J) || !(J > 0.0))
      throw InputError("limits.jerk[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) +
                       ") must be positive and finite, got " + num(J) + " rad/s^3");
  }
  const auto& x = p.path[0].x();
  if (x.size() < 2 || p.path[1].x() != x)
    throw InputError("jerk-limited path: both joint splines need the same knots (at least 2)");
}

// The law of an NLP solution; the jerk of each stage taken from its end
// accelerations, so sddot is continuous exactly.
JerkTimeLaw make_law(const Grid& grid, const Iterate& x, double& defect) {
  const std::size_t n = grid.stages();
  JerkTimeLaw law;
  law.t.assign(n + 1, 0.0);
  law.s.resize(n + 1);
  law.sdot = x.sdot;
  law.sddot = x.sddot;
  law.sdddot.resize(n);
  defect = 0.0;
  const double length = grid.nodes.back().s - grid.nodes.front().s;
  for (std::size_t k = 0; k <= n; ++k) law.s[k] = grid.nodes[k].s;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = x.h[k];
    if (!(h > 0.0) || !std::isfinite(h))
      throw detail::NotConverged{"jerk-limited solver: stage " + std::to_string(k) +
                                 " got the duration " + num(h) + " s"};
    law.t[k + 1] = law.t[k] + h;
    law.sdddot[k] = (x.sddot[k + 1] - x.sddot[k]) / h;
    const double v = law.sdddot[k];
    const double end = law.s[k] + ((v * h / 6.0 + 0.5 * x.sddot[k]) * h + x.sdot[k]) * h;
    defect = std::max(defect, std::abs(end - law.s[k + 1]) / length);
  }
  return law;
}

}  // namespace

#ifndef TWOLINK_WITH_IPOPT
NlpOutcome solve_nlp(const Problem&, const Grid&, const Tightening&, const Iterate&, double,
                     const JerkLimitedOptions&, const Multipliers*) {
  NlpOutcome out;
  out.solver = JerkSolver::ipopt;
  out.message = "Ipopt: not built in (TWOLINK_WITH_IPOPT=OFF)";
  return out;
}
#endif

JerkLimitedResult plan_jerk_limited(const ArmParams& arm, const std::array<CubicSpline, 2>& path,
                                    const JointLimits& limits, const Vec2& jerk_limit,
                                    const std::function<double(double)>* profile_bound_of_s,
                                    const JerkLimitedOptions& options, Grid& grid) {
  validate(options);
  const Problem problem{arm, path, limits, jerk_limit, profile_bound_of_s};
  validate_problem(problem);

  // Lower bounds: each joint's 7-segment time over its net displacement.
  double lower = 0.0;
  const auto& knots = path[0].x();
  for (int j = 0; j < 2; ++j) {
    const auto& spline = path[static_cast<std::size_t>(j)];
    const double distance = std::abs(spline(knots.back()) - spline(knots.front()));
    const double t7 =
        seven_segment_time(distance, limits.velocity[j], limits.acceleration[j], jerk_limit[j]);
    if (t7 > kMaxJerkDuration)
      throw InputError("limits.jerk[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) +
                       ") " + num(jerk_limit[j]) +
                       " rad/s^3 is too small: the joint alone needs at least " + num(t7) +
                       " s for its " + num(distance) + " rad, more than the bound of " +
                       num(kMaxJerkDuration) + " s");
    lower = std::max(lower, t7);
  }

  grid = make_grid(problem, options);
  const std::size_t n = grid.stages();
  for (std::size_t i = 0; i <= n; ++i)
    if (!(grid.nodes[i].cap >= 0.0))
      throw InputError("the profile bound at s = " + num(grid.nodes[i].s) +
                       " m must be non-negative, got " +
                       num((*profile_bound_of_s)(grid.nodes[i].s)) + " m/s");
  if (limits.torque) {
    for (const std::size_t i : {std::size_t{0}, n})
      for (int j = 0; j < 2; ++j)
        if (std::abs(grid.nodes[i].g[j]) > (*limits.torque)[j])
          throw InputError("limits.torque of joint " + std::to_string(j + 1) + " (" +
                           num((*limits.torque)[j]) +
                           " N m) cannot hold the arm at rest at s = " + num(grid.nodes[i].s) +
                           " m: gravity needs " + num(std::abs(grid.nodes[i].g[j])) + " N m");
  }
  const JerkFreeBound bound = jerk_free_bound(problem, grid);
  if (!std::isfinite(bound.duration))
    throw detail::Infeasible{
        "the limits admit no motion along the path (a speed bound of 0 inside it)"};

  JerkLimitedResult r;
  r.stages = n;
  r.jerk_free_estimate = bound.duration;
  double start_duration = 0.0;
  Iterate start;
  try {
    start = feasible_start(problem, grid, start_duration, true);
  } catch (const detail::Infeasible&) {
    if (!limits.torque) throw;
    start = feasible_start(problem, grid, start_duration, false);
  }
  const double time_scale = std::max(bound.duration, lower);
  Tightening tight(n);
  SolveLog log;
  // The dedicated interior point first; Ipopt from the same start where it fails.
  NlpOutcome out;
  if (options.interior_point)
    out = log.run(
        [&] { return solve_ipm(problem, grid, tight, start, time_scale, options, nullptr); });
  if (out.status == JerkSolverStatus::not_converged) {
    if (!kIpoptBuiltIn)
      throw detail::NotConverged{"jerk-limited solver: the interior point did not converge (" +
                                 out.message + ") and the Ipopt fallback is not built in " +
                                 "(TWOLINK_WITH_IPOPT=OFF): no motion returned"};
    out = log.run(
        [&] { return solve_nlp(problem, grid, tight, start, time_scale, options, nullptr); });
  }
  if (out.x.h.size() != n)
    throw detail::NotConverged{"jerk-limited solver: " + out.message + " (no solution returned)"};
  double defect = 0.0;
  JerkTimeLaw law = make_law(grid, out.x, defect);
  std::vector<StageMaxima> checks;
  double worst = 0.0;
  std::string stalled;
  for (r.refinements = 0;; ++r.refinements) {
    checks = check_law(problem, grid, law);
    worst = 0.0;
    bool over = false;
    for (std::size_t k = 0; k < n; ++k) {
      const StageMaxima& m = checks[k];
      worst = std::max(worst, m.worst());
      over = over || m.worst() > 1.0 + kJerkRefineThreshold;
    }
    if (!over || r.refinements == options.max_refinements) break;
    tighten(problem, checks, tight);
    // Warm start with the last multipliers; where that stalls, Ipopt from the
    // last point alone (about twice the iterations, but robust).
    JerkLimitedOptions warm_options = options;
    warm_options.max_iterations = std::min(options.max_iterations, kWarmIterations);
    NlpOutcome next;
    // The interior point continues only from its own solution (with its
    // multipliers); after an Ipopt round, Ipopt continues.
    if (options.interior_point && !out.duals.empty())
      next = log.run([&] {
        return solve_ipm(problem, grid, tight, out.x, time_scale, warm_options, &out.duals);
      });
    if (next.status == JerkSolverStatus::not_converged && !out.multipliers.empty())
      next = log.run([&] {
        return solve_nlp(problem, grid, tight, out.x, time_scale, warm_options, &out.multipliers);
      });
    if (next.status == JerkSolverStatus::not_converged && kIpoptBuiltIn) {
      const Multipliers none;
      next = log.run(
          [&] { return solve_nlp(problem, grid, tight, out.x, time_scale, options, &none); });
    } else if (next.status == JerkSolverStatus::not_converged) {
      // Without Ipopt: the interior point once more from the last point, without
      // the multipliers that stalled it.
      next = log.run(
          [&] { return solve_ipm(problem, grid, tight, out.x, time_scale, options, nullptr); });
      if (next.status == JerkSolverStatus::not_converged)
        next.message += "; the Ipopt fallback is not built in (TWOLINK_WITH_IPOPT=OFF)";
    }
    if (next.x.h.size() != n || next.status == JerkSolverStatus::not_converged) {
      // Keep the last law; its checks stand (and decide the status).
      stalled = "; tightening round " + std::to_string(r.refinements + 1) + " stopped (" +
                next.message + "), the law of the round before is kept";
      break;
    }
    out = std::move(next);
    law = make_law(grid, out.x, defect);
  }
  r.status = out.status;
  r.solver_message = out.message + stalled;
  r.solver = out.solver;
  r.interior_point_iterations = log.interior_point;
  r.ipopt_iterations = log.ipopt;
  r.iterations = out.solver == JerkSolver::ipopt ? log.ipopt : log.interior_point;
  r.solve_time_s = log.seconds;
  r.round_stopped = !stalled.empty();
  if (law.duration() > kMaxJerkDuration)
    throw InputError("limits.jerk (" + num(jerk_limit[0]) + ", " + num(jerk_limit[1]) +
                     " rad/s^3) too small: the motion would take " + num(law.duration()) +
                     " s, more than the bound of " + num(kMaxJerkDuration) + " s");
  for (const StageMaxima& m : checks) {
    r.max_velocity = r.max_velocity.cwiseMax(m.velocity);
    r.max_acceleration = r.max_acceleration.cwiseMax(m.acceleration);
    r.max_jerk = r.max_jerk.cwiseMax(m.jerk);
    r.max_torque = r.max_torque.cwiseMax(m.torque);
    r.max_profile_ratio = std::max(r.max_profile_ratio, m.profile_ratio);
  }
  // The refined peaks lie below the true ones by up to a part in 1e7: the
  // reported maxima are widened so that a dense sampling never finds more (the
  // ratios, which decide the status, are not).
  constexpr double kMaximaMargin = 1e-6;
  r.max_velocity *= 1.0 + kMaximaMargin;
  r.max_acceleration *= 1.0 + kMaximaMargin;
  r.max_jerk *= 1.0 + kMaximaMargin;
  r.max_torque *= 1.0 + kMaximaMargin;
  r.limit_ratio = worst;
  // A law whose stages do not join is no motion at all: the position jumps at
  // every stage end. An unconverged solve can leave one; it is not returned.
  if (defect > kStateDefect)
    throw detail::NotConverged{"jerk-limited solver: " + r.solver_message +
                               "; its last iterate's stages do not join (end states apart by " +
                               num(defect) + " of the path): no motion returned; plan without " +
                               "limits.jerk, or with larger jerk limits"};
  r.limits_ok = worst <= 1.0 + kJerkLimitTolerance;
  r.law = std::move(law);
  return r;
}

}  // namespace twolink::jerk
