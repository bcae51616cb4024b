// The two-variable LP of one TOPP-RA stage, in u = sddot and x = sdot^2 at the
// stage's start: rows lo <= a u + b x <= hi. project() is the set of x for which
// some u is feasible (the backward pass), max_u() the largest feasible u at a
// given x (the greedy forward pass).
//
// Defined here, inline: the reachability passes are compiled once per
// instruction set (TWOLINK_HOT_PATH) and these loops are their inner work, so
// they are compiled into each of them rather than called across files.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace twolink::detail {

// lo <= a u + b x <= hi: one linear constraint of a stage.
struct Row {
  double a, b, lo, hi;
};
// Per joint: acceleration, torque at the two ends of a payload range, each at
// both ends of the stage; then the target set.
constexpr int kMaxRows = 13;
using Rows = std::array<Row, kMaxRows>;

// The feasible x = sdot^2 [m^2/s^2] of one grid point; empty when lo > hi.
struct Interval {
  double lo, hi;
};

// A row whose u coefficient is this small relative to |b| * stage length bounds x alone.
constexpr double kPureRow = 1e-12;
// Round-off allowed when an interval of feasible x (= sdot^2) [m^2/s^2] closes up.
constexpr double kSetSlack = 1e-12;

// A row whose u term is negligible over a stage of length d bounds x alone.
inline bool pure(const Row& row, double d) {
  return std::abs(row.a) <= kPureRow * std::abs(row.b) * d;
}

// 1 / a for a row's u coefficient a != 0, but huge where 1 / a overflows (a
// subnormal a): there inf would turn a zero b into NaN.
inline double reciprocal(double a) {
  const double inv = 1.0 / a;
  return std::isfinite(inv) ? inv : std::copysign(std::numeric_limits<double>::max(), a);
}

// A pure row, lo <= b x <= hi, narrows [x_lo, x_hi]; false when it admits no x
// at all (b = 0 and 0 outside [lo, hi]).
[[gnu::always_inline]] inline bool narrow_by_pure_row(const Row& row, double& x_lo, double& x_hi) {
  if (row.b > 0.0) {
    x_hi = std::min(x_hi, row.hi / row.b);
    x_lo = std::max(x_lo, row.lo / row.b);
  } else if (row.b < 0.0) {
    x_hi = std::min(x_hi, row.lo / row.b);
    x_lo = std::max(x_lo, row.hi / row.b);
  } else if (row.lo > 0.0 || row.hi < 0.0) {
    return false;
  }
  return true;
}

// The x in [lo, hi] for which some u lies in [pl_k + q_k x, pu_k + q_k x] for
// every line k: every lower line below every upper line, one linear inequality
// in x per pair of lines. {inf, -inf} when a pair of parallel lines admits nothing.
[[gnu::always_inline]] inline Interval pairwise_interval(const double* q, const double* pl,
                                                         const double* pu, std::size_t lines,
                                                         double lo, double hi) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // The tightest bounds kept as fractions num / den (den > 0), divided once at
  // the end: this loop is the planner's hot spot. Each pair of lines r < k gives
  // two conditions with one slope s = q_r - q_k: pl_r + q_r x <= pu_k + q_k x
  // (s x <= pu_k - pl_r) and pl_k + q_k x <= pu_r + q_r x (-s x <= pu_r - pl_k).
  double hi_num = hi, hi_den = 1.0, lo_num = lo, lo_den = 1.0;
  const auto upper = [&](double num, double den) {  // x <= num / den, den > 0
    if (num * hi_den < hi_num * den) {
      hi_num = num;
      hi_den = den;
    }
  };
  const auto lower = [&](double num, double den) {  // x >= num / den, den > 0
    if (num * lo_den > lo_num * den) {
      lo_num = num;
      lo_den = den;
    }
  };
  for (std::size_t r = 0; r < lines; ++r) {
    for (std::size_t k = r + 1; k < lines; ++k) {
      const double slope = q[r] - q[k];
      const double gap_rk = pu[k] - pl[r], gap_kr = pu[r] - pl[k];
      if (slope > 0.0) {
        upper(gap_rk, slope);
        lower(-gap_kr, slope);
      } else if (slope < 0.0) {
        upper(gap_kr, -slope);
        lower(-gap_rk, -slope);
      } else if (gap_rk < 0.0 || gap_kr < 0.0) {
        return {kInf, -kInf};
      }
    }
  }
  hi = hi_num / hi_den;
  lo = lo_num / lo_den;
  if (lo > hi && lo - hi <= kSetSlack * std::max(1.0, std::abs(hi))) lo = hi;
  return {lo, hi};
}

// The x in [0, x_cap] for which some u satisfies the first `count` rows: exact,
// by eliminating u (Fourier-Motzkin). Each row with a != 0 confines u to
// [pl + q x, pu + q x]; a u exists iff every lower line lies below every upper
// line (pairwise_interval). {inf, -inf} when a pure row with b = 0 or a pair of
// parallel rows admits nothing.
inline Interval project(const Rows& rows, int count, double x_cap, double d) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = 0.0, hi = x_cap;
  std::array<double, kMaxRows> pl, pu, q;  // only the first `lines` are read
  std::size_t lines = 0;
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    if (pure(row, d)) {
      if (!narrow_by_pure_row(row, lo, hi)) return {kInf, -kInf};
      continue;
    }
    // One division a row, independent of the next stage's set (the target row's
    // bounds), so that it stays off the chain from one stage to the next.
    const double inv = reciprocal(row.a);
    q[lines] = -row.b * inv;
    pl[lines] = (row.a > 0.0 ? row.lo : row.hi) * inv;
    pu[lines] = (row.a > 0.0 ? row.hi : row.lo) * inv;
    ++lines;
  }
  return pairwise_interval(q.data(), pl.data(), pu.data(), lines, lo, hi);
}

// The largest u that the first `count` rows admit at x, the pure rows (which do
// not bound u) skipped; +inf when no row bounds u. Meant for an x in project()'s
// range, where it is feasible.
inline double max_u(const Rows& rows, int count, double x, double d) {
  double u = std::numeric_limits<double>::infinity();
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    if (pure(row, d)) continue;
    // Times the reciprocal: the division does not wait for x (the last stage's end).
    u = std::min(u, ((row.a > 0.0 ? row.hi : row.lo) - row.b * x) * reciprocal(row.a));
  }
  return u;
}

}  // namespace twolink::detail
