// Corner blends of a geometric path: each blended corner of a chain of line and
// circle segments is replaced by the circular fillet tangent to both sides, and
// the sides are trimmed to its tangent points.
#pragma once

#include <twolink/geometric_path.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace twolink::detail {

/// How messages name a corner and a side: by default `path.corner` and
/// "the corner at the end of path.segments[k]", "path.segments[i]".
struct CornerNames {
  std::string key = "path.corner";                 // the key a message begins with
  std::function<std::string(std::size_t)> corner;  // the corner at join k
  std::function<std::string(std::size_t)> side;    // side i
};

/// `sides` (lines and circular arcs, each ending where the next starts) with
/// every corner whose rule has blend R > 0 replaced by a fillet whose tangent
/// points lie within R of the corner point. `rules`: empty, or one per join.
/// Throws InputError naming the corner and R on a blend that is negative or not
/// finite, at a corner that turns back on itself, or too large for its sides.
std::vector<Segment> blend_corners(std::vector<Segment> sides, const std::vector<CornerRule>& rules,
                                   const CornerNames& names = {});

/// Two paths' segments joined where the first ends and the second starts, the
/// corner there blended by R [m] as blend_corners does (their own corners kept as
/// they are), and the index of the fillet among the joined segments (none where
/// the two meet tangentially). The sides at the join must be lines or circular
/// arcs.
struct BlendedJoin {
  std::vector<Segment> segments;
  std::optional<std::size_t> fillet;
};
BlendedJoin blend_join(std::vector<Segment> first, const std::vector<Segment>& second, double blend,
                       const CornerNames& names);

}  // namespace twolink::detail
