// Internal to twolink_io: the YAML walker shared by config.cpp and
// config_path.cpp, and the path readers config_path.cpp defines.
#pragma once

#include <twolink/io/config.hpp>

#include <twolink/geometric_path.hpp>
#include <twolink/path.hpp>
#include <twolink/program.hpp>

#include <yaml-cpp/yaml.h>

#include <array>
#include <set>
#include <string>
#include <vector>

namespace twolink::io::detail {

// Walks the YAML tree with the dotted name of each node, so every message says
// which key is wrong, on which line, and what was found there.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  // What a node that is not a scalar holds, for messages.
  static std::string kind(const YAML::Node& node) {
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a mapping";
    return "no value";
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& item,
                         const std::string& what) const {
    std::string where = source_;
    if (node.IsDefined() && node.Mark().line >= 0)
      where += ":" + std::to_string(node.Mark().line + 1);
    throw InputError(where + ": " + item + " " + what);
  }

  void require_map(const YAML::Node& node, const std::string& item) const {
    if (!node.IsMap()) fail(node, item, "must be a mapping of keys to values");
  }

  // A misspelt or repeated key must never be silently ignored.
  void only_keys(const YAML::Node& node, const std::string& item,
                 const std::set<std::string>& allowed) const {
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        fail(kv.first, item.empty() ? "the configuration" : item,
             "has a key that is " + kind(kv.first) + ", not a name");
      const auto key = kv.first.Scalar();
      if (!seen.insert(key).second)
        fail(kv.first, "key '" + (item.empty() ? key : item + "." + key) + "'", "appears twice");
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, "unknown key '" + (item.empty() ? key : item + "." + key) + "'",
             "(allowed here: " + list + ")");
      }
    }
  }

  // A quoted scalar ("1.6") is a string: yaml-cpp tags it "!", a plain one "?".
  void require_unquoted(const YAML::Node& node, const std::string& item, const char* what) const {
    if (node.Tag() == "!")
      fail(node, item,
           std::string("must be ") + what + ", got the string \"" + node.Scalar() + "\"");
  }

  double number(const YAML::Node& node, const std::string& item) const {
    if (!node.IsScalar()) fail(node, item, "must be a number, got " + kind(node));
    require_unquoted(node, item, "a number");
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value))
      fail(node, item, "must be a number, got '" + node.Scalar() + "'");
    return value;
  }

  int integer(const YAML::Node& node, const std::string& item) const {
    if (!node.IsScalar()) fail(node, item, "must be an integer, got " + kind(node));
    require_unquoted(node, item, "an integer");
    int value = 0;
    if (!YAML::convert<int>::decode(node, value))
      fail(node, item, "must be an integer, got '" + node.Scalar() + "'");
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& item) const {
    if (!node.IsScalar()) fail(node, item, "must be a string, got " + kind(node));
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& item,
                              std::size_t count) const {
    if (!node.IsSequence())
      fail(node, item, "must be a list of " + std::to_string(count) + " numbers");
    if (node.size() != count)
      fail(node, item,
           "must have " + std::to_string(count) + " entries, got " + std::to_string(node.size()));
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i)
      out.push_back(number(node[i], item + "[" + std::to_string(i) + "]"));
    return out;
  }

  Vec2 vec2(const YAML::Node& node, const std::string& item) const {
    const auto v = numbers(node, item, 2);
    return {v[0], v[1]};
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

/// Sets root[k1]...[kn] = VALUE for one "KEY=VALUE" override (`--set`), creating
/// missing mappings on the way. Throws InputError naming the assignment.
void apply_override(YAML::Node& root, const std::string& assignment);

// The ROS keys (config_ros.cpp): `joints` (names, offsets, directions) and `ros`.
void read_joints(const Reader& r, const YAML::Node& node, Config& c);
PointBound read_ros(const Reader& r, const YAML::Node& node);

// `cell:` (config_cell.cpp): body radii, clearance and obstacles, validated.
Cell read_cell(const Reader& r, const YAML::Node& node);

// The path readers (config_path.cpp).
// The path's points; `notes` (if given) collects the repeated points a file
// dropped and the warnings on knots that turn sharply.
std::vector<Vec2> read_path(const Reader& r, const YAML::Node& node, const std::string& base_dir,
                            PathNotes* notes = nullptr);
void read_path_geometry(const Reader& r, const YAML::Node& node, Problem& p);
std::array<Vec2, 2> read_position_limits(const Reader& r, const YAML::Node& node);
// `start_state: {phi: [p1, p2], dphi: [v1, v2]}` [rad, rad/s].
void read_start_state(const Reader& r, const YAML::Node& node, Problem& p);
ArcLengthProfile read_arc_length_profile(const Reader& r, const YAML::Node& node);

// `speed_limit` and `speed_profile` of a mapping (the root, or a move) into p,
// replacing what p had where the mapping sets them (config.cpp).
void read_speed_keys(const Reader& r, const YAML::Node& node, Problem& p);

// `moves:` (config_program.cpp): each move starts from `top` (arm, elbow, limits,
// tip-speed keys) and sets its own path and keys.
Program read_program(const Reader& r, const YAML::Node& node, const std::string& base_dir,
                     const Problem& top);

}  // namespace twolink::io::detail
