#include "optimal/time_law.hpp"

#include "check.hpp"

#include <cmath>

namespace twolink::detail {

void build_time_law(const StageConstraints& stages, const OptimalWorkspace& ws,
                    OptimalSolution& plan, Result& result) {
  const std::size_t n = stages.stages();
  const std::size_t n_knots = plan.knot_s.size();
  auto& law = plan.law;
  // Appended, not resized: a resize would first zero them.
  law.s.clear();
  law.s.reserve(n + 1);
  law.sdot.clear();
  law.sdot.reserve(n + 1);
  law.sddot = ws.u;
  for (std::size_t k = 0; k <= n; ++k) {
    law.s.push_back(stages.grid(k).s);
    law.sdot.push_back(std::sqrt(ws.x[k]));
  }
  law.t.clear();
  law.t.reserve(n + 1);
  law.t.push_back(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = law.sdot[i] + law.sdot[i + 1];
    if (!(speed > 0.0))
      throw Infeasible{"the limits admit no motion " +
                       where(stages.problem().arm, plan.knot_s, stages.grid(i)) +
                       ": the path speed must be 0 there"};
    law.t.push_back(law.t[i] + 2.0 * stages.step(i) / speed);
  }
  law.sdddot.assign(n, 0.0);
  result.duration = law.t.back();
  if (!std::isfinite(result.duration))
    throw Infeasible{"the limits admit no motion: the duration is " + num(result.duration) + " s"};
  result.knot_times.resize(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k) result.knot_times[k] = law.t[plan.knot_grid[k]];
  plan.arc_length = ws.sigma;
  plan.path_speed.clear();
  plan.path_speed.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) plan.path_speed.push_back(stages.grid(k).w);
  plan.knot_arc_length.resize(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k)
    plan.knot_arc_length[k] = plan.arc_length[plan.knot_grid[k]];
}

void build_waypoints(const StageConstraints& stages, const OptimalWorkspace& ws,
                     OptimalSolution& plan) {
  const std::size_t n = stages.stages();
  const auto& law = plan.law;
  const auto& u = ws.u;
  // Appended, not resized: a resize would first zero every waypoint.
  plan.waypoints.clear();
  plan.waypoints.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const PathPoint& p = stages.grid(k);
    const double u_mean = k == 0 ? u[0] : k == n ? u[n - 1] : 0.5 * (u[k - 1] + u[k]);
    plan.waypoints.push_back({law.t[k], p.phi, p.d1 * law.sdot[k], p.d1 * u_mean + p.d2 * ws.x[k]});
  }
}

}  // namespace twolink::detail
