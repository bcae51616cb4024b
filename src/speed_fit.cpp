#include <twolink/speed_fit.hpp>

#include <twolink/spline.hpp>

#include "check.hpp"
#include "multiversion.hpp"
#include "rest_spline.hpp"
#include "stop.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>
#include <string>
#include <utility>

namespace twolink {

void validate(const SpeedFitOptions& options) {
  if (options.iterations < 0)
    throw InputError("speed_fit.iterations must be non-negative, got " +
                     std::to_string(options.iterations));
  if (options.iterations > kMaxSpeedFitIterations)
    throw InputError("speed_fit.iterations must be at most " +
                     std::to_string(kMaxSpeedFitIterations) + ", got " +
                     std::to_string(options.iterations));
  detail::require_non_negative("speed_fit.plateau", options.plateau);
  const auto check_clamp = [](const char* item, const std::array<double, 2>& c) {
    // Names are built only for a message: plans validate their options every time.
    detail::require_positive([item] { return std::string(item) + "[0]"; }, c[0]);
    detail::require_positive([item] { return std::string(item) + "[1]"; }, c[1]);
    if (!(c[0] <= 1.0 && 1.0 <= c[1]))
      throw InputError(std::string(item) + " [" + detail::num(c[0]) + ", " + detail::num(c[1]) +
                       "] must contain 1");
  };
  check_clamp("speed_fit.first_clamp", options.first_clamp);
  check_clamp("speed_fit.clamp", options.clamp);
}

void validate_fit_size(const SpeedFitOptions& options, std::size_t knot_count) {
  const double entries =
      static_cast<double>(knot_count) * (static_cast<double>(options.iterations) + 1.0);
  if (entries > kMaxSpeedFitEntries)
    throw InputError("speed_fit.iterations = " + std::to_string(options.iterations) + " with " +
                     std::to_string(knot_count) + " knots keeps " + detail::num(entries) +
                     " knot entries in the speed-fit history, more than " +
                     detail::num(kMaxSpeedFitEntries) + ": use fewer iterations or fewer knots");
}

namespace {

// Tip speeds at the knots for changing knot times: the hot loop of the fit.
// |J phi'| does not depend on the frame the tip velocity is written in. In the
// frame of link 1 it is (-l2 sin phi2 (phi1' + phi2'), l1 phi1' + l2 cos phi2
// (phi1' + phi2')): the knot angles never change, so these coefficients are
// computed once, with one sine and cosine a knot.
// Bit for bit, so that a kept result is exactly the one a new solve would give
// (-0 and +0 compare equal).
bool same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0);
}

class KnotSpeedEvaluator {
 public:
  KnotSpeedEvaluator() = default;
  KnotSpeedEvaluator(const ArmParams& arm, const std::vector<Vec2>& knot_angles) {
    reset(arm, knot_angles);
  }

  /// For `arm` and `knot_angles`; nothing is recomputed when they are the ones
  /// of the last call (a Planner fitting the same path again).
  void reset(const ArmParams& arm, const std::vector<Vec2>& knot_angles) {
    if (arm.l1 == l1_ && arm.l2 == l2_ && same_bits(knot_angles, angles_)) return;
    solver_.reset(knot_angles);
    l1_ = arm.l1;
    l2_ = arm.l2;
    angles_ = knot_angles;
    link1_frame_.clear();
    link1_frame_.reserve(knot_angles.size());
    for (const Vec2& phi : knot_angles)
      link1_frame_.emplace_back(-arm.l2 * std::sin(phi[1]), arm.l2 * std::cos(phi[1]));
  }

  /// vb_i at knot times `t` into `speed` (both of N values).
  TWOLINK_HOT_PATH void speeds(std::span<const double> t, std::span<double> speed) {
    solver_.knot_velocities(t, velocities_);
    speeds_of_velocities(speed);
  }
  /// The same from the N-1 knot intervals.
  TWOLINK_HOT_PATH void speeds_from_intervals(std::span<const double> dt, std::span<double> speed) {
    solver_.knot_velocities_from_intervals(dt, velocities_);
    speeds_of_velocities(speed);
  }

 private:
  TWOLINK_HOT_PATH void speeds_of_velocities(std::span<double> speed) const {
    const std::size_t n = speed.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double elbow_rate = velocities_[i][0] + velocities_[i][1];  // phi1' + phi2'
      const double across = link1_frame_[i][0] * elbow_rate;
      const double along = l1_ * velocities_[i][0] + link1_frame_[i][1] * elbow_rate;
      const double squared = across * across + along * along;
      // v < kZeroSpeed: 0. This file is compiled without errno for the square
      // root (CMakeLists.txt), so the loop vectorizes, four wide in the AVX2 clone.
      speed[i] = std::sqrt(squared < kZeroSpeed * kZeroSpeed ? 0.0 : squared);
    }
  }

  detail::RestSplineSolver solver_;
  // NaN (never equal) until the first reset.
  double l1_ = ArmParams::kUnset, l2_ = ArmParams::kUnset;  // [m]
  std::vector<Vec2> angles_;       // the knot angles of the last reset [rad]
  std::vector<Vec2> link1_frame_;  // (-l2 sin phi2, l2 cos phi2) at each knot
  std::vector<Vec2> velocities_;
};

}  // namespace

namespace detail {
// The fit's buffers, kept between fits.
struct SpeedFitScratch {
  KnotSpeedEvaluator evaluator;
  std::vector<double> lambda_bar, target, error, intervals;
};
}  // namespace detail

SpeedFitWorkspace::SpeedFitWorkspace() : scratch_(std::make_unique<detail::SpeedFitScratch>()) {}
SpeedFitWorkspace::~SpeedFitWorkspace() = default;
SpeedFitWorkspace::SpeedFitWorkspace(SpeedFitWorkspace&&) noexcept = default;
SpeedFitWorkspace& SpeedFitWorkspace::operator=(SpeedFitWorkspace&&) noexcept = default;

std::vector<double> knot_tip_speeds(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                    const std::vector<double>& knot_times) {
  std::vector<double> speed(knot_times.size());
  KnotSpeedEvaluator(arm, knot_angles).speeds(knot_times, speed);
  return speed;
}

namespace {

// E_i into `error`; returns error_norm. Profile speeds below kZeroSpeed are zeroed.
// Written so that the compiler vectorizes it: both speeds are 0 or at least
// kZeroSpeed, so max(vb, vbs, kZeroSpeed) is max(vb, vbs) except where both are
// at rest, and there the numerator, hence E_i, is 0.
TWOLINK_HOT_PATH double relative_errors(std::span<const double> speed,
                                        std::vector<double>& profile_speed,
                                        std::vector<double>& error) {
  const std::size_t n = speed.size();
  error.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double wanted = profile_speed[i] < kZeroSpeed ? 0.0 : profile_speed[i];
    profile_speed[i] = wanted;
    error[i] = (speed[i] - wanted) / std::max(std::max(speed[i], wanted), kZeroSpeed);
  }
  // Eigen sums in several lanes at once; a plain loop would wait for each add.
  const auto errors = Eigen::Map<const Eigen::VectorXd>(error.data(), static_cast<Eigen::Index>(n));
  const double sum = errors.squaredNorm();
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace

KnotSpeedError knot_speed_error(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                const std::vector<double>& knot_times,
                                const SpeedProfile& profile) {
  return knot_speed_error(knot_tip_speeds(arm, knot_angles, knot_times), knot_times, profile);
}

KnotSpeedError knot_speed_error(std::span<const double> knot_speeds,
                                std::span<const double> knot_times, const SpeedProfile& profile) {
  return compare_knot_speeds({knot_speeds.begin(), knot_speeds.end()},
                             profile_speeds_at_knots(profile, knot_times));
}

KnotSpeedError compare_knot_speeds(std::vector<double> speed, std::vector<double> profile_speed) {
  KnotSpeedError out;
  out.speed = std::move(speed);
  for (double& v : out.speed) v = v < kZeroSpeed ? 0.0 : v;  // as the fit's own speeds
  out.profile_speed = std::move(profile_speed);
  out.error_norm = relative_errors(out.speed, out.profile_speed, out.error);
  return out;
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
  SpeedFitWorkspace workspace;
  SpeedFitResult result;
  fit_speed_profile(arm, knot_angles, initial_knot_times, profile, options, workspace, result);
  return result;
}

TWOLINK_HOT_PATH void fit_speed_profile(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                        const std::vector<double>& initial_knot_times,
                                        const SpeedProfile& profile, const SpeedFitOptions& options,
                                        SpeedFitWorkspace& workspace, SpeedFitResult& result) {
  validate(options);
  validate(profile, knot_angles.size());
  const std::size_t n = knot_angles.size();
  validate_fit_size(options, n);
  if (initial_knot_times.size() != n)
    throw InputError("speed fit: " + std::to_string(initial_knot_times.size()) +
                     " knot times for " + std::to_string(n) + " knot angles");
  detail::check_increasing("speed fit: knot times", "t", initial_knot_times);
  const auto iterations = static_cast<std::size_t>(options.iterations) + 1;
  result.history.clear();
  result.history.reserve(iterations);
  result.best_iteration = 0;
  // Every entry is written below: Eigen does not spend time zeroing them.
  result.knots.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(2 * iterations));
  std::copy(initial_knot_times.begin(), initial_knot_times.end(), result.knots.col(0).data());
  // Buffers reused by every iteration; each iteration's knot times and speeds are
  // written in place into the history.
  detail::SpeedFitScratch& scratch = workspace.scratch();
  std::vector<double>& lambda_bar = scratch.lambda_bar;
  std::vector<double>& target = scratch.target;
  std::vector<double>& error = scratch.error;
  std::vector<double>& intervals = scratch.intervals;
  lambda_bar.resize(n - 1);
  intervals.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
    intervals[i] = initial_knot_times[i + 1] - initial_knot_times[i];
  KnotSpeedEvaluator& evaluator = scratch.evaluator;
  evaluator.reset(arm, knot_angles);
  for (int k = 0;; ++k) {
    detail::check_stop("between the speed-fit iterations");
    const std::span<double> times(result.knots.col(Eigen::Index{2} * k).data(), n);
    const std::span<double> speed(times.data() + n, n);
    // From the intervals: the solve need not wait for the running sum of the times.
    evaluator.speeds_from_intervals(intervals, speed);
    profile_speeds_at_knots(profile, times, target);
    const double error_norm = relative_errors(speed, target, error);
    // lambda_bar_i = (vb_i + vb_{i+1}) / (vbs_i + vbs_{i+1}): eqs. 16-17 combined.
    // The same bound on the denominator as in relative_errors, so that the divisions
    // vectorize; then lambda_bar_i = 1 where vbs_i + vbs_{i+1} = 0, and each interval
    // is stretched by its clamped factor.
    for (std::size_t i = 0; i + 1 < n; ++i)
      lambda_bar[i] = (speed[i] + speed[i + 1]) / std::max(target[i] + target[i + 1], kZeroSpeed);
    const auto& [lo, hi] = k == 0 ? options.first_clamp : options.clamp;
    // No interval shrinks below kMinKnotIntervalRatio of the next duration (at least
    // lo times this one): where the profile asks for what the splines cannot give,
    // the factors would shrink an interval until the knot times coincide.
    const double shortest = kMinKnotIntervalRatio * lo * (times.back() - times.front());
    for (std::size_t i = 0; i + 1 < n; ++i) {
      lambda_bar[i] = target[i] + target[i + 1] == 0.0 ? 1.0 : lambda_bar[i];
      intervals[i] = std::max(intervals[i] * std::clamp(lambda_bar[i], lo, hi), shortest);
    }
    const double lambda_sum =
        Eigen::Map<const Eigen::VectorXd>(lambda_bar.data(), static_cast<Eigen::Index>(n - 1))
            .squaredNorm();
    result.history.push_back({k, times.back() - times.front(), error_norm,
                              std::sqrt(lambda_sum / static_cast<double>(n - 1))});
    if (k == options.iterations) break;
    // The next iteration's knot times.
    double* next = times.data() + 2 * n;
    next[0] = times[0];
    for (std::size_t i = 0; i + 1 < n; ++i) next[i + 1] = next[i] + intervals[i];
  }
  result.best_iteration = select_best_iteration(result.history, options.plateau);
}

}  // namespace twolink
