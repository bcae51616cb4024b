// Result (its pieces and Status: bind_result_pieces.cpp).
#include "bindings.hpp"

namespace twolink::python {

namespace {

// Applies f(t) -> Vec2 to every time of an array: an (n, 2) array.
template <class F>
py::array_t<double> over_times(const Array& times, F f) {
  auto t = times.unchecked<1>();
  py::array_t<double> out({t.shape(0), py::ssize_t{2}});
  auto m = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    const Vec2 v = f(t(i));
    m(i, 0) = v[0];
    m(i, 1) = v[1];
  }
  return out;
}

py::object json_loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

py::dict sample_dict(const Result& r, double rate) {
  const auto samples = sample(r, rate);
  const auto n = static_cast<py::ssize_t>(samples.size());
  std::vector<std::string> names;
  {
    std::stringstream header{std::string(io::plan_folder::kTrajectory.header)};
    for (std::string c; std::getline(header, c, ',');) names.push_back(c);
  }
  std::vector<py::array_t<double>> cols;
  std::vector<double*> p;
  for (std::size_t c = 0; c < names.size(); ++c) {
    cols.emplace_back(n);
    p.push_back(cols.back().mutable_data());
  }
  for (py::ssize_t i = 0; i < n; ++i) {
    const Sample& s = samples[static_cast<std::size_t>(i)];
    const double row[] = {s.t,
                          s.phi[0],
                          s.phi[1],
                          s.dphi[0],
                          s.dphi[1],
                          s.ddphi[0],
                          s.ddphi[1],
                          s.dddphi[0],
                          s.dddphi[1],
                          s.tip[0],
                          s.tip[1],
                          s.speed,
                          s.profile_speed.value_or(0.0),
                          s.tau[0],
                          s.tau[1]};
    for (std::size_t c = 0; c < names.size(); ++c) p[c][i] = row[c];
  }
  py::dict d;
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "profile_speed" && !r.problem.profile) continue;  // empty in the CSV
    d[py::str(names[c])] = cols[c];
  }
  return d;
}

std::array<std::string, 2> names_or(const std::optional<std::array<std::string, 2>>& names,
                                    const PyResult& r) {
  return names ? *names : r.joints;
}

// summary.json of a result at `rate` with the points of its ROS output.
std::string summary_text(const PyResult& p, double rate) {
  const io::RosOutput ros = ros_of(p);
  const io::SelectedPoints pts = io::select_points(p.r, ros.bound);
  return io::summary_json(p.r, sample(p.r, rate), rate, &pts, ros.joints);
}

void require_planned(const PyResult& r) {
  if (r.r.status.code == StatusCode::invalid_input) throw InputError(r.r.status.message);
}

py::dict points_dict(const std::vector<io::TrajectoryPoint>& pts) {
  const auto n = static_cast<py::ssize_t>(pts.size());
  py::array_t<double> t(n), pos({n, py::ssize_t{2}}), vel({n, py::ssize_t{2}}),
      acc({n, py::ssize_t{2}}), eff({n, py::ssize_t{2}});
  py::array_t<std::int64_t> ns(n);
  auto tm = t.mutable_unchecked<1>();
  auto nm = ns.mutable_unchecked<1>();
  auto pm = pos.mutable_unchecked<2>(), vm = vel.mutable_unchecked<2>(),
       am = acc.mutable_unchecked<2>(), em = eff.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& q = pts[static_cast<std::size_t>(i)];
    tm(i) = q.t;
    nm(i) = q.nanoseconds;
    for (py::ssize_t j = 0; j < 2; ++j) {
      pm(i, j) = q.positions[j];
      vm(i, j) = q.velocities[j];
      am(i, j) = q.accelerations[j];
      em(i, j) = q.effort[j];
    }
  }
  py::dict d;
  d["t"] = t;
  d["nanoseconds"] = ns;
  d["positions"] = pos;
  d["velocities"] = vel;
  d["accelerations"] = acc;
  d["effort"] = eff;
  return d;
}

// A method's report data as Python objects.
py::object to_python(const ReportValue& v) {
  struct Visit {
    py::object operator()(std::monostate) const { return py::none(); }
    py::object operator()(bool b) const { return py::bool_(b); }
    py::object operator()(std::int64_t i) const { return py::int_(i); }
    py::object operator()(double d) const { return py::float_(d); }
    py::object operator()(const std::string& s) const { return py::str(s); }
    py::object operator()(const ReportValue::Array& a) const {
      py::list out;
      for (const auto& e : a) out.append(to_python(e));
      return out;  // moved implicitly into the py::object
    }
    py::object operator()(const ReportValue::Object& o) const {
      py::dict out;
      for (const auto& [key, value] : o) out[py::str(key)] = to_python(value);
      return out;
    }
  };
  return std::visit(Visit{}, v.value);
}

py::dict report_dict(const Result& r, double rate) {
  const MethodReport report = method_entry(r.method).report(r, rate);
  py::dict out;
  out["summary"] = to_python(ReportValue(report.summary));
  out["final"] = to_python(ReportValue(report.final));
  out["figures"] = to_python(ReportValue(report.figures));
  py::list lines;
  for (const auto& l : report.lines) lines.append(l);
  out["lines"] = lines;
  py::dict tables;
  for (const auto& t : report.tables) {
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(t.rows.size()),
                         t.rows.empty() ? 0 : static_cast<Eigen::Index>(t.rows[0].size()));
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      for (std::size_t k = 0; k < t.rows[i].size(); ++k)
        rows(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = t.rows[i][k];
    tables[py::str(t.file)] = py::dict(py::arg("header") = t.header, py::arg("rows") = rows);
  }
  out["tables"] = tables;
  return out;
}

}  // namespace

void bind_result(py::module_& m) {
  bind_result_pieces(m);

  // --- Result -------------------------------------------------------------------
  py::class_<PyResult>(m, "Result",
                       "A plan, whatever the method: duration, knot times, the state at any time, "
                       "maxima, limit checks, status, the method's report; the configuration's "
                       "output rate and joint names.")
      .def_property_readonly(
          "method", [](const PyResult& p) { return p.r.method; }, "The Method that planned it")
      .def_property_readonly(
          "status", [](const PyResult& p) { return p.r.status; }, "Status")
      .def_property_readonly(
          "problem", [](const PyResult& p) { return p.r.problem; }, "The Problem planned (a copy)")
      .def_property_readonly(
          "duration", [](const PyResult& p) { return p.r.duration; }, "[s] (0 when infeasible)")
      .def_property_readonly(
          "knot_times", [](const PyResult& p) { return vec(p.r.knot_times); },
          "[s] when the tip passes each knot")
      .def_property_readonly(
          "knot_angles", [](const PyResult& p) { return vec2s(p.r.knot_angles); },
          "(N, 2) IK of the knots [rad]")
      .def_property_readonly(
          "maxima", [](const PyResult& p) { return p.r.maxima; }, "Maxima")
      .def_property_readonly(
          "checks", [](const PyResult& p) { return p.r.checks; },
          "LimitChecks: the maxima against the limits (the verdict is status)")
      .def_property_readonly(
          "knot_speed_error", [](const PyResult& p) { return p.r.knot_speed_error; },
          "KnotSpeedError, or None without a profile")
      .def_property_readonly(
          "law", [](const PyResult& p) { return p.r.motion.law; },
          "TimeLaw: the motion's s(t), whatever the method (the paper's: s = t)")
      .def(
          "report", [](const PyResult& p) { return report_dict(p.r, p.rate); },
          "The method's own report as a dict: 'summary', 'final' and 'figures' (what "
          "summary.json and plan.json add), 'lines' (the CLI report's), 'tables' (file: "
          "{'header', 'rows'})")
      .def_readwrite("rate", &PyResult::rate,
                     "[Hz] the configuration's output.rate (default of sample and summary)")
      .def_readwrite("joint_names", &PyResult::joints,
                     "The configuration's joint names (ROS output)")
      .def(
          "state", [](const PyResult& p, double t) { return p.r.state(t); }, arg("t"),
          "The JointState at time t [s] (rest at the end positions outside [0, duration]).")
      .def(
          "state",
          [](const PyResult& p, const Array& times) {
            auto t = times.unchecked<1>();
            const py::ssize_t n = t.shape(0);
            py::array_t<double> phi({n, py::ssize_t{2}}), dphi({n, py::ssize_t{2}}),
                ddphi({n, py::ssize_t{2}}), dddphi({n, py::ssize_t{2}});
            auto a = phi.mutable_unchecked<2>(), b = dphi.mutable_unchecked<2>(),
                 c = ddphi.mutable_unchecked<2>(), d = dddphi.mutable_unchecked<2>();
            JointState s;
            for (py::ssize_t i = 0; i < n; ++i) {
              if (std::isnan(t(i)))
                throw InputError("state: times[" + std::to_string(i) + "] is nan");
              p.r.at_time(t(i), s);
              for (py::ssize_t j = 0; j < 2; ++j) {
                a(i, j) = s.phi[j];
                b(i, j) = s.dphi[j];
                c(i, j) = s.ddphi[j];
                d(i, j) = s.dddphi[j];
              }
            }
            py::dict out;
            out["phi"] = phi;
            out["dphi"] = dphi;
            out["ddphi"] = ddphi;
            out["dddphi"] = dddphi;
            return out;
          },
          arg("times"), "At an array of times: dict of (n, 2) arrays phi, dphi, ddphi, dddphi.")
      .def(
          "torque", [](const PyResult& p, double t) { return p.r.torque(t); }, arg("t"),
          "Joint torques [N m] at t")
      .def(
          "torque",
          [](const PyResult& p, const Array& t) {
            return over_times(t, [&](double x) { return p.r.torque(x); });
          },
          arg("times"), "(n, 2) joint torques [N m]")
      .def(
          "tip", [](const PyResult& p, double t) { return p.r.tip(t); }, arg("t"),
          "Tip (y, z) [m] at t")
      .def(
          "tip",
          [](const PyResult& p, const Array& t) {
            return over_times(t, [&](double x) { return p.r.tip(x); });
          },
          arg("times"), "(n, 2) tip positions [m]")
      .def(
          "tip_speed", [](const PyResult& p, double t) { return p.r.tip_speed(t); }, arg("t"),
          "Tip speed [m/s] at t")
      .def(
          "tip_speed",
          [](const PyResult& p, const Array& times) {
            auto t = times.unchecked<1>();
            py::array_t<double> out(t.shape(0));
            auto o = out.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < t.shape(0); ++i) o(i) = p.r.tip_speed(t(i));
            return out;
          },
          arg("times"), "Tip speeds [m/s]")
      .def(
          "profile_speed", [](const PyResult& p, double t) { return p.r.profile_speed(t); },
          arg("t"), "The profile speed at t [m/s], None without a profile")
      .def_property_readonly(
          "breaks", [](const PyResult& p) { return vec(p.r.breaks()); },
          "Times where the pieces join (knot or grid times) [s]")
      .def(
          "max_torque", [](const PyResult& p) { return p.r.max_torque(); },
          "max |tau_j| [N m] (with a payload range, the larger of its two ends)")
      .def(
          "max_torque_at",
          [](const PyResult& p, double payload) { return p.r.max_torque_at(payload); },
          arg("payload"), "max |tau_j| [N m] with the tip payload `payload` [kg] instead of arm.mb")
      .def(
          "max_jerk", [](const PyResult& p) { return p.r.max_jerk(); }, "max |phi_j'''| [rad/s^3]")
      .def(
          "sample",
          [](const PyResult& p, std::optional<double> rate) {
            require_planned(p);
            const double r = rate.value_or(p.rate);
            if (!(r > 0.0) || !std::isfinite(r))
              throw InputError("rate must be positive and finite");
            return sample_dict(p.r, r);
          },
          arg("rate") = py::none(),
          "Samples at `rate` [Hz] (default: output.rate): dict of 1-D arrays keyed by the columns "
          "of "
          "trajectory.csv, equal to them; no 'profile_speed' key without a profile.")
      .def(
          "summary",
          [](const PyResult& p, std::optional<double> rate) {
            require_planned(p);
            const double r = rate.value_or(p.rate);
            if (!(r > 0.0) || !std::isfinite(r))
              throw InputError("rate must be positive and finite");
            return json_loads(summary_text(p, r));
          },
          arg("rate") = py::none(),
          "summary.json as a dict (equal to the CLI's for the same configuration).")
      .def(
          "summary_json",
          [](const PyResult& p, std::optional<double> rate) {
            require_planned(p);
            const double r = rate.value_or(p.rate);
            return summary_text(p, r);
          },
          arg("rate") = py::none(), "summary.json as text.")
      .def(
          "waypoints",
          [](const PyResult& p) {
            require_planned(p);
            return points_dict(arm_points(p));
          },
          "The JointTrajectory points as arrays: t [s], nanoseconds, positions, velocities, "
          "accelerations, effort ((n, 2) each).")
      .def(
          "joint_trajectory",
          [](const PyResult& p, std::optional<std::array<std::string, 2>> names) {
            require_planned(p);
            const auto pts = arm_points(p);
            py::list points;
            for (const auto& q : pts) {
              py::dict d;
              d["positions"] = py::list(py::make_tuple(q.positions[0], q.positions[1]));
              d["velocities"] = py::list(py::make_tuple(q.velocities[0], q.velocities[1]));
              d["accelerations"] = py::list(py::make_tuple(q.accelerations[0], q.accelerations[1]));
              d["effort"] = py::list(py::make_tuple(q.effort[0], q.effort[1]));
              py::dict tfs;
              tfs["sec"] = q.nanoseconds / 1000000000;
              tfs["nanosec"] = q.nanoseconds % 1000000000;
              d["time_from_start"] = tfs;
              points.append(d);
            }
            py::dict stamp;
            stamp["sec"] = 0;
            stamp["nanosec"] = 0;
            py::dict header;
            header["stamp"] = stamp;
            header["frame_id"] = "";
            py::dict msg;
            msg["header"] = header;
            const auto n = names_or(names, p);
            msg["joint_names"] = py::list(py::make_tuple(n[0], n[1]));
            msg["points"] = points;
            return msg;
          },
          arg("joint_names") = py::none(),
          "trajectory_msgs/msg/JointTrajectory as a dict (what joint_trajectory_yaml() holds).")
      .def(
          "joint_trajectory_yaml",
          [](const PyResult& p, std::optional<std::array<std::string, 2>> names) {
            require_planned(p);
            return io::joint_trajectory_yaml(arm_points(p), names_or(names, p));
          },
          arg("joint_names") = py::none(),
          "trajectory_msgs/msg/JointTrajectory as YAML (the content of joint_trajectory.yaml).")
      .def(
          "write_plan_folder",
          [](const PyResult& p, const std::string& dir, std::optional<double> rate) {
            require_planned(p);
            const double r = rate.value_or(p.rate);
            // The CLI's folder rules: created with its parents, refused unless empty or
            // twolink's own, written whole into a temporary folder and swapped in.
            io::write_directory_atomically(dir, [&](const std::filesystem::path& d) {
              io::write_plan_files(d, p.r, sample(p.r, r), r, ros_of(p));
            });
          },
          arg("dir"), arg("rate") = py::none(),
          "Writes the plan folder `dir` with the CLI's folder rules (created with its parents; "
          "an existing folder is replaced only when empty or twolink's; atomic).")
      .def("__repr__", [](const PyResult& p) {
        std::ostringstream s;
        s << "<twolink.Result " << to_string(p.r.method) << " " << p.r.status.name()
          << " duration=" << p.r.duration << " s>";
        return s.str();
      });
}

}  // namespace twolink::python