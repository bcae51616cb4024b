#include "optimal/time_law.hpp"

#include "optimal/shortfalls.hpp"

#include <twolink/speed_fit.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace twolink::detail {

void report_profile(const StageConstraints& stages, const OptimalWorkspace& ws,
                    OptimalSolution& plan, Result& result) {
  const auto& profile = stages.profile();
  if (!profile) return;
  const std::size_t n = stages.stages();
  const std::size_t n_knots = plan.knot_s.size();
  const auto& law = plan.law;
  const auto& x = ws.x;
  const auto& u = ws.u;

  // The tip speed at the knots against the profile (method.md section 5).
  std::vector<double> knot_speed(n_knots), knot_profile_speed(n_knots);
  for (std::size_t k = 0; k < n_knots; ++k) {
    const std::size_t g = plan.knot_grid[k];
    knot_speed[k] = stages.grid(g).w * law.sdot[g];
    knot_profile_speed[k] = std::sqrt((*profile)(plan.arc_length[g]));
  }
  result.knot_speed_error =
      compare_knot_speeds(std::move(knot_speed), std::move(knot_profile_speed));

  // Shortfalls, from samples in path order: grid point i, middle of stage i,
  // grid point i+1, ...
  ShortfallTracker shortfalls;
  for (std::size_t q = 0; q <= 2 * n; ++q) {
    const std::size_t i = q / 2;
    const bool middle = q % 2 == 1;
    const double sq = middle ? stages.mid_s(i) : law.s[i];
    const double xq = middle ? x[i] + stages.step(i) * u[i] : x[i];
    const double speed = (middle ? ws.mid_w[i] : stages.grid(i).w) * std::sqrt(xq);
    const double bound = std::sqrt((*profile)(middle ? stages.sigma_mid(i) : plan.arc_length[i]));
    // Constant sddot: the half stage takes its length over the mean speed.
    const double tq = middle ? law.t[i] + stages.step(i) / (law.sdot[i] + std::sqrt(xq)) : law.t[i];
    shortfalls.add(sq, tq, bound - speed, q == 2 * n, plan.knot_s, plan.profile_shortfalls);
  }
}

}  // namespace twolink::detail

namespace twolink::detail {

double OptimalSolution::profile_bound(const SpeedProfile& profile, double s) const {
  return detail::profile_bound(law.s, *this, profile, s);
}

double profile_bound(std::span<const double> grid_s, const OptimalDetails& details,
                     const SpeedProfile& profile, double s) {
  const auto& arc_length = details.arc_length;
  const auto& path_speed = details.path_speed;
  const auto& knot_arc_length = details.knot_arc_length;
  // Tip arc length at s: cubic Hermite on the grid (d sigma / ds = path speed).
  const double sc = std::clamp(s, grid_s.front(), grid_s.back());
  const auto it = std::upper_bound(grid_s.begin() + 1, grid_s.end() - 1, sc);
  const auto i = static_cast<std::size_t>(it - (grid_s.begin() + 1));
  const double h = grid_s[i + 1] - grid_s[i], r = (sc - grid_s[i]) / h;
  const double h00 = (1.0 + 2.0 * r) * (1.0 - r) * (1.0 - r), h10 = r * (1.0 - r) * (1.0 - r);
  const double h01 = r * r * (3.0 - 2.0 * r), h11 = r * r * (r - 1.0);
  const double sigma = h00 * arc_length[i] + h10 * h * path_speed[i] + h01 * arc_length[i + 1] +
                       h11 * h * path_speed[i + 1];
  // The squared profile speed is linear in arc length between breakpoints.
  const auto& bp = profile.breakpoints;
  const auto sigma_of = [&](const ProfileBreakpoint& b) {
    return knot_arc_length[static_cast<std::size_t>(b.knot - 1)];
  };
  if (sigma <= sigma_of(bp.front())) return bp.front().speed;
  if (sigma >= sigma_of(bp.back())) return bp.back().speed;
  const auto k = std::upper_bound(bp.begin(), bp.end(), sigma,
                                  [&](double value, const auto& b) { return value < sigma_of(b); });
  const auto& b0 = *(k - 1);
  const double w = (sigma - sigma_of(b0)) / (sigma_of(*k) - sigma_of(b0));
  return std::sqrt((1.0 - w) * b0.speed * b0.speed + w * k->speed * k->speed);
}

}  // namespace twolink::detail
