// Internal to the `twolink._twolink` extension: what the bind_*.cpp files share,
// and the functions that register each group of names, called by PYBIND11_MODULE
// (twolink_module.cpp) in this order: a class is registered before a later
// definition uses it as a default argument or return type.
#pragma once

#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_writer.hpp>

#include <twolink/twolink.hpp>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace twolink::python {

namespace py = pybind11;
using py::arg;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A result with what the configuration said about its output.
struct PyResult {
  Result r;
  double rate = 100.0;
  std::array<std::string, 2> joints = io::kDefaultJointNames;
  io::RosOutput ros;  // the joint conventions and the bound on the points (names: `joints`)
};

/// The ROS output of a result: its conventions and bound, the names as set now.
inline io::RosOutput ros_of(const PyResult& p) {
  io::RosOutput ros = p.ros;
  ros.joints.names = p.joints;
  return ros;
}

/// The ROS points of a result in the arm's frame.
inline std::vector<io::TrajectoryPoint> arm_points(const PyResult& p) {
  const io::RosOutput ros = ros_of(p);
  return io::to_arm_frame(io::select_points(p.r, ros.bound).points, ros.joints);
}

inline py::array_t<double> vec(std::span<const double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

inline py::array_t<double> vec2s(const std::vector<Vec2>& v) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = v[i][0];
    m(static_cast<py::ssize_t>(i), 1) = v[i][1];
  }
  return a;
}

inline std::vector<Vec2> to_vec2s(const Array& a) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw InputError("knots must be an (N, 2) array of tip positions (y, z)");
  std::vector<Vec2> out(static_cast<std::size_t>(a.shape(0)));
  auto u = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out[static_cast<std::size_t>(i)] = {u(i, 0), u(i, 1)};
  return out;
}

template <class T>
void copyable(py::class_<T>& c) {
  c.def(
      "copy", [](const T& self) { return T(self); }, "A deep copy.");
  c.def("__copy__", [](const T& self) { return T(self); });
  c.def(
      "__deepcopy__", [](const T& self, py::dict) { return T(self); }, arg("memo"));
}

inline std::string vec2_repr(const Vec2& v) {
  return "[" + py::repr(py::float_(v[0])).cast<std::string>() + ", " +
         py::repr(py::float_(v[1])).cast<std::string>() + "]";
}

// Enumerations, Problem and its pieces, method options (bind_problem.cpp).
void bind_problem(py::module_& m);
// Geometric paths and the task keys beyond the paper's (bind_task.cpp), after bind_problem.
void bind_task(py::module_& m);
// Output options, Config and the configuration readers (bind_io.cpp).
void bind_config(py::module_& m);
// Status, the result pieces (bind_result_pieces.cpp) and Result (bind_result.cpp).
void bind_result(py::module_& m);
void bind_result_pieces(py::module_& m);  // called by bind_result
// The dynamics functions and Result.simulate (bind_arm.cpp), after bind_result.
void bind_arm(py::module_& m);
// plan, plan_many and the JointTrajectory check (bind_io.cpp).
void bind_planning(py::module_& m);
// Move, Program, Result.moves, Config.program and plan(program) (bind_program.cpp), last.
void bind_program(py::module_& m);
void bind_cell(py::module_& m);

}  // namespace twolink::python
