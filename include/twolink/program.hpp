// A work cycle: moves one after another, each with its own path, tip-speed cap
// or profile and payload, the arm at rest between two moves for a dwell, planned
// as one motion (one Result: one timeline, one set of outputs). Each move is
// planned from rest to rest by the chosen method; result.moves records each
// move's times, dwell, payload, binding limit and path deviation.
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
};

struct Program {
  std::vector<Move> moves;  // at least one
};

/// A move starts where the previous one ended, to this distance.
inline constexpr double kMoveJoinTolerance = 1e-9;  // [m]

/// Throws InputError naming the first invalid move: no moves, a negative or
/// non-finite dwell, a move that does not start where the previous one ended, or
/// an arm (beside mb), elbow or limits that differ from the first move's.
void validate(const Program& program);

/// Plans every move with options.method and joins them in time. Throws
/// InputError on invalid input (the message names the move); a move the limits
/// cannot plan gives its status, the message naming the move.
Result plan(const Program& program, const MethodOptions& options = {});

}  // namespace twolink
