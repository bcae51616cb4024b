// The built-in methods behind the method table (method.hpp): each one's
// workspace, plan entry and table entry. A method fills a Result from a
// validated Problem with its own options.
#pragma once

#include <twolink/method.hpp>
#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/trajectory.hpp>

#include "jerk/workspace.hpp"
#include "optimal/workspace.hpp"
#include "paper/knot_angles.hpp"

namespace twolink::detail {

struct PaperWorkspace : MethodWorkspace {
  TrajectoryWorkspace trajectory;
  SpeedFitWorkspace speed_fit;
  KnotAngleCache knot_angles;
  std::vector<double> knot_times;  // [s] the initial, evenly spaced ones
};

struct OptimalMethodWorkspace : MethodWorkspace {
  OptimalWorkspace optimal;
  jerk::JerkWorkspace jerk;  // the jerk-limited solve of the optimal method
};

/// The paper's method. Throws InputError on invalid input.
void plan_paper(const Problem& problem, const PaperOptions& options, PaperWorkspace& ws,
                Result& result);

/// The time-optimal method. Throws InputError on invalid input; limits that
/// admit no motion are StatusCode::infeasible.
void plan_optimal(const Problem& problem, const OptimalOptions& options, OptimalMethodWorkspace& ws,
                  Result& result);

/// The time-optimal method's joint path phi(s) through the knots alone
/// (MethodEntry::plan_path): the time law is a placeholder, s for t.
void plan_optimal_path(const Problem& problem, Result& result);

/// The table entries of the built-in methods (src/paper/entry.cpp, src/optimal/entry.cpp).
MethodEntry paper_method_entry();
MethodEntry optimal_method_entry();

}  // namespace twolink::detail
