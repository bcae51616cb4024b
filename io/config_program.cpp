// `moves:` of a configuration: a work cycle (program.hpp). Each move has its
// own `path` (a later move's segments start where the previous move ended, so
// `start` may be left out), and may set `dwell`, `payload`, `speed_limit` and
// `speed_profile` and `blend` (go on into the next move without stopping); the
// arm, elbow and limits are the top level's, and so are the tip-speed keys a move
// does not set.
#include "config_reader.hpp"

#include <twolink/program.hpp>

#include <yaml-cpp/yaml.h>

#include <string>

namespace twolink::io::detail {

namespace {

// The move's path, with the previous move's end as `start` where segments have none.
YAML::Node move_path(const Reader& r, const YAML::Node& move, const std::string& item,
                     const Problem* previous) {
  const YAML::Node given = move["path"];
  if (!given) r.fail(move, item, "needs the key 'path'");
  r.require_map(given, item + ".path");
  YAML::Node path = YAML::Clone(given);
  if (previous != nullptr && path["segments"] && !path["start"]) {
    const Vec2& end = previous->knots.back();
    YAML::Node start(YAML::NodeType::Sequence);
    start.push_back(end[0]);
    start.push_back(end[1]);
    path["start"] = start;
  }
  return path;
}

}  // namespace

Program read_program(const Reader& r, const YAML::Node& node, const std::string& base_dir,
                     const Problem& top) {
  if (!node.IsSequence() || node.size() == 0)
    r.fail(node, "moves", "must be a non-empty list of moves ({path: ..., dwell: ...})");
  Program program;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string item = "moves[" + std::to_string(k) + "]";
    const YAML::Node m = node[k];
    r.require_map(m, item);
    r.only_keys(m, item, {"path", "dwell", "payload", "speed_limit", "speed_profile", "blend"});
    Move move;
    move.problem = top;
    move.problem.geometry.reset();
    const YAML::Node path = move_path(r, m, item, k == 0 ? nullptr : &program.moves.back().problem);
    try {
      move.problem.knots = read_path(r, path, base_dir);
      read_path_geometry(r, path, move.problem);
      read_speed_keys(r, m, move.problem);
    } catch (const InputError& e) {
      throw InputError(item + ": " + e.what());
    }
    if (const auto dwell = m["dwell"]) move.dwell = r.number(dwell, item + ".dwell");
    if (const auto blend = m["blend"]) {
      move.blend = r.number(blend, item + ".blend");
      if (!(move.blend >= 0.0))
        r.fail(blend, item + ".blend", "must be a distance in m >= 0 (0: the move ends at rest)");
    }
    if (const auto payload = m["payload"]) {
      move.problem.arm.mb = r.number(payload, item + ".payload");
      if (!(move.problem.arm.mb >= 0.0))
        r.fail(payload, item + ".payload", "must be a mass in kg >= 0");
      move.problem.payload_range.reset();  // its own payload, not the arm's range
    }
    if (move.problem.start_speed != 0.0 || move.problem.end_speed != 0.0)
      r.fail(path, item + ".path",
             "start_speed and end_speed are for a single path: the moves meet at rest");
    program.moves.push_back(std::move(move));
  }
  return program;
}

}  // namespace twolink::io::detail
