// Nonlinear time scaling (method.md section 5, paper eqs. 16-21): each knot
// interval is stretched by its own factor, iteratively, so the tip speed at the
// knots approaches the profile; the best iteration is selected from the history.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/profile.hpp>

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace twolink {

struct SpeedFitOptions {
  int iterations = 30;                          // number of updates after iteration 0
  std::array<double, 2> first_clamp{0.5, 1.5};  // [lo, hi] for the update 0 -> 1
  std::array<double, 2> clamp{0.25, 4.0};       // [lo, hi] for every later update
  double plateau = 0.10;  // iterations with error_norm <= (1 + plateau) E* form the plateau
};

/// Most speed-fit updates: the paper's 30 a hundred times over and more; the
/// history grows with them (a plan folder writes every iteration's knots).
inline constexpr int kMaxSpeedFitIterations = 10'000;
/// Largest knots x (iterations + 1) of one fit: the history matrix holds twice
/// that many doubles (512 MB at the bound) and iteration_knots.csv one line per
/// entry (about 2.4 GB). The default 30 iterations fit with a million knots.
inline constexpr double kMaxSpeedFitEntries = 32e6;

/// Throws InputError unless 0 <= iterations <= kMaxSpeedFitIterations, plateau
/// >= 0 and finite, and each clamp interval is positive with lo <= 1 <= hi.
void validate(const SpeedFitOptions& options);
/// Throws InputError unless knot_count x (iterations + 1) <= kMaxSpeedFitEntries.
void validate_fit_size(const SpeedFitOptions& options, std::size_t knot_count);

/// Tip speed against the profile at the knots, for one set of knot times.
struct KnotSpeedError {
  std::vector<double> speed;          // vb_i [m/s], |J(phi_i) phi'_i|
  std::vector<double> profile_speed;  // vbs_i [m/s]
  std::vector<double> error;          // E_i, relative, in [-1, 1]
  double error_norm = 0.0;            // sqrt(sum E_i^2 / N)
};

/// Speeds below this count as exactly zero (the clamped ends are 0 analytically).
inline constexpr double kZeroSpeed = 1e-12;  // [m/s]

/// The fit never shrinks a knot interval below this fraction of the duration: a
/// profile the splines cannot follow (1e-6 m/s beside 10 m/s) would otherwise
/// shrink intervals until knot times coincide; 1e-9 keeps 7 digits in each interval.
inline constexpr double kMinKnotIntervalRatio = 1e-9;

/// Tip speeds vb_i = |J(phi_i) phi'_i| at the knots of the clamped splines through
/// knot_angles at knot_times; below kZeroSpeed they are 0.
std::vector<double> knot_tip_speeds(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                    const std::vector<double>& knot_times);

/// Evaluates the knot speeds of the clamped spline through knot_angles at knot_times.
KnotSpeedError knot_speed_error(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                const std::vector<double>& knot_times, const SpeedProfile& profile);
/// The same from knot speeds already known (e.g. a fit iteration's).
KnotSpeedError knot_speed_error(std::span<const double> knot_speeds,
                                std::span<const double> knot_times, const SpeedProfile& profile);
/// E_i and their norm from tip speeds and the profile's speeds at the same knots,
/// whichever method timed them; speeds below kZeroSpeed count as 0.
KnotSpeedError compare_knot_speeds(std::vector<double> speed, std::vector<double> profile_speed);

struct SpeedFitIteration {
  int iteration = 0;
  double tf = 0.0;  // [s]
  double error_norm = 0.0;
  double lambda_norm = 0.0;  // sqrt(sum lambda_bar_i^2 / (N-1)), unclamped
};

/// The fit's whole history. The knot times and speeds of every iteration share
/// one N x 2(iterations + 1) matrix, allocated once: a plan with many knots makes
/// one large allocation instead of two per iteration.
struct SpeedFitResult {
  std::vector<SpeedFitIteration> history;  // iterations 0..options.iterations
  int best_iteration = 0;                  // index into history (= its iteration number)
  /// Column 2k: iteration k's knot times [s]; column 2k + 1: its knot speeds vb_i [m/s].
  Eigen::MatrixXd knots;

  const SpeedFitIteration& best() const {
    return history[static_cast<std::size_t>(best_iteration)];
  }
  std::span<const double> knot_times(int iteration) const { return column(2 * iteration); }
  std::span<const double> knot_speeds(int iteration) const { return column(2 * iteration + 1); }

 private:
  std::span<const double> column(int c) const {
    return {knots.col(c).data(), static_cast<std::size_t>(knots.rows())};
  }
};

/// Runs the fit from `initial_knot_times` (iteration 0, normally the linearly
/// scaled times). The knot angles never change.
SpeedFitResult fit_speed_profile(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                                 const std::vector<double>& initial_knot_times,
                                 const SpeedProfile& profile, const SpeedFitOptions& options = {});

namespace detail {
struct SpeedFitScratch;
}

/// Scratch space of the fit, reused across fits (a Planner planning again and
/// again): its buffers keep their capacity, and the per-knot terms of the tip
/// speed are kept while the arm's lengths and the knot angles stay the same.
class SpeedFitWorkspace {
 public:
  SpeedFitWorkspace();
  ~SpeedFitWorkspace();
  SpeedFitWorkspace(SpeedFitWorkspace&&) noexcept;
  SpeedFitWorkspace& operator=(SpeedFitWorkspace&&) noexcept;
  detail::SpeedFitScratch& scratch() { return *scratch_; }

 private:
  std::unique_ptr<detail::SpeedFitScratch> scratch_;
};

/// The same fit into `result` (its history and matrix reuse their storage), with
/// caller-owned scratch space.
void fit_speed_profile(const ArmParams& arm, const std::vector<Vec2>& knot_angles,
                       const std::vector<double>& initial_knot_times, const SpeedProfile& profile,
                       const SpeedFitOptions& options, SpeedFitWorkspace& workspace,
                       SpeedFitResult& result);

/// The selection rule of method.md section 5 step 5, on a history.
int select_best_iteration(const std::vector<SpeedFitIteration>& history, double plateau);

}  // namespace twolink
