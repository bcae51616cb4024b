// The arm's cell: the obstacles around it and the arm's bodies as shapes. Link 1
// is a capsule (a segment with a radius) from the shoulder (0, 0) to the elbow,
// link 2 one from the elbow to the tip, and the tool a disc at the tip. An
// obstacle is a circle or a simple polygon (convex or not) in the y-z plane,
// fixed or moving by a time-dependent offset. Distances are surface to surface
// [m]: positive apart, zero touching, negative overlapping.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/types.hpp>

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace twolink {

struct CircleShape {
  Vec2 center = Vec2::Zero();  // [m]
  double radius = 0.0;         // [m]
};
/// A simple polygon, closed implicitly (the last point joins the first), in
/// either orientation, at least 3 points.
using PolygonShape = std::vector<Vec2>;

/// The shape's offset (dy, dz) [m] against time: a constant velocity, or
/// waypoints linear between and held before the first and after the last.
struct ObstacleMotion {
  std::optional<Vec2> velocity;                  // [m/s] from t = 0, for ever; or
  std::vector<std::array<double, 3>> waypoints;  // [t s, dy m, dz m], t increasing
  /// The offset at time t [s]; the velocity's offset is zero for t <= 0.
  Vec2 offset_at(double t) const;
  /// [m/s] the largest speed of the offset at any time.
  double max_speed() const;
};

struct Obstacle {
  std::string name;
  std::variant<CircleShape, PolygonShape> shape;
  std::optional<ObstacleMotion> motion;  // empty: static
  bool moves() const { return motion.has_value(); }
  /// The shape's offset at time t [s] (zero for a static obstacle).
  Vec2 offset_at(double t) const { return motion ? motion->offset_at(t) : Vec2::Zero(); }
};

struct Cell {
  Vec2 link_radius = Vec2::Zero();    // [m] capsule radius of link 1 and link 2
  std::optional<double> tool_radius;  // [m] disc at the tip; default link_radius[1]
  double clearance = 0.0;             // [m] least distance kept from every obstacle
  std::vector<Obstacle> obstacles;
  double tool() const { return tool_radius.value_or(link_radius[1]); }
  bool has_moving() const;
  bool has_static() const;
};

enum class Body { link1, link2, tool };
inline constexpr std::array kBodies{Body::link1, Body::link2, Body::tool};
std::string_view body_name(Body body);  // "link1", "link2", "tool"

enum class ObstacleSet { all, static_only, moving_only };

/// The least distance over bodies and obstacles.
struct Clearance {
  double distance =
      std::numeric_limits<double>::infinity();  // [m] surface to surface; <= 0 contact
  std::size_t obstacle = 0;                     // index into Cell::obstacles
  Body body = Body::link1;
};

/// The least surface distance between the arm at joint angles phi and the
/// obstacles of `which`, the moving ones placed at time t [s]. Infinity (never
/// written out) when `which` is empty.
Clearance clearance(const ArmParams& arm, const Cell& cell, const Vec2& phi, double t,
                    ObstacleSet which = ObstacleSet::all);

/// The least distance between the arm at phi and one obstacle, cell.obstacles[index],
/// placed at time t [s] (over the three bodies).
Clearance clearance_to(const ArmParams& arm, const Cell& cell, std::size_t index, const Vec2& phi,
                       double t);

/// The surface distance [m] between one body of the arm at phi and one obstacle
/// placed at time t [s].
double body_distance(const ArmParams& arm, const Cell& cell, Body body, const Vec2& phi,
                     const Obstacle& obstacle, double t);

/// The name of the cell's first moving obstacle ("" when none moves).
std::string first_moving(const Cell& cell);

/// Whether an obstacle belongs to a set.
inline bool in_set(const Obstacle& obstacle, ObstacleSet which) {
  return which == ObstacleSet::all || (which == ObstacleSet::moving_only) == obstacle.moves();
}

/// [m] the largest coordinate, radius or clearance of a cell, as kMaxArmLength:
/// no cell is larger, and the distances stay far from overflow.
inline constexpr double kMaxCellCoordinate = 1e6;

/// Throws InputError naming the first invalid item: a radius or clearance that is
/// negative or not finite, an obstacle without a name or with a repeated one, a
/// circle's centre or radius not finite or negative, a polygon with fewer than 3
/// points or that intersects itself (Boost.Geometry's is_valid, its reason
/// given), a motion with both or neither of velocity and waypoints, fewer than 2
/// waypoints, or times that do not increase.
void validate(const Cell& cell);

}  // namespace twolink
