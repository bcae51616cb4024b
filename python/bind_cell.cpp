// The cell on the Python side: Cell and Obstacle (the `cell:` keys), the
// distance at one pose (clearance), and a result's least distance
// (Result.min_clearance, a MinClearance) and elbow choice. Registered after
// bind_program.
#include "bindings.hpp"

#include <twolink/cell.hpp>

namespace twolink::python {

namespace {

std::optional<ObstacleMotion> motion_of(
    const std::optional<Vec2>& velocity,
    const std::optional<std::vector<std::array<double, 3>>>& w) {
  if (!velocity && !w) return std::nullopt;
  ObstacleMotion m;
  m.velocity = velocity;
  if (w) m.waypoints = *w;
  return m;
}

}  // namespace

void bind_cell(py::module_& m) {
  py::enum_<Body>(m, "Body", "A body of the arm: link1, link2 (capsules) or tool (a disc).")
      .value("link1", Body::link1)
      .value("link2", Body::link2)
      .value("tool", Body::tool);

  py::class_<Obstacle> obstacle(
      m, "Obstacle",
      "An obstacle of the cell: a circle or a simple polygon in the y-z plane, fixed or moving "
      "(velocity [m/s] from t = 0, or waypoints [[t, dy, dz], ...]).");
  obstacle
      .def_static(
          "circle",
          [](std::string name, const Vec2& center, double radius, std::optional<Vec2> velocity,
             std::optional<std::vector<std::array<double, 3>>> waypoints) {
            return Obstacle{std::move(name), CircleShape{center, radius},
                            motion_of(velocity, waypoints)};
          },
          arg("name"), arg("center"), arg("radius"), arg("velocity") = py::none(),
          arg("waypoints") = py::none(), "A circle: center [y, z] [m], radius [m]")
      .def_static(
          "polygon",
          [](std::string name, const Array& points, std::optional<Vec2> velocity,
             std::optional<std::vector<std::array<double, 3>>> waypoints) {
            return Obstacle{std::move(name), to_vec2s(points), motion_of(velocity, waypoints)};
          },
          arg("name"), arg("points"), arg("velocity") = py::none(), arg("waypoints") = py::none(),
          "A simple polygon: (N, 2) points [m], closed implicitly")
      .def_readwrite("name", &Obstacle::name)
      .def_property_readonly(
          "kind",
          [](const Obstacle& o) {
            return std::holds_alternative<CircleShape>(o.shape) ? "circle" : "polygon";
          },
          "'circle' or 'polygon'")
      .def_property_readonly(
          "center",
          [](const Obstacle& o) -> std::optional<Vec2> {
            if (const auto* c = std::get_if<CircleShape>(&o.shape)) return c->center;
            return std::nullopt;
          },
          "[m] a circle's centre, None for a polygon")
      .def_property_readonly(
          "radius",
          [](const Obstacle& o) -> std::optional<double> {
            if (const auto* c = std::get_if<CircleShape>(&o.shape)) return c->radius;
            return std::nullopt;
          },
          "[m] a circle's radius, None for a polygon")
      .def_property_readonly(
          "points",
          [](const Obstacle& o) -> py::object {
            if (const auto* p = std::get_if<PolygonShape>(&o.shape)) return vec2s(*p);
            return py::none();
          },
          "(N, 2) a polygon's points [m], None for a circle")
      .def_property_readonly("moves", &Obstacle::moves)
      .def("offset_at", &Obstacle::offset_at, arg("t"), "The shape's offset (dy, dz) [m] at t [s]");
  copyable(obstacle);

  py::class_<Cell> cell(m, "Cell",
                        "The arm's body radii, the clearance to keep and the obstacles (cell:).");
  cell.def(py::init<>())
      .def_readwrite("link_radius", &Cell::link_radius, "[m] capsule radius of link 1 and link 2")
      .def_readwrite("tool_radius", &Cell::tool_radius, "[m] tool disc, None: link_radius[1]")
      .def_readwrite("clearance", &Cell::clearance, "[m] least distance kept from every obstacle")
      .def_readwrite("obstacles", &Cell::obstacles, "list of Obstacle")
      .def("tool", &Cell::tool, "[m] the tool disc's radius");
  copyable(cell);

  auto problem = py::reinterpret_borrow<py::class_<Problem>>(m.attr("Problem"));
  problem.def_readwrite("cell", &Problem::cell, "Cell or None (cell:)");

  m.def(
      "clearance",
      [](const ArmParams& arm, const Cell& c, const Vec2& phi, double t) {
        validate(c);
        const Clearance least = clearance(arm, c, phi, t);
        return py::make_tuple(
            least.distance, c.obstacles.empty() ? std::string() : c.obstacles[least.obstacle].name,
            least.body);
      },
      arg("arm"), arg("cell"), arg("phi"), arg("t") = 0.0,
      "(distance [m], obstacle name, Body): the least surface distance between the arm at phi "
      "[rad] and the obstacles at time t [s] (inf and '' without obstacles)");

  py::class_<MinClearance>(m, "MinClearance",
                           "The least distance over a plan's motion (a bound never above a dense "
                           "sampling), as summary.json's final.min_clearance.")
      .def_readonly("distance", &MinClearance::distance, "[m] <= 0: contact or overlap")
      .def_readonly("obstacle", &MinClearance::obstacle, "index into problem.cell.obstacles")
      .def_readonly("body", &MinClearance::body)
      .def_readonly("t", &MinClearance::t, "[s]")
      .def_readonly("s", &MinClearance::s, "[m] the tip's arc length at t");
  py::class_<CellWait>(m, "CellWait",
                       "A rest the optimal method takes to let a moving obstacle pass, as "
                       "summary.json's cell.waits.")
      .def_readonly("t_start", &CellWait::t_start, "[s] on the obstacles' clock")
      .def_readonly("t_end", &CellWait::t_end, "[s]")
      .def_readonly("s", &CellWait::s, "[m] the tip's arc length where it rests");
  auto result = py::reinterpret_borrow<py::class_<PyResult>>(m.attr("Result"));
  result
      .def_property_readonly(
          "min_clearance", [](const PyResult& p) { return p.r.min_clearance; },
          "MinClearance, or None without obstacles")
      .def_property_readonly(
          "elbow_choice", [](const PyResult& p) { return p.r.elbow_choice; },
          "Why elbow: auto passed the positive branch over ('' otherwise)")
      .def_property_readonly(
          "cell_waits", [](const PyResult& p) { return p.r.cell_waits; },
          "List[CellWait]: the rests for moving obstacles (empty without)")
      .def_property_readonly(
          "cell_delay", [](const PyResult& p) { return p.r.cell_delay; },
          "[s] the duration against the same plan without moving obstacles");
}

}  // namespace twolink::python
