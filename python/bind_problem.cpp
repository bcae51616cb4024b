// Enumerations, Problem and its pieces, method options.
#include "bindings.hpp"

namespace twolink::python {

void bind_problem(py::module_& m) {
  // --- Enumerations -------------------------------------------------------------
  py::enum_<Elbow>(m, "Elbow",
                   "Which inverse-kinematics branch: positive (phi2 in [0, pi]) or negative.")
      .value("positive", Elbow::positive)
      .value("negative", Elbow::negative)
      .value("automatic", Elbow::automatic);
  py::class_<Method>(m, "Method",
                     "A planning method by its registered name: Method.paper (two-phase time "
                     "scaling), Method.optimal (TOPP-RA), or Method('name') of one registered "
                     "later.")
      .def(py::init<std::string>(), arg("name"))
      .def_readonly_static("paper", &Method::paper)
      .def_readonly_static("optimal", &Method::optimal)
      .def_property_readonly("name", &Method::name)
      .def("__eq__", [](const Method& a, const Method& b) { return a == b; })
      .def("__hash__", [](const Method& a) { return py::hash(py::str(a.name())); })
      .def("__repr__", [](const Method& a) { return "Method." + a.name(); })
      .def("__str__", [](const Method& a) { return a.name(); });
  py::implicitly_convertible<std::string, Method>();
  m.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (const auto& method : registered_methods()) names.push_back(method.name());
        return names;
      },
      "The names of every registered method.");
  py::enum_<LinearScalingVariant>(m, "LinearScalingVariant",
                                  "tight: lambda2 = sqrt(max|phi''|/AL); paper: eq. 13 as printed.")
      .value("paper", LinearScalingVariant::paper)
      .value("tight", LinearScalingVariant::tight);
  py::enum_<StatusCode>(m, "StatusCode",
                        "Outcome of planning: ok, invalid_input, limits_exceeded, infeasible, "
                        "not_converged, cancelled (a KeyboardInterrupt is raised instead).")
      .value("ok", StatusCode::ok)
      .value("invalid_input", StatusCode::invalid_input)
      .value("limits_exceeded", StatusCode::limits_exceeded)
      .value("infeasible", StatusCode::infeasible)
      .value("not_converged", StatusCode::not_converged)
      .value("cancelled", StatusCode::cancelled);

  // --- Problem ------------------------------------------------------------------
  py::class_<ArmParams> arm(
      m, "ArmParams",
      "Physical parameters [m, kg, kg m^2, m/s^2]; unset lengths, link masses "
      "and g are NaN (paper_arm() has the paper's values).");
  arm.def(py::init<>())
      .def_readwrite("l1", &ArmParams::l1, "[m] shoulder-elbow length")
      .def_readwrite("l2", &ArmParams::l2, "[m] elbow-tip length")
      .def_readwrite("lc1", &ArmParams::lc1, "[m] shoulder to link 1 centre of mass")
      .def_readwrite("lc2", &ArmParams::lc2, "[m] elbow to link 2 centre of mass")
      .def_readwrite("m1", &ArmParams::m1, "[kg] link 1")
      .def_readwrite("m2", &ArmParams::m2, "[kg] link 2")
      .def_readwrite("ma", &ArmParams::ma, "[kg] point mass at the elbow")
      .def_readwrite("mb", &ArmParams::mb, "[kg] point mass at the tip (payload)")
      .def_readwrite("I1", &ArmParams::I1, "[kg m^2] link 1 about its centre of mass")
      .def_readwrite("I2", &ArmParams::I2, "[kg m^2] link 2 about its centre of mass")
      .def_readwrite("g", &ArmParams::g, "[m/s^2] gravity along -z")
      .def("__repr__", [](const ArmParams& a) {
        std::ostringstream s;
        s << "ArmParams(l1=" << a.l1 << ", l2=" << a.l2 << ", lc1=" << a.lc1 << ", lc2=" << a.lc2
          << ", m1=" << a.m1 << ", m2=" << a.m2 << ", ma=" << a.ma << ", mb=" << a.mb
          << ", I1=" << a.I1 << ", I2=" << a.I2 << ", g=" << a.g << ")";
        return s.str();
      });
  copyable(arm);
  m.def("paper_arm", &paper_arm,
        "The paper's arm: 1.6 m links, 1 kg links, 1 kg at the elbow, 4 kg payload, g = 9.81.");

  py::class_<JointLimits> limits(
      m, "JointLimits",
      "Joint limits: velocity [rad/s], acceleration [rad/s^2], optional torque [N m].");
  limits.def(py::init<>())
      .def(py::init([](const Vec2& v, const Vec2& a, std::optional<Vec2> tau) {
             JointLimits l;
             l.velocity = v;
             l.acceleration = a;
             l.torque = tau;
             return l;
           }),
           arg("velocity"), arg("acceleration"), arg("torque") = py::none())
      .def_readwrite("velocity", &JointLimits::velocity, "[rad/s] (VL1, VL2)")
      .def_readwrite("acceleration", &JointLimits::acceleration, "[rad/s^2] (AL1, AL2)")
      .def_readwrite("torque", &JointLimits::torque,
                     "[N m] (TL1, TL2) or None: imposed by optimal, reported by paper")
      .def("__repr__", [](const JointLimits& l) {
        return "JointLimits(velocity=" + vec2_repr(l.velocity) +
               ", acceleration=" + vec2_repr(l.acceleration) +
               ", torque=" + (l.torque ? vec2_repr(*l.torque) : "None") + ")";
      });
  copyable(limits);
  m.def("paper_limits", &paper_limits,
        "The paper's limits: VL = (0.35, 0.5) rad/s, AL = (0.4, 0.8) rad/s^2.");

  py::class_<SpeedProfile> profile(
      m, "SpeedProfile",
      "Tip-speed profile: breakpoints (knot, speed) with 1-based knots, first "
      "at knot 1 and last at knot N, speed 0 at both ends [m/s].");
  profile.def(py::init<>())
      .def(py::init([](const std::vector<std::pair<int, double>>& bps) {
             SpeedProfile p;
             for (const auto& [k, s] : bps) p.breakpoints.push_back({k, s});
             return p;
           }),
           arg("breakpoints"))
      .def_property(
          "breakpoints",
          [](const SpeedProfile& p) {
            std::vector<std::pair<int, double>> out;
            for (const auto& b : p.breakpoints) out.emplace_back(b.knot, b.speed);
            return out;
          },
          [](SpeedProfile& p, const std::vector<std::pair<int, double>>& bps) {
            p.breakpoints.clear();
            for (const auto& [k, s] : bps) p.breakpoints.push_back({k, s});
          },
          "List of (knot, speed [m/s]) pairs (a copy: assign a new list to change it).");
  copyable(profile);

  py::class_<Problem> problem(
      m, "Problem",
      "The task: arm, elbow branch, tip knots (y, z) [m], joint limits, optional "
      "tip-speed profile.");
  problem.def(py::init<>())
      .def(py::init([](const ArmParams& a, const Array& knots, const JointLimits& l,
                       std::optional<SpeedProfile> p, Elbow e) {
             Problem pr;
             pr.arm = a;
             pr.knots = to_vec2s(knots);
             pr.limits = l;
             pr.profile = std::move(p);
             pr.elbow = e;
             return pr;
           }),
           arg("arm"), arg("knots"), arg("limits"), arg("profile") = py::none(),
           arg("elbow") = Elbow::positive)
      .def_readwrite("arm", &Problem::arm, "ArmParams")
      .def_readwrite("elbow", &Problem::elbow, "Elbow branch")
      .def_property(
          "knots", [](const Problem& p) { return vec2s(p.knots); },
          [](Problem& p, const Array& a) { p.knots = to_vec2s(a); },
          "(N, 2) array of tip positions (y, z) [m] (a copy: assign an array to change it).")
      .def_readwrite("limits", &Problem::limits, "JointLimits")
      .def_readwrite("profile", &Problem::profile, "SpeedProfile or None")
      .def_property(
          "payload_range",
          [](const Problem& p) -> py::object {
            if (!p.payload_range) return py::none();
            return py::make_tuple(p.payload_range->lightest, p.payload_range->heaviest);
          },
          [](Problem& p, const std::optional<std::array<double, 2>>& range) {
            if (range)
              p.payload_range = PayloadRange{(*range)[0], (*range)[1]};
            else
              p.payload_range.reset();
          },
          "(lightest, heaviest) tip payload [kg] the plan must hold for, or None (arm.mb "
          "alone); arm.mb must lie within it")
      .def(
          "validate", [](const Problem& p) { validate(p); },
          "Raises InputError naming the first invalid or missing item.");
  copyable(problem);
  m.def(
      "paper_problem", [](const Array& knots) { return paper_problem(to_vec2s(knots)); },
      arg("knots"), "The paper's arm and limits with the given (N, 2) knots, no profile.");

  // --- Options ------------------------------------------------------------------
  py::class_<SpeedFitOptions> sfo(m, "SpeedFitOptions",
                                  "Options of the paper's speed fit (method.md section 5).");
  sfo.def(py::init<>())
      .def_readwrite("iterations", &SpeedFitOptions::iterations, "Updates after iteration 0")
      .def_readwrite("first_clamp", &SpeedFitOptions::first_clamp, "[lo, hi] of the update 0 -> 1")
      .def_readwrite("clamp", &SpeedFitOptions::clamp, "[lo, hi] of every later update")
      .def_readwrite("plateau", &SpeedFitOptions::plateau,
                     "Relative width of the selection plateau");
  copyable(sfo);
  py::class_<PaperOptions> po(m, "PaperOptions", "Options of the paper's method.");
  po.def(py::init<>())
      .def_readwrite("tf", &PaperOptions::tf, "[s] initial duration, or None for auto")
      .def_readwrite("linear_scaling", &PaperOptions::linear_scaling, "LinearScalingVariant")
      .def_readwrite("speed_fit", &PaperOptions::speed_fit, "SpeedFitOptions")
      .def_readwrite("enforce_limits", &PaperOptions::enforce_limits,
                     "Rescale after the fit where it broke a limit (False: paper-exact)");
  copyable(po);
  py::class_<OptimalOptions> oo(m, "OptimalOptions", "Options of the time-optimal method.");
  oo.def(py::init<>())
      .def_readwrite("min_stages", &OptimalOptions::min_stages,
                     "Grid stages over the path, at least")
      .def_readwrite("refine_factor", &OptimalOptions::refine_factor,
                     "Split factor of binding stages")
      .def_readwrite("max_refinements", &OptimalOptions::max_refinements,
                     "Rounds of continuous check and tightening")
      .def_property(
          "jerk_time_limit", [](const OptimalOptions& o) { return o.jerk.time_limit; },
          [](OptimalOptions& o, double seconds) { o.jerk.time_limit = seconds; },
          "[s] wall time of the whole jerk-limited plan (optimal.jerk.time_limit)");
  copyable(oo);
  py::class_<MethodOptions> mo(m, "MethodOptions", "The method and the options of every method.");
  mo.def(py::init<>())
      .def(py::init([](Method method) {
             MethodOptions o;
             o.method = method;
             return o;
           }),
           arg("method"))
      .def_readwrite("method", &MethodOptions::method, "Method")
      .def_readwrite("paper", &MethodOptions::paper, "PaperOptions")
      .def_readwrite("optimal", &MethodOptions::optimal, "OptimalOptions");
  copyable(mo);
  py::implicitly_convertible<Method, MethodOptions>();
}

}  // namespace twolink::python
