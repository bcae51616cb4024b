// Status and the result pieces (checks, maxima, the speed fit, the time law);
// Result itself: bind_result.cpp.
#include "bindings.hpp"

namespace twolink::python {

void bind_result_pieces(py::module_& m) {
  // --- Status and result pieces -------------------------------------------------
  py::class_<Status>(m, "Status", "Outcome code and message (empty when ok).")
      .def_readonly("code", &Status::code, "StatusCode")
      .def_readonly("message", &Status::message, "What happened, naming the limit, place and value")
      .def_property_readonly("ok", &Status::ok, "True when the code is ok")
      .def_property_readonly(
          "name", [](const Status& s) { return std::string(s.name()); }, "The code's name")
      .def("__repr__", [](const Status& s) {
        return "Status(" + std::string(s.name()) + (s.message.empty() ? "" : ": " + s.message) +
               ")";
      });

  py::class_<JointState>(m, "JointState", "Joint state at one time.")
      .def_readonly("phi", &JointState::phi, "[rad]")
      .def_readonly("dphi", &JointState::dphi, "[rad/s]")
      .def_readonly("ddphi", &JointState::ddphi, "[rad/s^2]")
      .def_readonly("dddphi", &JointState::dddphi, "[rad/s^3] (the value just after a jump)");
  py::class_<Maxima>(m, "Maxima", "Largest absolute values over the continuous motion.")
      .def_readonly("velocity", &Maxima::velocity, "[rad/s]")
      .def_readonly("acceleration", &Maxima::acceleration, "[rad/s^2]")
      .def_readonly("torque", &Maxima::torque, "[N m], or None (without torque limits)")
      .def_readonly("jerk", &Maxima::jerk, "[rad/s^3], or None (without jerk limits)");
  py::enum_<LimitKind>(m, "LimitKind", "Every kind of limit a problem can set.")
      .value("velocity", LimitKind::velocity)
      .value("acceleration", LimitKind::acceleration)
      .value("jerk", LimitKind::jerk)
      .value("torque", LimitKind::torque)
      .value("position", LimitKind::position)
      .value("speed_limit", LimitKind::speed_limit)
      .value("speed_profile", LimitKind::speed_profile)
      .value("moving_obstacles", LimitKind::moving_obstacles);
  py::class_<LimitChecks>(m, "LimitChecks",
                          "The maxima against the limits, as ratios (max / limit per joint); a "
                          "limit holds while its ratio is at most 1 + tolerance.")
      .def_readonly("tolerance", &LimitChecks::tolerance, "Relative slack of the method's checks")
      .def_readonly("velocity_ratio", &LimitChecks::velocity_ratio, "max|phi'| / VL")
      .def_readonly("acceleration_ratio", &LimitChecks::acceleration_ratio, "max|phi''| / AL")
      .def_readonly("torque_ratio", &LimitChecks::torque_ratio, "max|tau| / TL, or None")
      .def_readonly("jerk_ratio", &LimitChecks::jerk_ratio, "max|jerk| / JL, or None")
      .def_readonly("tip_speed_ratio", &LimitChecks::tip_speed_ratio,
                    "max tip speed / speed_limit, or None")
      .def("holds", &LimitChecks::holds, arg("kind"),
           "Whether the limit of this LimitKind holds (True for a kind not checked)")
      .def("all_hold", &LimitChecks::all_hold, "Every checked limit holds");
  py::class_<KnotSpeedError>(m, "KnotSpeedError", "Tip speed against the profile at the knots.")
      .def_property_readonly(
          "speed", [](const KnotSpeedError& e) { return vec(e.speed); }, "vb_i [m/s]")
      .def_property_readonly(
          "profile_speed", [](const KnotSpeedError& e) { return vec(e.profile_speed); },
          "vbs_i [m/s]")
      .def_property_readonly(
          "error", [](const KnotSpeedError& e) { return vec(e.error); }, "E_i, relative")
      .def_readonly("error_norm", &KnotSpeedError::error_norm, "sqrt(sum E_i^2 / N)");

  py::class_<SpeedFitIteration>(m, "SpeedFitIteration", "One iteration of the speed fit.")
      .def_readonly("iteration", &SpeedFitIteration::iteration, "Iteration number (0: the start)")
      .def_readonly("tf", &SpeedFitIteration::tf, "[s]")
      .def_readonly("error_norm", &SpeedFitIteration::error_norm, "sqrt(sum E_i^2 / N)")
      .def_readonly("lambda_norm", &SpeedFitIteration::lambda_norm,
                    "sqrt(sum lambda_bar_i^2 / (N-1)), unclamped");
  py::class_<SpeedFitResult>(m, "SpeedFitResult", "The speed fit's whole history.")
      .def_readonly("history", &SpeedFitResult::history, "List of SpeedFitIteration")
      .def_readonly("best_iteration", &SpeedFitResult::best_iteration, "The selected iteration")
      .def_property_readonly(
          "iterations",
          [](const SpeedFitResult& f) {
            std::vector<double> v;
            for (const auto& h : f.history) v.push_back(h.iteration);
            return vec(v);
          },
          "Iteration numbers (array)")
      .def_property_readonly(
          "tf",
          [](const SpeedFitResult& f) {
            std::vector<double> v;
            for (const auto& h : f.history) v.push_back(h.tf);
            return vec(v);
          },
          "Duration of every iteration [s] (array)")
      .def_property_readonly(
          "error_norm",
          [](const SpeedFitResult& f) {
            std::vector<double> v;
            for (const auto& h : f.history) v.push_back(h.error_norm);
            return vec(v);
          },
          "Error norm of every iteration (array)")
      .def_property_readonly(
          "lambda_norm",
          [](const SpeedFitResult& f) {
            std::vector<double> v;
            for (const auto& h : f.history) v.push_back(h.lambda_norm);
            return vec(v);
          },
          "Lambda norm of every iteration (array)")
      .def(
          "knot_times",
          [](const SpeedFitResult& f, int k) {
            if (k < 0 || k >= static_cast<int>(f.history.size()))
              throw py::index_error("no such iteration");
            return vec(f.knot_times(k));
          },
          arg("iteration"), "Knot times of an iteration [s]")
      .def(
          "knot_speeds",
          [](const SpeedFitResult& f, int k) {
            if (k < 0 || k >= static_cast<int>(f.history.size()))
              throw py::index_error("no such iteration");
            return vec(f.knot_speeds(k));
          },
          arg("iteration"), "Knot tip speeds of an iteration [m/s]");

  py::class_<TimeLaw>(m, "TimeLaw",
                      "The motion's time law s(t) on its grid (sddot, sdddot per stage).")
      .def_property_readonly(
          "s", [](const TimeLaw& l) { return vec(l.s); }, "path parameter at each grid point")
      .def_property_readonly(
          "t", [](const TimeLaw& l) { return vec(l.t); }, "[s] at each grid point")
      .def_property_readonly(
          "sdot", [](const TimeLaw& l) { return vec(l.sdot); }, "[m/s]")
      .def_property_readonly(
          "sddot", [](const TimeLaw& l) { return vec(l.sddot); }, "[m/s^2] per stage")
      .def_property_readonly(
          "sdddot", [](const TimeLaw& l) { return vec(l.sdddot); }, "[m/s^3] per stage");
}

}  // namespace twolink::python
