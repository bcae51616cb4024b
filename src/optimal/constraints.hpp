// The constraints of every stage of a grid: joint acceleration and torque at
// both ends of the stage (first-order interpolation, as rows of the stage's LP),
// and the bound on x = sdot^2 at each grid point from the joint velocity limits
// and the tip-speed profile, with the tightening the continuous check adds.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/problem.hpp>
#include <twolink/profile.hpp>

#include "optimal/lp.hpp"
#include "optimal/workspace.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace twolink::detail {

// The squared profile speed, linear in tip arc length between breakpoints.
class SquaredProfile {
 public:
  SquaredProfile() = default;
  SquaredProfile(const SpeedProfile& profile, const std::vector<double>& knot_arc_length);
  double operator()(double sigma) const {
    if (sigma <= sigma_.front()) return v2_.front();
    if (sigma >= sigma_.back()) return v2_.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(sigma_.begin(), sigma_.end(), sigma) -
                                            sigma_.begin());
    const double w = (sigma - sigma_[k - 1]) / (sigma_[k] - sigma_[k - 1]);
    return (1.0 - w) * v2_[k - 1] + w * v2_[k];
  }

 private:
  std::vector<double> sigma_, v2_;
};

// The stages of the grid in ws.points. Construction fills the grid's per-stage
// data in ws (tip arc length, caps, the spline's cubic coefficients) and clears
// the tightening; the passes and the checks then read it through this view.
class StageConstraints {
 public:
  StageConstraints(const Problem& problem, const JointPath& path,
                   const std::vector<std::size_t>& knot_grid, OptimalWorkspace& ws);

  const Problem& problem() const { return problem_; }
  const JointPath& path() const { return path_; }
  std::size_t stages() const { return n_; }
  const PathPoint& grid(std::size_t k) const { return ws_.points[k]; }
  double step(std::size_t i) const { return grid(i + 1).s - grid(i).s; }
  double mid_s(std::size_t i) const { return 0.5 * (grid(i).s + grid(i + 1).s); }
  const std::optional<SquaredProfile>& profile() const { return profile_; }
  // Payload e (0 .. payload_ends() - 1) as a shift from arm.mb [kg].
  std::size_t payload_ends() const { return payload_ends_; }
  double payload_shift(std::size_t e) const { return payload_shift_[e]; }
  // The tip-speed cap the stages impose [m/s]: speed_limit less the excess the
  // continuous check lets pass between grid points, so the motion never exceeds
  // speed_limit itself (the margin takes at most half of a cap below 0.2 mm/s);
  // nullopt without a cap.
  std::optional<double> speed_cap() const {
    if (!problem_.speed_limit) return std::nullopt;
    return std::max(0.5 * *problem_.speed_limit, *problem_.speed_limit - kProfileRefineExcess);
  }

  // Tip arc length at the middle of stage i: the quadratic through w at the
  // stage's ends and middle, integrated over its first half.
  double sigma_mid(std::size_t i) const {
    return ws_.sigma[i] + step(i) * (5.0 * grid(i).w + 8.0 * ws_.mid_w[i] - grid(i + 1).w) / 24.0;
  }

  // Bound on x at grid point k: velocity limits and profile, and the tightening.
  double cap(std::size_t k) const { return std::min(ws_.cap[k], ws_.tight_cap[k]); }

  // The constraints of stage i on (u, x_i), with x_{i+1} = x_i + 2 d u:
  // acceleration and torque at both ends (first-order interpolation), then
  // x_{i+1} in the next controllable set (last). The bound x_i <= cap(i) is
  // applied in project(); x_{i+1} <= cap(i+1) is part of the next set.
  int rows(std::size_t i, Interval next, Rows& rows) const {
    std::size_t count = static_cast<std::size_t>(stage_rows(i, rows));
    rows[count++] = {2.0 * step(i), 1.0, next.lo, next.hi};
    return static_cast<int>(count);
  }

  // The rows of stage i without the target set: line_count() of them.
  int line_count() const { return lim_rows_; }
  int stage_rows(std::size_t i, Rows& rows) const {
    const PathPoint& p0 = grid(i);
    const PathPoint& p1 = grid(i + 1);
    const double d2 = 2.0 * step(i);
    const auto& lim = problem_.limits;
    std::size_t count = 0;
    for (int j = 0; j < 2; ++j) {
      const double al = lim.acceleration[j] * ws_.tight_acceleration[i];
      rows[count++] = {p0.d1[j], p0.d2[j], -al, al};
      rows[count++] = {p1.d1[j] + d2 * p1.d2[j], p1.d2[j], -al, al};
      if (lim.torque) {
        const double tl = (*lim.torque)[j] * ws_.tight_torque[i];
        // At arm.mb, and with a payload range at each end of it (dm from arm.mb).
        for (std::size_t e = 0; e < payload_ends_; ++e) {
          const double dm = payload_shift_[e];
          const double a0 = p0.A[j] + dm * p0.Ap[j], b0 = p0.B[j] + dm * p0.Bp[j];
          const double g0 = p0.g[j] + dm * p0.gp[j];
          const double a1 = p1.A[j] + dm * p1.Ap[j], b1 = p1.B[j] + dm * p1.Bp[j];
          const double g1 = p1.g[j] + dm * p1.gp[j];
          rows[count++] = {a0, b0, -tl - g0, tl - g0};
          rows[count++] = {a1 + d2 * b1, b1, -tl - g1, tl - g1};
        }
      }
    }
    return static_cast<int>(count);
  }

  // The stage midpoints into ws.mid_points, for the torque check: the grid the
  // passes solve first is refined before it is checked, so it never needs them.
  void need_mid_points() const {
    if (ws_.mid_points.size() != n_) add_mid_points();
  }

 private:
  void add_mid_points() const;
  double base_x_cap(std::size_t k) const;

  const Problem& problem_;
  const JointPath& path_;
  OptimalWorkspace& ws_;
  std::size_t n_;  // stages
  std::optional<SquaredProfile> profile_;
  // The payloads whose torques the rows bound, as shifts from arm.mb [kg]: arm.mb
  // alone, or the two ends of the payload range.
  std::array<double, 2> payload_shift_{0.0, 0.0};
  std::size_t payload_ends_ = 1;
  int lim_rows_ = 4;  // rows of a stage without its target: 2 joints x 2 ends x (1 + payloads)
};

}  // namespace twolink::detail
