#include "config_reader.hpp"

#include <twolink/io/csv.hpp>
#include <twolink/io/limits.hpp>

#include <twolink/geometric_path.hpp>
#include <twolink/path.hpp>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace twolink::io::detail {

std::vector<EllipticalArc> read_arcs(const Reader& r, const YAML::Node& arcs);
GeometricPath read_segments(const Reader& r, const YAML::Node& node);

namespace {

// A number as written in messages: the shortest form that reads back the same.
std::string num(double v) { return fmt::format("{}", v); }

// Where an interior knot turns the chord direction by more than this, the spline
// through the knots rounds a corner off visibly: the configuration is warned.
constexpr double kKnotCornerWarning = 30.0;  // [deg]
// Knots named in that warning; the rest are counted.
constexpr std::size_t kWarnedKnots = 5;

// `stop` or `{blend: R}` at `item`.
CornerRule read_corner(const Reader& r, const YAML::Node& node, const std::string& item) {
  if (node.IsScalar() && node.Scalar() == "stop") return {};
  if (!node.IsMap())
    r.fail(node, item,
           "must be stop or {blend: R} (R in m), got " +
               (node.IsScalar() ? "'" + node.Scalar() + "'" : Reader::kind(node)));
  r.only_keys(node, item, {"blend"});
  if (!node["blend"]) r.fail(node, item, "needs the key 'blend' (R in m) or the word stop");
  const double blend = r.number(node["blend"], item + ".blend");
  if (!(blend > 0.0) || !std::isfinite(blend))
    r.fail(node["blend"], item + ".blend",
           "must be positive and finite (or write " + item + ": stop), got " + num(blend));
  return {blend};
}

// The points of a list of [y, z] pairs at `item`.
std::vector<Vec2> read_points(const Reader& r, const YAML::Node& list, const std::string& item,
                              const char* noun) {
  if (!list.IsSequence()) r.fail(list, item, "must be a list of [y, z] pairs");
  if (list.size() > kMaxKnots)
    r.fail(list, item,
           "has " + std::to_string(list.size()) + " " + noun + "s, more than the " +
               std::to_string(kMaxKnots) + " twolink plans");
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(r.vec2(list[i], item + "[" + std::to_string(i) + "] (" + noun + " " +
                                      std::to_string(i + 1) + ")"));
  return out;
}

// `path.columns` and `path.unit` of a points file.
io::PointColumns read_columns(const Reader& r, const YAML::Node& node) {
  io::PointColumns columns;
  if (const auto names = node["columns"]) {
    if (!names.IsSequence() || names.size() != 2)
      r.fail(names, "path.columns", "must be [Y, Z]: the header names of the y and z columns");
    for (std::size_t j = 0; j < 2; ++j)
      columns.names[j] = r.text(names[j], "path.columns[" + std::to_string(j) + "]");
    columns.named = true;
  }
  if (const auto unit = node["unit"]) {
    const std::string u = r.text(unit, "path.unit");
    if (u == "mm")
      columns.scale = 1e-3;
    else if (u != "m")
      r.fail(unit, "path.unit", "must be m or mm, got '" + u + "'");
  }
  return columns;
}

std::vector<Vec2> read_points_file(const Reader& r, const YAML::Node& node, const char* key,
                                   const std::string& base_dir, const char* what,
                                   PathNotes* notes) {
  std::filesystem::path p = r.text(node[key], std::string("path.") + key);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  auto read = io::read_points_csv(p.string(), read_columns(r, node), what);
  if (notes) {
    notes->repeated_points_dropped += read.repeated_dropped;
    notes->source = p.string();
  }
  return std::move(read.points);
}

// The interior knots where the chord direction turns by more than
// kKnotCornerWarning: a spline rounds them off, a polyline would not.
void warn_knot_corners(const std::vector<Vec2>& knots, const char* key, PathNotes* notes) {
  if (!notes) return;
  std::string named;
  std::size_t count = 0;
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    const Vec2 a = knots[k] - knots[k - 1], b = knots[k + 1] - knots[k];
    const double turn =
        std::abs(std::atan2(a[0] * b[1] - a[1] * b[0], a.dot(b))) * 180.0 / std::numbers::pi;
    if (!(turn > kKnotCornerWarning)) continue;
    if (++count <= kWarnedKnots)
      named += std::string(named.empty() ? "" : ", ") + "knot " + std::to_string(k + 1) +
               " (y=" + num(knots[k][0]) + ", z=" + num(knots[k][1]) + ", " +
               fmt::format("{:.1f}", turn) + " deg)";
  }
  if (count == 0) return;
  if (count > kWarnedKnots) named += " and " + std::to_string(count - kWarnedKnots) + " more";
  notes->warnings.push_back(
      std::string("path.") + key + ": the chord direction turns by more than " +
      fmt::format("{:g}", kKnotCornerWarning) + " degrees at " + named +
      "; the joint splines round these corners off (final.max_chord_deviation in summary.json "
      "says how far the tip leaves the chords): give corners as path.polyline or "
      "path.segments");
}

}  // namespace

std::vector<Vec2> read_path(const Reader& r, const YAML::Node& node, const std::string& base_dir,
                            PathNotes* notes) {
  r.require_map(node, "path");
  r.only_keys(node, "path",
              {"knots", "knots_file", "arcs", "start", "segments", "polyline", "polyline_file",
               "corner", "columns", "unit", "tolerance", "start_speed", "end_speed",
               "start_acceleration", "end_acceleration"});
  const int given = (node["knots"] ? 1 : 0) + (node["knots_file"] ? 1 : 0) +
                    (node["arcs"] ? 1 : 0) + (node["segments"] ? 1 : 0) +
                    (node["polyline"] ? 1 : 0) + (node["polyline_file"] ? 1 : 0);
  if (given != 1)
    r.fail(node, "path",
           "must have exactly one of knots, knots_file, arcs, segments, polyline, polyline_file "
           "(got " +
               std::to_string(given) + ")");
  const bool file = node["knots_file"] || node["polyline_file"];
  for (const char* key : {"columns", "unit"})
    if (node[key] && !file)
      r.fail(node[key], std::string("path.") + key, "needs path.knots_file or path.polyline_file");
  if (node["corner"] && !node["segments"] && !node["polyline"] && !node["polyline_file"])
    r.fail(node["corner"], "path.corner",
           "needs path.segments, path.polyline or path.polyline_file (knots and arcs are "
           "smooth splines, without corners)");
  if (node["segments"]) return read_segments(r, node).knots();
  if (const auto points = node["polyline"]) {
    auto out = read_points(r, points, "path.polyline", "point");
    for (std::size_t i = 1; i < out.size(); ++i)
      if (out[i] == out[i - 1])
        r.fail(points[i], "path.polyline[" + std::to_string(i) + "]",
               "(y=" + num(out[i][0]) + ", z=" + num(out[i][1]) +
                   ") repeats the point before it: remove it");
    return out;
  }
  if (node["polyline_file"])
    return read_points_file(r, node, "polyline_file", base_dir, "polyline file", notes);
  if (const auto knots = node["knots"]) {
    auto out = read_points(r, knots, "path.knots", "knot");
    warn_knot_corners(out, "knots", notes);
    return out;
  }
  if (node["knots_file"]) {
    auto out = read_points_file(r, node, "knots_file", base_dir, "knots file", notes);
    warn_knot_corners(out, "knots_file", notes);
    return out;
  }
  return knots_from_arcs(read_arcs(r, node["arcs"]));
}

std::vector<EllipticalArc> read_arcs(const Reader& r, const YAML::Node& arcs) {
  if (!arcs.IsSequence() || arcs.size() == 0)
    r.fail(arcs, "path.arcs", "must be a non-empty list of arcs");
  std::vector<EllipticalArc> list;
  double knot_count = 1.0;  // in a double: the sum of many large ints must not wrap
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const std::string item = "path.arcs[" + std::to_string(i) + "]";
    const auto a = arcs[i];
    r.require_map(a, item);
    r.only_keys(a, item, {"center", "axes", "from_deg", "to_deg", "intervals"});
    for (const char* key : {"center", "axes", "from_deg", "to_deg", "intervals"})
      if (!a[key]) r.fail(a, item, std::string("needs the key '") + key + "'");
    EllipticalArc arc;
    arc.center = r.vec2(a["center"], item + ".center");
    arc.axes = r.vec2(a["axes"], item + ".axes");
    arc.from_deg = r.number(a["from_deg"], item + ".from_deg");
    arc.to_deg = r.number(a["to_deg"], item + ".to_deg");
    arc.intervals = r.integer(a["intervals"], item + ".intervals");
    knot_count += arc.intervals;
    if (knot_count > static_cast<double>(kMaxKnots))
      r.fail(a["intervals"], item + ".intervals",
             "= " + std::to_string(arc.intervals) + " makes the path more than the " +
                 std::to_string(kMaxKnots) + " knots twolink plans");
    list.push_back(arc);
  }
  return list;
}

GeometricPath read_segments(const Reader& r, const YAML::Node& node) {
  if (!node["start"])
    r.fail(node, "path", "needs the key 'start' ([y, z] of the first tip position) with segments");
  const Vec2 start = r.vec2(node["start"], "path.start");
  const auto list = node["segments"];
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "path.segments", "must be a non-empty list of {line: ...} or {arc: ...}");
  const CornerRule common =
      node["corner"] ? read_corner(r, node["corner"], "path.corner") : CornerRule{};
  std::vector<SegmentSpec> specs;
  std::vector<CornerRule> corners;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = "path.segments[" + std::to_string(i) + "]";
    const auto s = list[i];
    r.require_map(s, item);
    r.only_keys(s, item, {"line", "arc", "corner"});
    if ((s["line"] ? 1 : 0) + (s["arc"] ? 1 : 0) != 1)
      r.fail(s, item, "must be exactly one of line, arc");
    if (const auto line = s["line"]) {
      r.require_map(line, item + ".line");
      r.only_keys(line, item + ".line", {"to"});
      if (!line["to"]) r.fail(line, item + ".line", "needs the key 'to' ([y, z] of its end)");
      specs.emplace_back(LineTo{r.vec2(line["to"], item + ".line.to")});
    } else {
      const auto arc = s["arc"];
      r.require_map(arc, item + ".arc");
      r.only_keys(arc, item + ".arc", {"center", "sweep_deg"});
      for (const char* key : {"center", "sweep_deg"})
        if (!arc[key]) r.fail(arc, item + ".arc", std::string("needs the key '") + key + "'");
      specs.emplace_back(ArcAround{r.vec2(arc["center"], item + ".arc.center"),
                                   r.number(arc["sweep_deg"], item + ".arc.sweep_deg")});
    }
    if (const auto own = s["corner"]; own && i + 1 == list.size())
      r.fail(own, item + ".corner",
             "is the corner at the end of the last segment, where the path ends: remove it");
    if (i + 1 < list.size())
      corners.push_back(s["corner"] ? read_corner(r, s["corner"], item + ".corner") : common);
  }
  return GeometricPath::from_segments(start, specs, corners);
}

namespace {

// The straight lines between the points, with `path.corner` at every join.
GeometricPath polyline_geometry(const Reader& r, const YAML::Node& node,
                                const std::vector<Vec2>& points) {
  const char* key = node["polyline"] ? "path.polyline" : "path.polyline_file";
  if (points.size() < 2)
    r.fail(node, key, "needs at least 2 points, got " + std::to_string(points.size()));
  const CornerRule rule =
      node["corner"] ? read_corner(r, node["corner"], "path.corner") : CornerRule{};
  std::vector<SegmentSpec> lines;
  for (std::size_t i = 1; i < points.size(); ++i) lines.emplace_back(LineTo{points[i]});
  try {
    return GeometricPath::from_segments(points.front(), lines,
                                        std::vector<CornerRule>(lines.size() - 1, rule));
  } catch (const InputError& e) {
    // Segment i of a polyline runs from its point i to point i + 1.
    std::string what = e.what();
    for (std::size_t at = 0; (at = what.find("path.segments[", at)) != std::string::npos;)
      what.replace(at, 14, "the polyline's segment [");
    throw InputError(std::string(key) + ": " + what + " (segment i runs from point i to i + 1)");
  }
}

// `path.start_speed`, `end_speed` [m/s] and `start_acceleration`, `end_acceleration` [m/s^2].
void read_end_speeds(const Reader& r, const YAML::Node& node, Problem& p) {
  if (node["start_speed"]) p.start_speed = r.number(node["start_speed"], "path.start_speed");
  if (node["end_speed"]) p.end_speed = r.number(node["end_speed"], "path.end_speed");
  if (node["start_acceleration"])
    p.start_acceleration = r.number(node["start_acceleration"], "path.start_acceleration");
  if (node["end_acceleration"])
    p.end_acceleration = r.number(node["end_acceleration"], "path.end_acceleration");
}

}  // namespace

// The geometry of `path` and its tolerance. `tolerance: none` with arcs keeps
// the arcs' knots as they are (the paper's example): no geometry, no refinement.
// A polyline's geometry is built on p.knots, its points as read_path returned them.
void read_path_geometry(const Reader& r, const YAML::Node& node, Problem& p) {
  bool none = false;
  if (const auto tol = node["tolerance"]) {
    if (tol.IsScalar() && tol.Scalar() == "none")
      none = true;
    else
      p.tolerance = r.number(tol, "path.tolerance");
  }
  read_end_speeds(r, node, p);
  if (node["start"] && !node["segments"])
    r.fail(node["start"], "path.start", "needs path.segments");
  if (node["segments"] || node["polyline"] || node["polyline_file"]) {
    if (none)
      r.fail(node["tolerance"], "path.tolerance",
             "none needs path.arcs (segments and polylines have no knots to keep)");
    p.geometry = node["segments"] ? read_segments(r, node) : polyline_geometry(r, node, p.knots);
    p.knots = p.geometry->knots();
  } else if (node["arcs"]) {
    if (none)
      p.tolerance.reset();
    else
      p.geometry = GeometricPath::from_arcs(read_arcs(r, node["arcs"]));
  } else if (node["tolerance"]) {
    r.fail(node["tolerance"], "path.tolerance",
           "needs path.segments, path.polyline or path.arcs (plain knots have no exact path to "
           "keep to)");
  }
}

void read_start_state(const Reader& r, const YAML::Node& node, Problem& p) {
  r.require_map(node, "start_state");
  r.only_keys(node, "start_state", {"phi", "dphi"});
  for (const char* key : {"phi", "dphi"})
    if (!node[key])
      r.fail(node, "start_state", std::string("needs the key '") + key + "' ([joint 1, joint 2])");
  p.start_state =
      StartState{r.vec2(node["phi"], "start_state.phi"), r.vec2(node["dphi"], "start_state.dphi")};
}

std::array<Vec2, 2> read_position_limits(const Reader& r, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() != 2)
    r.fail(node, "limits.position", "must be [[lower1, upper1], [lower2, upper2]] in rad");
  return {r.vec2(node[0], "limits.position[0] (joint 1)"),
          r.vec2(node[1], "limits.position[1] (joint 2)")};
}

ArcLengthProfile read_arc_length_profile(const Reader& r, const YAML::Node& node) {
  r.only_keys(node, "speed_profile", {"arc_length"});
  const auto list = node["arc_length"];
  if (!list || !list.IsSequence())
    r.fail(node, "speed_profile.arc_length", "must be a list of [arc length m, speed m/s] pairs");
  ArcLengthProfile profile;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string item = "speed_profile.arc_length[" + std::to_string(i) + "]";
    const auto v = r.numbers(list[i], item, 2);
    profile.breakpoints.push_back({v[0], v[1]});
  }
  return profile;
}

}  // namespace twolink::io::detail
