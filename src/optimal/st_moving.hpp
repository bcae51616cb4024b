// The optimal method around moving obstacles: the search of st_speed.hpp on the
// method's solved grid, and its rests put into the plan's time law.
#pragma once

#include <twolink/result.hpp>

#include "methods.hpp"
#include "optimal/constraints.hpp"
#include "optimal/solution.hpp"
#include "optimal/st_speed.hpp"
#include "optimal/workspace.hpp"

#include <functional>

namespace twolink::detail {

/// The moving obstacles of a plan, made from its solved grid (the arm's path
/// at each s); empty: none.
using MovingObstacles = std::function<MovingClearance(const StageConstraints&)>;

/// The problem's moving obstacles (Problem::cell), their time the plan's plus
/// Problem::cell_time; empty when the problem has none.
MovingObstacles cell_moving_obstacles(const Problem& problem);

/// The optimal method (plan_optimal) with these moving obstacles in place of
/// the problem's own; the tests' seam for obstacles made by hand.
void plan_optimal_with(const Problem& problem, const OptimalOptions& options,
                       OptimalMethodWorkspace& ws, Result& result, const MovingObstacles& moving);

/// The law in ws (the free law, solved) replaced by the fastest one that keeps
/// the clearance; returns it (its waits go into the time law with add_waits).
/// The free law's duration goes into `free_duration`, and whether the law on
/// the grid differs from it (not only by its waits) into `changed`.
StLaw replace_by_moving_law(const StageConstraints& stages, OptimalWorkspace& ws,
                            const MovingClearance& clearance, double& free_duration, bool& changed);

/// The rests of `law` inserted into the plan's time law (a stage of zero length
/// in s each), the knot times, waypoints and profile stretches after them moved
/// on, and the result's duration, cell_waits (on the obstacles' clock, from
/// `clock`; their arc length is left for the caller, who has the motion) and
/// cell_delay set.
void add_waits(const StLaw& law, double clock, double free_duration, OptimalSolution& plan,
               Result& result);

}  // namespace twolink::detail
