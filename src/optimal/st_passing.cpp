// Laws that slow down without stopping (st_legs.hpp, LegBuilder::passing_behind):
// a leg capped at a constant speed up to the point it must pass late, so that
// it passes behind an obstacle instead of stopping and waiting for it.
#include "optimal/st_legs.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace twolink::detail {

namespace {

// Bisection steps of the cap: x is found to 2^-60 of its range.
constexpr int kCapSteps = 60;
// Delays (doubling) tried for a leg that slows down to pass behind an obstacle.
constexpr int kMostPassings = 12;
// A passing law's delay is found to this.
constexpr double kDelayResolution = 1e-4;  // [s]
// A stage's rows hold to this, relative to the size of their terms (the greedy
// pass meets its bounds to round-off).
constexpr double kRowSlack = 1e-9;

// [s] from grid point `from` to `to` of `x` (given from `first` on), each x capped at `cap`.
double capped_time(const StageConstraints& stages, const std::vector<double>& x, std::size_t first,
                   std::size_t to, double cap) {
  double t = 0.0;
  for (std::size_t i = first; i < to; ++i) {
    const double speed =
        std::sqrt(std::min(x[i - first], cap)) + std::sqrt(std::min(x[i + 1 - first], cap));
    if (!(speed > 0.0)) return HUGE_VAL;
    t += 2.0 * stages.step(i) / speed;
  }
  return t;
}

bool rows_hold(const Rows& rows, int count, double u, double x) {
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    const double v = row.a * u + row.b * x;
    const double slack = kRowSlack * std::max({1.0, std::abs(row.a * u), std::abs(row.b * x)});
    if (v < row.lo - slack || v > row.hi + slack) return false;
  }
  return true;
}

}  // namespace

std::optional<Leg> LegBuilder::passing_behind(const Leg& law, std::size_t h, double t_min) {
  const std::size_t first = law.first, last = law.last;
  if (h <= first || h > last || law.t[h - first] >= t_min) return std::nullopt;
  // The time to h falls as the cap rises: the largest cap still late enough.
  double late = 0.0, early = 0.0;
  for (std::size_t i = first; i <= h; ++i) early = std::max(early, law.x[i - first]);
  for (int k = 0; k < kCapSteps; ++k) {
    const double mid = 0.5 * (late + early);
    (capped_time(stages_, law.x, first, h, mid) >= t_min ? late : early) = mid;
  }
  const double cap = late;
  if (!(cap > 0.0)) return std::nullopt;
  Leg out;
  out.first = first;
  out.last = last;
  out.x = law.x;
  out.u.resize(law.u.size());
  out.t.assign(law.t.size(), 0.0);
  for (std::size_t i = first; i <= h; ++i) out.x[i - first] = std::min(law.x[i - first], cap);
  // On from h: the greedy pass from the cap until it is back on `law`.
  Rows rows{};
  for (std::size_t i = h; i < last; ++i) {
    const std::size_t j = i - first;
    if (out.x[j] >= law.x[j]) break;  // back on law, which it follows from here
    const Interval next = target(last, i + 1);
    const int count = stages_.rows(i, next, rows);
    const double d = stages_.step(i);
    out.x[j + 1] =
        std::min({out.x[j] + 2.0 * d * max_u(rows, count, out.x[j], d), law.x[j + 1], next.hi});
  }
  // Every stage within its rows (the cruise needs u = 0 at the cap), and times.
  for (std::size_t i = first; i < last; ++i) {
    const std::size_t j = i - first;
    const double d = stages_.step(i);
    out.u[j] = (out.x[j + 1] - out.x[j]) / (2.0 * d);
    const int count = stages_.rows(i, target(last, i + 1), rows);
    if (!rows_hold(rows, count, out.u[j], out.x[j])) return std::nullopt;
    const double speed = std::sqrt(out.x[j]) + std::sqrt(out.x[j + 1]);
    if (!(speed > 0.0)) return std::nullopt;
    out.t[j + 1] = out.t[j] + 2.0 * d / speed;
  }
  for (double x : out.x) out.top_speed = std::max(out.top_speed, std::sqrt(x));
  return out;
}

std::optional<Leg> pass_behind_slowed(LegBuilder& legs, const Leg& leg,
                                      const StageConstraints& stages, double depart, double beat,
                                      const MovingClearance& c, int& checks, int most_checks,
                                      const std::function<void(const StHit&)>& on_hit) {
  ++checks;
  const auto hit = check_leg(leg, stages, depart, c);
  if (!hit) return std::nullopt;
  on_hit(*hit);
  std::size_t h = leg.first;
  while (h + 1 <= leg.last && stages.grid(h + 1).s <= hit->s) ++h;
  if (h <= leg.first) return std::nullopt;
  const double base = leg.t[h - leg.first];
  // The law passing grid point h `delay` later than the leg, and whether it is clear.
  const auto clear_law = [&](double delay) -> std::pair<std::optional<Leg>, bool> {
    auto law = legs.passing_behind(leg, h, base + delay);
    if (!law || depart + law->duration() >= beat) return {std::nullopt, false};
    ++checks;
    const auto again = check_leg(*law, stages, depart, c);
    if (again) on_hit(*again);
    return {std::move(law), !again};
  };
  double too_close = 0.0;
  double delay = std::max(blocked_until(hit->s, hit->t, c) - hit->t, kDelayResolution);
  std::optional<Leg> best;
  for (int k = 0; k < kMostPassings && checks <= most_checks; ++k, delay *= 2.0) {
    auto [law, clear] = clear_law(delay);
    if (!law) return std::nullopt;  // slower than waiting, or it cannot cruise
    if (clear) {
      best = std::move(law);
      break;
    }
    too_close = delay;
  }
  if (!best) return std::nullopt;
  while (delay - too_close > kDelayResolution && checks <= most_checks) {
    const double mid = 0.5 * (too_close + delay);
    auto [law, clear] = clear_law(mid);
    if (law && clear) {
      best = std::move(law);
      delay = mid;
    } else {
      too_close = mid;
    }
  }
  return best;
}

}  // namespace twolink::detail
