// The arm's dynamics with numpy in and out, and Result.simulate (the tracking
// simulation of include/twolink/simulation.hpp).
#include "bindings.hpp"

#include <twolink/io/simulation_io.hpp>

#include <twolink/dynamics.hpp>
#include <twolink/simulation.hpp>

namespace twolink::python {

namespace {

// Rows of an (n, 2) array, or the one row of a (2,) array.
struct Rows {
  std::vector<Vec2> v;
  bool single = false;
};
Rows rows(const Array& a, const char* name) {
  Rows r;
  if (a.ndim() == 1 && a.shape(0) == 2) {
    r.single = true;
    r.v.push_back({a.at(0), a.at(1)});
    return r;
  }
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw InputError(std::string(name) + " must be a (2,) or (n, 2) array");
  auto u = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) r.v.push_back({u(i, 0), u(i, 1)});
  return r;
}

py::array_t<double> out_rows(const std::vector<Vec2>& v, bool single) {
  if (single) {
    py::array_t<double> a(2);
    a.mutable_at(0) = v[0][0];
    a.mutable_at(1) = v[0][1];
    return a;
  }
  return vec2s(v);
}

// f(phi, dphi, x) row by row, every input of the same row count.
template <class F>
py::array_t<double> rowwise(const Array& a, const Array& b, const Array& c, const char* names[3],
                            F f) {
  const Rows ra = rows(a, names[0]), rb = rows(b, names[1]), rc = rows(c, names[2]);
  if (ra.v.size() != rb.v.size() || ra.v.size() != rc.v.size())
    throw InputError(std::string(names[0]) + ", " + names[1] + " and " + names[2] +
                     " must have the same number of rows");
  std::vector<Vec2> out(ra.v.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = f(ra.v[i], rb.v[i], rc.v[i]);
  return out_rows(out, ra.single);
}

// A Python value as YAML text for a `--set` assignment.
std::string yaml_value(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
    return py::repr(py::float_(v.cast<double>())).cast<std::string>();
  if (py::isinstance<py::sequence>(v) && !py::isinstance<py::str>(v)) {
    std::string s = "[";
    for (const auto& item : v.cast<py::sequence>())
      s += (s.size() > 1 ? ", " : "") + yaml_value(item);
    return s + "]";
  }
  throw InputError("simulate: " + py::repr(v).cast<std::string>() +
                   " is not a number, bool or list");
}

py::dict simulate_result(const PyResult& p, const py::kwargs& kwargs) {
  if (p.r.status.code == StatusCode::invalid_input) throw InputError(p.r.status.message);
  io::Overrides sets;
  for (const auto& [key, value] : kwargs) {
    const std::string k = key.cast<std::string>();
    if (k == "arm" && py::isinstance<py::dict>(value)) {
      for (const auto& [ak, av] : value.cast<py::dict>())
        sets.push_back("arm." + ak.cast<std::string>() + "=" + yaml_value(av));
    } else if (k == "arm" && py::isinstance<ArmParams>(value)) {
      const auto a = value.cast<ArmParams>();
      for (const auto& [name, x] : {std::pair{"l1", a.l1},
                                    {"l2", a.l2},
                                    {"lc1", a.lc1},
                                    {"lc2", a.lc2},
                                    {"m1", a.m1},
                                    {"m2", a.m2},
                                    {"ma", a.ma},
                                    {"mb", a.mb},
                                    {"I1", a.I1},
                                    {"I2", a.I2},
                                    {"g", a.g}})
        sets.push_back(std::string("arm.") + name + "=" + yaml_value(py::float_(x)));
    } else {
      sets.push_back(k + "=" + yaml_value(value));
    }
  }
  const SimulationOptions o = io::simulation_options(p.r.problem.arm, p.r.problem.limits.torque,
                                                     p.r.duration, p.r.state(0.0).phi, sets);
  SimulationResult s;
  {
    py::gil_scoped_release release;
    s = simulate(reference_of(p.r), o);
  }
  const auto n = s.samples.size();
  std::vector<double> t(n), dist(n), tip_error(n);
  std::vector<Vec2> phi(n), dphi(n), cmd(n), applied(n), tip(n), err(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = s.samples[i];
    t[i] = x.t;
    dist[i] = x.path_distance;
    tip_error[i] = x.tip_error;
    phi[i] = x.phi;
    dphi[i] = x.dphi;
    cmd[i] = x.tau_cmd;
    applied[i] = x.tau_applied;
    tip[i] = x.tip;
    err[i] = x.error;
  }
  py::dict d;
  d["t"] = vec(t);
  d["phi"] = vec2s(phi);
  d["dphi"] = vec2s(dphi);
  d["tau_cmd"] = vec2s(cmd);
  d["tau_applied"] = vec2s(applied);
  d["tip"] = vec2s(tip);
  d["path_distance"] = vec(dist);
  d["tip_error"] = vec(tip_error);
  d["error"] = vec2s(err);
  d["summary"] = py::module_::import("json").attr("loads")(io::simulation_json(s, o));
  return d;
}

}  // namespace

void bind_arm(py::module_& m) {
  static const char* id_names[3] = {"phi", "dphi", "ddphi"};
  static const char* fd_names[3] = {"phi", "dphi", "tau"};
  m.def(
      "inverse_dynamics",
      [](const ArmParams& arm, const Array& phi, const Array& dphi, const Array& ddphi) {
        return rowwise(phi, dphi, ddphi, id_names,
                       [&](const Vec2& a, const Vec2& b, const Vec2& c) {
                         return inverse_dynamics(arm, a, b, c);
                       });
      },
      arg("arm"), arg("phi"), arg("dphi"), arg("ddphi"),
      "Joint torques tau = M(phi) phi'' + Q(phi, phi') [N m]; (2,) or (n, 2) arrays in and out.");
  m.def(
      "forward_dynamics",
      [](const ArmParams& arm, const Array& phi, const Array& dphi, const Array& tau) {
        return rowwise(phi, dphi, tau, fd_names, [&](const Vec2& a, const Vec2& b, const Vec2& c) {
          return forward_dynamics(arm, a, b, c);
        });
      },
      arg("arm"), arg("phi"), arg("dphi"), arg("tau"),
      "Joint accelerations phi'' = M^-1 (tau - Q) [rad/s^2]; (2,) or (n, 2) arrays.");
  m.def(
      "mass_matrix",
      [](const ArmParams& arm, const Array& phi) {
        const Rows r = rows(phi, "phi");
        if (r.single) return py::array_t<double>(py::cast(Mat2(mass_matrix(arm, r.v[0]))));
        py::array_t<double> out(
            {static_cast<py::ssize_t>(r.v.size()), py::ssize_t{2}, py::ssize_t{2}});
        auto u = out.mutable_unchecked<3>();
        for (std::size_t i = 0; i < r.v.size(); ++i) {
          const Mat2 mm = mass_matrix(arm, r.v[i]);
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) u(static_cast<py::ssize_t>(i), a, b) = mm(a, b);
        }
        return out;
      },
      arg("arm"), arg("phi"), "Mass matrix M(phi) [kg m^2]: (2, 2), or (n, 2, 2) for (n, 2) phi.");

  auto result = py::reinterpret_borrow<py::class_<PyResult>>(m.attr("Result"));
  result.def("simulate", &simulate_result,
             "Simulates the plan on the real arm (keys of `twolink simulate`: arm={'mb': 3.0} or "
             "an ArmParams, rate=1000 (0: continuous), bandwidth=30 or kp=[..], kd=[..], "
             "feedforward=True, encoder_resolution=0). Returns t, phi, dphi, tau_cmd, "
             "tau_applied, tip, path_distance, tip_error, error as arrays and summary "
             "(simulation.json as a dict).");
}

}  // namespace twolink::python
