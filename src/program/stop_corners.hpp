// A path's stop corners: the corners its geometry keeps (a blend, where asked
// for, has replaced the others by a tangent-continuous curve) are where the tip
// comes to rest. The planner plans the parts between them each from rest to rest
// by the chosen method and joins them (joined.hpp).
#pragma once

#include <twolink/problem.hpp>

#include <vector>

namespace twolink::detail {

/// The problem's parts between its stop corners, in order: each with the
/// geometry between two corners (or an end), its knots, and its part of the
/// profile (which rests at the corners). Empty when the problem has no geometry
/// or its geometry no corner. Throws InputError when a part holds no profile
/// breakpoint between its corners, naming the corner.
std::vector<Problem> split_at_stop_corners(const Problem& problem);

}  // namespace twolink::detail
