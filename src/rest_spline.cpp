#include "rest_spline.hpp"

#include "multiversion.hpp"

#include <Eigen/Core>

#include <cassert>

namespace twolink::detail {

void RestSplineSolver::reset(const std::vector<Vec2>& knot_angles) {
  const std::size_t n = knot_angles.size();
  inverse_dt_.resize(n);
  pivot_.resize(n);
  back_factor_.resize(n);
  back_rhs_.resize(n);
  steps_.resize(n);
  for (std::size_t i = 0; i + 1 < n; ++i) steps_[i] = 3.0 * (knot_angles[i + 1] - knot_angles[i]);
}

TWOLINK_HOT_PATH void RestSplineSolver::knot_velocities(std::span<const double> t,
                                                        std::vector<Vec2>& velocities) {
  assert(t.size() == steps_.size());
  for (std::size_t i = 0; i + 1 < t.size(); ++i) inverse_dt_[i] = 1.0 / (t[i + 1] - t[i]);
  solve(velocities);
}

TWOLINK_HOT_PATH void RestSplineSolver::knot_velocities_from_intervals(
    std::span<const double> dt, std::vector<Vec2>& velocities) {
  assert(dt.size() + 1 == steps_.size());
  for (std::size_t i = 0; i < dt.size(); ++i) inverse_dt_[i] = 1.0 / dt[i];
  solve(velocities);
}

// Row i (1 <= i <= N-2) of the clamped spline system, divided by dt_{i-1} dt_i
// (g_i = 1 / dt_i, D_i = phi_{i+1} - phi_i):
//   g_{i-1} s_{i-1} + b_i s_i + g_i s_{i+1} = r_i,
//   b_i = 2 (g_{i-1} + g_i),  r_i = 3 (g_{i-1}^2 D_{i-1} + g_i^2 D_i),
// with s_0 = s_{N-1} = 0. It is symmetric and diagonally dominant.
//
// Eliminated from the top, Thomas' pivots are ratios of continuants,
// d_i = theta_i / theta_{i-1} with theta_i = b_i theta_{i-1} - g_{i-1}^2 theta_{i-2},
// so the chain from row to row only multiplies and adds: the divisions,
// 1 / theta_i, come after the chain. z_i = theta_{i-1} y_i carries the eliminated
// right-hand side y_i the same way. The rows are eliminated from both ends at
// once (a twisted factorization; from the bottom the continuants are phi_i, the
// pivots e_i = phi_i / phi_{i+1}) so that the two chains overlap; they meet at row k.
TWOLINK_HOT_PATH void RestSplineSolver::solve(std::vector<Vec2>& velocities) {
  const std::size_t n = steps_.size();
  if (n < 3) {  // no interior knot: at rest throughout
    velocities.assign(n, Vec2::Zero());
    return;
  }
  velocities.resize(n);
  const std::size_t last = n - 1;
  // Raw pointers: stores through them cannot move the vectors' own pointers, so
  // the loops below keep them in registers.
  const double* g = inverse_dt_.data();
  double* back_factor = back_factor_.data();
  Vec2* back_rhs = back_rhs_.data();
  Vec2* s = velocities.data();
  const Vec2* steps = steps_.data();
  const auto rhs = [&](std::size_t i) {
    return g[i - 1] * g[i - 1] * steps[i - 1] + g[i] * g[i] * steps[i];
  };
  // Rows 1 .. k-1 from the top, rows k+1 .. N-2 from the bottom (one more there
  // when the count is odd).
  const std::size_t rows = last - 1;
  const std::size_t top = (rows - 1) / 2, bottom = rows - 1 - top;
  const std::size_t k = top + 1;

  // Top: theta_{i-1}, theta_{i-2}, z_{i-1}; bottom, mirrored: phi_{i+1}, phi_{i+2}, u_{i+1}.
  double theta = 1.0, theta_before = 0.0, phi = 1.0, phi_before = 0.0;
  Vec2 z = Vec2::Zero(), u = Vec2::Zero();
  // theta and phi change by a factor of about b_i per row: keep them in range.
  // Only ratios are stored, and they do not depend on the scale.
  const auto in_range = [](double x) { return x < 1e100 && x > 1e-100; };
  // Each row keeps its continuant, z (or u) and g theta_{i-1} (or g phi_{i+1});
  // the divisions by the continuants wait for a pass of their own after the
  // chains, where they go four at a time and delay no chain.
  double* pivot = pivot_.data();
  const auto keep = [&](std::size_t i, double continuant, double numerator, const Vec2& carried) {
    pivot[i] = continuant;
    back_factor[i] = numerator;
    back_rhs[i] = carried;
  };
  const auto bottom_step = [&](std::size_t i) {
    const double next = 2.0 * (g[i - 1] + g[i]) * phi - g[i] * g[i] * phi_before;
    u = phi * rhs(i) - g[i] * u;
    phi_before = phi;
    phi = next;
    keep(i, phi, g[i - 1] * phi_before, u);
    if (!in_range(phi)) [[unlikely]] {
      const double inverse = 1.0 / phi;
      phi_before *= inverse;
      phi = 1.0;
      u *= inverse;
    }
  };
  for (std::size_t j = 1; j <= top; ++j) {
    const std::size_t i = j, ib = last - j;
    const double gp = g[i - 1];
    const double next = 2.0 * (gp + g[i]) * theta - gp * gp * theta_before;
    z = theta * rhs(i) - gp * z;
    theta_before = theta;
    theta = next;
    keep(i, theta, g[i] * theta_before, z);
    if (!in_range(theta)) [[unlikely]] {
      const double inverse = 1.0 / theta;
      theta_before *= inverse;
      theta = 1.0;
      z *= inverse;
    }
    bottom_step(ib);
  }
  if (bottom > top) bottom_step(k + 1);
  // back_rhs_i = y_i / d_i = z_i / theta_i, back_factor_i = g_i / d_i (from the
  // bottom: u_i / phi_i, g_{i-1} / e_i). Row k's entries are not used; they are
  // set so that the pass divides by no stale or zero value.
  keep(k, 1.0, 0.0, Vec2::Zero());
  for (std::size_t i = 1; i < last; ++i) pivot[i] = 1.0 / pivot[i];
  for (std::size_t i = 1; i < last; ++i) {
    back_rhs[i] *= pivot[i];
    back_factor[i] *= pivot[i];
  }
  // Row k, its neighbours substituted: s_{k-1} = a_{k-1} - c_{k-1} s_k, and the
  // same from below.
  double diagonal = 2.0 * (g[k - 1] + g[k]);
  Vec2 right = rhs(k);
  if (top > 0) {
    diagonal -= g[k - 1] * back_factor[k - 1];
    right -= g[k - 1] * back_rhs[k - 1];
  }
  if (bottom > 0) {
    diagonal -= g[k] * back_factor[k + 1];
    right -= g[k] * back_rhs[k + 1];
  }
  s[0] = Vec2::Zero();
  s[last] = Vec2::Zero();
  s[k] = right / diagonal;
  // Back substitution outwards from row k, both directions at once.
  Vec2 up = s[k], down = s[k];
  const std::size_t odd = bottom - top;  // 0 or 1
  if (odd == 1) {
    down = back_rhs[k + 1] - back_factor[k + 1] * down;
    s[k + 1] = down;
  }
  for (std::size_t j = 1; j <= top; ++j) {
    const std::size_t i = k - j, ib = k + odd + j;
    up = back_rhs[i] - back_factor[i] * up;
    down = back_rhs[ib] - back_factor[ib] * down;
    s[i] = up;
    s[ib] = down;
  }
}

}  // namespace twolink::detail
