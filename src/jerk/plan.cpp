// plan_jerk_limited: validation, the grid, the NLP, the continuous check and
// the bounded tightening rounds.
#include "jerk/detail.hpp"
#include "jerk/workspace.hpp"

#include "check.hpp"
#include "outcomes.hpp"
#include "stop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

namespace twolink::jerk {

using detail::num;

namespace {

// Tightening aims this far inside the limit, so one round normally suffices.
constexpr double kTightenMargin = 2e-5;
// Largest mismatch [relative to the path length] between a stage's integrated
// end position and its grid point that still counts as a consistent law.
constexpr double kStateDefect = 1e-7;
// A warm-started round that needs more iterations than this has stalled (they
// take 10-70 on the test paths): restart it without the multipliers.
constexpr int kWarmIterations = 200;
// The refined peaks lie below the true ones by up to a part in 1e7: the
// reported maxima are widened so that a dense sampling never finds more (the
// ratios, which decide the status, are not).
constexpr double kMaximaMargin = 1e-6;

// Every NLP solve of one plan: the iterations of each solver and the wall time.
struct SolveLog {
  int interior_point = 0, ipopt = 0;
  double seconds = 0.0;  // [s]
  // solve(out) fills `out`, reset first.
  template <class Solve>
  void run(NlpOutcome& out, Solve&& solve) {
    const auto start = std::chrono::steady_clock::now();
    out.reset();
    solve(out);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    (out.solver == JerkSolver::ipopt ? ipopt : interior_point) += out.iterations;
  }
};

// Tightens, on every stage whose continuous maxima exceed a limit by more than
// kOptimalRefineThreshold, that limit there (the jerk on the stage; acceleration,
// torque and speed at both its grid points).
void tighten(const Problem& problem, const std::vector<detail::StageCheck>& checks,
             Tightening& tight) {
  const auto& limits = problem.limits;
  const auto shrink = [](double ratio) { return 1.0 / (ratio * (1.0 + kTightenMargin)); };
  for (std::size_t k = 0; k < checks.size(); ++k) {
    const detail::StageCheck& m = checks[k];
    if (!(worst(m) > 1.0 + kOptimalRefineThreshold)) continue;
    for (int j = 0; j < 2; ++j) {
      const double jr = m.jerk[j] / problem.jerk[j],
                   ar = m.acceleration[j] / limits.acceleration[j];
      if (jr > 1.0 + kOptimalRefineThreshold) tight.jerk[k][j] *= shrink(jr);
      for (const std::size_t i : {k, k + 1}) {
        if (ar > 1.0 + kOptimalRefineThreshold) tight.acceleration[i][j] *= shrink(ar);
        if (limits.torque) {
          const double tr = m.torque[j] / (*limits.torque)[j];
          if (tr > 1.0 + kOptimalRefineThreshold) tight.torque[i][j] *= shrink(tr);
        }
      }
    }
    const double speed = std::max(m.velocity_ratio, m.profile_ratio);
    if (speed > 1.0 + kOptimalRefineThreshold)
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
  for (std::size_t e = 0; e < 2; ++e) {
    const char* key = e == 0 ? "path.start_speed" : "path.end_speed";
    if (!std::isfinite(p.ends.sdot[e]) || p.ends.sdot[e] < 0.0)
      throw InputError(std::string(key) + " must be finite and at least 0, got " +
                       num(p.ends.sdot[e]));
    if (p.ends.sddot[e] && (!std::isfinite(*p.ends.sddot[e]) || !p.ends.moving(e)))
      throw InputError(std::string(e == 0 ? "path.start_acceleration" : "path.end_acceleration") +
                       " needs a moving end and a finite value, got " + num(*p.ends.sddot[e]));
  }
  const auto& x = p.path[0].x();
  if (x.size() < 2 || p.path[1].x() != x)
    throw InputError("jerk-limited path: both joint splines need the same knots (at least 2)");
}

// The law of an NLP solution into `law`; the jerk of each stage taken from its
// end accelerations, so sddot is continuous exactly. Returns the largest
// mismatch of a stage's integrated end and its grid point (relative to the path).
double make_law(const Grid& grid, const Iterate& x, TimeLaw& law) {
  const std::size_t n = grid.stages();
  law.t.assign(n + 1, 0.0);
  law.s.resize(n + 1);
  law.sdot = x.sdot;
  law.sddot.assign(x.sddot.begin(), x.sddot.end() - 1);  // at each stage's start
  law.sdddot.resize(n);
  double defect = 0.0;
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
  return defect;
}

// The largest ratio over every stage, and whether one exceeds a limit by more
// than the refinement threshold.
std::pair<double, bool> worst_of(const std::vector<detail::StageCheck>& checks) {
  double most = 0.0;
  for (const auto& c : checks) most = std::max(most, worst(c));
  return {most, most > 1.0 + kOptimalRefineThreshold};
}

// Each joint's 7-segment time over its net displacement [s]: a lower bound on the
// duration. Throws InputError where a jerk limit makes it longer than kMaxJerkDuration.
double seven_segment_bound(const Problem& problem) {
  double lower = 0.0;
  const auto& knots = problem.path[0].x();
  const auto& limits = problem.limits;
  for (int j = 0; j < 2; ++j) {
    const auto& spline = problem.path[static_cast<std::size_t>(j)];
    const double distance = std::abs(spline(knots.back()) - spline(knots.front()));
    const double jerk = problem.jerk[j];
    const double t7 =
        seven_segment_time(distance, limits.velocity[j], limits.acceleration[j], jerk);
    if (t7 > kMaxJerkDuration)
      throw InputError("limits.jerk[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) +
                       ") " + num(jerk) + " rad/s^3 is too small: the joint alone needs at least " +
                       num(t7) + " s for its " + num(distance) + " rad, more than the bound of " +
                       num(kMaxJerkDuration) + " s");
    lower = std::max(lower, t7);
  }
  return lower;
}

// The grid's bounds on sdot and the rest at an end at rest under the torque limits.
void check_grid(const Problem& problem, const Grid& grid) {
  const std::size_t n = grid.stages();
  for (std::size_t i = 0; i <= n; ++i)
    if (!(grid.nodes[i].cap >= 0.0))
      throw InputError("the profile bound at s = " + num(grid.nodes[i].s) +
                       " m must be non-negative, got " + num((*problem.profile)(grid.nodes[i].s)) +
                       " m/s");
  const auto& torque = problem.limits.torque;
  if (!torque) return;
  for (const std::size_t i : {std::size_t{0}, n})
    for (int j = 0; j < 2; ++j)
      if (!problem.ends.moving(i == 0 ? 0 : 1) && std::abs(grid.nodes[i].g[j]) > (*torque)[j])
        throw InputError("limits.torque of joint " + std::to_string(j + 1) + " (" +
                         num((*torque)[j]) +
                         " N m) cannot hold the arm at rest at s = " + num(grid.nodes[i].s) +
                         " m: gravity needs " + num(std::abs(grid.nodes[i].g[j])) + " N m");
}

// The maxima of the stage checks into r, widened by kMaximaMargin.
void take_maxima(const std::vector<detail::StageCheck>& checks, JerkLimitedResult& r) {
  r.max_velocity = r.max_acceleration = r.max_jerk = r.max_torque = Vec2::Zero();
  r.max_profile_ratio = 0.0;
  for (const auto& m : checks) {
    r.max_velocity = r.max_velocity.cwiseMax(m.velocity);
    r.max_acceleration = r.max_acceleration.cwiseMax(m.acceleration);
    r.max_jerk = r.max_jerk.cwiseMax(m.jerk);
    r.max_torque = r.max_torque.cwiseMax(m.torque);
    r.max_profile_ratio = std::max(r.max_profile_ratio, m.profile_ratio);
  }
  r.max_velocity *= 1.0 + kMaximaMargin;
  r.max_acceleration *= 1.0 + kMaximaMargin;
  r.max_jerk *= 1.0 + kMaximaMargin;
  r.max_torque *= 1.0 + kMaximaMargin;
}

}  // namespace

#ifndef TWOLINK_WITH_IPOPT
void solve_nlp(const Problem&, const Grid&, const Tightening&, const Iterate&, double,
               const JerkSolverSettings&, const Multipliers*, NlpOutcome& out) {
  out.reset();
  out.solver = JerkSolver::ipopt;
  out.message = "Ipopt: not built in (TWOLINK_WITH_IPOPT=OFF)";
}
#endif

const JerkLimitedResult& plan_jerk_limited(const ArmParams& arm,
                                           const std::array<CubicSpline, 2>& path,
                                           const JointLimits& limits, const Vec2& jerk_limit,
                                           const std::function<double(double)>* profile_bound_of_s,
                                           const OptimalOptions& options,
                                           const JerkSolverSettings& settings, JerkWorkspace& ws,
                                           const EndConditions& ends) {
  const Problem problem{arm, path, limits, jerk_limit, profile_bound_of_s, ends};
  validate_problem(problem);
  // The interior point's transcription holds both ends at rest: a moving end is
  // Ipopt's alone.
  const bool interior = settings.interior_point && !ends.moving();
  if (ends.moving() && !kIpoptBuiltIn)
    throw InputError(
        "limits.jerk with a moving end (path.start_speed or path.end_speed) needs the Ipopt "
        "solver, which this build does not have (TWOLINK_WITH_IPOPT=OFF): plan from rest, or "
        "without limits.jerk");
  const double lower = seven_segment_bound(problem);
  Grid& grid = ws.grid;
  make_grid(problem, options.min_stages, settings.end_grading, ws.grid_points, grid);
  const std::size_t n = grid.stages();
  check_grid(problem, grid);
  jerk_free_bound(problem, grid, ws.bound);
  if (!std::isfinite(ws.bound.duration))
    throw detail::Infeasible{
        "the limits admit no motion along the path (a speed bound of 0 inside it)"};

  JerkLimitedResult& r = ws.result;
  r.stages = n;
  r.jerk_free_estimate = ws.bound.duration;
  double start_duration = 0.0;
  try {
    feasible_start(problem, grid, start_duration, true, ws.start);
  } catch (const detail::Infeasible&) {
    if (!limits.torque) throw;
    feasible_start(problem, grid, start_duration, false, ws.start);
  }
  const double time_scale = std::max(ws.bound.duration, lower);
  Tightening& tight = ws.tight;
  tight.reset(n);
  SolveLog log;
  NlpOutcome& out = ws.out;
  NlpOutcome& next = ws.next;
  // The dedicated interior point first; Ipopt from the same start where it fails.
  out.reset();
  if (interior)
    log.run(out, [&](NlpOutcome& o) {
      solve_ipm(problem, grid, tight, ws.start, time_scale, settings, nullptr, ws.ipm, o);
    });
  const auto time_limit_text = [&] {
    return "optimal.jerk.time_limit (" + num(options.jerk.time_limit) + " s) reached";
  };
  if (out.status == JerkSolverStatus::not_converged && !settings.past_deadline()) {
    if (!kIpoptBuiltIn)
      throw detail::NotConverged{"jerk-limited solver: the interior point did not converge (" +
                                 out.message + ") and the Ipopt fallback is not built in " +
                                 "(TWOLINK_WITH_IPOPT=OFF): no motion returned"};
    // A stated end acceleration: first with it free (which converges from the
    // raised start), then from that law with it fixed, a small step away.
    if (ends.sddot[0] || ends.sddot[1]) {
      Problem free_ends = problem;
      free_ends.ends.sddot = {};
      log.run(next, [&](NlpOutcome& o) {
        solve_nlp(free_ends, grid, tight, ws.start, time_scale, settings, nullptr, o);
      });
    }
    const Iterate& first = next.x.h.size() == n ? next.x : ws.start;
    log.run(out, [&](NlpOutcome& o) {
      solve_nlp(problem, grid, tight, first, time_scale, settings, nullptr, o);
    });
  }
  if (out.status == JerkSolverStatus::not_converged && settings.past_deadline())
    throw detail::NotConverged{"jerk-limited solver: " + time_limit_text() +
                               " in the first solve (" + out.message + "; " +
                               std::to_string(log.interior_point + log.ipopt) +
                               " iterations): no motion returned; raise optimal.jerk.time_limit, "
                               "or plan with larger jerk limits"};
  if (out.x.h.size() != n)
    throw detail::NotConverged{"jerk-limited solver: " + out.message + " (no solution returned)"};
  double defect = make_law(grid, out.x, r.law);
  double ratio = 0.0;  // the largest over every stage
  std::string stalled;
  for (r.refinements = 0;; ++r.refinements) {
    twolink::detail::check_stop("between the tightening rounds of the jerk-limited solve");
    check_law(problem, grid, r.law, ws.checks);
    const auto [most, over] = worst_of(ws.checks);
    ratio = most;
    if (!over || r.refinements == options.max_refinements) break;
    if (settings.past_deadline()) {
      stalled = "; " + time_limit_text() + " before tightening round " +
                std::to_string(r.refinements + 1) + ", the law of the round before is kept";
      break;
    }
    tighten(problem, ws.checks, tight);
    // Warm start with the last multipliers; where that stalls, Ipopt from the
    // last point alone (about twice the iterations, but robust).
    JerkSolverSettings warm = settings;
    warm.max_iterations = std::min(settings.max_iterations, kWarmIterations);
    next.reset();
    // The interior point continues only from its own solution (with its
    // multipliers); after an Ipopt round, Ipopt continues.
    if (interior && !out.duals.empty())
      log.run(next, [&](NlpOutcome& o) {
        solve_ipm(problem, grid, tight, out.x, time_scale, warm, &out.duals, ws.ipm, o);
      });
    // Past the deadline no fallback runs: the round has failed.
    const auto retry = [&] {
      return next.status == JerkSolverStatus::not_converged && !settings.past_deadline();
    };
    if (retry() && !out.multipliers.empty())
      log.run(next, [&](NlpOutcome& o) {
        solve_nlp(problem, grid, tight, out.x, time_scale, warm, &out.multipliers, o);
      });
    if (retry() && kIpoptBuiltIn) {
      const Multipliers none;
      log.run(next, [&](NlpOutcome& o) {
        solve_nlp(problem, grid, tight, out.x, time_scale, settings, &none, o);
      });
    } else if (retry()) {
      // Without Ipopt: the interior point once more from the last point, without
      // the multipliers that stalled it.
      log.run(next, [&](NlpOutcome& o) {
        solve_ipm(problem, grid, tight, out.x, time_scale, settings, nullptr, ws.ipm, o);
      });
      if (next.status == JerkSolverStatus::not_converged)
        next.message += "; the Ipopt fallback is not built in (TWOLINK_WITH_IPOPT=OFF)";
    }
    if (next.x.h.size() != n || next.status == JerkSolverStatus::not_converged) {
      // Keep the last law; its checks stand (and decide the status).
      stalled = "; tightening round " + std::to_string(r.refinements + 1) + " stopped (" +
                (settings.past_deadline() ? time_limit_text() + ": " : std::string()) +
                next.message + "), the law of the round before is kept";
      break;
    }
    std::swap(out, next);
    defect = make_law(grid, out.x, r.law);
  }
  r.status = out.status;
  r.solver_message.assign(out.message).append(stalled);
  r.solver = out.solver;
  r.interior_point_iterations = log.interior_point;
  r.ipopt_iterations = log.ipopt;
  r.iterations = out.solver == JerkSolver::ipopt ? log.ipopt : log.interior_point;
  r.solve_time_s = log.seconds;
  r.round_stopped = !stalled.empty();
  r.timed_out =
      settings.past_deadline() && (r.round_stopped || r.status == JerkSolverStatus::not_converged);
  if (r.law.t.back() > kMaxJerkDuration)
    throw InputError("limits.jerk (" + num(jerk_limit[0]) + ", " + num(jerk_limit[1]) +
                     " rad/s^3) too small: the motion would take " + num(r.law.t.back()) +
                     " s, more than the bound of " + num(kMaxJerkDuration) + " s");
  take_maxima(ws.checks, r);
  r.limit_ratio = ratio;
  // A law whose stages do not join is no motion at all: the position jumps at
  // every stage end. An unconverged solve can leave one; it is not returned.
  if (defect > kStateDefect)
    throw detail::NotConverged{"jerk-limited solver: " + r.solver_message +
                               "; its last iterate's stages do not join (end states apart by " +
                               num(defect) + " of the path): no motion returned; plan without " +
                               "limits.jerk, or with larger jerk limits"};
  r.limits_ok = ratio <= 1.0 + kOptimalLimitTolerance;
  return r;
}

}  // namespace twolink::jerk
