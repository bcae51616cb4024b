// TOPP-RA's two passes over the stages (Pham & Pham 2018): the controllable sets
// K_i backwards from rest at the end (sec. IV), then the greedy forward pass
// that takes the largest feasible sddot on every stage (sec. V).
#pragma once

#include "optimal/constraints.hpp"
#include "optimal/workspace.hpp"

#include <cstddef>
#include <optional>

namespace twolink::detail {

/// x = sdot^2 at the start (start = true) or end of the grid for the problem's
/// start_speed or end_speed (0: at rest).
double end_x(const StageConstraints& stages, bool start);

/// The controllable sets into ws.k. Returns the grid index from which no motion
/// reaches the end at rest, or nullopt.
std::optional<std::size_t> controllable_sets(const StageConstraints& stages, OptimalWorkspace& ws);

/// The greedy law into ws.x and ws.u, from rest, inside the sets ws.k.
void greedy_forward(const StageConstraints& stages, OptimalWorkspace& ws);

/// Both passes. Returns the grid index from which no motion reaches the end at
/// rest, or nullopt on success.
std::optional<std::size_t> solve(const StageConstraints& stages, OptimalWorkspace& ws);

}  // namespace twolink::detail
