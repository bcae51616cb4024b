// A work cycle: moves one after another, each with its own path, tip-speed cap
// or profile and payload, the arm at rest between two moves for a dwell, planned
// as one motion (one Result: one timeline, one set of outputs). Each move is
// planned from rest to rest by the chosen method, unless it blends into the next
// (Move::blend): the moves of a blend are planned as one path, the corner where
// they meet rounded by a fillet, and split again at the instant the tip passes
// nearest that corner. result.moves records each move's times, dwell, payload,
// binding limit and path deviation.
#pragma once

#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>

#include <optional>
#include <vector>

namespace twolink {

struct Move {
  /// The move's task: its path (knots or geometry and tolerance), speed_limit and
  /// profile; problem.arm.mb is the payload [kg] during the move. The rest of the
  /// arm, the elbow and the limits are the program's: every move has the same.
  Problem problem;
  double dwell = 0.0;  // [s] at rest after the move
  /// [m] 0: the move ends at rest. R > 0: it goes on into the next move without
  /// stopping, the corner between the two replaced by the circular fillet of
  /// `path.corner: {blend: R}`. Both moves' paths are geometric (segments or a
  /// polyline), their payloads equal; no dwell. The moves of a chain of blends
  /// are planned as one path with the lowest of their speed_limits and the
  /// strictest of their tolerances, and no speed_profile.
  double blend = 0.0;
};

struct Program {
  std::vector<Move> moves;  // at least one
};

/// A move starts where the previous one ended, to this distance.
inline constexpr double kMoveJoinTolerance = 1e-9;  // [m]

/// Throws InputError naming the first invalid move: no moves, a negative or
/// non-finite dwell or blend, a move that does not start where the previous one
/// ended, an arm (beside mb), elbow or limits that differ from the first move's,
/// or a blend after the last move, with a dwell, or between moves whose payloads
/// differ.
void validate(const Program& program);

/// Plans every move with options.method and joins them in time. Throws
/// InputError on invalid input (the message names the move); a move the limits
/// cannot plan gives its status, the message naming the move.
Result plan(const Program& program, const MethodOptions& options = {});

}  // namespace twolink
