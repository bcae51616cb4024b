// The `twolink._twolink` extension: the C++ vocabulary (problem, options, result,
// status), the YAML reader, the plan folder's writers and the ROS JointTrajectory
// output, with numpy arrays in and out. NumPy is imported on first use of an
// array, so `import twolink` works without it.
#include "bindings.hpp"

#include <twolink/twolink.hpp>

namespace py = pybind11;

PYBIND11_MODULE(_twolink, m) {
  m.doc() = "twolink: joint trajectories for two-link planar arms (C++ core, pybind11 bindings). "
            "SI units and radians throughout; 2-vectors are (joint 1, joint 2) or (y, z).";
  m.attr("__version__") = twolink::kVersion;

  py::register_exception<twolink::InputError>(m, "InputError", PyExc_ValueError);

  twolink::python::bind_problem(m);
  twolink::python::bind_task(m);
  twolink::python::bind_config(m);
  twolink::python::bind_result(m);
  twolink::python::bind_arm(m);
  twolink::python::bind_planning(m);
  twolink::python::bind_program(m);
  twolink::python::bind_cell(m);
}
