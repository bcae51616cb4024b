// The task keys beyond the paper's on the Python side: geometric paths (lines and
// arcs, with their tolerance), the tip-speed cap, the profile by arc length, jerk
// and position limits, the automatic elbow. Registered after bind_problem.
#include "bindings.hpp"

#include <twolink/geometric_path.hpp>

namespace twolink::python {

namespace {

using ArcLengthPairs = std::vector<std::pair<double, double>>;

// {"line": {"to": [y, z]}} or {"arc": {"center": [y, z], "sweep_deg": d}}.
SegmentSpec segment_of(const py::dict& d, std::size_t i) {
  const std::string item = "segments[" + std::to_string(i) + "]";
  if (d.size() != 1) throw InputError(item + " must be {'line': {...}} or {'arc': {...}}");
  if (d.contains("line")) {
    const auto line = d["line"].cast<py::dict>();
    if (!line.contains("to")) throw InputError(item + ".line needs 'to': [y, z]");
    return LineTo{line["to"].cast<Vec2>()};
  }
  if (d.contains("arc")) {
    const auto arc = d["arc"].cast<py::dict>();
    if (!arc.contains("center") || !arc.contains("sweep_deg"))
      throw InputError(item + ".arc needs 'center': [y, z] and 'sweep_deg'");
    return ArcAround{arc["center"].cast<Vec2>(), arc["sweep_deg"].cast<double>()};
  }
  throw InputError(item + " must be {'line': {...}} or {'arc': {...}}");
}

}  // namespace

void bind_task(py::module_& m) {
  py::class_<GeometricPath> geometry(
      m, "GeometricPath",
      "An exact tip path of lines and arcs (the YAML's path.start + path.segments).");
  geometry
      .def_static(
          "from_segments",
          [](const Vec2& start, const py::list& segments,
             const std::optional<std::vector<double>>& corners) {
            std::vector<SegmentSpec> specs;
            for (std::size_t i = 0; i < segments.size(); ++i)
              specs.push_back(segment_of(segments[i].cast<py::dict>(), i));
            std::vector<CornerRule> rules;
            if (corners)
              for (const double r : *corners) rules.push_back({r});
            return GeometricPath::from_segments(start, specs, rules);
          },
          arg("start"), arg("segments"), arg("corners") = py::none(),
          "start [y, z] [m], segments [{'line': {'to': [y, z]}} | {'arc': {'center': [y, z], "
          "'sweep_deg': d}}, ...], corners: None (every corner stops) or one blend R [m] per "
          "join (0: stop), as path.corner and a segment's corner")
      .def_static(
          "polyline",
          [](const Array& points, double blend) {
            const auto p = to_vec2s(points);
            if (p.size() < 2) throw InputError("polyline needs at least 2 points");
            std::vector<SegmentSpec> lines;
            for (std::size_t i = 1; i < p.size(); ++i) lines.emplace_back(LineTo{p[i]});
            return GeometricPath::from_segments(p.front(), lines,
                                                std::vector<CornerRule>(lines.size() - 1, {blend}));
          },
          arg("points"), arg("blend") = 0.0,
          "Straight lines between the (N, 2) points (path.polyline); blend R [m] at every "
          "corner (path.corner: {blend: R}), 0: stop")
      .def("corners", &GeometricPath::corners,
           "Arc lengths [m] of the corners left (where the tangent turns)")
      .def("length", &GeometricPath::length, "[m]")
      .def_property_readonly(
          "knots", [](const GeometricPath& g) { return vec2s(g.knots()); },
          "(N, 2) initial knots: segment ends and quarter-arc points");
  copyable(geometry);

  auto problem = py::reinterpret_borrow<py::class_<Problem>>(m.attr("Problem"));
  problem
      .def_property(
          "geometry", [](const Problem& p) { return p.geometry; },
          [](Problem& p, std::optional<GeometricPath> g) {
            if (g) p.knots = g->knots();
            p.geometry = std::move(g);
          },
          "GeometricPath or None; setting one sets knots to its initial knots")
      .def_readwrite("tolerance", &Problem::tolerance,
                     "[m] largest tip distance from the geometry (None: report only)")
      .def_readwrite("speed_limit", &Problem::speed_limit, "[m/s] tip-speed cap or None")
      .def_property(
          "arc_length_profile",
          [](const Problem& p) -> std::optional<ArcLengthPairs> {
            if (!p.arc_length_profile) return std::nullopt;
            ArcLengthPairs out;
            for (const auto& b : p.arc_length_profile->breakpoints)
              out.emplace_back(b.arc_length, b.speed);
            return out;
          },
          [](Problem& p, const std::optional<ArcLengthPairs>& pairs) {
            if (!pairs) {
              p.arc_length_profile.reset();
              return;
            }
            ArcLengthProfile prof;
            for (const auto& [s, v] : *pairs) prof.breakpoints.push_back({s, v});
            p.arc_length_profile = prof;
          },
          "[(arc length [m], speed [m/s]), ...] or None (speed_profile: {arc_length: ...})");

  py::class_<StartState> start_state(m, "StartState",
                                     "A moving arm a plan starts from (start_state: {phi, dphi})");
  start_state.def(py::init<>())
      .def(py::init([](const Vec2& phi, const Vec2& dphi) {
             return StartState{phi, dphi};
           }),
           arg("phi"), arg("dphi"))
      .def_readwrite("phi", &StartState::phi, "[rad] (phi1, phi2)")
      .def_readwrite("dphi", &StartState::dphi, "[rad/s] (dphi1, dphi2)");
  copyable(start_state);
  problem
      .def_readwrite("start_speed", &Problem::start_speed,
                     "[m/s] tip speed at the start (path.start_speed)")
      .def_readwrite("end_speed", &Problem::end_speed,
                     "[m/s] tip speed at the end (path.end_speed)")
      .def_readwrite("start_acceleration", &Problem::start_acceleration,
                     "[m/s^2] or None (path.start_acceleration)")
      .def_readwrite("end_acceleration", &Problem::end_acceleration,
                     "[m/s^2] or None (path.end_acceleration)")
      .def_readwrite("start_state", &Problem::start_state, "StartState or None (start_state)");

  auto limits = py::reinterpret_borrow<py::class_<JointLimits>>(m.attr("JointLimits"));
  limits.def_readwrite("jerk", &JointLimits::jerk, "[rad/s^3] (JL1, JL2) or None")
      .def_readwrite("position", &JointLimits::position,
                     "[rad] ([lo1, hi1], [lo2, hi2]) or None, on the continuous path");
}

}  // namespace twolink::python
