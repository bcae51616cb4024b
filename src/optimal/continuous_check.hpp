// The result between grid points: the continuous maxima of every stage against
// the limits and the profile, the local tightening where they are exceeded, and
// which stages a binding acceleration or torque limit marks for refinement.
#pragma once

#include "optimal/constraints.hpp"
#include "optimal/workspace.hpp"

#include <cstddef>

namespace twolink::detail {

/// The continuous maxima of stage i of the law in ws.x, ws.u (with torque
/// limits, once check() has made the stage midpoints).
StageCheck check_stage(const StageConstraints& stages, const OptimalWorkspace& ws, std::size_t i);

/// Every stage's check into ws.checks; returns the largest joint-limit ratio.
double check(const StageConstraints& stages, OptimalWorkspace& ws);

/// Tightens every stage whose continuous maxima exceed a joint limit by more
/// than kOptimalRefineThreshold or the profile by kProfileRefineExcess;
/// returns whether any was.
bool tighten(std::size_t stage_count, OptimalWorkspace& ws);

/// Whether an acceleration or torque row of stage i holds with equality at the
/// solution: there the optimal sddot changes along the stage, and a constant
/// one loses time in proportion to the stage length.
bool acceleration_bound(const StageConstraints& stages, const OptimalWorkspace& ws, std::size_t i);

}  // namespace twolink::detail
