// Work cycles in Python: Move, Program, the moves of a Result and of a Config,
// and plan(program).
#include "bindings.hpp"

#include <twolink/io/config.hpp>
#include <twolink/program.hpp>

namespace twolink::python {

namespace {

PyResult plan_program(const Program& program, const MethodOptions& options) {
  PyResult out;
  {
    const py::gil_scoped_release release;
    out.r = plan(program, options);
  }
  return out;
}

}  // namespace

void bind_program(py::module_& m) {
  py::class_<Move> move(m, "Move",
                        "One move of a Program: its Problem (path, speed_limit, profile; "
                        "problem.arm.mb is the payload [kg]) and the dwell [s] after it.");
  move.def(py::init<>())
      .def(py::init([](const Problem& problem, double dwell, double blend) {
             Move mv;
             mv.problem = problem;
             mv.dwell = dwell;
             mv.blend = blend;
             return mv;
           }),
           arg("problem"), arg("dwell") = 0.0, arg("blend") = 0.0)
      .def_readwrite("problem", &Move::problem, "Problem")
      .def_readwrite("dwell", &Move::dwell, "[s] at rest after the move")
      .def_readwrite("blend", &Move::blend,
                     "[m] 0: the move ends at rest; R > 0: it goes on into the next move "
                     "through a fillet within R of the corner (same payload, no dwell)");
  copyable(move);

  py::class_<Program> program(m, "Program",
                              "A work cycle: moves one after another, each starting where the "
                              "previous one ended; planned into one Result.");
  program.def(py::init<>())
      .def(py::init([](std::vector<Move> moves) {
             Program p;
             p.moves = std::move(moves);
             return p;
           }),
           arg("moves"))
      .def_readwrite("moves", &Program::moves, "list of Move")
      .def(
          "validate", [](const Program& p) { validate(p); },
          "Raises InputError naming the first invalid move.");
  copyable(program);

  py::class_<MoveRecord>(m, "MoveRecord",
                         "A program's move on the result's timeline: the motion from t_start to "
                         "t_end [s], then the dwell [s].")
      .def_readonly("index", &MoveRecord::index)
      .def_readonly("t_start", &MoveRecord::t_start, "[s]")
      .def_readonly("t_end", &MoveRecord::t_end, "[s]")
      .def_readonly("dwell", &MoveRecord::dwell, "[s]")
      .def_property_readonly(
          "payload", [](const MoveRecord& r) { return r.arm.mb; }, "[kg]")
      .def_property_readonly("duration", &MoveRecord::duration, "[s] t_end - t_start")
      .def_readonly("binding_limit", &MoveRecord::binding_limit)
      .def_readonly("max_path_deviation", &MoveRecord::max_path_deviation, "[m] or None");

  auto result = py::reinterpret_borrow<py::class_<PyResult>>(m.attr("Result"));
  result.def_property_readonly(
      "moves", [](const PyResult& p) { return p.r.moves; },
      "A program's moves (list of MoveRecord); empty for a single move.");

  auto config = py::reinterpret_borrow<py::class_<io::Config>>(m.attr("Config"));
  config.def_readwrite("program", &io::Config::program,
                       "Program of `moves:` (no moves for a configuration with `path:`)");

  m.def("plan", &plan_program, arg("program"), arg("options") = MethodOptions{},
        "Plans a Program with MethodOptions: one Result for the whole cycle. Raises InputError.");
}

}  // namespace twolink::python
