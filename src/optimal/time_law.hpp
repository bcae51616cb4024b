// From the solution x = sdot^2, u = sddot on the grid to what a plan reports:
// the time law s(t), the knot times and path data, the profile's knot speed
// error and shortfalls, and the waypoints.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/result.hpp>

#include "optimal/constraints.hpp"
#include "optimal/solution.hpp"
#include "optimal/workspace.hpp"

namespace twolink::detail {

/// The time law, the duration, the knot times and the grid's tip arc length and
/// path speed. Throws Infeasible where the law cannot move.
void build_time_law(const StageConstraints& stages, const OptimalWorkspace& ws,
                    OptimalSolution& plan, Result& result);

/// Waypoints at the grid times (needs the time law).
void build_waypoints(const StageConstraints& stages, const OptimalWorkspace& ws,
                     OptimalSolution& plan);

/// With a profile: the knot speed error and the stretches short of the profile
/// (needs the time law).
void report_profile(const StageConstraints& stages, const OptimalWorkspace& ws,
                    OptimalSolution& plan, Result& result);

}  // namespace twolink::detail
