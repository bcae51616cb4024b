// Status and the result pieces (checks, the speed fit, the methods' details);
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

  py::class_<State>(m, "State", "Joint state at one time.")
      .def_readonly("phi", &State::phi, "[rad]")
      .def_readonly("dphi", &State::dphi, "[rad/s]")
      .def_readonly("ddphi", &State::ddphi, "[rad/s^2]")
      .def_readonly("dddphi", &State::dddphi, "[rad/s^3] (the value just after a jump)");
  py::class_<Maxima>(m, "Maxima", "Largest absolute values over the continuous motion.")
      .def_readonly("velocity", &Maxima::velocity, "[rad/s]")
      .def_readonly("acceleration", &Maxima::acceleration, "[rad/s^2]");
  py::class_<LimitChecks>(m, "LimitChecks",
                          "Which limits the motion holds (relative tolerance 1e-9).")
      .def_readonly("velocity_ratio", &LimitChecks::velocity_ratio, "max|phi'| / VL")
      .def_readonly("acceleration_ratio", &LimitChecks::acceleration_ratio, "max|phi''| / AL")
      .def_readonly("torque_ratio", &LimitChecks::torque_ratio, "max|tau| / TL, or None")
      .def_readonly("velocity_ok", &LimitChecks::velocity_ok,
                    "Every joint within its velocity limit")
      .def_readonly("acceleration_ok", &LimitChecks::acceleration_ok,
                    "Every joint within its acceleration limit")
      .def_readonly("torque_ok", &LimitChecks::torque_ok, "None without torque limits")
      .def("all_ok", &LimitChecks::all_ok, "Every checked limit holds");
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

  py::class_<LinearScaling>(m, "LinearScaling", "Linear time scaling factors.")
      .def_readonly("variant", &LinearScaling::variant, "LinearScalingVariant")
      .def_readonly("lambda1", &LinearScaling::lambda1, "Velocity factor")
      .def_readonly("lambda2", &LinearScaling::lambda2, "Acceleration factor")
      .def_readonly("lambda_", &LinearScaling::lambda, "The applied factor");
  py::class_<TrajectoryPeaks>(m, "TrajectoryPeaks", "Peak joint rates of one stage's trajectory.")
      .def_readonly("tf", &TrajectoryPeaks::tf, "[s]")
      .def_readonly("max_velocity", &TrajectoryPeaks::max_velocity, "[rad/s]")
      .def_readonly("max_acceleration", &TrajectoryPeaks::max_acceleration, "[rad/s^2]");
  py::class_<PaperDetails>(m, "PaperDetails", "Every intermediate result of the paper's method.")
      .def_readonly("options", &PaperDetails::options, "The PaperOptions used")
      .def_readonly("initial_tf", &PaperDetails::initial_tf, "[s]")
      .def_readonly("initial_peaks", &PaperDetails::initial_peaks,
                    "Peaks of the evenly timed splines")
      .def_readonly("linear", &PaperDetails::linear, "LinearScaling")
      .def_readonly("speed_fit", &PaperDetails::speed_fit, "SpeedFitResult or None (no profile)")
      .def_readonly("fitted_peaks", &PaperDetails::fitted_peaks, "Peaks of the selected iteration")
      .def_readonly("limit_rescale", &PaperDetails::limit_rescale, "Final rescale factor (1: none)")
      .def_readonly("final_peaks", &PaperDetails::final_peaks, "Peaks of the final motion")
      .def_property_readonly(
          "initial_knot_times", [](const PaperDetails& d) { return vec(d.initial.knot_times()); },
          "[s]")
      .def_property_readonly(
          "scaled_knot_times", [](const PaperDetails& d) { return vec(d.scaled.knot_times()); },
          "[s]")
      .def_property_readonly(
          "fitted_knot_times", [](const PaperDetails& d) { return vec(d.fitted.knot_times()); },
          "[s]")
      .def_property_readonly(
          "final_knot_times", [](const PaperDetails& d) { return vec(d.final.knot_times()); },
          "[s]");

  py::class_<TimeLaw>(m, "TimeLaw", "The optimal time law on its grid (sddot, sdddot per stage).")
      .def_property_readonly(
          "s", [](const TimeLaw& l) { return vec(l.s); }, "[m] grid")
      .def_property_readonly(
          "t", [](const TimeLaw& l) { return vec(l.t); }, "[s] at each grid point")
      .def_property_readonly(
          "sdot", [](const TimeLaw& l) { return vec(l.sdot); }, "[m/s]")
      .def_property_readonly(
          "sddot", [](const TimeLaw& l) { return vec(l.sddot); }, "[m/s^2] per stage")
      .def_property_readonly(
          "sdddot", [](const TimeLaw& l) { return vec(l.sdddot); }, "[m/s^3] per stage");
  py::class_<ProfileShortfall>(m, "ProfileShortfall",
                               "A stretch where the limits keep the tip below the profile.")
      .def_readonly("s_from", &ProfileShortfall::s_from, "[m] path parameter")
      .def_readonly("s_to", &ProfileShortfall::s_to, "[m] path parameter")
      .def_readonly("t_from", &ProfileShortfall::t_from, "[s]")
      .def_readonly("t_to", &ProfileShortfall::t_to, "[s]")
      .def_readonly("knot_from", &ProfileShortfall::knot_from, "1-based knot before the stretch")
      .def_readonly("knot_to", &ProfileShortfall::knot_to, "1-based knot after the stretch")
      .def_readonly("max_deficit", &ProfileShortfall::max_deficit, "[m/s]");
  py::class_<JerkSolveReport>(m, "JerkSolveReport", "How the jerk-limited solve went.")
      .def_readonly("jerk_free_duration", &JerkSolveReport::jerk_free_duration, "[s]")
      .def_readonly("stages", &JerkSolveReport::stages, "Stages of the jerk-limited grid")
      .def_readonly("solver", &JerkSolveReport::solver, "'interior_point' or 'ipopt': the law's")
      .def_readonly("iterations", &JerkSolveReport::iterations, "Of the solver of the law")
      .def_readonly("interior_point_iterations", &JerkSolveReport::interior_point_iterations)
      .def_readonly("ipopt_iterations", &JerkSolveReport::ipopt_iterations)
      .def_readonly("solve_time_s", &JerkSolveReport::solve_time_s, "[s] wall time of the solves")
      .def_readonly("converged", &JerkSolveReport::converged)
      .def_readonly("solver_message", &JerkSolveReport::solver_message);
  py::class_<OptimalDetails>(m, "OptimalDetails", "What the optimal method computed.")
      .def_readonly("options", &OptimalDetails::options, "The OptimalOptions used")
      .def_property_readonly(
          "knot_s", [](const OptimalDetails& d) { return vec(d.knot_s); },
          "[m] path parameter of each knot")
      .def_readonly("knot_grid", &OptimalDetails::knot_grid, "Grid index of each knot")
      .def_readonly("law", &OptimalDetails::law, "TimeLaw")
      .def_property_readonly(
          "arc_length", [](const OptimalDetails& d) { return vec(d.arc_length); },
          "[m] at the grid points")
      .def_property_readonly(
          "path_speed", [](const OptimalDetails& d) { return vec(d.path_speed); },
          "|J phi_s| at the grid points")
      .def_readonly("limit_ratio", &OptimalDetails::limit_ratio,
                    "Largest max/limit (<= 1: all hold)")
      .def_readonly("refinements", &OptimalDetails::refinements, "Tightening rounds used")
      .def_readonly("max_profile_excess", &OptimalDetails::max_profile_excess, "[m/s]")
      .def_readonly("profile_shortfalls", &OptimalDetails::profile_shortfalls,
                    "List of ProfileShortfall (with a profile)")
      .def_readonly("jerk", &OptimalDetails::jerk, "JerkSolveReport, or None without limits.jerk");
}

}  // namespace twolink::python
