// The jerk-limited step of the optimal method: after TOPP-RA (the jerk-free
// optimum, a lower bound and the profile's arc length), the jerk-limited solver
// replaces the time law and everything derived from it.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>

#include "optimal/solution.hpp"

#include <chrono>
namespace twolink::jerk {
struct JerkWorkspace;
}

namespace twolink::detail {

/// Maxima the solver's own continuous check found per stage, to be combined
/// with the sampled ones of the finished Result.
struct JerkStageMaxima {
  Vec2 jerk = Vec2::Zero();    // [rad/s^3]
  Vec2 torque = Vec2::Zero();  // [N m]
  // A tightening round failed and the law is the one of the round before: where
  // that law exceeds a limit, the solve made no progress (not_converged), it is
  // not a plan over its limits.
  bool round_stopped = false;
  // optimal.jerk.time_limit ended the solve (the law is the last finished round's).
  bool timed_out = false;
};

/// Every solve stops once the steady clock passes `deadline`.
/// With the workspace `ws` (kept by the Planner), replaces plan.law, knot_grid, arc lengths,
/// waypoints, profile report and plan.jerk, and result.duration, knot_times, maxima and
/// knot_speed_error, by the jerk-limited solution (problem.limits.jerk must be set). Throws
/// InputError for a jerk limit too small to plan with, Infeasible when the
/// solver returns no law at all.
JerkStageMaxima solve_jerk_limited(const Problem& problem, const OptimalOptions& options,
                                   std::chrono::steady_clock::time_point deadline,
                                   jerk::JerkWorkspace& ws, OptimalSolution& plan, Result& result);

}  // namespace twolink::detail
