#include "program/blend_moves.hpp"

#include <twolink/dynamics.hpp>

#include "check.hpp"
#include "corner_blend.hpp"
#include "path_refinement.hpp"
#include "peak_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace twolink::detail {

namespace {

std::string move_item(std::size_t k) { return "moves[" + std::to_string(k) + "]"; }

// Samples of the tip's distance from a join point across its fillet, before the
// nearest one is refined: the distance falls and rises once along a fillet.
constexpr int kFilletSamples = 64;
// Samples of each piece of the motion when a move's binding limit is named: the
// limit nearest its bound, not a maximum that is reported.
constexpr int kPieceSamples = 16;

// The knot of `planned` at the point p, from knot `from` on: fillet ends and
// joins are segment ends, so knots of every plan on the path.
std::size_t knot_at(const Result& planned, const Vec2& p, std::size_t from) {
  const auto& knots = planned.problem.knots;
  std::size_t best = from;
  for (std::size_t i = from; i < knots.size(); ++i)
    if ((knots[i] - p).squaredNorm() < (knots[best] - p).squaredNorm()) best = i;
  return best;
}

// The instant in [a, b] at which the tip is nearest p.
double nearest_instant(const Result& planned, const Vec2& p, double a, double b) {
  const auto closeness = [&](double t) { return -(planned.tip(t) - p).norm(); };
  std::size_t best = 0;
  std::array<double, kFilletSamples + 1> value{};
  for (std::size_t k = 0; k < value.size(); ++k) {
    value[k] = closeness(a + (b - a) * static_cast<double>(k) / kFilletSamples);
    if (value[k] > value[best]) best = k;
  }
  const auto t_of = [&](std::size_t k) {
    return a +
           (b - a) * static_cast<double>(std::min<std::size_t>(k, kFilletSamples)) / kFilletSamples;
  };
  const Peak peak = bracket_peak(closeness, t_of(best > 0 ? best - 1 : 0), t_of(best + 1));
  return peak.value >= value[best] ? peak.at : t_of(best);
}

// The limit nearest its bound on [t0, t1] of the planned motion, named as
// binding_limit names it.
std::string binding_limit_between(const Result& planned, double t0, double t1) {
  const Problem& p = planned.problem;
  const JointLimits& lim = p.limits;
  const std::vector<double> payloads = payloads_to_check(p);
  std::array<Vec2, 4> top{};  // velocity, acceleration, torque, jerk ratios
  top.fill(Vec2::Zero());
  double tip = 0.0;
  const auto sample = [&](double t) {
    const JointState s = planned.state(t);
    top[0] = top[0].cwiseMax(s.dphi.cwiseAbs().cwiseQuotient(lim.velocity));
    top[1] = top[1].cwiseMax(s.ddphi.cwiseAbs().cwiseQuotient(lim.acceleration));
    if (lim.torque)
      for (const double mb : payloads) {
        ArmParams arm = p.arm;
        arm.mb = mb;
        const Vec2 tau = inverse_dynamics(arm, s.phi, s.dphi, s.ddphi);
        top[2] = top[2].cwiseMax(tau.cwiseAbs().cwiseQuotient(*lim.torque));
      }
    if (lim.jerk) top[3] = top[3].cwiseMax(s.dddphi.cwiseAbs().cwiseQuotient(*lim.jerk));
    if (p.speed_limit)
      tip = std::max(tip, tip_velocity(p.arm, s.phi, s.dphi).norm() / *p.speed_limit);
  };
  const auto breaks = planned.motion.breaks();
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = std::max(breaks[i], t0), b = std::min(breaks[i + 1], t1);
    if (!(b > a)) continue;
    for (int q = 0; q <= kPieceSamples; ++q) sample(a + (b - a) * q / kPieceSamples);
  }
  const LimitKind kinds[] = {LimitKind::velocity, LimitKind::acceleration, LimitKind::torque,
                             LimitKind::jerk};
  std::string name;
  double best = -1.0;
  for (std::size_t k = 0; k < 4; ++k)
    for (int j = 0; j < 2; ++j)
      if (top[k][j] > best) {
        best = top[k][j];
        name = std::string(config_key(kinds[k])) + "[" + std::to_string(j) + "]";
      }
  if (p.speed_limit && tip > best) name = std::string(config_key(LimitKind::speed_limit));
  return name;
}

}  // namespace

BlendedMoves blended_moves(const Program& program, std::size_t first, std::size_t last) {
  BlendedMoves out;
  out.problem = program.moves[first].problem;
  Problem& p = out.problem;
  std::vector<Segment> segments;
  std::vector<std::size_t> side_move;  // the move of each joined segment
  for (std::size_t k = first; k <= last; ++k) {
    const Problem& m = program.moves[k].problem;
    const std::string item = move_item(k);
    const std::string pair =
        k < last ? item + " and " + move_item(k + 1) : move_item(k - 1) + " and " + item;
    if (!m.geometry)
      throw InputError(item + (k < last ? ".blend" : "") + ": a blend joins " + pair +
                       " by a fillet, which needs both paths as segments or a polyline; " + item +
                       " has splined knots (give it as path.polyline or path.segments)");
    if (m.profile || m.arc_length_profile)
      throw InputError(item + ".speed_profile: the moves of a blend (" + pair +
                       ") are planned as one path, which takes no speed_profile of a move");
    if (m.speed_limit)
      p.speed_limit = std::min(p.speed_limit.value_or(*m.speed_limit), *m.speed_limit);
    if (m.tolerance) p.tolerance = std::min(p.tolerance.value_or(*m.tolerance), *m.tolerance);
    const auto& own = m.geometry->segments();
    side_move.insert(side_move.end(), own.size(), k);
    if (k == first) {
      segments = own;
      continue;
    }
    const Vec2 join = program.moves[k - 1].problem.knots.back();
    out.joins.push_back(join);
    CornerNames names;
    names.key = move_item(k - 1) + ".blend";
    names.corner = [&, k](std::size_t) {
      return "the join of " + move_item(k - 1) + " and " + move_item(k);
    };
    names.side = [&](std::size_t i) {
      const std::size_t mv = side_move[std::min(i, side_move.size() - 1)];
      return move_item(mv) + "'s path";
    };
    const double r = program.moves[k - 1].blend;
    BlendedJoin joined = blend_join(std::move(segments), own, r, names);
    segments = std::move(joined.segments);
    if (joined.fillet) {
      const Segment& f = segments[*joined.fillet];
      out.fillets.push_back({f.from, f.to});
      side_move.insert(side_move.begin() + static_cast<std::ptrdiff_t>(*joined.fillet), k - 1);
    } else {
      out.fillets.push_back({join, join});
    }
  }
  p.geometry = GeometricPath::from_pieces(std::move(segments));
  p.knots = p.geometry->knots();
  p.profile.reset();
  p.arc_length_profile.reset();
  p.end_speed = 0.0;
  return out;
}

std::vector<MoveSpan> split_blended(const BlendedMoves& blended, const Result& planned) {
  std::vector<double> bounds{0.0};
  std::size_t from = 0;
  for (std::size_t j = 0; j < blended.joins.size(); ++j) {
    const std::size_t in = knot_at(planned, blended.fillets[j][0], from);
    const std::size_t out = knot_at(planned, blended.fillets[j][1], in);
    const double t_in = planned.knot_times[in], t_out = planned.knot_times[out];
    bounds.push_back(nearest_instant(planned, blended.joins[j], t_in, t_out));
    from = out;
  }
  bounds.push_back(planned.duration);
  // Each knot interval's deviation, given to every move whose span it meets.
  std::vector<double> interval;
  if (planned.problem.geometry)
    for (std::size_t i = 0; i + 1 < planned.knot_times.size(); ++i)
      interval.push_back(interval_deviation(planned, *planned.problem.geometry, i));
  std::vector<MoveSpan> spans;
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    MoveSpan s{bounds[k], bounds[k + 1], binding_limit_between(planned, bounds[k], bounds[k + 1]),
               std::nullopt};
    for (std::size_t i = 0; i < interval.size(); ++i)
      if (planned.knot_times[i] < s.t_end && planned.knot_times[i + 1] > s.t_start)
        s.max_path_deviation = std::max(s.max_path_deviation.value_or(0.0), interval[i]);
    spans.push_back(s);
  }
  return spans;
}

}  // namespace twolink::detail
