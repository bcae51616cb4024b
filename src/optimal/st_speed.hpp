// Speed control around moving obstacles along the optimal method's fixed path:
// a moving obstacle is a region of the (s, t) plane the time law must avoid
// (path-velocity decomposition, Kant and Zucker 1986). The laws searched are
// built from the method's own passes: the greedy law from rest (or the start
// speed) at a stop, braking to rest at the next stop (a backward pass of
// controllable sets ending at rest there), with a wait at each stop; where an
// obstacle comes to a stop before the leg may leave, the leg leaves at once and
// slows down (a constant-speed cap up to a point it passes late enough) to pass
// behind an obstacle further on. A search
// over stops and their free time windows (safe-interval A*, the remaining free
// time from rest as its heuristic) takes the earliest arrival at the end; every
// law it takes is certified clear between samples by Lipschitz bounds.
#pragma once

#include "optimal/constraints.hpp"
#include "optimal/workspace.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace twolink::detail {

/// The least distance from the arm to the moving obstacles, and which one.
struct StDistance {
  double distance = 0.0;     // [m] surface to surface
  std::size_t obstacle = 0;  // index into MovingClearance::names
};

/// The moving obstacles as the search sees them.
struct MovingClearance {
  /// The arm at path parameter s [m] against the obstacles at time t [s] of the plan's clock.
  std::function<StDistance(double s, double t)> at;
  double required = 0.0;  // [m] distance kept at every instant
  double rate_t = 0.0;    // [m/s] bound on |d distance / dt| at fixed s (the obstacles' top speed)
  double rate_s = 0.0;    // [m/m] bound on |d distance / ds| at fixed t (the arm's points per s)
  double settle = 0.0;    // [s] from then on nothing within reach of the arm moves
  double clock = 0.0;     // [s] added to the times in messages (a program's move start)
  std::vector<std::string> names;  // obstacle names, for messages
};

/// A rest at grid point `grid` from t_start to t_end [s] (plan clock).
struct StWait {
  std::size_t grid = 0;
  double t_start = 0.0, t_end = 0.0;
};

/// The law found: x = sdot^2 at every grid point (0 at the stops), the waits in
/// time order, its duration with the waits, and the wait-at-start bound (the
/// free law started as early as it is clear; infinity when none is).
struct StLaw {
  std::vector<double> x;
  std::vector<StWait> waits;
  double duration = 0.0;  // [s]
  double bound = 0.0;     // [s]
};

/// The distance certified between samples is kept this far above the required
/// one, and a sample closer than twice it counts as too close: a law found clear
/// stays clear under the continuous check's own bound.
constexpr double kStClearanceMargin = 2e-4;  // [m]

/// The fastest law in the family above that keeps the clearance, from the free
/// law and controllable sets in ws (after the method's solve). Throws Infeasible
/// naming the obstacle and the time when no law does.
StLaw plan_around_moving(const StageConstraints& stages, const OptimalWorkspace& ws,
                         const MovingClearance& clearance);

/// A bound on how fast any point of the arm's links moves per unit of s along
/// the grid's path [m/m] (the capsules' radii do not change it).
double arm_rate_s(const StageConstraints& stages);

}  // namespace twolink::detail
