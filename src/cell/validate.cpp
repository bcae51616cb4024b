// The cell's input checks: every message names the obstacle (by name, or by its
// place in the list when the name is what is wrong) and the value.
#include <twolink/cell.hpp>

#include "cell/geometry.hpp"
#include "check.hpp"

#include <cmath>
#include <set>
#include <string>

namespace twolink {

namespace {

using detail::num;

void require_coordinate(const std::string& item, double value) {
  detail::require_finite(item, value);
  if (std::abs(value) > kMaxCellCoordinate)
    throw InputError(item + " = " + num(value) + " m is beyond the cell's bound of " +
                     num(kMaxCellCoordinate) + " m");
}

void require_length(const std::string& item, double value) {
  detail::require_non_negative(item, value);
  require_coordinate(item, value);
}

void validate_polygon(const std::string& item, const PolygonShape& points) {
  if (points.size() < 3)
    throw InputError(item + " polygon must have at least 3 points, got " +
                     std::to_string(points.size()));
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int c = 0; c < 2; ++c)
      require_coordinate(item + " polygon[" + std::to_string(k) + "][" + std::to_string(c) + "]",
                         points[k][c]);
  const cell::BgPolygon polygon = cell::to_polygon(points, Vec2::Zero());
  std::string reason;
  if (!boost::geometry::is_valid(polygon, reason))
    throw InputError(item + " polygon is not a simple polygon: " + reason);
}

void validate_motion(const std::string& item, const ObstacleMotion& motion) {
  if (motion.velocity.has_value() == !motion.waypoints.empty())
    throw InputError(item + " motion needs exactly one of velocity and waypoints");
  if (motion.velocity) {
    for (int c = 0; c < 2; ++c)
      require_coordinate(item + " motion.velocity[" + std::to_string(c) + "]",
                         (*motion.velocity)[c]);
    return;
  }
  const auto& w = motion.waypoints;
  if (w.size() < 2)
    throw InputError(item + " motion.waypoints must have at least 2 entries [t, dy, dz], got " +
                     std::to_string(w.size()));
  for (std::size_t k = 0; k < w.size(); ++k) {
    const std::string entry = item + " motion.waypoints[" + std::to_string(k) + "]";
    for (int c = 0; c < 3; ++c) require_coordinate(entry + "[" + std::to_string(c) + "]", w[k][c]);
    if (k > 0 && !(w[k][0] > w[k - 1][0]))
      throw InputError(entry + ": the times must increase, but t = " + num(w[k][0]) +
                       " s <= t = " + num(w[k - 1][0]) + " s of the entry before");
  }
}

}  // namespace

void validate(const Cell& cell) {
  require_length("cell.link_radius[0]", cell.link_radius[0]);
  require_length("cell.link_radius[1]", cell.link_radius[1]);
  if (cell.tool_radius) require_length("cell.tool_radius", *cell.tool_radius);
  require_length("cell.clearance", cell.clearance);
  std::set<std::string> names;
  for (std::size_t i = 0; i < cell.obstacles.size(); ++i) {
    const Obstacle& o = cell.obstacles[i];
    if (o.name.empty()) throw InputError("cell.obstacles[" + std::to_string(i) + "] needs a name");
    if (!names.insert(o.name).second)
      throw InputError("cell.obstacles[" + std::to_string(i) + "]: the name '" + o.name +
                       "' is taken by an obstacle before it");
    const std::string item = "obstacle '" + o.name + "'";
    if (const auto* circle = std::get_if<CircleShape>(&o.shape)) {
      require_coordinate(item + " circle.center[0]", circle->center[0]);
      require_coordinate(item + " circle.center[1]", circle->center[1]);
      require_length(item + " circle.radius", circle->radius);
    } else {
      validate_polygon(item, std::get<PolygonShape>(o.shape));
    }
    if (o.motion) validate_motion(item, *o.motion);
  }
}

}  // namespace twolink
