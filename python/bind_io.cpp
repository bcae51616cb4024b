// The configuration readers, and planning (plan, plan_many).
#include "bindings.hpp"

namespace twolink::python {

namespace {

PyResult plan_config(const io::Config& c) {
  PyResult out;
  out.r = plan(c.problem, c.method);
  out.rate = c.output.rate;
  out.joints = c.joints;
  out.ros = c.ros_output();
  return out;
}

std::vector<PyResult> plan_many(const std::vector<io::Config>& configs, std::optional<int> threads,
                                const std::string& errors) {
  if (errors != "raise" && errors != "status")
    throw InputError("errors must be 'raise' or 'status', got '" + errors + "'");
  if (threads && *threads < 1)
    throw InputError("threads must be at least 1, got " + std::to_string(*threads));
  std::vector<PyResult> results(configs.size());
  std::size_t n_threads = threads ? static_cast<std::size_t>(*threads)
                                  : std::max(1u, std::thread::hardware_concurrency());
  n_threads = std::max<std::size_t>(1, std::min(n_threads, configs.size()));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  {
    py::gil_scoped_release release;
    auto work = [&](std::exception_ptr& mine) {
      try {
        Planner planner;  // one workspace per thread, reused for every plan
        for (std::size_t i = next++; i < configs.size() && !failed; i = next++) {
          const io::Config& c = configs[i];
          planner.plan(c.problem, c.method, results[i].r);
          results[i].rate = c.output.rate;
          results[i].joints = c.joints;
          results[i].ros = c.ros_output();
        }
      } catch (...) {
        mine = std::current_exception();
        failed = true;
      }
    };
    std::vector<std::exception_ptr> errs(n_threads);
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < n_threads; ++k) pool.emplace_back(work, std::ref(errs[k]));
    work(errs[0]);
    for (auto& t : pool) t.join();
    for (auto& e : errs)
      if (e && !failure) failure = e;
  }
  if (failure) std::rethrow_exception(failure);
  if (errors == "raise")
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].r.status.code == StatusCode::invalid_input)
        throw InputError("configs[" + std::to_string(i) + "]: " + results[i].r.status.message);
  return results;
}

}  // namespace

void bind_config(py::module_& m) {
  py::class_<io::OutputOptions> out(m, "OutputOptions", "Output options of a configuration.");
  out.def(py::init<>())
      .def_readwrite("rate", &io::OutputOptions::rate, "[Hz] sampling rate of trajectory.csv");
  py::class_<io::PointBound> bound(m, "PointBound", "At most one bound on the ROS points written.");
  bound.def(py::init<>())
      .def_readwrite("max_points", &io::PointBound::max_points, "at most this many points")
      .def_readwrite("rate", &io::PointBound::rate, "[Hz] evenly spaced points");
  py::class_<io::Config> config(
      m, "Config",
      "A configuration as `twolink plan` reads it: problem, method options, "
      "output options, joint names.");
  config.def(py::init<>())
      .def_readwrite("problem", &io::Config::problem, "Problem")
      .def_readwrite("method", &io::Config::method, "MethodOptions")
      .def_readwrite("output", &io::Config::output, "OutputOptions")
      .def_readwrite("joints", &io::Config::joints, "Joint names [2] of the ROS output")
      .def_readwrite("joint_offset", &io::Config::joint_offset,
                     "[rad] the real arm's joint q = joint_direction * phi + joint_offset")
      .def_readwrite("joint_direction", &io::Config::joint_direction, "+1 or -1 per joint")
      .def_readwrite("ros", &io::Config::ros, "PointBound: ros.max_points or ros.rate");
  copyable(config);

  m.def(
      "_load_config_file",
      [](const std::string& path, const io::Overrides& overrides) {
        return io::load_config_file(path, overrides);
      },
      arg("path"), arg("overrides") = io::Overrides{},
      "Reads a configuration file like the CLI (relative knots_file against its folder).");
  m.def(
      "parse_config",
      [](const std::string& text, const std::string& source, const std::string& base_dir,
         const io::Overrides& overrides) {
        return io::parse_config(text, source, base_dir, overrides);
      },
      arg("text"), arg("source") = "<text>", arg("base_dir") = ".",
      arg("overrides") = io::Overrides{},
      "Parses configuration text; `source` names it in messages, `base_dir` resolves relative "
      "knot files, `overrides` are the CLI's --set KEY=VALUE strings.");
  m.def("paper_example", &io::paper_example_config, arg("knots") = 61,
        "The paper's example configuration with 61 or 121 knots (data/paper-*.yaml).");
  m.def(
      "paper_example_yaml", [](int n) { return std::string(io::paper_example_yaml(n)); },
      arg("knots") = 61, "The YAML text of the paper's example with 61 or 121 knots.");
}

void bind_planning(py::module_& m) {
  // --- Planning -----------------------------------------------------------------
  m.def("plan", &plan_config, arg("config"), py::call_guard<py::gil_scoped_release>(),
        "Plans a configuration with its method (the GIL is released). Raises InputError.");
  m.def(
      "plan",
      [](const Problem& problem, const MethodOptions& options) {
        PyResult out;
        out.r = plan(problem, options);
        return out;
      },
      arg("problem"), arg("options") = MethodOptions{}, py::call_guard<py::gil_scoped_release>(),
      "Plans a Problem with MethodOptions (or a Method). Raises InputError.");
  m.def("plan_many", &plan_many, arg("configs"), arg("threads") = py::none(),
        arg("errors") = "raise",
        "Plans every configuration on a pool of `threads` std::threads (default: hardware "
        "concurrency), "
        "one Planner each, the GIL released; results in order. errors='raise' raises InputError "
        "for the "
        "first invalid configuration ('configs[i]: message'); 'status' returns it as the result's "
        "status.");
  m.def(
      "joint_trajectory_points_check",
      [](const PyResult& p, int samples) {
        // Largest quintic deviation from the plan and limit ratios, for reports.
        const auto pts = io::joint_trajectory_points(p.r);
        double dev = 0.0;
        Vec2 vr = Vec2::Zero(), ar = Vec2::Zero();
        const auto& lim = p.r.problem.limits;
        for (std::size_t i = 1; i < pts.size(); ++i)
          for (int k = 0; k <= samples; ++k) {
            const double t = pts[i - 1].t + (pts[i].t - pts[i - 1].t) * k / samples;
            const auto q = io::quintic_at(pts[i - 1], pts[i], t);
            const State s = p.r.state(std::min(t, p.r.duration));
            dev = std::max(dev, (q.p - s.phi).cwiseAbs().maxCoeff());
            vr = vr.cwiseMax(q.v.cwiseAbs().cwiseQuotient(lim.velocity));
            ar = ar.cwiseMax(q.a.cwiseAbs().cwiseQuotient(lim.acceleration));
          }
        py::dict d;
        d["points"] = pts.size();
        d["max_deviation"] = dev;
        d["velocity_ratio"] = vr;
        d["acceleration_ratio"] = ar;
        return d;
      },
      arg("result"), arg("samples") = 64,
      "Checks the controller's quintic through the JointTrajectory points densely: points, "
      "max_deviation [rad] from the plan, velocity_ratio and acceleration_ratio (max/limit).");
}

}  // namespace twolink::python
