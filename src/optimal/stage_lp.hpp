// The stage LPs of lp.hpp as the two passes of one solve use them: the backward
// pass turns each stage's rows into lines u in [pl + q x, pu + q x] once and
// keeps them per stage, and the greedy pass reads them again instead of
// rebuilding the rows and dividing by their u coefficients a second time.
#pragma once

#include "optimal/lp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

namespace twolink::detail {

// Where the lines u in [pl_k + q_k x, pu_k + q_k x] leave room for u: the gap
// f(x) = min_k (pu_k + q_k x) - max_k (pl_k + q_k x) at x, and the lines that
// attain the minimum (upper) and the maximum (lower).
struct Envelope {
  double gap;
  std::size_t upper, lower;
};
[[gnu::always_inline]] inline Envelope envelope(const double* q, const double* pl, const double* pu,
                                                std::size_t lines, double x) {
  Envelope e{0.0, 0, 0};
  double u = pu[0] + q[0] * x, l = pl[0] + q[0] * x;
  for (std::size_t k = 1; k < lines; ++k) {
    const double uk = pu[k] + q[k] * x, lk = pl[k] + q[k] * x;
    if (uk < u) {
      u = uk;
      e.upper = k;
    }
    if (lk > l) {
      l = lk;
      e.lower = k;
    }
  }
  e.gap = u - l;
  return e;
}

// envelope() at two values of x, in one pass over the lines.
[[gnu::always_inline]] inline std::array<Envelope, 2> envelopes(const double* q, const double* pl,
                                                                const double* pu, std::size_t lines,
                                                                double x0, double x1) {
  std::array<Envelope, 2> e{};
  double u0 = pu[0] + q[0] * x0, l0 = pl[0] + q[0] * x0;
  double u1 = pu[0] + q[0] * x1, l1 = pl[0] + q[0] * x1;
  for (std::size_t k = 1; k < lines; ++k) {
    const double uk0 = pu[k] + q[k] * x0, lk0 = pl[k] + q[k] * x0;
    const double uk1 = pu[k] + q[k] * x1, lk1 = pl[k] + q[k] * x1;
    if (uk0 < u0) {
      u0 = uk0;
      e[0].upper = k;
    }
    if (lk0 > l0) {
      l0 = lk0;
      e[0].lower = k;
    }
    if (uk1 < u1) {
      u1 = uk1;
      e[1].upper = k;
    }
    if (lk1 > l1) {
      l1 = lk1;
      e[1].lower = k;
    }
  }
  e[0].gap = u0 - l0;
  e[1].gap = u1 - l1;
  return e;
}

// Newton steps of the search below before it leaves the set to the pairs.
constexpr int kMaxEndSteps = 16;

// The x in [lo, hi] (finite) with f(x) >= 0: an interval, since f is concave.
// Each end is where the two lines active there cross, found by Newton's method
// on the piecewise linear f from the outside (it ends on the right pieces in a
// few steps, typically none or one): a few passes over the lines instead of
// every pair of them. The crossing is the quotient project() forms for that
// pair, so both agree. nullopt where the set is empty or the steps do not
// settle: the caller then takes every pair, as project() does, with its
// treatment of a set that closes up to round-off.
[[gnu::always_inline]] inline std::optional<Interval> search_ends(const double* q, const double* pl,
                                                                  const double* pu,
                                                                  std::size_t lines, double lo,
                                                                  double hi) {
  if (!std::isfinite(hi) || !(lo <= hi)) return std::nullopt;
  // The crossing of lower line a with upper line b: the end of the set that
  // they bound, moving from x towards the set.
  const auto end_from = [&](double x, Envelope e, bool upper_end) -> std::optional<double> {
    if (e.gap >= 0.0) return x;
    for (int step = 0; step < kMaxEndSteps; ++step) {
      const std::size_t a = e.lower, b = e.upper;
      const double den = q[a] - q[b];  // f falls (upper end) or rises (lower end) as x grows
      if (upper_end ? !(den > 0.0) : !(den < 0.0)) return std::nullopt;
      const double next = (pu[b] - pl[a]) / den;
      if (!(next >= lo && next <= hi)) return std::nullopt;
      const Envelope at = envelope(q, pl, pu, lines, next);
      if (at.gap >= 0.0 || (at.upper == b && at.lower == a)) return next;
      e = at;
    }
    return std::nullopt;
  };
  const auto [at_hi, at_lo] = envelopes(q, pl, pu, lines, hi, lo);
  const auto top = end_from(hi, at_hi, true);
  if (!top) return std::nullopt;
  const auto bottom = end_from(lo, at_lo, false);
  if (!bottom || !(*bottom <= *top)) return std::nullopt;
  return Interval{*bottom, *top};
}

// project() of a stage's `count` rows (without the target set) and the target
// row next.lo <= 2 d u + x <= next.hi, on x in [0, x_cap]. Row r's line goes to
// q[r], pl[r], pu[r]; a pure row (one that does not bound u) leaves a line that
// bounds nothing: q = 0, pl = -inf, pu = +inf.
[[gnu::always_inline]] inline Interval project_stage(const Rows& rows, int count, double x_cap,
                                                     double d, Interval next, double* q, double* pl,
                                                     double* pu) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = x_cap;
  // The rows' lines that bound u, then the target's (the pairs as project() forms them).
  std::array<double, kMaxRows> lq, lpl, lpu;
  std::size_t lines = 0;
  bool feasible = true;
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    if (pure(row, d)) {
      q[r] = 0.0;
      pl[r] = -kInf;
      pu[r] = kInf;
      feasible = narrow_by_pure_row(row, lo, hi) && feasible;
      continue;
    }
    const double inv = reciprocal(row.a);
    q[r] = lq[lines] = -row.b * inv;
    pl[r] = lpl[lines] = (row.a > 0.0 ? row.lo : row.hi) * inv;
    pu[r] = lpu[lines] = (row.a > 0.0 ? row.hi : row.lo) * inv;
    ++lines;
  }
  if (!feasible) return {kInf, -kInf};
  // The target row {2 d, 1, next.lo, next.hi}, never pure.
  const double inv = reciprocal(2.0 * d);
  lq[lines] = -inv;
  lpl[lines] = next.lo * inv;
  lpu[lines] = next.hi * inv;
  ++lines;
  if (const auto found = search_ends(lq.data(), lpl.data(), lpu.data(), lines, lo, hi))
    return *found;
  return pairwise_interval(lq.data(), lpl.data(), lpu.data(), lines, lo, hi);
}

// max_u() of the same rows and target row at x, from the lines project_stage() kept.
[[gnu::always_inline]] inline double max_u_stage(const double* q, const double* pu, int count,
                                                 double x, double next_hi, double d) {
  double u = (next_hi - x) * reciprocal(2.0 * d);  // the target row always bounds u
  for (int r = 0; r < count; ++r) u = std::min(u, pu[r] + q[r] * x);
  return u;
}

}  // namespace twolink::detail
