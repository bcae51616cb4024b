// The two-variable LP of a TOPP-RA stage (src/optimal/lp.hpp): project() against
// brute-force vertex enumeration on seeded random LPs, max_u() against the
// intersection of the rows' u intervals, the passes' form of both
// (src/optimal/stage_lp.hpp) against them, and the degenerate rows by hand.
#include "optimal/lp.hpp"
#include "optimal/stage_lp.hpp"

#include "support/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using twolink::detail::Interval;
using twolink::detail::kMaxRows;
using twolink::detail::max_u;
using twolink::detail::max_u_stage;
using twolink::detail::project;
using twolink::detail::project_stage;
using twolink::detail::Row;
using twolink::detail::Rows;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFeasible = 1e-9;  // brute force: a vertex this close to every row is feasible
constexpr double kMatch = 1e-7;     // relative agreement of project() with the brute force
// max_u multiplies by 1 / a where the check divides by a: two roundings, a few ulp.
constexpr double kReciprocalRoundOff = 8.0 * std::numeric_limits<double>::epsilon();

bool empty(const Interval& k) { return !(k.lo <= k.hi); }

// The x range of {(u, x): lo <= a u + b x <= hi for every row, 0 <= x <= x_cap}
// from its vertices: every pairwise intersection of the constraint lines, kept
// where it satisfies all constraints. Exact for a pointed set, i.e. whenever
// some row has a != 0. nullopt when no vertex is feasible.
std::optional<Interval> brute_force(const Rows& rows, int count, double x_cap) {
  struct Line {
    double a, b, c;  // a u + b x = c
  };
  std::vector<Line> lines{{0.0, 1.0, 0.0}, {0.0, 1.0, x_cap}};
  for (int r = 0; r < count; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    lines.push_back({row.a, row.b, row.lo});
    lines.push_back({row.a, row.b, row.hi});
  }
  const auto feasible = [&](double u, double x) {
    if (x < -kFeasible || x > x_cap + kFeasible * std::max(1.0, x_cap)) return false;
    for (int r = 0; r < count; ++r) {
      const Row& row = rows[static_cast<std::size_t>(r)];
      const double v = row.a * u + row.b * x;
      const double scale = std::max({1.0, std::abs(row.lo), std::abs(row.hi)});
      if (v < row.lo - kFeasible * scale || v > row.hi + kFeasible * scale) return false;
    }
    return true;
  };
  std::optional<Interval> range;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t k = i + 1; k < lines.size(); ++k) {
      const Line& p = lines[i];
      const Line& q = lines[k];
      const double det = p.a * q.b - q.a * p.b;
      if (std::abs(det) < 1e-14) continue;
      const double u = (p.c * q.b - q.c * p.b) / det;
      const double x = (p.a * q.c - q.a * p.c) / det;
      if (!feasible(u, x)) continue;
      if (!range) range = Interval{x, x};
      range->lo = std::min(range->lo, x);
      range->hi = std::max(range->hi, x);
    }
  }
  return range;
}

// A random stage LP. Most rows pass through a chosen feasible point; some LPs
// get rows with random bounds (often empty), pure rows (a = 0) and rows
// parallel to an earlier one.
struct RandomLp {
  Rows rows{};
  int count = 0;
  double x_cap = 0.0, d = 0.0;
};

RandomLp random_lp(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  RandomLp lp;
  lp.count = 1 + static_cast<int>(unit(rng) * kMaxRows);
  lp.x_cap = unit(rng) < 0.1 ? 0.0 : uniform(0.1, 10.0);
  lp.d = uniform(1e-3, 0.1);
  const bool anchored = unit(rng) < 0.8;
  const double u0 = uniform(-3.0, 3.0), x0 = uniform(0.0, lp.x_cap);
  bool has_u = false;
  for (int r = 0; r < lp.count; ++r) {
    Row row{};
    const double kind = unit(rng);
    if (r > 0 && kind < 0.15) {  // parallel to an earlier row
      const Row& other = lp.rows[static_cast<std::size_t>(unit(rng) * r)];
      const double f = uniform(-2.0, 2.0);
      row.a = f * other.a;
      row.b = f * other.b;
    } else if (kind < 0.3) {  // pure: bounds x alone
      row.a = 0.0;
      row.b = uniform(-2.0, 2.0);
    } else {
      row.a = (unit(rng) < 0.5 ? -1.0 : 1.0) * uniform(1e-3, 3.0);
      row.b = uniform(-3.0, 3.0);
    }
    const double centre = anchored ? row.a * u0 + row.b * x0 : uniform(-5.0, 5.0);
    row.lo = centre - uniform(0.0, 2.0);
    row.hi = centre + uniform(0.0, 2.0);
    has_u = has_u || row.a != 0.0;
    lp.rows[static_cast<std::size_t>(r)] = row;
  }
  // The brute force needs a pointed set: one row with a u term.
  if (!has_u) {
    Row& row = lp.rows[static_cast<std::size_t>(lp.count - 1)];
    row.a = uniform(0.5, 2.0);
    const double centre = anchored ? row.a * u0 + row.b * x0 : uniform(-5.0, 5.0);
    row.lo = centre - uniform(0.0, 2.0);
    row.hi = centre + uniform(0.0, 2.0);
  }
  return lp;
}

std::string describe(const RandomLp& lp) {
  std::string s = "x_cap = " + std::to_string(lp.x_cap) + ", d = " + std::to_string(lp.d);
  for (int r = 0; r < lp.count; ++r) {
    const Row& row = lp.rows[static_cast<std::size_t>(r)];
    s += "\n  " + std::to_string(row.lo) + " <= " + std::to_string(row.a) + " u + " +
         std::to_string(row.b) + " x <= " + std::to_string(row.hi);
  }
  return s;
}

TEST(LpRandom, ProjectMatchesVertexEnumeration) {
  const std::uint64_t seed = twolink::test::seed();
  const std::uint64_t cases = twolink::test::cases(std::uint64_t{10000});
  int nonempty = 0, emptied = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    std::mt19937_64 rng(seed + c);
    const RandomLp lp = random_lp(rng);
    SCOPED_TRACE(twolink::test::reproduce(seed + c) + "\n" + describe(lp));
    const Interval k = project(lp.rows, lp.count, lp.x_cap, lp.d);
    const auto expected = brute_force(lp.rows, lp.count, lp.x_cap);
    const double tol = kMatch * std::max(1.0, lp.x_cap);
    if (!expected) {
      ASSERT_TRUE(empty(k)) << "project = [" << k.lo << ", " << k.hi << "]";
      ++emptied;
      continue;
    }
    if (empty(k)) {  // only a set within round-off of a point may close up
      ASSERT_LE(expected->hi - expected->lo, tol);
      ASSERT_LE(k.lo - k.hi, tol);
      continue;
    }
    ++nonempty;
    ASSERT_NEAR(k.lo, expected->lo, tol);
    ASSERT_NEAR(k.hi, expected->hi, tol);

    // The greedy step: at any x of the range, max_u is the largest feasible u.
    for (const double w : {0.0, 0.3, 1.0}) {
      const double x = k.lo + w * (k.hi - k.lo);
      const double u = max_u(lp.rows, lp.count, x, lp.d);
      ASSERT_TRUE(std::isfinite(u));
      double u_lo = -kInf, u_hi = kInf;
      for (int r = 0; r < lp.count; ++r) {
        const Row& row = lp.rows[static_cast<std::size_t>(r)];
        if (row.a == 0.0) continue;
        const double p = (row.lo - row.b * x) / row.a, q = (row.hi - row.b * x) / row.a;
        u_lo = std::max(u_lo, std::min(p, q));
        u_hi = std::min(u_hi, std::max(p, q));
      }
      ASSERT_NEAR(u, u_hi, kReciprocalRoundOff * std::max(1.0, std::abs(u_hi)));
      ASSERT_LE(u_lo, u + 1e-7 * std::max(1.0, std::abs(u)));
    }
  }
  // The generator covers both outcomes.
  EXPECT_GT(nonempty, static_cast<int>(cases / 2));
  if (cases >= 1000) {
    EXPECT_GT(emptied, static_cast<int>(cases / 50));
  }
  std::printf("%d non-empty and %d empty of %llu LPs\n", nonempty, emptied,
              static_cast<unsigned long long>(cases));
}

// The backward pass's project_stage() (ends found from the active lines, every
// pair only where that does not settle) and the greedy pass's max_u_stage() from
// the lines it keeps, against project() and max_u() of the same rows with the
// target row {2 d, 1, next.lo, next.hi} last, and against the brute force.
TEST(LpRandom, StageFormMatchesProject) {
  const std::uint64_t seed = twolink::test::seed();
  const std::uint64_t cases = twolink::test::cases(std::uint64_t{10000});
  int nonempty = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    std::mt19937_64 rng(seed + c);
    RandomLp lp = random_lp(rng);
    // The stage's own rows: at most kMaxRows - 1, then the target.
    const int own = std::min(lp.count, kMaxRows - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double next_lo = unit(rng) < 0.3 ? 0.0 : 2.0 * unit(rng);
    const Interval next{next_lo, next_lo + (unit(rng) < 0.1 ? 0.0 : 3.0 * unit(rng))};
    lp.rows[static_cast<std::size_t>(own)] = {2.0 * lp.d, 1.0, next.lo, next.hi};
    lp.count = own + 1;
    SCOPED_TRACE(twolink::test::reproduce(seed + c) + "\n" + describe(lp));
    std::vector<double> q(kMaxRows), pl(kMaxRows), pu(kMaxRows);
    const Interval k =
        project_stage(lp.rows, own, lp.x_cap, lp.d, next, q.data(), pl.data(), pu.data());
    const Interval reference = project(lp.rows, lp.count, lp.x_cap, lp.d);
    const double tol = kMatch * std::max(1.0, lp.x_cap);
    if (empty(reference)) {
      ASSERT_TRUE(empty(k)) << "project_stage = [" << k.lo << ", " << k.hi << "]";
      continue;
    }
    ASSERT_FALSE(empty(k)) << "project = [" << reference.lo << ", " << reference.hi << "]";
    ++nonempty;
    ASSERT_NEAR(k.lo, reference.lo, tol);
    ASSERT_NEAR(k.hi, reference.hi, tol);
    if (const auto expected = brute_force(lp.rows, lp.count, lp.x_cap)) {
      ASSERT_NEAR(k.lo, expected->lo, tol);
      ASSERT_NEAR(k.hi, expected->hi, tol);
    }
    for (const double w : {0.0, 0.3, 1.0}) {
      const double x = k.lo + w * (k.hi - k.lo);
      const double u = max_u_stage(q.data(), pu.data(), own, x, next.hi, lp.d);
      const double u_rows = max_u(lp.rows, lp.count, x, lp.d);
      ASSERT_NEAR(u, u_rows, 1e-9 * std::max(1.0, std::abs(u_rows)));
    }
  }
  EXPECT_GT(nonempty, static_cast<int>(cases / 4));
}

Rows make_rows(std::initializer_list<Row> list) {
  Rows rows{};
  std::copy(list.begin(), list.end(), rows.begin());
  return rows;
}

constexpr double kD = 0.01;  // stage length of the hand-made cases

TEST(LpDegenerate, PureRowsBoundXAlone) {
  // x <= 2 from 2 x <= 4, and -3 <= -x <= 1, i.e. x <= 3; u is free.
  const Rows rows = make_rows({{0.0, 2.0, -1.0, 4.0}, {0.0, -1.0, -3.0, 1.0}});
  const Interval k = project(rows, 2, 10.0, kD);
  EXPECT_EQ(k.lo, 0.0);
  EXPECT_EQ(k.hi, 2.0);
  // A pure lower bound above 0.
  const Rows lower = make_rows({{0.0, 1.0, 0.5, 8.0}});
  const Interval l = project(lower, 1, 10.0, kD);
  EXPECT_EQ(l.lo, 0.5);
  EXPECT_EQ(l.hi, 8.0);
  // max_u skips the pure rows: nothing bounds u.
  EXPECT_EQ(max_u(rows, 2, 1.0, kD), kInf);
}

TEST(LpDegenerate, RowWithoutTermsIsAllOrNothing) {
  const Rows holds = make_rows({{0.0, 0.0, -1.0, 1.0}, {1.0, 1.0, 0.0, 1.0}});
  const Interval k = project(holds, 2, 5.0, kD);
  EXPECT_EQ(k.lo, 0.0);
  EXPECT_EQ(k.hi, 5.0);
  const Rows fails = make_rows({{0.0, 0.0, 0.5, 1.0}, {1.0, 1.0, 0.0, 1.0}});
  EXPECT_TRUE(empty(project(fails, 2, 5.0, kD)));
}

TEST(LpDegenerate, TinyUTermCountsAsPure) {
  // |a| below kPureRow |b| d: the row bounds x alone (x <= 1 here).
  const Rows rows = make_rows({{1e-16, 1.0, 0.0, 1.0}});
  const Interval k = project(rows, 1, 10.0, kD);
  EXPECT_EQ(k.lo, 0.0);
  EXPECT_EQ(k.hi, 1.0);
}

TEST(LpDegenerate, ParallelRows) {
  // u + x in [0, 2] and in [1, 3] (2 u + 2 x in [2, 6]), u in [-1, 1]: x in [0, 3].
  const Rows overlap =
      make_rows({{1.0, 1.0, 0.0, 2.0}, {2.0, 2.0, 2.0, 6.0}, {1.0, 0.0, -1.0, 1.0}});
  const Interval k = project(overlap, 3, 10.0, kD);
  EXPECT_NEAR(k.lo, 0.0, 1e-15);
  EXPECT_NEAR(k.hi, 3.0, 1e-15);
  // u + x in [0, 1] and in [1.5, 2]: disjoint.
  const Rows disjoint = make_rows({{1.0, 1.0, 0.0, 1.0}, {2.0, 2.0, 3.0, 4.0}});
  EXPECT_TRUE(empty(project(disjoint, 2, 10.0, kD)));
  // Opposite signs: -u - x in [-1, 0] is u + x in [0, 1].
  const Rows flipped =
      make_rows({{1.0, 1.0, 0.0, 1.0}, {-1.0, -1.0, -1.0, 0.0}, {1.0, 0.0, -1.0, 1.0}});
  const Interval f = project(flipped, 3, 10.0, kD);
  EXPECT_NEAR(f.lo, 0.0, 1e-15);
  EXPECT_NEAR(f.hi, 2.0, 1e-15);
}

TEST(LpDegenerate, EmptySet) {
  // u >= 1 and u <= 0.
  const Rows rows = make_rows({{1.0, 0.0, 1.0, 2.0}, {1.0, 0.0, -1.0, 0.0}});
  EXPECT_TRUE(empty(project(rows, 2, 10.0, kD)));
  // Every x needs u <= x - 2 and u >= 0: x >= 2, beyond x_cap = 1.
  const Rows beyond = make_rows({{1.0, -1.0, -kInf, -2.0}, {1.0, 0.0, 0.0, kInf}});
  EXPECT_TRUE(empty(project(beyond, 2, 1.0, kD)));
}

TEST(LpDegenerate, ZeroCap) {
  const Rows rows = make_rows({{1.0, 1.0, -1.0, 1.0}});
  const Interval k = project(rows, 1, 0.0, kD);
  EXPECT_EQ(k.lo, 0.0);
  EXPECT_EQ(k.hi, 0.0);
  EXPECT_EQ(max_u(rows, 1, 0.0, kD), 1.0);
  // Infeasible at x = 0: u + x >= 2 with u <= 1 needs x >= 1.
  const Rows far = make_rows({{1.0, 1.0, 2.0, 3.0}, {1.0, 0.0, -1.0, 1.0}});
  EXPECT_TRUE(empty(project(far, 2, 0.0, kD)));
}

TEST(LpDegenerate, SinglePoint) {
  // u + x = 1 and u - x = -1: the point (u, x) = (0, 1).
  const Rows rows = make_rows({{1.0, 1.0, 1.0, 1.0}, {1.0, -1.0, -1.0, -1.0}});
  const Interval k = project(rows, 2, 10.0, kD);
  EXPECT_EQ(k.lo, 1.0);
  EXPECT_EQ(k.hi, 1.0);
  EXPECT_EQ(max_u(rows, 2, 1.0, kD), 0.0);
}

TEST(LpDegenerate, NoRows) {
  const Rows rows{};
  const Interval k = project(rows, 0, 4.0, kD);
  EXPECT_EQ(k.lo, 0.0);
  EXPECT_EQ(k.hi, 4.0);
  EXPECT_EQ(max_u(rows, 0, 1.0, kD), kInf);
}

}  // namespace
