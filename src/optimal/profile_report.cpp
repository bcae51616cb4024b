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
                    OptimalDetails& plan, Result& result) {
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
