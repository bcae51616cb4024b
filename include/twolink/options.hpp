// The planning methods and each one's own options: what a user chooses beside the
// task itself (problem.hpp).
#pragma once

#include <twolink/method.hpp>
#include <twolink/scaling.hpp>
#include <twolink/speed_fit.hpp>

#include <any>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <string>

namespace twolink {

/// Options of the paper's method (docs/method.md sections 2-5).
struct PaperOptions {
  /// [s] initial duration of the evenly timed splines, before scaling. Unset
  /// (the default): "auto", the initial spline is scaled so that the binding
  /// limit is met exactly, lambda = max(lambda1, lambda2, ...) even below 1. Set:
  /// the paper's rule lambda = max(1, lambda1, lambda2).
  std::optional<double> tf;
  LinearScalingVariant linear_scaling = LinearScalingVariant::tight;
  SpeedFitOptions speed_fit;
  /// Where the speed fit breaks a limit that linear scaling had met, a final
  /// linear rescale restores it. false: the paper-exact result, limits_exceeded.
  bool enforce_limits = true;
};

/// Options of the time-optimal method.
struct OptimalOptions {
  /// Grid stages over the whole path, at least; the path length divided by this
  /// is the largest stage, and every knot interval gets at least one stage, so
  /// the grid grows linearly with the number of knots.
  int min_stages = 250;
  /// Stages where an acceleration or torque limit binds are split into this
  /// many and solved again: there a constant sddot per stage loses time in
  /// proportion to the stage length (elsewhere in proportion to its square).
  int refine_factor = 8;
  /// Rounds of "check the continuous result, tighten the stages that exceed a
  /// limit between grid points, solve again". Bounded, so it never loops
  /// forever; the result's status tells the outcome.
  int max_refinements = 4;
  /// Options of the jerk-limited solve (limits.jerk given), `optimal.jerk`.
  struct Jerk {
    /// [s] wall time (steady clock) the whole jerk-limited plan may take: the
    /// jerk-free pass, every solve and every tightening round. A plan that
    /// reaches it ends StatusCode::not_converged, its message saying how far it
    /// got (the law of the last finished round, or none).
    double time_limit = 2.0;
  } jerk;
};

/// Most grid stages asked for: a grid point costs about 0.5 KB and 30 us, so a
/// million stages take about a minute and 1 GB (docs/resources.md).
inline constexpr int kMaxOptimalStages = 1'000'000;
/// Largest min_stages x refine_factor: the finest stage a refinement may ask for.
inline constexpr double kMaxRefinedStages = 8e6;

/// Throws InputError unless 1 <= min_stages <= kMaxOptimalStages, refine_factor >= 1,
/// min_stages x refine_factor <= kMaxRefinedStages, max_refinements >= 0 and
/// jerk.time_limit is positive and finite.
void validate(const OptimalOptions& options);
/// Throws InputError naming the first invalid option.
void validate(const PaperOptions& options);

/// A method and the options of every method (only the chosen one's are used).
struct MethodOptions {
  Method method = Method::paper;
  PaperOptions paper;
  OptimalOptions optimal;
  /// The options of methods registered beyond the built-in ones, by method name
  /// (each method reads its own type back with std::any_cast).
  std::map<std::string, std::any, std::less<>> more;
  /// Cancellation: asked on the planning thread between refinement rounds of a
  /// geometric path, speed-fit iterations, optimal refinements and jerk-limited
  /// solver iterations. Once it returns true it is not asked again and the plan
  /// ends with StatusCode::cancelled and no motion (plan() returns that result,
  /// it does not throw). Unset: never asked. Python's plan and plan_many check for
  /// Ctrl-C through it.
  std::function<bool()> stop_requested;
};

}  // namespace twolink
