#include "rest_spline.hpp"

namespace twolink::detail {

void RestSplineSolver::reset(const std::vector<Vec2>& knot_angles) {
  const std::size_t n = knot_angles.size();
  inverse_dt_.resize(n);
  back_factor_.resize(n);
  back_rhs_.resize(n);
  steps_.resize(n);
  for (std::size_t i = 0; i + 1 < n; ++i) steps_[i] = 3.0 * (knot_angles[i + 1] - knot_angles[i]);
}

// Row i (1 <= i <= N-2) of the clamped spline system, divided by dt_{i-1} dt_i
// (g_i = 1 / dt_i, D_i = phi_{i+1} - phi_i):
//   g_{i-1} s_{i-1} + 2 (g_{i-1} + g_i) s_i + g_i s_{i+1} = 3 (g_{i-1}^2 D_{i-1} + g_i^2 D_i),
// with s_0 = s_{N-1} = 0. It is symmetric and diagonally dominant. Thomas' pivots
// are ratios of continuants, d_i = theta_i / theta_{i-1} with
//   theta_i = b_i theta_{i-1} - g_{i-1}^2 theta_{i-2},
// so the chain from row to row only multiplies and adds; the one division per row,
// 1 / theta_i, is off the chain and overlaps with the next rows. This halves the
// time of the usual elimination, which waits for a division at every row.
// z_i = theta_{i-1} y_i carries the eliminated right-hand side y_i the same way.
void RestSplineSolver::knot_velocities(const std::vector<double>& t,
                                       std::vector<Vec2>& velocities) {
  const std::size_t n = t.size();
  velocities.assign(n, Vec2::Zero());
  if (n < 3) return;  // no interior knot: at rest throughout
  const std::size_t last = n - 1;
  double* g = inverse_dt_.data();
  for (std::size_t i = 0; i < last; ++i) g[i] = 1.0 / (t[i + 1] - t[i]);

  // Row 1: theta_0 = 1, theta_1 = b_1, z_1 = r_1.
  double theta_before = 1.0, theta = 2.0 * (g[0] + g[1]);
  Vec2 z = g[0] * g[0] * steps_[0] + g[1] * g[1] * steps_[1];
  double w = 1.0 / theta;
  back_rhs_[1] = z * w;
  back_factor_[1] = g[1] * w;
  for (std::size_t i = 2; i < last; ++i) {
    const double gp = g[i - 1], gi = g[i];
    const double next = 2.0 * (gp + gi) * theta - gp * gp * theta_before;
    z = theta * (gp * gp * steps_[i - 1] + gi * gi * steps_[i]) - gp * z;
    w = 1.0 / next;
    back_rhs_[i] = z * w;                   // y_i / d_i
    back_factor_[i] = gi * theta * w;       // g_i / d_i
    theta_before = theta;
    theta = next;
    // theta changes by a factor of about b_i per row: keep it in range. Only the
    // ratios above are used, and they do not depend on the scale.
    if (!(theta < 1e100 && theta > 1e-100)) [[unlikely]] {
      theta_before *= w;
      theta = 1.0;
      z *= w;
    }
  }
  Vec2 s = Vec2::Zero();  // s_{N-1} = 0
  for (std::size_t i = last - 1; i >= 1; --i) {
    s = back_rhs_[i] - back_factor_[i] * s;
    velocities[i] = s;
  }
}

}  // namespace twolink::detail
