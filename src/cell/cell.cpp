// The distances between the arm's bodies and the cell's obstacles, through
// Boost.Geometry: a link is a segment and a radius, the tool a point and a
// radius, so each distance is the geometry's point or segment distance to the
// obstacle's shape, less the radii. A segment or point inside a polygon is at
// distance 0 from it (Boost.Geometry treats the polygon as an area), so a body
// inside a polygon obstacle comes out at minus its radius.
#include <twolink/cell.hpp>

#include "cell/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace twolink {

Vec2 ObstacleMotion::offset_at(double t) const {
  if (velocity) return *velocity * std::max(t, 0.0);
  if (waypoints.empty()) return Vec2::Zero();
  const auto at = [&](std::size_t i) { return Vec2(waypoints[i][1], waypoints[i][2]); };
  if (t <= waypoints.front()[0]) return at(0);
  if (t >= waypoints.back()[0]) return at(waypoints.size() - 1);
  // The first waypoint after t (times increase: validate(Cell) checked it).
  const auto next = std::upper_bound(waypoints.begin(), waypoints.end(), t,
                                     [](double time, const auto& w) { return time < w[0]; });
  const auto i = static_cast<std::size_t>(next - waypoints.begin());
  const double t0 = waypoints[i - 1][0];
  const double t1 = waypoints[i][0];
  const double u = (t - t0) / (t1 - t0);
  return at(i - 1) + u * (at(i) - at(i - 1));
}

double ObstacleMotion::max_speed() const {
  if (velocity) return velocity->norm();
  double fastest = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Vec2 step(waypoints[i][1] - waypoints[i - 1][1], waypoints[i][2] - waypoints[i - 1][2]);
    fastest = std::max(fastest, step.norm() / (waypoints[i][0] - waypoints[i - 1][0]));
  }
  return fastest;
}

bool Cell::has_moving() const {
  return std::any_of(obstacles.begin(), obstacles.end(), [](const auto& o) { return o.moves(); });
}

bool Cell::has_static() const {
  return std::any_of(obstacles.begin(), obstacles.end(), [](const auto& o) { return !o.moves(); });
}

std::string first_moving(const Cell& cell) {
  for (const Obstacle& o : cell.obstacles)
    if (o.moves()) return o.name;
  return "";
}

std::string_view body_name(Body body) {
  switch (body) {
    case Body::link1: return "link1";
    case Body::link2: return "link2";
    case Body::tool: return "tool";
  }
  return "?";
}

namespace {

namespace bg = boost::geometry;
using cell::BgPoint;
using cell::BgPolygon;
using cell::BgSegment;

BgPoint point(const Vec2& p) { return {p[0], p[1]}; }

// The distance from a body's core (a point or a segment) to a shape at `offset`,
// before the radii are taken off.
template <class Core>
double core_distance(const Core& core, const std::variant<CircleShape, PolygonShape>& shape,
                     const Vec2& offset) {
  if (const auto* circle = std::get_if<CircleShape>(&shape))
    return bg::distance(point(circle->center + offset), core) - circle->radius;
  const BgPolygon polygon = cell::to_polygon(std::get<PolygonShape>(shape), offset);
  return bg::distance(core, polygon);
}

}  // namespace

double body_distance(const ArmParams& arm, const Cell& cell, Body body, const Vec2& phi,
                     const Obstacle& obstacle, double t) {
  const Vec2 offset = obstacle.offset_at(t);
  const Vec2 elbow(arm.l1 * std::cos(phi[0]), arm.l1 * std::sin(phi[0]));
  switch (body) {
    case Body::link1:
      return core_distance(BgSegment(BgPoint(0.0, 0.0), point(elbow)), obstacle.shape, offset) -
             cell.link_radius[0];
    case Body::link2:
      return core_distance(BgSegment(point(elbow), point(forward_kinematics(arm, phi))),
                           obstacle.shape, offset) -
             cell.link_radius[1];
    case Body::tool:
      return core_distance(point(forward_kinematics(arm, phi)), obstacle.shape, offset) -
             cell.tool();
  }
  return 0.0;
}

namespace {

// The least distance over the bodies to obstacle i, the body cores given.
Clearance least_to(const Cell& cell, std::size_t i, const BgSegment& link1, const BgSegment& link2,
                   const BgPoint& tool, double t) {
  const Obstacle& o = cell.obstacles[i];
  const Vec2 offset = o.offset_at(t);
  const double d[] = {core_distance(link1, o.shape, offset) - cell.link_radius[0],
                      core_distance(link2, o.shape, offset) - cell.link_radius[1],
                      core_distance(tool, o.shape, offset) - cell.tool()};
  Clearance least;
  for (std::size_t b = 0; b < kBodies.size(); ++b)
    if (d[b] < least.distance) least = {d[b], i, kBodies[b]};
  return least;
}

struct Cores {
  BgSegment link1, link2;
  BgPoint tool;
};

Cores cores(const ArmParams& arm, const Vec2& phi) {
  const Vec2 elbow(arm.l1 * std::cos(phi[0]), arm.l1 * std::sin(phi[0]));
  const Vec2 tip = forward_kinematics(arm, phi);
  return {BgSegment(BgPoint(0.0, 0.0), point(elbow)), BgSegment(point(elbow), point(tip)),
          point(tip)};
}

}  // namespace

Clearance clearance_to(const ArmParams& arm, const Cell& cell, std::size_t index, const Vec2& phi,
                       double t) {
  const Cores c = cores(arm, phi);
  return least_to(cell, index, c.link1, c.link2, c.tool, t);
}

Clearance clearance(const ArmParams& arm, const Cell& cell, const Vec2& phi, double t,
                    ObstacleSet which) {
  Clearance least;
  const Cores c = cores(arm, phi);
  for (std::size_t i = 0; i < cell.obstacles.size(); ++i) {
    if (!in_set(cell.obstacles[i], which)) continue;
    const Clearance one = least_to(cell, i, c.link1, c.link2, c.tool, t);
    if (one.distance < least.distance) least = one;
  }
  return least;
}

}  // namespace twolink
