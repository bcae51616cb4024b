#include <twolink/speed_fit.hpp>

#include <twolink/spline.hpp>

#include "check.hpp"

#include <algorithm>
#include <cmath>

namespace twolink {

void validate(const SpeedFitOptions& options) {
  if (options.iterations < 0)
    throw InputError("speed_fit.iterations must be non-negative, got " +
                     std::to_string(options.iterations));
  detail::require_non_negative("speed_fit.plateau", options.plateau);
  const auto check_clamp = [](const std::string& item, const std::array<double, 2>& c) {
    detail::require_positive(item + "[0]", c[0]);
    detail::require_positive(item + "[1]", c[1]);
    if (!(c[0] <= 1.0 && 1.0 <= c[1]))
      throw InputError(item + " [" + detail::num(c[0]) + ", " + detail::num(c[1]) +
                       "] must contain 1");
  };
  check_clamp("speed_fit.first_clamp", options.first_clamp);
  check_clamp("speed_fit.clamp", options.clamp);
}

namespace {

// Tip speeds at the knots: the knot slopes of the clamped splines are phi'_i, so
// one tridiagonal solve per joint is all an iteration needs.
std::vector<double> knot_tip_speeds(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                    const std::vector<double>& knot_times,
                                    std::vector<double>& scratch) {
  const std::size_t n = knot_angles.size();
  std::array<std::vector<double>, 2> slopes;
  for (int j = 0; j < 2; ++j) {
    scratch.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch[i] = knot_angles[i][j];
    slopes[static_cast<std::size_t>(j)] = cubic_spline_slopes(
        knot_times, scratch, BoundaryCondition::clamped(), BoundaryCondition::clamped());
  }
  std::vector<double> speed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = tip_velocity(arm, knot_angles[i], {slopes[0][i], slopes[1][i]}).norm();
    speed[i] = v < kZeroSpeed ? 0.0 : v;
  }
  return speed;
}

KnotSpeedError compare(std::vector<double> speed, std::vector<double> profile_speed) {
  KnotSpeedError out;
  const std::size_t n = speed.size();
  out.error.resize(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (profile_speed[i] < kZeroSpeed) profile_speed[i] = 0.0;
    const double larger = std::max(speed[i], profile_speed[i]);
    out.error[i] = larger == 0.0 ? 0.0 : (speed[i] - profile_speed[i]) / larger;
    sum += out.error[i] * out.error[i];
  }
  out.error_norm = std::sqrt(sum / static_cast<double>(n));
  out.speed = std::move(speed);
  out.profile_speed = std::move(profile_speed);
  return out;
}

}  // namespace

KnotSpeedError knot_speed_error(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                const std::vector<double>& knot_times,
                                const SpeedProfile& profile) {
  std::vector<double> scratch;
  return compare(knot_tip_speeds(arm, knot_angles, knot_times, scratch),
                 profile_speeds_at_knots(profile, knot_times));
}

int select_best_iteration(const std::vector<SpeedFitIteration>& history, double plateau) {
  double least = history.front().error_norm;
  int least_at = 0;
  for (const auto& it : history)
    if (it.error_norm < least) {
      least = it.error_norm;
      least_at = it.iteration;
    }
  int on_plateau = 0;
  int best = least_at;
  double best_deviation = 0.0;
  for (const auto& it : history) {
    if (!(it.error_norm <= (1.0 + plateau) * least)) continue;
    const double deviation = std::abs(1.0 - it.lambda_norm);
    if (on_plateau == 0 || deviation < best_deviation) {  // strict: the earliest on a tie
      best = it.iteration;
      best_deviation = deviation;
    }
    ++on_plateau;
  }
  return on_plateau >= 2 ? best : least_at;
}

SpeedFitResult fit_speed_profile(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                 const std::vector<double>& initial_knot_times,
                                 const SpeedProfile& profile, const SpeedFitOptions& options) {
  validate(options);
  validate(profile, knot_angles.size());
  const std::size_t n = knot_angles.size();
  SpeedFitResult result;
  result.history.reserve(static_cast<std::size_t>(options.iterations) + 1);
  std::vector<double> times = initial_knot_times;
  std::vector<double> dt(n - 1), scratch;
  for (int k = 0;; ++k) {
    const KnotSpeedError e = compare(knot_tip_speeds(arm, knot_angles, times, scratch),
                                     profile_speeds_at_knots(profile, times));
    // lambda_bar_i = (vb_i + vb_{i+1}) / (vbs_i + vbs_{i+1}): eqs. 16-17 combined.
    double lambda_sum = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double target = e.profile_speed[i] + e.profile_speed[i + 1];
      dt[i] = target == 0.0 ? 1.0 : (e.speed[i] + e.speed[i + 1]) / target;
      lambda_sum += dt[i] * dt[i];
    }
    result.history.push_back({k, times.back() - times.front(), e.error_norm,
                              std::sqrt(lambda_sum / static_cast<double>(n - 1)), times});
    if (k == options.iterations) break;
    // Stretch each interval by its clamped factor, then rebuild the knot times.
    const auto& [lo, hi] = k == 0 ? options.first_clamp : options.clamp;
    const std::vector<double> previous = times;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double factor = std::clamp(dt[i], lo, hi);
      times[i + 1] = times[i] + factor * (previous[i + 1] - previous[i]);
    }
  }
  result.best_iteration = select_best_iteration(result.history, options.plateau);
  return result;
}

}  // namespace twolink
