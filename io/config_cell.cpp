// `cell:` of a configuration: the arm's body radii, the clearance to keep and
// the obstacles (circles and simple polygons, fixed or moving). Every message
// names the obstacle or the key, the line and the value.
#include "config_reader.hpp"

#include <twolink/cell.hpp>

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace twolink::io::detail {

namespace {

CircleShape read_circle(const Reader& r, const YAML::Node& node, const std::string& item) {
  r.require_map(node, item);
  r.only_keys(node, item, {"center", "radius"});
  if (!node["center"]) r.fail(node, item, "needs the key 'center' ([y, z] m)");
  if (!node["radius"]) r.fail(node, item, "needs the key 'radius' (m)");
  CircleShape circle;
  circle.center = r.vec2(node["center"], item + ".center");
  circle.radius = r.number(node["radius"], item + ".radius");
  if (!(circle.radius >= 0.0))
    r.fail(node["radius"], item + ".radius",
           "must be a radius >= 0 m, got " + node["radius"].Scalar());
  return circle;
}

PolygonShape read_polygon(const Reader& r, const YAML::Node& node, const std::string& item) {
  if (!node.IsSequence() || node.size() < 3)
    r.fail(node, item, "must be a list of at least 3 points [y, z]");
  PolygonShape points;
  for (std::size_t k = 0; k < node.size(); ++k)
    points.push_back(r.vec2(node[k], item + "[" + std::to_string(k) + "]"));
  return points;
}

ObstacleMotion read_motion(const Reader& r, const YAML::Node& node, const std::string& item) {
  r.require_map(node, item);
  r.only_keys(node, item, {"velocity", "waypoints"});
  const bool velocity = static_cast<bool>(node["velocity"]);
  if (velocity == static_cast<bool>(node["waypoints"]))
    r.fail(node, item,
           "needs exactly one of 'velocity' ([vy, vz] m/s) and 'waypoints' ([[t, dy, dz], ...])");
  ObstacleMotion motion;
  if (velocity) {
    motion.velocity = r.vec2(node["velocity"], item + ".velocity");
    return motion;
  }
  const YAML::Node w = node["waypoints"];
  const std::string list = item + ".waypoints";
  if (!w.IsSequence() || w.size() < 2)
    r.fail(w, list, "must be a list of at least 2 entries [t s, dy m, dz m]");
  for (std::size_t k = 0; k < w.size(); ++k) {
    const std::string entry = list + "[" + std::to_string(k) + "]";
    const auto v = r.numbers(w[k], entry, 3);
    if (k > 0 && !(v[0] > motion.waypoints.back()[0]))
      r.fail(w[k][0], entry,
             "has t = " + w[k][0].Scalar() + " s, not after the entry before (t = " +
                 w[k - 1][0].Scalar() + " s): the times must increase");
    motion.waypoints.push_back({v[0], v[1], v[2]});
  }
  return motion;
}

}  // namespace

Cell read_cell(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "cell");
  r.only_keys(node, "cell", {"link_radius", "tool_radius", "clearance", "obstacles"});
  Cell cell;
  if (node["link_radius"]) cell.link_radius = r.vec2(node["link_radius"], "cell.link_radius");
  if (node["tool_radius"]) cell.tool_radius = r.number(node["tool_radius"], "cell.tool_radius");
  if (node["clearance"]) cell.clearance = r.number(node["clearance"], "cell.clearance");
  const YAML::Node list = node["obstacles"];
  if (!list || list.IsNull()) return cell;
  if (!list.IsSequence())
    r.fail(list, "cell.obstacles", "must be a list of obstacles ({name: ..., circle: ...})");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node o = list[i];
    const std::string index = "cell.obstacles[" + std::to_string(i) + "]";
    r.require_map(o, index);
    r.only_keys(o, index, {"name", "circle", "polygon", "motion"});
    if (!o["name"]) r.fail(o, index, "needs the key 'name'");
    Obstacle obstacle;
    obstacle.name = r.text(o["name"], index + ".name");
    if (obstacle.name.empty()) r.fail(o["name"], index + ".name", "must not be empty");
    if (!names.insert(obstacle.name).second)
      r.fail(o["name"], index + ".name",
             "'" + obstacle.name + "' is the name of an obstacle before it: names must differ");
    const std::string item = "obstacle '" + obstacle.name + "'";
    const bool circle = static_cast<bool>(o["circle"]);
    if (circle == static_cast<bool>(o["polygon"]))
      r.fail(o, item, "needs exactly one shape: 'circle' or 'polygon'");
    if (circle)
      obstacle.shape = read_circle(r, o["circle"], item + " circle");
    else
      obstacle.shape = read_polygon(r, o["polygon"], item + " polygon");
    if (o["motion"]) obstacle.motion = read_motion(r, o["motion"], item + " motion");
    cell.obstacles.push_back(std::move(obstacle));
    // The geometry's own checks (a polygon that intersects itself), on the line of
    // the obstacle.
    Cell one;
    one.obstacles.push_back(cell.obstacles.back());
    try {
      validate(one);
    } catch (const InputError& e) {
      r.fail(o, index + ":", e.what());
    }
  }
  try {
    validate(cell);
  } catch (const InputError& e) {
    r.fail(node, "cell:", e.what());
  }
  return cell;
}

}  // namespace twolink::io::detail
