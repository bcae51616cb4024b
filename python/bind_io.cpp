// The configuration readers, and planning (plan, plan_many).
#include "bindings.hpp"

namespace twolink::python {

namespace {

// Time between two checks for signals: Ctrl-C is answered within this, and the
// GIL is taken at most this often from a long plan.
constexpr auto kSignalCheckInterval = std::chrono::milliseconds(20);

// A stop_requested hook for a plan on the main thread (the GIL released): true once
// Python's signal handlers raised (Ctrl-C: KeyboardInterrupt, left pending for
// raise_pending).
struct SignalCheck {
  std::chrono::steady_clock::time_point next = std::chrono::steady_clock::now();
  bool raised = false;
  bool operator()() {
    const auto now = std::chrono::steady_clock::now();
    if (raised || now < next) return raised;
    next = now + kSignalCheckInterval;
    const py::gil_scoped_acquire gil;
    raised = PyErr_CheckSignals() != 0;
    return raised;
  }
};

// Plans with Python's signals checked between rounds and iterations; a signal's
// exception (KeyboardInterrupt) is raised instead of returning the cancelled plan.
PyResult plan_checked(const Problem& problem, const MethodOptions& options) {
  PyResult out;
  auto check = std::make_shared<SignalCheck>();
  MethodOptions checked = options;
  checked.stop_requested = [check] { return (*check)(); };
  {
    const py::gil_scoped_release release;
    out.r = plan(problem, checked);
  }
  if (check->raised) throw py::error_already_set();
  return out;
}

PyResult plan_config(const io::Config& c) {
  PyResult out;
  if (c.program.moves.empty()) {
    out = plan_checked(c.problem, c.method);
  } else {
    const py::gil_scoped_release release;
    out.r = plan(c.program, c.method);
  }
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
  std::atomic<bool> stop{false};  // Ctrl-C: every worker ends its plan and takes no other
  bool interrupted = false;
  {
    const py::gil_scoped_release release;
    std::mutex mutex;
    std::condition_variable finished;
    std::size_t running = n_threads;
    auto work = [&](std::exception_ptr& mine) {
      try {
        Planner planner;  // one workspace per thread, reused for every plan
        MethodOptions options;
        for (std::size_t i = next++; i < configs.size() && !failed && !stop; i = next++) {
          const io::Config& c = configs[i];
          options = c.method;
          options.stop_requested = [&stop] { return stop.load(); };
          if (c.program.moves.empty()) {
            planner.plan(c.problem, options, results[i].r);
          } else {
            // A program's invalid input is its result's status, as a problem's is.
            try {
              results[i].r = plan(c.program, options);
            } catch (const InputError& e) {
              results[i].r = Result{};
              results[i].r.status = {StatusCode::invalid_input, e.what()};
            }
          }
          results[i].rate = c.output.rate;
          results[i].joints = c.joints;
          results[i].ros = c.ros_output();
        }
      } catch (...) {
        mine = std::current_exception();
        failed = true;
      }
      const std::lock_guard lock(mutex);
      --running;
      finished.notify_one();
    };
    std::vector<std::exception_ptr> errs(n_threads);
    std::vector<std::thread> pool;
    for (std::size_t k = 0; k < n_threads; ++k) pool.emplace_back(work, std::ref(errs[k]));
    // Only the main thread runs Python's signal handlers: it waits, checking them.
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, kSignalCheckInterval, [&] { return running == 0; })) {
      lock.unlock();
      {
        const py::gil_scoped_acquire gil;
        if (!interrupted && PyErr_CheckSignals() != 0) {
          interrupted = true;
          stop = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    for (auto& t : pool) t.join();
    for (auto& e : errs)
      if (e && !failure) failure = e;
  }
  if (interrupted) throw py::error_already_set();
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
      .def_readwrite("ros", &io::Config::ros, "PointBound: ros.max_points or ros.rate")
      .def_property_readonly(
          "path_warnings", [](const io::Config& c) { return c.path_notes.warnings; },
          "Warnings from reading path (e.g. knots that turn by more than 30 degrees)")
      .def_property_readonly(
          "repeated_points_dropped",
          [](const io::Config& c) { return c.path_notes.repeated_points_dropped; },
          "Consecutive repeated points dropped from a points file");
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
  m.def("plan", &plan_config, arg("config"),
        "Plans a configuration with its method (the GIL is released). Raises InputError; "
        "Ctrl-C raises KeyboardInterrupt.");
  m.def("plan", &plan_checked, arg("problem"), arg("options") = MethodOptions{},
        "Plans a Problem with MethodOptions (or a Method). Raises InputError; Ctrl-C raises "
        "KeyboardInterrupt.");
  m.def("plan_many", &plan_many, arg("configs"), arg("threads") = py::none(),
        arg("errors") = "raise",
        "Plans every configuration on a pool of `threads` std::threads (default: hardware "
        "concurrency), "
        "one Planner each, the GIL released; results in order. errors='raise' raises InputError "
        "for the "
        "first invalid configuration ('configs[i]: message'); 'status' returns it as the result's "
        "status. Ctrl-C stops every worker and raises KeyboardInterrupt.");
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
            const JointState s = p.r.state(std::min(t, p.r.duration));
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
