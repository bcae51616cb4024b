// The methods behind Planner::plan, each filling a Result from a validated
// Problem with its own options and the planner's workspace.
#pragma once

#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>
#include <twolink/trajectory.hpp>

#include "jerk/workspace.hpp"
#include "optimal/workspace.hpp"

namespace twolink::detail {

struct PlannerWorkspace {
  TrajectoryWorkspace trajectory;
  OptimalWorkspace optimal;
  jerk::JerkWorkspace jerk;  // the jerk-limited solve of the optimal method
};

/// The paper's method. Throws InputError on invalid input.
void plan_paper(const Problem& problem, const PaperOptions& options, PlannerWorkspace& ws,
                Result& result);

/// The time-optimal method. Throws InputError on invalid input; limits that
/// admit no motion are StatusCode::infeasible.
void plan_optimal(const Problem& problem, const OptimalOptions& options, PlannerWorkspace& ws,
                  Result& result);

}  // namespace twolink::detail
