#include <twolink/dynamics.hpp>
#include <twolink/path.hpp>
#include <twolink/plan.hpp>

#include "check.hpp"

#include <cmath>

namespace twolink {

void validate(const PlanInput& input) {
  validate(input.arm);
  validate_knots(input.knots);
  detail::require_positive("tf", input.tf);
  validate(input.limits);
  // The speed-fit options are checked even without a profile: a bad value in the
  // input is an error whether or not it is used.
  validate(input.speed_fit);
  if (input.profile) validate(*input.profile, input.knots.size());
}

namespace {

TrajectoryPeaks peaks_of(const JointTrajectory& trajectory) {
  return {trajectory.duration(), trajectory.max_abs_velocity(), trajectory.max_abs_acceleration()};
}

bool within(const Vec2& value, const Vec2& limit) {
  return (value.array() <= limit.array() * (1.0 + kLimitCheckTolerance)).all();
}

}  // namespace

Plan plan_trajectory(const PlanInput& input) {
  validate(input);
  Plan plan;
  plan.input = input;
  // 1. Inverse kinematics of the knots (eqs. 4-7).
  plan.knot_angles = inverse_kinematics(input.arm, input.knots, input.elbow);
  // 2. Clamped splines on evenly spaced knot times (eq. 8).
  plan.initial = JointTrajectory(uniform_knot_times(input.knots.size(), input.tf), plan.knot_angles);
  plan.initial_peaks = peaks_of(plan.initial);
  // 3. Linear time scaling (eqs. 9-15).
  plan.linear = linear_scaling(plan.initial_peaks.max_velocity, plan.initial_peaks.max_acceleration,
                               input.limits, input.linear_scaling);
  // The spline refitted on lambda t is the old one in t / lambda (method.md 3).
  plan.scaled = plan.initial.time_scaled(plan.linear.lambda);
  // 4. Nonlinear time scaling towards the profile (eqs. 16-21).
  if (input.profile) {
    plan.speed_fit = fit_speed_profile(input.arm, plan.knot_angles, plan.scaled.knot_times(),
                                       *input.profile, input.speed_fit);
    const int best = plan.speed_fit->best_iteration;
    const auto times = plan.speed_fit->knot_times(best);
    plan.final = JointTrajectory({times.begin(), times.end()}, plan.knot_angles);
    plan.final_speed_error =
        knot_speed_error(plan.speed_fit->knot_speeds(best), times, *input.profile);
  } else {
    plan.final = plan.scaled;
  }
  plan.final_peaks = peaks_of(plan.final);
  plan.limits_ok = within(plan.final_peaks.max_velocity, input.limits.velocity) &&
                   within(plan.final_peaks.max_acceleration, input.limits.acceleration);
  return plan;
}

std::vector<double> sample_times(double tf, double rate) {
  detail::require_positive("output.rate", rate);
  detail::require_positive("tf", tf);
  // A mistyped rate must not ask for billions of samples.
  constexpr double kMaxSamples = 1e7;
  if (tf * rate > kMaxSamples)
    throw InputError("output.rate " + detail::num(rate) + " Hz over tf = " + detail::num(tf) +
                     " s gives " + detail::num(tf * rate) + " samples, more than " +
                     detail::num(kMaxSamples));
  // A sample closer to tf than this is tf itself (rate * tf may be whole).
  constexpr double kSameTime = 1e-9;  // [s]
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(tf * rate) + 2);
  for (std::size_t k = 0;; ++k) {
    const double tk = static_cast<double>(k) / rate;
    if (tk >= tf - kSameTime) break;
    t.push_back(tk);
  }
  t.push_back(tf);
  return t;
}

std::vector<Sample> sample(const Plan& plan, double rate) {
  const auto& arm = plan.input.arm;
  const double t0 = plan.final.knot_times().front();
  std::vector<Sample> samples;
  for (double t : sample_times(plan.final.duration(), rate)) {
    Sample s{};
    s.t = t;
    s.phi = plan.final.position(t0 + t);
    s.dphi = plan.final.velocity(t0 + t);
    s.ddphi = plan.final.acceleration(t0 + t);
    s.tip = forward_kinematics(arm, s.phi);
    s.speed = tip_velocity(arm, s.phi, s.dphi).norm();
    if (plan.input.profile)
      s.profile_speed = profile_speed(*plan.input.profile, plan.final.knot_times(), t0 + t);
    s.tau = inverse_dynamics(arm, s.phi, s.dphi, s.ddphi);
    samples.push_back(s);
  }
  return samples;
}

Vec2 max_abs_torque(const std::vector<Sample>& samples) {
  Vec2 peak = Vec2::Zero();
  for (const auto& s : samples) peak = peak.cwiseMax(s.tau.cwiseAbs());
  return peak;
}

}  // namespace twolink
