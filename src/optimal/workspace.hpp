// Internal state of the time-optimal method: the workspace a Planner keeps
// between plans (the controllable sets, the per-stage checks, the grid).
#pragma once

#include <twolink/types.hpp>

#include "optimal/lp.hpp"
#include "optimal/path.hpp"
#include "outcomes.hpp"
#include "stage_check.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace twolink::detail {

// The arrays of one plan, owned by the Planner: repeated planning (a control
// loop, a benchmark) reuses their memory instead of faulting in fresh pages.
struct OptimalWorkspace {
  std::vector<PathPoint> points, refined;  // grid points
  std::vector<double> mid_w;               // path speed at the stage midpoints
  std::vector<PathPoint> mid_points;       // the stage midpoints, with torque limits only
  std::vector<double> sigma;               // tip arc length at the grid points [m]
  std::vector<double> cap;                 // bound on x at the grid points, untightened
  std::vector<double> c3;                  // c[0] of each stage's spline piece, per joint
  // Tightening, none on the first solve of a grid: factors per stage on the
  // acceleration and torque limits, and a further bound on x per grid point.
  std::vector<double> tight_acceleration, tight_torque, tight_cap;
  // The lines u in [pl + q x, pu + q x] of every stage's rows (line_count() a
  // stage, stage after stage), from the backward pass for the greedy one.
  std::vector<double> line_q, line_pl, line_pu;
  std::vector<Interval> k;  // controllable sets
  std::vector<double> x, u;
  std::vector<StageCheck> checks;
};

}  // namespace twolink::detail
