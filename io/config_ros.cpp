// The configuration's ROS keys: `joints` (plain names, or names with the real
// arm's zero offset and direction) and `ros` (a bound on the points written).
#include "config_reader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace twolink::io::detail {

namespace {

/// Most points `ros.max_points` may ask for (the bound of the samples a plan writes).
constexpr int kMaxRosPoints = 10000000;
/// Largest joint offset [rad]: beyond it the written angles lose their sub-microradian digits.
constexpr double kMaxJointOffset = 1e6;
/// Highest `ros.rate` [Hz]: a point per microsecond, far beyond any controller's rate.
constexpr double kMaxRosRate = 1e6;

}  // namespace

// `joints: [name1, name2]` or `joints: [{name, offset, direction}, ...]`: two
// distinct, non-empty UTF-8 names (written to YAML with escapes, so any text reads
// back exactly), an offset [rad] and a direction of 1 or -1 each.
void read_joints(const Reader& r, const YAML::Node& node, Config& c) {
  if (!node.IsSequence() || node.size() != 2)
    r.fail(node, "joints", "must be a list of 2 joints (names, or {name, offset, direction})");
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string item = "joints[" + std::to_string(i) + "]";
    const YAML::Node j = node[i];
    if (j.IsMap()) {
      r.only_keys(j, item, {"name", "offset", "direction"});
      if (!j["name"]) r.fail(j, item, "needs the key 'name'");
      c.joints[i] = r.text(j["name"], item + ".name");
      if (j["offset"]) {
        const double offset = r.number(j["offset"], item + ".offset");
        if (!std::isfinite(offset) || std::abs(offset) > kMaxJointOffset)
          r.fail(j["offset"], item + ".offset",
                 fmt::format("must be finite and at most {} rad, got {}", kMaxJointOffset, offset));
        c.joint_offset[static_cast<Eigen::Index>(i)] = offset;
      }
      if (j["direction"]) {
        const double direction = r.number(j["direction"], item + ".direction");
        if (direction != 1.0 && direction != -1.0)
          r.fail(j["direction"], item + ".direction",
                 fmt::format("must be 1 or -1, got {}", direction));
        c.joint_direction[static_cast<Eigen::Index>(i)] = direction;
      }
    } else {
      c.joints[i] = r.text(j, item);
    }
    if (c.joints[i].empty()) r.fail(j, item, "must not be empty");
    yaml_quoted(c.joints[i], r.source() + ": " + item + " name");  // UTF-8, or an error
  }
  if (c.joints[0] == c.joints[1])
    r.fail(node, "joints", "must be two different names, got '" + c.joints[0] + "' twice");
}

// `ros: {max_points: N}` or `ros: {rate: HZ}`.
PointBound read_ros(const Reader& r, const YAML::Node& node) {
  r.require_map(node, "ros");
  r.only_keys(node, "ros", {"max_points", "rate"});
  if (node["max_points"] && node["rate"]) r.fail(node, "ros", "takes max_points or rate, not both");
  PointBound b;
  if (node["max_points"]) {
    const int n = r.integer(node["max_points"], "ros.max_points");
    if (n < 2 || n > kMaxRosPoints)
      r.fail(node["max_points"], "ros.max_points",
             fmt::format("must be between 2 and {}, got {}", kMaxRosPoints, n));
    b.max_points = static_cast<std::size_t>(n);
  }
  if (node["rate"]) {
    const double rate = r.number(node["rate"], "ros.rate");
    if (!(rate > 0.0) || !std::isfinite(rate) || rate > kMaxRosRate)
      r.fail(node["rate"], "ros.rate",
             fmt::format("must be in (0, {}] Hz, got {}", kMaxRosRate, rate));
    b.rate = rate;
  }
  return b;
}

}  // namespace twolink::io::detail
