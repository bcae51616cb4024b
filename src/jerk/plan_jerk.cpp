#include "jerk/plan_jerk.hpp"

#include <twolink/arm.hpp>
#include <twolink/speed_fit.hpp>

#include "check.hpp"
#include "jerk/detail.hpp"
#include "jerk/workspace.hpp"
#include "optimal/path.hpp"
#include "optimal/shortfalls.hpp"
#include "outcomes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace twolink::detail {

namespace {

// Samples per stage for the profile report (grid points and interior times).
constexpr int kProfileSamples = 4;

// The knot speed error and the stretches short of the profile, from the tip
// speed at the grid points and kProfileSamples - 1 interior times per stage.
void report_jerk_profile(const Problem& problem, const jerk::Grid& grid, OptimalSolution& plan,
                         Result& result) {
  const SpeedProfile& profile = *problem.profile;
  const auto& law = plan.law;
  const std::size_t n_knots = plan.knot_s.size();
  std::vector<double> knot_speed(n_knots), knot_profile_speed(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k) {
    const std::size_t g = plan.knot_grid[k];
    knot_speed[k] = grid.nodes[g].w * law.sdot[g];
    knot_profile_speed[k] = plan.profile_bound(profile, law.s[g]);
  }
  result.knot_speed_error =
      compare_knot_speeds(std::move(knot_speed), std::move(knot_profile_speed));

  plan.max_profile_excess = -std::numeric_limits<double>::infinity();
  ShortfallTracker shortfalls;
  const std::size_t n = law.sdddot.size();
  for (std::size_t i = 0; i <= n; ++i) {
    for (int q = 0; q < (i == n ? 1 : kProfileSamples); ++q) {
      const double tq =
          i == n ? law.t[n] : law.t[i] + (law.t[i + 1] - law.t[i]) * q / kProfileSamples;
      const auto p = law.at(tq);
      const std::size_t piece = grid.nodes[std::min(i, n - 1)].piece;
      const double speed = path_point(problem.arm, plan.path, piece, p.s).w * p.sdot;
      const double deficit = plan.profile_bound(profile, p.s) - speed;
      plan.max_profile_excess = std::max(plan.max_profile_excess, -deficit);
      shortfalls.add(p.s, tq, deficit, i == n, plan.knot_s, plan.profile_shortfalls);
    }
  }
}

// Step of the central difference of the Jacobian along the path [rad of joint
// motion per unit s]: its error (h^2) and round-off (eps / h) both stay near 1e-12.
constexpr double kJacobianStep = 1e-6;

// The law of s at the path's ends from the tip's: sdot = v / w, and the tip's
// acceleration along the path a = w sddot + (t . c) sdot^2, where t is the unit
// tangent J phi_s / w and c = d/ds (J phi_s) the tip's curvature term per unit s^2.
jerk::EndConditions end_conditions(const Problem& problem, const JointPath& path) {
  jerk::EndConditions ends;
  const std::size_t last = path[0].x().size() - 2;
  for (std::size_t e = 0; e < 2; ++e) {
    const double speed = e == 0 ? problem.start_speed : problem.end_speed;
    if (speed == 0.0) continue;
    const double s = e == 0 ? path[0].x().front() : path[0].x().back();
    const PathPoint p = path_point(problem.arm, path, e == 0 ? 0 : last, s);
    ends.sdot[e] = speed / p.w;
    const auto& stated = e == 0 ? problem.start_acceleration : problem.end_acceleration;
    if (!stated) continue;
    const Mat2 jac = jacobian(problem.arm, p.phi);
    const Vec2 tangent = jac * p.d1 / p.w;
    const Mat2 djac = (jacobian(problem.arm, p.phi + kJacobianStep * p.d1) -
                       jacobian(problem.arm, p.phi - kJacobianStep * p.d1)) /
                      (2.0 * kJacobianStep);
    const Vec2 c = jac * p.d2 + djac * p.d1;
    ends.sddot[e] = (*stated - tangent.dot(c) * ends.sdot[e] * ends.sdot[e]) / p.w;
  }
  return ends;
}

}  // namespace

JerkStageMaxima solve_jerk_limited(const Problem& problem, const OptimalOptions& options,
                                   std::chrono::steady_clock::time_point deadline,
                                   jerk::JerkWorkspace& ws, OptimalSolution& plan, Result& result) {
  const ArmParams& arm = problem.arm;
  // The tip-speed bound as a function of s: the profile through the jerk-free
  // grid's arc length (plan's, replaced only after the solve), and the cap
  // (alone where there is no profile; the planner has lowered a profile's
  // breakpoints to it already).
  const std::function<double(double)> bound = [&](double s) {
    const double cap = problem.speed_limit.value_or(std::numeric_limits<double>::infinity());
    return problem.profile ? std::min(plan.profile_bound(*problem.profile, s), cap) : cap;
  };
  jerk::JerkSolverSettings settings;
  settings.deadline = deadline;
  const jerk::JerkLimitedResult& r =
      jerk::plan_jerk_limited(arm, plan.path, problem.limits, *problem.limits.jerk,
                              problem.profile || problem.speed_limit ? &bound : nullptr, options,
                              settings, ws, end_conditions(problem, plan.path));
  const jerk::Grid& grid = ws.grid;

  const std::size_t n = grid.stages();
  JerkSolveReport report;
  report.jerk_free_duration = result.duration;
  report.stages = n;
  report.solver = r.solver == jerk::JerkSolver::ipopt ? "ipopt" : "interior_point";
  report.iterations = r.iterations;
  report.interior_point_iterations = r.interior_point_iterations;
  report.ipopt_iterations = r.ipopt_iterations;
  report.solve_time_s = r.solve_time_s;
  report.converged = r.status != jerk::JerkSolverStatus::not_converged;
  report.solver_message = r.solver_message;
  plan.jerk = std::move(report);
  plan.limit_ratio = r.limit_ratio;
  plan.refinements = r.refinements;

  // The time law, exactly as solved.
  TimeLaw& law = plan.law;
  law = r.law;
  result.duration = law.t.back();

  const std::size_t n_knots = plan.knot_s.size();
  plan.knot_grid.assign(n_knots, 0);
  for (std::size_t k = 0, g = 0; k < n_knots; ++k) {
    while (g < n && grid.nodes[g].s < plan.knot_s[k]) ++g;  // knots are grid points
    plan.knot_grid[k] = g;
  }
  result.knot_times.resize(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k) result.knot_times[k] = law.t[plan.knot_grid[k]];

  // Tip arc length and path speed on the new grid.
  std::vector<PathPoint> points(n + 1);
  for (std::size_t k = 0; k <= n; ++k)
    points[k] = path_point(arm, plan.path, grid.nodes[k].piece, grid.nodes[k].s);
  std::vector<double> mid_w(n);
  plan.arc_length.assign(n + 1, 0.0);
  tip_arc_length(arm, plan.path, points, mid_w, plan.arc_length);
  plan.path_speed.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) plan.path_speed[k] = points[k].w;
  plan.knot_arc_length.resize(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k)
    plan.knot_arc_length[k] = plan.arc_length[plan.knot_grid[k]];

  // Waypoints with the exact accelerations: sddot is continuous at grid points.
  plan.waypoints.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const jerk::Node& p = grid.nodes[k];
    // The end's acceleration: the last stage's, integrated over it.
    const double v = law.sdot[k],
                 a = k < n ? law.sddot[k]
                           : law.sddot[n - 1] + law.sdddot[n - 1] * (law.t[n] - law.t[n - 1]);
    plan.waypoints[k] = {law.t[k], p.phi, p.d1 * v, p.d1 * a + p.d2 * (v * v)};
  }

  result.maxima = {r.max_velocity, r.max_acceleration, {}, {}};
  result.knot_speed_error.reset();
  plan.profile_shortfalls.clear();
  plan.max_profile_excess = 0.0;
  if (problem.profile) report_jerk_profile(problem, grid, plan, result);
  return {r.max_jerk, r.max_torque, r.round_stopped, r.timed_out};
}

}  // namespace twolink::detail
