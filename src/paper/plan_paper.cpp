// The paper's method (docs/method.md sections 1-5) in the common vocabulary.
#include <twolink/paper_method.hpp>

#include "check.hpp"
#include "limit_checks.hpp"
#include "methods.hpp"
#include "tip_speed.hpp"

#include <algorithm>
#include <any>
#include <cmath>

namespace twolink {

namespace detail {

namespace {

TrajectoryPeaks peaks_of(const JointTrajectory& trajectory) {
  const auto [velocity, acceleration] = trajectory.max_abs_rates();
  return {trajectory.duration(), velocity, acceleration};
}

// The initial duration when tf is "auto": any positive value gives the same
// scaled motion with the tight variant (lambda is exact); one second keeps the
// initial trajectory's numbers readable.
constexpr double kAutoInitialTf = 1.0;  // [s]

// Extra rounds of the final rescale, and how far inside the limit they aim.
constexpr int kMaxRescaleRounds = 3;
constexpr double kRescaleMargin = 1e-12;

// The smallest factor r >= 1 that brings the peaks within the limits when the
// motion is slowed by r (velocity and tip speed scale by 1/r, acceleration by 1/r^2).
double rescale_factor(const TrajectoryPeaks& peaks, const Problem& problem,
                      const JointTrajectory& trajectory) {
  const JointLimits& limits = problem.limits;
  const double velocity = (peaks.max_velocity.array() / limits.velocity.array()).maxCoeff();
  const double acceleration =
      (peaks.max_acceleration.array() / limits.acceleration.array()).maxCoeff();
  const double tip =
      problem.speed_limit ? max_tip_speed(problem.arm, trajectory) / *problem.speed_limit : 0.0;
  // Round-off above a limit met with equality is no reason to rescale; the
  // ratios themselves are judged (the acceleration's square root would let an
  // excess of up to twice the tolerance through).
  const double bound = 1.0 + kLimitCheckTolerance;
  if (velocity <= bound && acceleration <= bound && tip <= bound) return 1.0;
  return std::max({1.0, velocity, std::sqrt(acceleration), tip});
}

// The limit whose factor made the linearly scaled motion last `duration`.
std::string too_long_message(const Problem& problem, const LinearScaling& linear, double duration) {
  const std::string takes =
      " makes the motion take " + num(duration) + " s, more than " + num(kMaxTf) + " s";
  if (problem.speed_limit && linear.lambda3 >= std::max(linear.lambda1, linear.lambda2))
    return "speed_limit " + num(*problem.speed_limit) + " m/s" + takes + ": raise speed_limit";
  const bool velocity = linear.lambda1 >= linear.lambda2;
  return std::string(velocity ? "limits.velocity" : "limits.acceleration") + " [" +
         num(velocity ? problem.limits.velocity[0] : problem.limits.acceleration[0]) + ", " +
         num(velocity ? problem.limits.velocity[1] : problem.limits.acceleration[1]) + "]" + takes +
         ": raise the limits";
}

}  // namespace

void plan_paper(const Problem& problem, const PaperOptions& options, PaperWorkspace& ws,
                Result& result) {
  validate(options);
  // Before any work: a history too large for memory is an error, not a bad_alloc.
  if (problem.profile) validate_fit_size(options.speed_fit, problem.knots.size());
  // The last plan's motion, problem and knot times lend their memory to this
  // one: a Planner that plans into one Result again and again reuses it.
  Motion motion = std::move(result.motion);
  Problem kept_problem = std::move(result.problem);
  std::vector<double> knot_times = std::move(result.knot_times);
  std::vector<Vec2> knot_angles = std::move(result.knot_angles);
  // So do the last plan's details: every field of them is set again below.
  PaperDetails d;
  if (auto* last = std::any_cast<PaperDetails>(&result.details)) d = std::move(*last);
  result = Result{};
  result.method = Method::paper;
  kept_problem = problem;
  result.problem = std::move(kept_problem);
  d.options = options;
  d.initial_tf = options.tf.value_or(kAutoInitialTf);
  // 1. Inverse kinematics of the knots (eqs. 4-7), solved again only for new knots.
  const std::vector<Vec2>& angles = ws.knot_angles.of(problem);
  knot_angles.assign(angles.begin(), angles.end());
  result.knot_angles = std::move(knot_angles);
  // The motion starts and ends at rest: gravity beyond a torque limit there admits
  // no motion, for this method as for every other.
  for (const std::size_t k : {std::size_t{0}, problem.knots.size() - 1}) {
    if (auto why = gravity_at_rest_excess(problem, angles[k], k)) {
      result.status = {StatusCode::infeasible, std::move(*why)};
      auto& none = result.details.emplace<PaperDetails>();
      none.options = options;
      none.initial_tf = d.initial_tf;
      return;
    }
  }
  // 2. Clamped splines on evenly spaced knot times (eq. 8).
  uniform_knot_times(problem.knots.size(), d.initial_tf, ws.knot_times);
  d.initial.refit(ws.knot_times, angles, ws.trajectory);
  d.initial_peaks = peaks_of(d.initial);
  // 3. Linear time scaling (eqs. 9-15); "auto" lets lambda fall below 1.
  d.linear = linear_scaling(d.initial_peaks.max_velocity, d.initial_peaks.max_acceleration,
                            problem.limits, options.linear_scaling);
  // The tip-speed cap is a third factor: the tip speed scales with 1 / lambda.
  if (problem.speed_limit) {
    d.linear.lambda3 = max_tip_speed(problem.arm, d.initial) / *problem.speed_limit;
    d.linear.lambda = std::max(d.linear.lambda, d.linear.lambda3);
  }
  if (!options.tf)
    d.linear.lambda = std::max({d.linear.lambda1, d.linear.lambda2, d.linear.lambda3});
  // Before the splines are refitted on it: a duration beyond kMaxTf names the
  // limit that sets it, not the profile fitted later.
  if (!(d.linear.lambda * d.initial.duration() <= kMaxTf))
    throw InputError(too_long_message(problem, d.linear, d.linear.lambda * d.initial.duration()));
  // The spline refitted on lambda t is the old one in t / lambda (method.md 3).
  d.initial.time_scaled(d.linear.lambda, d.scaled);
  // 4. Nonlinear time scaling towards the profile (eqs. 16-21).
  if (problem.profile) {
    if (!d.speed_fit) d.speed_fit.emplace();
    fit_speed_profile(problem.arm, angles, d.scaled.knot_times(), *problem.profile,
                      options.speed_fit, ws.speed_fit, *d.speed_fit);
    d.fitted.refit(d.speed_fit->knot_times(d.speed_fit->best_iteration), angles, ws.trajectory);
  } else {
    d.speed_fit.reset();
    d.fitted = d.scaled;
  }
  d.fitted_peaks = peaks_of(d.fitted);
  // 5. Limits that always hold: where the fit broke one, slow the whole motion.
  d.limit_rescale =
      options.enforce_limits ? rescale_factor(d.fitted_peaks, problem, d.fitted) : 1.0;
  if (d.limit_rescale > 1.0) {
    d.fitted.time_scaled(d.limit_rescale, d.final);
    d.final_peaks = peaks_of(d.final);
    // The rescaled knot intervals are differences of rescaled knot times: where
    // the fit made intervals tiny against the duration they lose digits, and the
    // rescaled peaks can miss the limit by more than round-off. Rescale again by
    // what is left (once or twice at most).
    for (int round = 0; round < kMaxRescaleRounds; ++round) {
      const double again = rescale_factor(d.final_peaks, problem, d.final);
      if (again <= 1.0) break;
      d.limit_rescale *= again;
      d.final.time_scaled(again * (1.0 + kRescaleMargin), d.final);
      d.limit_rescale *= 1.0 + kRescaleMargin;
      d.final_peaks = peaks_of(d.final);
    }
  } else {
    d.final = d.fitted;
    d.final_peaks = d.fitted_peaks;
  }
  if (problem.profile) {
    const int best = d.speed_fit->best_iteration;
    const auto speeds = d.speed_fit->knot_speeds(best);
    if (d.limit_rescale > 1.0) {
      std::vector<double> slowed(speeds.begin(), speeds.end());
      for (double& v : slowed) v /= d.limit_rescale;
      result.knot_speed_error = knot_speed_error(slowed, d.final.knot_times(), *problem.profile);
    } else {
      result.knot_speed_error =
          knot_speed_error(speeds, d.speed_fit->knot_times(best), *problem.profile);
    }
  }
  if (!(d.final.duration() <= kMaxTf))
    throw InputError("the speed fit cannot follow speed_profile: its motion would take " +
                     num(d.final.duration()) + " s, more than " + num(kMaxTf) +
                     " s (are some profile speeds far below the others?)");
  const auto& times = d.final.knot_times();
  knot_times.resize(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) knot_times[i] = times[i] - times.front();
  result.knot_times = std::move(knot_times);
  result.duration = d.final.duration();
  result.maxima = {d.final_peaks.max_velocity, d.final_peaks.max_acceleration, {}, {}};
  Motion::in_time(d.final.joint(0), d.final.joint(1), motion);
  result.motion = std::move(motion);
  result.details = std::move(d);
  finish_limit_checks(result, kLimitCheckTolerance);
}

}  // namespace detail
}  // namespace twolink
