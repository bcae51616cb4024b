// The optimal method's solution while it is being built: its details, and the
// joint path and time law that become the result's motion when the plan is done.
#pragma once

#include <twolink/motion.hpp>
#include <twolink/optimal.hpp>
#include <twolink/profile.hpp>

#include <array>
#include <span>

namespace twolink::detail {

struct OptimalSolution : OptimalDetails {
  std::array<CubicSpline, 2> path;  // phi_j(s) [rad]
  TimeLaw law;

  /// The profile's bound on the tip speed at path parameter s (needs a profile
  /// and the grid's arc length).
  double profile_bound(const SpeedProfile& profile, double s) const;
};

/// The same for the grid `grid_s` (the time law's s) and the details' arc lengths.
double profile_bound(std::span<const double> grid_s, const OptimalDetails& details,
                     const SpeedProfile& profile, double s);

}  // namespace twolink::detail
