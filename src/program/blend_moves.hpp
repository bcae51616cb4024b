// Moves joined by blends (Move::blend): planned as one path, the corner where
// two moves meet rounded by the fillet of `path.corner: {blend: R}`, and split
// again into the moves' records at the instant the tip passes nearest that corner.
#pragma once

#include <twolink/program.hpp>

#include "program/joined.hpp"

#include <cstddef>
#include <vector>

namespace twolink::detail {

/// Moves first..last of a program (each but the last blending into the next) as
/// one problem: their paths' segments end to end with a fillet at every join, the
/// arm and payload of the first, the lowest of their speed_limits and the
/// strictest of their tolerances. `fillets` [first tangent point, last] per join
/// (both the join point where the moves meet tangentially).
struct BlendedMoves {
  Problem problem;
  std::vector<std::array<Vec2, 2>> fillets;
  std::vector<Vec2> joins;  // [m] where each move ends and the next starts
};

/// Throws InputError naming the moves when a path is not geometric (segments or
/// a polyline), a move has a speed_profile, or a fillet does not fit.
BlendedMoves blended_moves(const Program& program, std::size_t first, std::size_t last);

/// The moves' spans on the plan of blended.problem: each boundary at the instant
/// the tip is nearest the join point within its fillet, each move's binding limit
/// and path deviation over its own span.
std::vector<MoveSpan> split_blended(const BlendedMoves& blended, const Result& planned);

}  // namespace twolink::detail
