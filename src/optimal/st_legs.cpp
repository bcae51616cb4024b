#include "optimal/st_legs.hpp"

#include "optimal/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twolink::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Two sets of x = sdot^2 [m^2/s^2] this close (relative) are one: the braking
// sets then equal the controllable sets from there down.
constexpr double kSameSet = 1e-12;
// A rest window's search steps at least this far past a time found too close,
// so that it ends on every input (a gap in a window shorter than this is lost).
constexpr double kWindowStep = 1e-4;  // [s]
// The horizon of a rest window's search when nothing settles.
constexpr double kLongestHorizon = 3600.0;  // [s]

bool same(const Interval& a, const Interval& b) {
  const auto near = [](double p, double q) {
    return std::abs(p - q) <= kSameSet * std::max(1.0, std::abs(q));
  };
  return near(a.lo, b.lo) && near(a.hi, b.hi);
}

}  // namespace

LegBuilder::LegBuilder(const StageConstraints& stages, const OptimalWorkspace& ws)
    : stages_(stages), ws_(ws), braking_(stages.stages() + 1) {}

double LegBuilder::start_cap(std::size_t i) const {
  // As the controllable sets: a start speed sampled from a plan may sit on its cap.
  return i == 0 ? std::max(stages_.cap(0), end_x(stages_, true)) : stages_.cap(i);
}

bool LegBuilder::can_rest(std::size_t k) const {
  const std::size_t n = stages_.stages();
  if (k == 0 || k >= n || !(ws_.k[k].lo <= kSetSlack)) return false;
  Rows rows{};
  const int count = stages_.rows(k, ws_.k[k + 1], rows);
  // Every row but the last (the next set) at u = 0, x = 0: gravity within the torque limits.
  for (int r = 0; r + 1 < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    if (row.lo > kSetSlack || row.hi < -kSetSlack) return false;
  }
  return true;
}

const LegBuilder::Braking& LegBuilder::braking(std::size_t stop, std::size_t down_to) {
  auto& slot = braking_[stop];
  if (!slot) {
    slot = Braking{};
    slot->ok = can_rest(stop);
    slot->from = stop;
    slot->reversed = {{0.0, 0.0}};
  }
  Braking& b = *slot;
  // Backwards from rest at the stop, only as far as a leg needs (a braking
  // from full speed can span much of the path) and until the sets are the
  // method's own.
  Rows rows{};
  while (b.ok && !b.merged && b.from > down_to) {
    const std::size_t i = b.from - 1;
    const int count = stages_.rows(i, b.reversed.back(), rows);
    const Interval k = project(rows, count, start_cap(i), stages_.step(i));
    if (!(k.lo <= k.hi) || !std::isfinite(k.hi)) {
      b.blocked = true;  // no state at i or before stops at `stop`
      break;
    }
    if (same(k, ws_.k[i])) {
      b.merged = true;
      break;
    }
    b.reversed.push_back(k);
    b.from = i;
  }
  return b;
}

Interval LegBuilder::target(std::size_t last, std::size_t i) {
  if (last >= stages_.stages()) return ws_.k[i];
  const Braking& b = braking(last, i);
  return i >= b.from ? b.reversed[last - i] : ws_.k[i];
}

std::optional<Leg> LegBuilder::leg(std::size_t first, std::size_t last) {
  const std::size_t n = stages_.stages();
  if (first >= last || last > n) return std::nullopt;
  const Braking* b = last < n ? &braking(last, first) : nullptr;
  if (b && (!b->ok || (b->blocked && first < b->from))) return std::nullopt;
  const auto target = [&](std::size_t i) {
    return b && i >= b->from ? b->reversed[last - i] : ws_.k[i];
  };
  const double x0 = first == 0 ? end_x(stages_, true) : 0.0;
  const Interval k0 = target(first);
  if (x0 < k0.lo - kSetSlack || x0 > k0.hi * (1.0 + kSameSet) + kSetSlack) return std::nullopt;
  Leg leg;
  leg.first = first;
  leg.last = last;
  leg.x.resize(last - first + 1);
  leg.u.resize(last - first);
  leg.t.assign(last - first + 1, 0.0);
  leg.x[0] = std::clamp(x0, k0.lo, k0.hi);
  Rows rows{};
  bool merged = false;  // on the free law, which the greedy pass then repeats
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t j = i - first;
    if (!merged && leg.x[j] >= ws_.x[i]) {
      merged = true;
      leg.x[j] = ws_.x[i];
    }
    const bool free_next = !b || i + 1 < b->from;
    if (merged && free_next) {
      leg.x[j + 1] = ws_.x[i + 1];
      leg.u[j] = ws_.u[i];
    } else {
      merged = false;
      const Interval next = target(i + 1);
      const int count = stages_.rows(i, next, rows);
      const double d = stages_.step(i);
      const double u = max_u(rows, count, leg.x[j], d);
      leg.x[j + 1] = std::clamp(leg.x[j] + 2.0 * d * u, next.lo, next.hi);
      leg.u[j] = (leg.x[j + 1] - leg.x[j]) / (2.0 * d);
    }
    const double speed = std::sqrt(leg.x[j]) + std::sqrt(leg.x[j + 1]);
    if (!(speed > 0.0)) return std::nullopt;
    leg.t[j + 1] = leg.t[j] + 2.0 * stages_.step(i) / speed;
  }
  if (!std::isfinite(leg.t.back())) return std::nullopt;
  for (double x : leg.x) leg.top_speed = std::max(leg.top_speed, std::sqrt(x));
  return leg;
}

double leg_s(const Leg& leg, const StageConstraints& stages, double since, std::size_t& stage) {
  // A short walk forward, or a binary search for a jump.
  for (int k = 0; k < 4 && stage + 1 < leg.last && leg.t[stage + 1 - leg.first] <= since; ++k)
    ++stage;
  if (stage + 1 < leg.last && leg.t[stage + 1 - leg.first] <= since) {
    const auto it = std::upper_bound(leg.t.begin() + static_cast<std::ptrdiff_t>(stage - leg.first),
                                     leg.t.end() - 1, since);
    stage = leg.first + static_cast<std::size_t>(it - leg.t.begin()) - 1;
  }
  const std::size_t k = stage - leg.first;
  const double tau = std::max(0.0, since - leg.t[k]);
  const double s0 = stages.grid(stage).s;
  const double s = s0 + (std::sqrt(leg.x[k]) + 0.5 * leg.u[k] * tau) * tau;
  return std::clamp(s, s0, stages.grid(stage + 1).s);
}

std::optional<StHit> check_leg(const Leg& leg, const StageConstraints& stages, double depart,
                               const MovingClearance& c) {
  const double end = leg.duration();
  std::size_t stage = leg.first;
  double since = 0.0;
  for (;;) {
    const double s = leg_s(leg, stages, since, stage);
    const StDistance d = c.at(s, depart + since);
    const double gap = d.distance - c.required;
    if (!(gap >= 2.0 * kStClearanceMargin)) return StHit{depart + since, s, d};
    if (since >= end) return std::nullopt;
    // Clear (above the required distance plus the margin) for as long as the
    // distance cannot fall by the gap less the margin: at the obstacles' speed
    // plus the arm's, from the largest sdot of the stages the step covers.
    const double room = gap - kStClearanceMargin;
    std::size_t j = stage;
    double v = std::sqrt(std::max(leg.x[j - leg.first], leg.x[j + 1 - leg.first]));
    double step = 0.0;
    for (;;) {
      const double rate = c.rate_t + c.rate_s * v;
      step = rate > 0.0 ? room / rate : end;
      if (j + 1 >= leg.last || leg.t[j + 1 - leg.first] >= since + step) break;
      ++j;
      v = std::max(v, std::sqrt(leg.x[j + 1 - leg.first]));
    }
    since = std::min(end, since + step);
  }
}

double blocked_until(double s, double t, const MovingClearance& c) {
  const double horizon = std::isfinite(c.settle) ? std::max(0.0, c.settle) : kLongestHorizon;
  for (;;) {
    const double gap = c.at(s, t).distance - c.required;
    if (gap >= 2.0 * kStClearanceMargin) return t;
    if (t >= horizon || !(c.rate_t > 0.0)) return kInf;
    t = std::min(horizon, t + std::max((2.0 * kStClearanceMargin - gap) / c.rate_t, kWindowStep));
  }
}

std::vector<Window> rest_windows(double s, const MovingClearance& c) {
  std::vector<Window> out;
  const double horizon = std::isfinite(c.settle) ? std::max(0.0, c.settle) : kLongestHorizon;
  bool open = false;
  double start = 0.0;
  for (double t = 0.0;;) {
    const double gap = c.at(s, t).distance - c.required;
    const bool clear = gap >= 2.0 * kStClearanceMargin;
    if (t >= horizon || !(c.rate_t > 0.0)) {  // nothing moves from here on
      if (clear)
        out.push_back({open ? start : t, kInf});
      else if (open)
        out.push_back({start, t});
      return out;
    }
    double next = 0.0;
    if (clear) {
      if (!open) start = t;
      open = true;
      next = t + (gap - kStClearanceMargin) / c.rate_t;
    } else {
      if (open) out.push_back({start, t});
      open = false;
      next = t + std::max((2.0 * kStClearanceMargin - gap) / c.rate_t, kWindowStep);
    }
    t = std::min(next, horizon);
  }
}

double arm_rate_s(const StageConstraints& stages) {
  // The grid's largest slope, widened for the path between grid points (the
  // method's stages turn a joint by milliradians, so the slope changes little).
  constexpr double kBetweenPoints = 1.25;
  const ArmParams& arm = stages.problem().arm;
  double rate = 0.0;
  for (std::size_t k = 0; k <= stages.stages(); ++k) {
    // Link 2's points move affinely in their distance from the elbow, so the
    // fastest point of the arm is the elbow or the tip.
    const PathPoint& p = stages.grid(k);
    rate = std::max({rate, arm.l1 * std::abs(p.d1[0]), p.w});
  }
  return kBetweenPoints * rate;
}

}  // namespace twolink::detail
