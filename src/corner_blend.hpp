// Corner blends of a geometric path: each blended corner of a chain of line and
// circle segments is replaced by the circular fillet tangent to both sides, and
// the sides are trimmed to its tangent points.
#pragma once

#include <twolink/geometric_path.hpp>

#include <vector>

namespace twolink::detail {

/// `sides` (lines and circular arcs, each ending where the next starts) with
/// every corner whose rule has blend R > 0 replaced by a fillet whose tangent
/// points lie within R of the corner point. `rules`: empty, or one per join.
/// Throws InputError naming the corner and R on a blend that is negative or not
/// finite, at a corner that turns back on itself, or too large for its sides.
std::vector<Segment> blend_corners(std::vector<Segment> sides,
                                   const std::vector<CornerRule>& rules);

}  // namespace twolink::detail
