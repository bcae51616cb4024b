// Results planned one after another, each from rest to rest and each starting
// where the previous one ended, joined into one result: one motion (the joint
// paths placed end to end in the path parameter, the time laws end to end in
// time, a rest of its own for each dwell), the knots, knot times and profiles
// end to end, the maxima and checks of the whole. Stop corners and programs both
// plan their parts through the method seam and join them here, so every reader of
// a Result reads a joined one unchanged.
#pragma once

#include <twolink/method.hpp>
#include <twolink/problem.hpp>
#include <twolink/result.hpp>

#include <optional>
#include <string>
#include <vector>

namespace twolink::detail {

/// A joined result's details: its parts as planned, each on its own clock.
struct JoinedDetails {
  std::vector<Result> parts;
  std::vector<double> t_start;  // [s] each part's start on the joined timeline
};

/// One move of a part that holds several (moves joined by blends), on the part's clock.
struct MoveSpan {
  double t_start = 0.0;  // [s]
  double t_end = 0.0;    // [s]
  std::string binding_limit;
  std::optional<double> max_path_deviation;  // [m]
};

struct JoinPart {
  Result result;       // planned from rest to rest, with a motion
  double dwell = 0.0;  // [s] at rest after it
  /// As moves of a program: empty, the part is one move; else its moves, in order.
  std::vector<MoveSpan> moves{};
};

/// Two parts meet where the first's last joint angles and the next's first ones
/// differ by less than this after the whole turns of 2 pi are taken out: their
/// knots are one point.
inline constexpr double kJoinAngle = 1e-6;  // [rad]

/// Joins the parts into `out`. `whole` is the problem the joined result reports:
/// its arm, elbow, limits, tolerance and geometry are kept, its knots, profile and
/// speed_limit are set from the parts (the cap where every part has the same).
/// With `as_moves`, each part is a move of a program: out.moves records them.
/// Throws InputError when two parts do not meet (naming the part and the angles),
/// PositionLimitError when the joined path leaves limits.position.
void join_parts(std::vector<JoinPart> parts, Problem whole, bool as_moves, Result& out);

/// The entry with its report and profile speed taken part by part for a joined
/// result (the method's own functions read only their own details).
MethodEntry with_joined_parts(MethodEntry entry);

/// The limit a result comes nearest to: "limits.acceleration[0]", "speed_limit", ...
std::string binding_limit(const Result& result);

}  // namespace twolink::detail
