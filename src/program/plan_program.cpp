#include <twolink/planner.hpp>
#include <twolink/program.hpp>

#include "cell/clearance_check.hpp"
#include "check.hpp"
#include "position_limits.hpp"
#include "program/blend_moves.hpp"
#include "program/joined.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace twolink {

using detail::num;

namespace {

std::string move_item(std::size_t k) { return "moves[" + std::to_string(k) + "]"; }

bool same_arm_but_payload(const ArmParams& a, const ArmParams& b) {
  // Every field but mb; NaN (unset) equals NaN here.
  constexpr double ArmParams::*kFields[] = {
      &ArmParams::l1, &ArmParams::l2, &ArmParams::lc1, &ArmParams::lc2, &ArmParams::m1,
      &ArmParams::m2, &ArmParams::ma, &ArmParams::I1,  &ArmParams::I2,  &ArmParams::g};
  for (const auto field : kFields)
    if (!(a.*field == b.*field || (std::isnan(a.*field) && std::isnan(b.*field)))) return false;
  return true;
}

bool same_limits(const JointLimits& a, const JointLimits& b) {
  const auto same_vec = [](const Vec2& u, const Vec2& v) {
    return ((u.array() == v.array()) || (u.array().isNaN() && v.array().isNaN())).all();
  };
  const auto same_opt = [&](const std::optional<Vec2>& u, const std::optional<Vec2>& v) {
    return u.has_value() == v.has_value() && (!u || same_vec(*u, *v));
  };
  const bool position = a.position.has_value() == b.position.has_value() &&
                        (!a.position || (same_vec((*a.position)[0], (*b.position)[0]) &&
                                         same_vec((*a.position)[1], (*b.position)[1])));
  return same_vec(a.velocity, b.velocity) && same_vec(a.acceleration, b.acceleration) &&
         same_opt(a.torque, b.torque) && same_opt(a.jerk, b.jerk) && position;
}

std::string payload_text(const Problem& p) {
  if (p.payload_range)
    return "[" + num(p.payload_range->lightest) + ", " + num(p.payload_range->heaviest) + "] kg";
  return num(p.arm.mb) + " kg";
}

bool same_payload(const Problem& a, const Problem& b) {
  if (a.payload_range.has_value() != b.payload_range.has_value()) return false;
  if (a.payload_range && (a.payload_range->lightest != b.payload_range->lightest ||
                          a.payload_range->heaviest != b.payload_range->heaviest))
    return false;
  return a.arm.mb == b.arm.mb;
}

// Plans every move on one elbow branch and joins them; the moves of a chain of
// blends are planned as one path and split again. `chosen`: the branch is
// elbow: auto's try, so a move that does not keep cell.clearance on it throws
// ClearanceError naming the move (the other branch is tried).
Result plan_moves(const Program& program, const MethodOptions& options, Elbow elbow,
                  bool chosen = false) {
  std::vector<detail::JoinPart> parts;
  double clock = 0.0;  // [s] program time: the moving obstacles' clock
  for (std::size_t k = 0; k < program.moves.size();) {
    std::size_t last = k;
    while (program.moves[last].blend > 0.0) ++last;  // validate: never the last move
    std::optional<detail::BlendedMoves> blended;
    if (last > k) blended = detail::blended_moves(program, k, last);
    Problem p = blended ? blended->problem : program.moves[k].problem;
    p.elbow = elbow;
    p.cell_time = clock;
    const std::string item = last > k ? move_item(k) + " to " + move_item(last) : move_item(k);
    Result r;
    try {
      r = chosen ? detail::plan_keeping_clearance_errors(p, options) : plan(p, options);
    } catch (const detail::PositionLimitError& e) {
      throw detail::PositionLimitError(item + ": " + e.what());
    } catch (const detail::ClearanceError& e) {
      throw detail::ClearanceError(item + ": " + e.what());
    } catch (const InputError& e) {
      throw InputError(item + ": " + e.what());
    }
    if (!r.has_motion()) {
      r.status.message = (last > k ? "moves " + std::to_string(k) + " to " + std::to_string(last)
                                   : "move " + std::to_string(k)) +
                         ": " + r.status.message;
      return r;
    }
    clock += r.duration + program.moves[last].dwell;
    std::vector<detail::MoveSpan> spans;
    if (blended) spans = detail::split_blended(*blended, r);
    parts.push_back({std::move(r), program.moves[last].dwell, std::move(spans)});
    k = last + 1;
  }
  Problem whole = program.moves.front().problem;
  whole.elbow = elbow;
  whole.geometry.reset();  // each move has its own
  Result out;
  detail::join_parts(std::move(parts), std::move(whole), true, out);
  detail::finish_clearance_status(out);  // over the program's timeline
  return out;
}

}  // namespace

void validate(const Program& program) {
  if (program.moves.empty()) throw InputError("moves: needs at least one move");
  const Problem& first = program.moves.front().problem;
  for (std::size_t k = 0; k < program.moves.size(); ++k) {
    const Move& m = program.moves[k];
    const std::string item = move_item(k);
    if (!std::isfinite(m.dwell) || m.dwell < 0.0)
      throw InputError(item + ".dwell must be a finite number of seconds >= 0, got " +
                       num(m.dwell));
    if (m.problem.knots.empty()) throw InputError(item + ".path has no points");
    if (!std::isfinite(m.blend) || m.blend < 0.0)
      throw InputError(item + ".blend must be a finite distance in m >= 0, got " + num(m.blend));
    if (m.blend > 0.0) {
      if (k + 1 == program.moves.size())
        throw InputError(item + ".blend: the last move has no next move to blend into");
      if (m.dwell > 0.0)
        throw InputError(item + ": blend and dwell exclude each other (dwell " + num(m.dwell) +
                         " s): a blended move goes on into the next without stopping");
      const Problem& next = program.moves[k + 1].problem;
      if (!same_payload(m.problem, next))
        throw InputError(item + ".blend: " + item + " carries a payload of " +
                         payload_text(m.problem) + " and " + move_item(k + 1) + " one of " +
                         payload_text(next) +
                         ": the tip does not stop between blended moves, so the payload cannot "
                         "change there (give both the same payload, or leave out the blend)");
    }
    if (!same_arm_but_payload(m.problem.arm, first.arm))
      throw InputError(item + ": the arm differs from the first move's beyond its payload (mb)");
    if (m.problem.elbow != first.elbow)
      throw InputError(item + ": the elbow differs from the first move's");
    if (!same_limits(m.problem.limits, first.limits))
      throw InputError(item + ": the limits differ from the first move's");
    if (k == 0) continue;
    const Vec2& end = program.moves[k - 1].problem.knots.back();
    const Vec2& start = m.problem.knots.front();
    const double gap = (start - end).norm();
    if (!(gap <= kMoveJoinTolerance))
      throw InputError(
          item + ".path starts at (y=" + num(start[0]) + ", z=" + num(start[1]) + "), " + num(gap) +
          " m from where " + move_item(k - 1) + " ends (y=" + num(end[0]) + ", z=" + num(end[1]) +
          "): a move starts where the previous one ended (to " + num(kMoveJoinTolerance) + " m)");
  }
}

Result plan(const Program& program, const MethodOptions& options) {
  validate(program);
  const Elbow elbow = program.moves.front().problem.elbow;
  if (elbow != Elbow::automatic) return plan_moves(program, options, elbow);
  // One branch for the whole cycle: a change of branch between two moves would
  // make the joint angles jump. Positive unless only negative keeps the position
  // limits and the clearance of every move.
  struct Hit {
    std::string what;
    bool position = false;  // limits.position (else cell.clearance)
  };
  Hit positive;
  try {
    return plan_moves(program, options, Elbow::positive, true);
  } catch (const detail::PositionLimitError& e) {
    positive = {e.what(), true};
  } catch (const detail::ClearanceError& e) {
    positive = {e.what(), false};
  }
  Hit negative;
  try {
    Result r = plan_moves(program, options, Elbow::negative, true);
    r.elbow_choice = "elbow: auto took the negative branch: the positive one " +
                     std::string(positive.position ? "leaves limits.position: "
                                                   : "does not keep cell.clearance: ") +
                     positive.what;
    return r;
  } catch (const detail::PositionLimitError& e) {
    negative = {e.what(), true};
  } catch (const detail::ClearanceError& e) {
    negative = {e.what(), false};
  }
  if (positive.position && negative.position)
    throw InputError(
        "elbow: auto: neither branch keeps every move within limits.position; positive: " +
        positive.what + "; negative: " + negative.what);
  Result r;
  r.method = options.method;
  r.options = options;
  r.problem = program.moves.front().problem;
  r.status = {StatusCode::infeasible,
              "elbow: auto: neither branch keeps cell.clearance and limits.position in every "
              "move; positive: " +
                  positive.what + "; negative: " + negative.what};
  return r;
}

}  // namespace twolink
