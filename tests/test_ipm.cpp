// The jerk-limited solver's interior point (src/jerk/ipm*.cpp), step by step:
// the block tridiagonal Newton system against a dense Eigen factorisation (solve,
// product, inertia) on seeded random instances; the fraction to the boundary and
// the bound push on iterates a few ulps from a bound (the step that put an iterate
// on its bound, where the barrier terms divide by zero); convergence on a small
// transcription whose optimum is known in closed form; and an infeasible one that
// must end not_converged, naming the violation (infeasibility detected); and the workspace: a
// second jerk-limited solve of one problem size allocates nothing.
#include "jerk/detail.hpp"
#include "jerk/ipm.hpp"
#include "jerk/workspace.hpp"
#include "support/counting_new.hpp"

#include <twolink/arm.hpp>
#include <twolink/paper_arm.hpp>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using namespace twolink::jerk;
using ipm::kB;
using ipm::kC;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- the Newton system ------------------------------------------------------

// A random symmetric indefinite block tridiagonal system: blocks of kB with
// couplings of kC rows against the columns kE0..kE1-1, diagonals of both signs
// kept away from zero.
struct RandomSystem {
  ipm::BlockSystem sys;
  Eigen::MatrixXd dense;
};

RandomSystem random_system(std::size_t blocks, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomSystem r;
  r.sys.resize(blocks);
  r.sys.clear();
  const auto n = static_cast<Eigen::Index>(blocks * kB);
  r.dense = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t P = 0; P < blocks * kB; ++P) {
    // Diagonal: |d| in [4, 6], the sign alternating with the position in the block.
    const double d = (P % 2 == 0 ? 1.0 : -1.0) * (5.0 + u(rng));
    r.sys.add(P, P, d);
    for (std::size_t Q = P + 1; Q < blocks * kB; ++Q) {
      const bool same = P / kB == Q / kB;
      // The transcription's coupling pattern (ipm_blocks.hpp: E_k's columns kE0..kE1-1).
      const bool coupled = Q / kB == P / kB + 1 && Q % kB < static_cast<std::size_t>(kC) &&
                           P % kB >= static_cast<std::size_t>(ipm::kE0) &&
                           P % kB < static_cast<std::size_t>(ipm::kE1);
      if (!same && !coupled) continue;
      r.sys.add(P, Q, u(rng));
    }
  }
  // The dense matrix from the blocks (D_k, and E_k: rows < kC of block k+1 against block k).
  for (std::size_t k = 0; k < blocks; ++k)
    for (int i = 0; i < kB; ++i)
      for (int j = 0; j < kB; ++j) {
        const auto ki = static_cast<Eigen::Index>(k * kB);
        r.dense(ki + i, ki + j) = r.sys.D[k][static_cast<std::size_t>(i * kB + j)];
        if (k + 1 < blocks && i < kC) {
          const double e = r.sys.E[k][static_cast<std::size_t>(i * kB + j)];
          r.dense(ki + kB + i, ki + j) = r.dense(ki + j, ki + kB + i) = e;
        }
      }
  return r;
}

int negative_eigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

TEST(IpmKkt, BlockSolveMatchesADenseFactorisation) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    RandomSystem r = random_system(5, seed);
    ASSERT_TRUE(r.dense.isApprox(r.dense.transpose()));
    const int neg = negative_eigenvalues(r.dense);
    int found = -1;
    ASSERT_TRUE(r.sys.factor(1e-14, neg, 0.0, 0.0, found)) << "negative pivots " << found;
    EXPECT_EQ(found, neg);  // the pivot signs are the inertia (Sylvester)
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd b(r.dense.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = u(rng);
    const Eigen::VectorXd expected = r.dense.fullPivLu().solve(b);
    std::vector<double> x(b.data(), b.data() + b.size());
    r.sys.solve(x.data());
    const Eigen::Map<const Eigen::VectorXd> got(x.data(), b.size());
    EXPECT_LT((got - expected).norm(), 1e-10 * expected.norm());
    // The product the iterative refinement uses is the dense one.
    std::vector<double> y(x.size());
    r.sys.multiply(expected.data(), y.data(), 0.0, 0.0);
    const Eigen::Map<const Eigen::VectorXd> product(y.data(), b.size());
    EXPECT_LT((product - b).norm(), 1e-10 * b.norm());
  }
}

TEST(IpmKkt, WrongInertiaIsDetectedAndRegularisationShiftsIt) {
  RandomSystem r = random_system(4, 7);
  const int neg = negative_eigenvalues(r.dense);
  int found = -1;
  // Asked for one negative pivot fewer than the matrix has: rejected.
  EXPECT_FALSE(r.sys.factor(1e-14, neg - 1, 0.0, 0.0, found));
  // delta_w on every position makes the matrix positive definite once it
  // exceeds the most negative eigenvalue; the product includes it.
  std::fill(r.sys.reg_w.begin(), r.sys.reg_w.end(), 1.0);
  const double shift =
      1.0 - Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(r.dense).eigenvalues().minCoeff();
  ASSERT_TRUE(r.sys.factor(1e-14, 0, shift, 0.0, found)) << found;
  const Eigen::MatrixXd shifted =
      r.dense + shift * Eigen::MatrixXd::Identity(r.dense.rows(), r.dense.cols());
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(r.dense.rows(), -1.0, 2.0);
  std::vector<double> x(b.data(), b.data() + b.size());
  r.sys.solve(x.data());
  const Eigen::VectorXd expected = shifted.llt().solve(b);
  EXPECT_LT((Eigen::Map<const Eigen::VectorXd>(x.data(), b.size()) - expected).norm(),
            1e-10 * expected.norm());
}

// ---- fraction to the boundary ----------------------------------------------------

TEST(IpmBoundary, FractionToTheBoundaryIsExactAwayFromRounding) {
  const std::vector<double> v{0.5, 2.0, 0.0}, lo{0.0, 1.0, -kInf}, hi{1.0, kInf, kInf};
  // Towards the lower bound of entry 0: a = tau * 0.5 / 2.
  EXPECT_DOUBLE_EQ(ipm::fraction_to_boundary(v, {-2.0, 0.0, 5.0}, lo, hi, 0.99, nullptr),
                   0.99 * 0.5 / 2.0);
  // Towards the lower bound of entry 1: tau * 1 / 4.
  EXPECT_DOUBLE_EQ(ipm::fraction_to_boundary(v, {0.0, -4.0, 0.0}, lo, hi, 0.99, nullptr),
                   0.99 / 4.0);
  // Far from every bound: the full step.
  EXPECT_EQ(ipm::fraction_to_boundary(v, {0.1, 0.1, -100.0}, lo, hi, 0.99, nullptr), 1.0);
  // A skipped entry does not limit the step.
  const std::vector<char> skip{1, 0, 0};
  EXPECT_EQ(ipm::fraction_to_boundary(v, {-2.0, 0.0, 0.0}, lo, hi, 0.99, &skip), 1.0);
  // No direction keeps a NaN inside: no step.
  EXPECT_EQ(ipm::fraction_to_boundary(v, {std::nan(""), 0.0, 0.0}, lo, hi, 0.99, nullptr), 0.0);
}

// The step that put an iterate on its bound: one ulp above a lower bound of 1, moving
// down. tau times the gap over |dv| rounds, added back, to the bound itself, where the
// barrier terms divide by (x - lower) = 0.
TEST(IpmBoundary, IterateOneUlpFromItsBoundStaysStrictlyInside) {
  const double lower = 1.0, x = std::nextafter(1.0, 2.0), dv = -1.0, tau = 0.99;
  const double plain = -tau * (x - lower) / dv;  // the fraction to the boundary as written
  ASSERT_EQ(x + plain * dv, lower) << "the input must be the bound-hitting case";
  const double a = ipm::fraction_to_boundary({x}, {dv}, {lower}, {kInf}, tau, nullptr);
  EXPECT_GT(a, 0.0);
  EXPECT_GT(x + a * dv, lower);
  // The same at an upper bound, on a slack of a torque row far from zero.
  const double upper = -1000.0, s = std::nextafter(upper, -2000.0);
  const double b = ipm::fraction_to_boundary({s}, {3.0}, {-kInf}, {upper}, tau, nullptr);
  EXPECT_GT(b, 0.0);
  EXPECT_LT(s + b * 3.0, upper);
}

// The bound push of a start below a range a few ulps wide: push times the range is
// below the bound's last bit, so the push alone left the value on the bound.
TEST(IpmBoundary, BoundPushOfANarrowRangeLandsStrictlyInside) {
  const double lo = -1000.0;
  double hi = lo;
  for (int i = 0; i < 4; ++i) hi = std::nextafter(hi, 0.0);
  const double push = 1e-8;
  ASSERT_EQ(lo + std::min(push * 1000.0, push * (hi - lo)), lo) << "the push is absorbed";
  const double v = ipm::push_inside(lo - 1.0, lo, hi, push);
  EXPECT_GT(v, lo);
  EXPECT_LT(v, hi);
  // An ordinary range: moved in by push times the range, as Ipopt's bound push.
  EXPECT_DOUBLE_EQ(ipm::push_inside(-5.0, 0.0, 0.5, push), push * 0.5);
  EXPECT_DOUBLE_EQ(ipm::push_inside(5.0, 0.0, 0.5, push), 0.5 - push * 0.5);
  // ... and by push times the bound where that is less.
  EXPECT_DOUBLE_EQ(ipm::push_inside(-5.0, 0.0, 2.0, push), push);
  EXPECT_DOUBLE_EQ(ipm::push_inside(0.5, 0.0, kInf, push), 0.5);
  EXPECT_DOUBLE_EQ(ipm::push_inside(0.0, 0.0, kInf, push), push);
}

// ---- whole solves on small transcriptions -------------------------------------

// Velocity and acceleration limits that do not bind: the jerk alone does.
JointLimits loose_limits() {
  JointLimits l;
  l.velocity = Vec2(1e3, 1e3);
  l.acceleration = Vec2(1e3, 1e3);
  return l;
}

// A joint path on which joint 1 moves linearly in s (phi_s = 1, phi_ss = 0) and
// joint 2 stands still, with knots (= stage boundaries) at `knots_s`.
struct LinePath {
  ArmParams arm = paper_arm();
  std::array<CubicSpline, 2> path;
  JointLimits limits;
  jerk::Problem problem;
  Grid grid;
  explicit LinePath(const std::vector<double>& knots_s, double jerk)
      : path{CubicSpline(knots_s, knots_s, BoundaryCondition::natural(),
                         BoundaryCondition::natural()),
             CubicSpline(knots_s, std::vector<double>(knots_s.size(), 1.0),
                         BoundaryCondition::natural(), BoundaryCondition::natural())},
        limits(loose_limits()), problem{arm, path, limits, Vec2(jerk, jerk), nullptr} {
    std::vector<std::pair<std::size_t, double>> scratch;
    make_grid(problem, 1, 0, scratch, grid);  // one stage per knot interval, no grading
  }
};

// Rest to rest over L = 2 J tau^3 under a jerk limit J alone: the optimum is
// jerk +J, -J, -J, +J for tau each (T = 4 tau). With stage boundaries where that
// motion is at t = tau and 3 tau (s = L / 12 and 11 L / 12), three constant-jerk
// stages of tau, 2 tau, tau hold it exactly, and nothing faster exists.
TEST(IpmSolve, ThreeStageLineConvergesToTheBangBangOptimum) {
  const double J = 1.0, tau = 1.0, L = 2.0 * J * tau * tau * tau;
  LinePath line({0.0, L / 12.0, 11.0 * L / 12.0, L}, J);
  ASSERT_EQ(line.grid.stages(), 3u);
  double start_duration = 0.0;
  Iterate start;
  feasible_start(line.problem, line.grid, start_duration, false, start);
  EXPECT_GT(start_duration, 4.0 * tau);  // the start is slower than the optimum
  ipm::Ipm ipm;
  NlpOutcome out;
  solve_ipm(line.problem, line.grid, Tightening(3), start, start_duration, JerkSolverSettings{},
            nullptr, ipm, out);
  ASSERT_EQ(out.status, JerkSolverStatus::converged) << out.message;
  EXPECT_EQ(out.message, "interior point: converged");
  EXPECT_GT(out.iterations, 0);
  const double T = std::accumulate(out.x.h.begin(), out.x.h.end(), 0.0);
  EXPECT_NEAR(T, 4.0 * tau, 1e-5);
  EXPECT_NEAR(out.x.h[0], tau, 1e-4);
  EXPECT_NEAR(out.x.h[1], 2.0 * tau, 1e-4);
  EXPECT_NEAR(out.x.h[2], tau, 1e-4);
  EXPECT_NEAR(out.x.v[0], J, 1e-4);
  EXPECT_NEAR(out.x.v[1], -J, 1e-4);
  EXPECT_NEAR(out.x.v[2], J, 1e-4);
  EXPECT_NEAR(out.x.sdot[1], 0.5 * J * tau * tau, 1e-4);  // the state at t = tau
  EXPECT_NEAR(out.x.sddot[1], J * tau, 1e-4);
}

// Two constant-jerk stages cannot go rest to rest with zero acceleration at both
// ends: from a0 = 0, a(t) is one linear piece up and one down to 0, so sdot never
// returns to 0 (stage 1 needs v0 h0 (h0 + h1) = 0, no motion at all). The solve
// must stop short, say why, and not claim a solution.
TEST(IpmSolve, TwoStageLineIsInfeasibleAndNotConverged) {
  LinePath line({0.0, 1.0, 2.0}, 1.0);
  ASSERT_EQ(line.grid.stages(), 2u);
  double start_duration = 0.0;
  Iterate start;
  feasible_start(line.problem, line.grid, start_duration, false, start);
  ipm::Ipm ipm;
  NlpOutcome out;
  solve_ipm(line.problem, line.grid, Tightening(2), start, start_duration, JerkSolverSettings{},
            nullptr, ipm, out);
  EXPECT_EQ(out.status, JerkSolverStatus::not_converged);
  EXPECT_NE(out.message.find("no feasible point found"), std::string::npos) << out.message;
  EXPECT_NE(out.message.find("stay violated by"), std::string::npos) << out.message;
  for (double h : out.x.h) EXPECT_TRUE(std::isfinite(h));
}

// ---- the workspace --------------------------------------------------------------

// Path H (a half circle of 61 knots, the paper's arm and limits) as the optimal
// method builds it: knot angles, chord-length parameter, not-a-knot joint splines.
struct PathH {
  twolink::Problem problem;
  std::vector<double> knot_s;
  detail::JointPath path;
  PathH() {
    std::vector<Vec2> tips;
    for (int k = 0; k <= 60; ++k) {
      const double theta = 3.14159265358979323846 * k / 60.0;
      tips.push_back({2.0 * std::cos(theta), 1.0 + std::sin(theta)});
    }
    problem = paper_problem(std::move(tips));
    detail::build_path(problem.knots, inverse_kinematics(problem.arm, problem.knots, problem.elbow),
                       knot_s, path);
  }
};

// Each jerk pair once to size the workspace, then again counted: the plain solve
// (0.5, 1) and ones with a tightening round, warm-started, (0.1, 0.2) and (2, 4).
TEST(JerkWorkspace, SecondSolveOfOneProblemSizeAllocatesNothing) {
  const PathH h;
  JerkWorkspace ws;
  const OptimalOptions options;
  for (const Vec2& jerk : {Vec2(0.5, 1.0), Vec2(0.1, 0.2), Vec2(2.0, 4.0)}) {
    SCOPED_TRACE("jerk " + std::to_string(jerk[0]));
    const auto solve = [&]() -> const JerkLimitedResult& {
      return plan_jerk_limited(h.problem.arm, h.path, h.problem.limits, jerk, nullptr, options,
                               JerkSolverSettings{}, ws);
    };
    const JerkLimitedResult first = solve();
    ASSERT_NE(first.status, JerkSolverStatus::not_converged) << first.solver_message;
    const long count = test::allocations_of([&] { solve(); });
    EXPECT_EQ(count, 0) << "allocations in the second solve";
    // The same law both times (the workspace carries nothing over).
    EXPECT_EQ(ws.result.law.t, first.law.t);
    EXPECT_EQ(ws.result.iterations, first.iterations);
  }
  // The counter works: the first solve into a fresh workspace allocates.
  JerkWorkspace fresh;
  EXPECT_GT(test::allocations_of([&] {
              plan_jerk_limited(h.problem.arm, h.path, h.problem.limits, Vec2(0.5, 1.0), nullptr,
                                options, JerkSolverSettings{}, fresh);
            }),
            0);
}

}  // namespace
