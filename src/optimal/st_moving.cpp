#include "optimal/st_moving.hpp"

#include <twolink/cell.hpp>

#include <algorithm>
#include <cmath>
#include <variant>

namespace twolink::detail {

namespace {

// [m] the farthest point of an obstacle's shape from the shoulder at zero offset.
double extent(const Obstacle& o) {
  if (const auto* c = std::get_if<CircleShape>(&o.shape)) return c->center.norm() + c->radius;
  double far = 0.0;
  for (const Vec2& p : std::get<PolygonShape>(o.shape)) far = std::max(far, p.norm());
  return far;
}

// [s] on the obstacles' clock: from then on the obstacle stands still (its last
// waypoint) or is beyond the reach of every body of the arm (a velocity).
double settles(const Obstacle& o, const ArmParams& arm, const Cell& cell) {
  const ObstacleMotion& m = *o.motion;
  if (!m.velocity) return m.waypoints.empty() ? 0.0 : m.waypoints.back()[0];
  const double speed = m.velocity->norm();
  if (!(speed > 0.0)) return 0.0;
  const double reach =
      arm.l1 + arm.l2 + std::max({cell.link_radius[0], cell.link_radius[1], cell.tool()});
  return (reach + cell.clearance + extent(o)) / speed;
}

}  // namespace

MovingObstacles cell_moving_obstacles(const Problem& problem) {
  if (!problem.cell || !problem.cell->has_moving()) return {};
  return [&problem](const StageConstraints& stages) {
    const Cell& cell = *problem.cell;
    const ArmParams& arm = problem.arm;
    const JointPath& path = stages.path();
    const double clock = problem.cell_time;
    MovingClearance c;
    c.at = [&cell, &arm, &path, clock](double s, double t) {
      const Clearance near =
          clearance(arm, cell, {path[0](s), path[1](s)}, t + clock, ObstacleSet::moving_only);
      return StDistance{near.distance, near.obstacle};
    };
    c.required = cell.clearance;
    c.rate_s = arm_rate_s(stages);
    c.clock = clock;
    for (const Obstacle& o : cell.obstacles) {
      c.names.push_back(o.name);
      if (!o.moves()) continue;
      c.rate_t = std::max(c.rate_t, o.motion->max_speed());
      c.settle = std::max(c.settle, settles(o, arm, cell) - clock);
    }
    return c;
  };
}

StLaw replace_by_moving_law(const StageConstraints& stages, OptimalWorkspace& ws,
                            const MovingClearance& clearance, double& free_duration,
                            bool& changed) {
  const std::size_t n = stages.stages();
  free_duration = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    free_duration += 2.0 * stages.step(i) / (std::sqrt(ws.x[i]) + std::sqrt(ws.x[i + 1]));
  StLaw law = plan_around_moving(stages, ws, clearance);
  changed = law.x != ws.x;
  ws.x = law.x;
  for (std::size_t i = 0; i < n; ++i) ws.u[i] = (ws.x[i + 1] - ws.x[i]) / (2.0 * stages.step(i));
  return law;
}

void add_waits(const StLaw& law, double clock, double free_duration, OptimalSolution& plan,
               Result& result) {
  TimeLaw& tl = plan.law;
  // From the last rest back, so that the grid indices of the earlier ones hold.
  for (std::size_t r = law.waits.size(); r-- > 0;) {
    const StWait& w = law.waits[r];
    const std::size_t k = w.grid;
    const double rest = w.t_end - w.t_start;
    const auto at = [k](auto& v, std::size_t offset) {
      return v.begin() + static_cast<std::ptrdiff_t>(k + offset);
    };
    for (std::size_t i = k + 1; i < tl.t.size(); ++i) tl.t[i] += rest;
    tl.s.insert(at(tl.s, 1), tl.s[k]);
    tl.t.insert(at(tl.t, 1), tl.t[k] + rest);
    tl.sdot.insert(at(tl.sdot, 1), 0.0);
    tl.sddot.insert(at(tl.sddot, 0), 0.0);
    tl.sdddot.insert(at(tl.sdddot, 0), 0.0);
    plan.arc_length.insert(at(plan.arc_length, 1), plan.arc_length[k]);
    plan.path_speed.insert(at(plan.path_speed, 1), plan.path_speed[k]);
    for (auto& g : plan.knot_grid)
      if (g > k) ++g;
    for (std::size_t i = k + 1; i < plan.waypoints.size(); ++i) plan.waypoints[i].t += rest;
    Waypoint resting = plan.waypoints[k];
    resting.t += rest;
    plan.waypoints.insert(at(plan.waypoints, 1), resting);
    for (auto& f : plan.profile_shortfalls) {
      if (f.t_from >= w.t_start) f.t_from += rest;
      if (f.t_to > w.t_start) f.t_to += rest;
    }
  }
  for (std::size_t k = 0; k < result.knot_times.size(); ++k)
    result.knot_times[k] = tl.t[plan.knot_grid[k]];
  result.duration = tl.t.back();
  result.cell_waits.clear();
  // Their place (the tip's arc length) once the motion is built.
  for (const StWait& w : law.waits)
    result.cell_waits.push_back({w.t_start + clock, w.t_end + clock});
  result.cell_delay = std::max(0.0, result.duration - free_duration);
}

}  // namespace twolink::detail
