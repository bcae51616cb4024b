// The paper's method and the time-optimal one side by side on one case: the
// figures `twolink paper` prints and the README tabulates.
#pragma once

#include <twolink/plan.hpp>

#include <optional>
#include <string>

namespace twolink::io {

/// Path H (issue 4): y = 2 cos(theta), z = 1 + sin(theta), theta = pi k / (knots - 1),
/// the paper's arm, elbow positive, VL = (0.35, 0.5), AL = (0.4, 0.8), no profile.
PlanInput path_h_input(int knots = 61);

/// Lower bound on path H's duration: joint 1 alone, bang-bang with cruise.
double path_h_lower_bound();

struct MethodMetrics {
  std::string method;            // e.g. "paper (tight)" or "optimal"
  double duration = 0.0;         // [s]
  Vec2 velocity_ratio;           // max |phi_j'| / VL_j over the continuous result
  Vec2 acceleration_ratio;       // max |phi_j''| / AL_j
  Vec2 max_torque;               // [N m] max |tau_j|
  std::optional<double> error_norm;             // method.md section 5, at the knots
  std::optional<double> max_profile_deviation;  // [m/s] max |v - profile| sampled at 1 kHz
  double max_path_deviation = 0.0;  // [m] executed tip path from the planned geometric path
  double planning_time_us = 0.0;    // best of several runs
};

/// The paper's method (the variant in input.linear_scaling). Its planned
/// geometric path is the initial spline's, before any retiming.
MethodMetrics measure_paper_method(const PlanInput& input);

/// The time-optimal method. Its geometric path phi(s) never changes.
MethodMetrics measure_optimal_method(const PlanInput& input);

}  // namespace twolink::io
