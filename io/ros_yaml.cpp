// The ROS files of a plan: trajectory_msgs/msg/JointTrajectory and the
// control_msgs/action/FollowJointTrajectory goal as YAML, waypoints.csv, and the
// map between the model's angles and the real arm's joints.
#include <twolink/io/joint_trajectory.hpp>

#include <twolink/io/plan_folder.hpp>

#include <twolink/dynamics.hpp>

#include <fmt/format.h>

#include <cstdint>

namespace twolink::io {

namespace {

// The shortest round-trip form, spelt so that YAML 1.1 readers (PyYAML, which
// `ros2 topic pub` uses) take it as a float: a '.' in the mantissa, a signed exponent.
std::string yaml_float(double v) {
  std::string s = fmt::format("{}", v);
  const auto e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
  if (exponent.empty()) return mantissa;
  if (exponent[0] != '-' && exponent[0] != '+') exponent = "+" + exponent;
  return mantissa + "e" + exponent;
}

// Decodes one UTF-8 sequence at s[i]; 0 bytes for an invalid one.
std::size_t utf8_decode(const std::string& s, std::size_t i, std::uint32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  if ((c & 0xE0) == 0xC0) {
    n = 2;
    cp = c & 0x1Fu;
  } else if ((c & 0xF0) == 0xE0) {
    n = 3;
    cp = c & 0x0Fu;
  } else if ((c & 0xF8) == 0xF0) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
  constexpr std::uint32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kLeast[n] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return 0;
  return n;
}

// YAML's printable set (YAML 1.2, 5.1), less the byte order mark: everything else is escaped.
bool yaml_printable(std::uint32_t cp) {
  return cp == 0x09 || (cp >= 0x20 && cp <= 0x7E) || cp == 0x85 || (cp >= 0xA0 && cp <= 0xD7FF) ||
         (cp >= 0xE000 && cp <= 0xFFFD && cp != 0xFEFF) || (cp >= 0x10000 && cp <= 0x10FFFF);
}

std::string names_line(const std::array<std::string, 2>& names) {
  return "[" + yaml_quoted(names[0], "joints[0].name") + ", " +
         yaml_quoted(names[1], "joints[1].name") + "]";
}

// The points of a JointTrajectory, each line indented by `indent`.
std::string points_yaml(const std::vector<TrajectoryPoint>& points, const std::string& indent) {
  if (points.empty()) return indent + "points: []\n";
  std::string y = indent + "points:\n";
  for (const auto& p : points) {
    const std::int64_t sec = p.nanoseconds / 1000000000;
    const std::int64_t nsec = p.nanoseconds % 1000000000;
    y += fmt::format("{0}  - positions: [{1}, {2}]\n{0}    velocities: [{3}, {4}]\n"
                     "{0}    accelerations: [{5}, {6}]\n{0}    effort: [{7}, {8}]\n"
                     "{0}    time_from_start: {{sec: {9}, nanosec: {10}}}\n",
                     indent, yaml_float(p.positions[0]), yaml_float(p.positions[1]),
                     yaml_float(p.velocities[0]), yaml_float(p.velocities[1]),
                     yaml_float(p.accelerations[0]), yaml_float(p.accelerations[1]),
                     yaml_float(p.effort[0]), yaml_float(p.effort[1]), sec, nsec);
  }
  return y;
}

std::vector<TrajectoryPoint> mapped(std::vector<TrajectoryPoint> points, const Vec2& scale,
                                    const Vec2& shift) {
  // Adding +0.0 turns the -0.0 of a reversed zero into 0.0 (a plain "0.0" in the files).
  const Vec2 zero = Vec2::Zero();
  for (auto& p : points) {
    p.positions = p.positions.cwiseProduct(scale) + shift;
    p.velocities = p.velocities.cwiseProduct(scale) + zero;
    p.accelerations = p.accelerations.cwiseProduct(scale) + zero;
    p.effort = p.effort.cwiseProduct(scale) + zero;
  }
  return points;
}

}  // namespace

std::string yaml_quoted(const std::string& text, const std::string& item) {
  std::string q = "\"";
  for (std::size_t i = 0; i < text.size();) {
    std::uint32_t cp = 0;
    const std::size_t n = utf8_decode(text, i, cp);
    if (n == 0)
      throw InputError(fmt::format("{} is not UTF-8 text (byte 0x{:02X} at offset {})", item,
                                   static_cast<unsigned char>(text[i]), i));
    if (cp == '"' || cp == '\\') {
      q += '\\';
      q += static_cast<char>(cp);
    } else if (cp == 0x09 || !yaml_printable(cp)) {
      // \x, \u and \U name code points; below 0x80 that is the byte itself.
      q += cp <= 0xFF
               ? fmt::format("\\x{:02X}", cp)
               : (cp <= 0xFFFF ? fmt::format("\\u{:04X}", cp) : fmt::format("\\U{:08X}", cp));
    } else {
      q.append(text, i, n);
    }
    i += n;
  }
  return q + "\"";
}

std::vector<TrajectoryPoint> to_arm_frame(std::vector<TrajectoryPoint> points,
                                          const JointConventions& joints) {
  return mapped(std::move(points), joints.direction, joints.offset);
}

std::vector<TrajectoryPoint> to_model_frame(std::vector<TrajectoryPoint> points,
                                            const JointConventions& joints) {
  // phi = direction * (q - offset), direction being +1 or -1.
  return mapped(std::move(points), joints.direction, -joints.offset.cwiseProduct(joints.direction));
}

std::string joint_trajectory_yaml(const std::vector<TrajectoryPoint>& points,
                                  const std::array<std::string, 2>& names) {
  return "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: ''\njoint_names: " +
         names_line(names) + "\n" + points_yaml(points, "");
}

std::string joint_trajectory_yaml(const Result& result, const std::array<std::string, 2>& names) {
  return joint_trajectory_yaml(joint_trajectory_points(result), names);
}

std::string follow_joint_trajectory_goal_yaml(const std::vector<TrajectoryPoint>& points,
                                              const std::array<std::string, 2>& names) {
  return "trajectory:\n  header:\n    stamp: {sec: 0, nanosec: 0}\n    frame_id: ''\n"
         "  joint_names: " +
         names_line(names) + "\n" + points_yaml(points, "  ") +
         "path_tolerance: []\ngoal_tolerance: []\ngoal_time_tolerance: {sec: 0, nanosec: 0}\n";
}

std::string waypoints_csv(const std::vector<TrajectoryPoint>& points) {
  std::string csv = std::string(plan_folder::kWaypoints.header) + "\n";
  for (const auto& w : points)
    csv += fmt::format("{},{},{},{},{},{},{}\n", w.t, w.positions[0], w.positions[1],
                       w.velocities[0], w.velocities[1], w.accelerations[0], w.accelerations[1]);
  return csv;
}

}  // namespace twolink::io
