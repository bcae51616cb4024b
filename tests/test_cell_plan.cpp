// The cell in every plan: a branch that comes too close to a fixed obstacle is
// infeasible (before its time law is planned where the path alone shows it),
// elbow: auto takes the branch that keeps the clearance, the reported least
// distance is a lower bound never above a 10 kHz sampling, and the methods that
// cannot keep clear of moving obstacles refuse them.
#include <twolink/cell.hpp>
#include <twolink/planner.hpp>
#include <twolink/program.hpp>

#include "support/input_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using twolink::Body;
using twolink::CircleShape;
using twolink::Elbow;
using twolink::Method;
using twolink::Obstacle;
using twolink::ObstacleMotion;
using twolink::PolygonShape;
using twolink::Problem;
using twolink::StatusCode;
using twolink::Vec2;
using twolink::test::input_error_message;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The SCARA (0.325 m + 0.275 m, horizontal) moving its tip out and back around
// the front: (0.35, 0.3) -> (0.55, 0) -> (0.35, -0.3). On the positive branch
// the elbow swings below, through a fixture at (0.17, -0.2); the negative
// branch's elbow stays above, clear of it. The knots' poses clear it on both.
Problem scara_beside_fixture(Elbow elbow) {
  Problem p;
  p.arm.l1 = 0.325;
  p.arm.l2 = 0.275;
  p.arm.lc1 = 0.16;
  p.arm.lc2 = 0.14;
  p.arm.m1 = 5.0;
  p.arm.m2 = 3.0;
  p.arm.g = 0.0;
  p.elbow = elbow;
  p.knots = {{0.35, 0.3}, {0.55, 0.0}, {0.35, -0.3}};
  p.limits.velocity = {3.0, 3.0};
  p.limits.acceleration = {10.0, 10.0};
  twolink::Cell cell;
  cell.link_radius = {0.03, 0.025};
  cell.tool_radius = 0.04;
  cell.clearance = 0.01;
  cell.obstacles.push_back({"fixture", CircleShape{{0.17, -0.2}, 0.05}, {}});
  p.cell = cell;
  return p;
}

twolink::MethodOptions with_method(const Method& m) {
  twolink::MethodOptions o;
  o.method = m;
  return o;
}

// The least distance at 10 kHz over the motion.
double sampled_minimum(const twolink::Result& r) {
  constexpr double kRate = 10000.0;  // [Hz]
  double least = HUGE_VAL;
  for (const double t : twolink::sample_times(r.duration, kRate))
    least = std::min(
        least, twolink::clearance(r.problem.arm, *r.problem.cell, r.state(t).phi, t).distance);
  return least;
}

TEST(CellPlan, PositiveBranchThroughTheFixtureIsInfeasible) {
  for (const Method& m : {Method::optimal, Method::paper}) {
    const auto r = twolink::plan(scara_beside_fixture(Elbow::positive), with_method(m));
    ASSERT_EQ(r.status.code, StatusCode::infeasible) << m << ": " << r.status.message;
    EXPECT_FALSE(r.has_motion());
    const auto& msg = r.status.message;
    EXPECT_TRUE(contains(msg, "obstacle 'fixture'")) << msg;
    EXPECT_TRUE(contains(msg, "link1 comes") || contains(msg, "link2 comes")) << msg;
    EXPECT_TRUE(contains(msg, "closer than cell.clearance 0.01 m")) << msg;
    EXPECT_TRUE(contains(msg, "tip (y=")) << msg;
    EXPECT_TRUE(contains(msg, "arc length s = ")) << msg;
    EXPECT_TRUE(contains(msg, "positive elbow branch")) << msg;
  }
}

TEST(CellPlan, AutoTakesTheBranchThatClears) {
  for (const Method& m : {Method::optimal, Method::paper}) {
    const auto r = twolink::plan(scara_beside_fixture(Elbow::automatic), with_method(m));
    ASSERT_TRUE(r.status.ok()) << m << ": " << r.status.message;
    EXPECT_EQ(r.problem.elbow, Elbow::negative);
    EXPECT_TRUE(contains(r.elbow_choice, "took the negative branch")) << r.elbow_choice;
    EXPECT_TRUE(contains(r.elbow_choice, "obstacle 'fixture'")) << r.elbow_choice;
    ASSERT_TRUE(r.min_clearance);
    EXPECT_GE(r.min_clearance->distance, 0.01);
    EXPECT_EQ(r.min_clearance->obstacle, 0U);
    // Never above a dense sampling, and close to it.
    const double dense = sampled_minimum(r);
    EXPECT_LE(r.min_clearance->distance, dense);
    EXPECT_GT(r.min_clearance->distance, dense - 1e-4);
  }
}

TEST(CellPlan, NeitherBranchNamesWhatEachHits) {
  Problem p = scara_beside_fixture(Elbow::automatic);
  // A post in front of the elbow's upper swing too.
  p.cell->obstacles.push_back({"post", CircleShape{{0.17, 0.2}, 0.05}, {}});
  const auto r = twolink::plan(p, with_method(Method::optimal));
  ASSERT_EQ(r.status.code, StatusCode::infeasible) << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "neither branch keeps cell.clearance"))
      << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "positive: obstacle 'fixture'")) << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "negative: obstacle 'post'")) << r.status.message;
}

TEST(CellPlan, KnotInsideAnObstacleFailsBeforeTiming) {
  Problem p = scara_beside_fixture(Elbow::negative);
  p.cell->obstacles.push_back(
      {"box", PolygonShape{{0.5, -0.05}, {0.6, -0.05}, {0.6, 0.05}, {0.5, 0.05}}, {}});
  const auto r = twolink::plan(p, with_method(Method::paper));
  ASSERT_EQ(r.status.code, StatusCode::infeasible) << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "obstacle 'box'")) << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "at knot 2, tip (y=0.55, z=0)")) << r.status.message;
}

TEST(CellPlan, ContinuousBoundNeverAboveTenKilohertzSampling) {
  // Polygons and circles at several places near the negative branch's sweep,
  // with the clearance 0 so that every plan is kept and measured.
  const PolygonShape notched{{0.45, 0.3}, {0.6, 0.3}, {0.6, 0.45}, {0.52, 0.36}, {0.45, 0.45}};
  for (const Method& m : {Method::optimal, Method::paper})
    for (int k = 0; k < 4; ++k) {
      Problem p = scara_beside_fixture(Elbow::negative);
      p.cell->clearance = 0.0;
      p.cell->obstacles = {{"post", CircleShape{{0.05 + 0.04 * k, 0.42}, 0.02}, {}},
                           {"notched", notched, {}},
                           {"bar",
                            PolygonShape{{0.6 + 0.01 * k, -0.1},
                                         {0.62 + 0.01 * k, -0.1},
                                         {0.62 + 0.01 * k, 0.1},
                                         {0.6 + 0.01 * k, 0.1}},
                            {}}};
      const auto r = twolink::plan(p, with_method(m));
      ASSERT_TRUE(r.has_motion()) << m << " " << k << ": " << r.status.message;
      ASSERT_TRUE(r.min_clearance);
      const double dense = sampled_minimum(r);
      EXPECT_LE(r.min_clearance->distance, dense) << m << " " << k;
      EXPECT_GT(r.min_clearance->distance, dense - 1e-4) << m << " " << k;
      // The place reported is where the distance is that small.
      const auto at =
          twolink::clearance_to(r.problem.arm, *r.problem.cell, r.min_clearance->obstacle,
                                r.state(r.min_clearance->t).phi, r.min_clearance->t);
      EXPECT_NEAR(at.distance, r.min_clearance->distance, 1e-4) << m << " " << k;
    }
}

TEST(CellPlan, MovingObstaclesRefusedByThePaperAndJerkLimitedMethods) {
  Problem p = scara_beside_fixture(Elbow::negative);
  p.cell->obstacles.push_back(
      {"part", CircleShape{{0.6, -0.3}, 0.04}, ObstacleMotion{Vec2(0.0, 0.2), {}}});
  auto e = input_error_message([&] { twolink::plan(p, with_method(Method::paper)); });
  EXPECT_TRUE(contains(e, "method 'paper' cannot honour moving obstacles: obstacle 'part' moves"))
      << e;
  p.limits.jerk = Vec2(200.0, 200.0);
  e = input_error_message([&] { twolink::plan(p, with_method(Method::optimal)); });
  EXPECT_TRUE(contains(e, "'optimal'")) << e;
  EXPECT_TRUE(contains(e, "obstacle 'part'")) << e;
  EXPECT_EQ(twolink::method_entry(Method::paper).handling(twolink::LimitKind::moving_obstacles),
            twolink::LimitHandling::refuses);
}

TEST(CellPlan, NoCellNoClearance) {
  Problem p = scara_beside_fixture(Elbow::negative);
  p.cell.reset();
  const auto r = twolink::plan(p, with_method(Method::optimal));
  ASSERT_TRUE(r.status.ok());
  EXPECT_FALSE(r.min_clearance);
}

// A program of two moves on one branch: a short line that clears the fixture on
// both branches, then the swing around the front that the positive elbow takes
// through it. elbow: auto takes the negative branch for the whole program (the
// post added below stands in the negative elbow's way in both moves).
twolink::Program program_beside_fixture(const Problem& swing) {
  Problem line = swing;
  line.knots = {{0.50, 0.30}, {0.35, 0.3}};
  twolink::Program program;
  program.moves.push_back({line, 0.1, 0.0});
  program.moves.push_back({swing, 0.0, 0.0});
  return program;
}

TEST(CellPlan, ProgramAutoTakesTheBranchOnWhichEveryMoveClears) {
  const auto program = program_beside_fixture(scara_beside_fixture(Elbow::automatic));
  const auto r = twolink::plan(program, with_method(Method::optimal));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.problem.elbow, Elbow::negative);
  EXPECT_TRUE(contains(r.elbow_choice, "took the negative branch")) << r.elbow_choice;
  EXPECT_TRUE(contains(r.elbow_choice, "moves[1]")) << r.elbow_choice;
  EXPECT_TRUE(contains(r.elbow_choice, "obstacle 'fixture'")) << r.elbow_choice;
  ASSERT_TRUE(r.min_clearance);
  EXPECT_GE(r.min_clearance->distance, 0.01);
  EXPECT_LE(r.min_clearance->distance, sampled_minimum(r));
  // On the positive branch alone the same program is infeasible, naming the move.
  auto positive = program;
  for (auto& m : positive.moves) m.problem.elbow = Elbow::positive;
  const auto p = twolink::plan(positive, with_method(Method::optimal));
  EXPECT_EQ(p.status.code, StatusCode::infeasible) << p.status.message;
  EXPECT_TRUE(contains(p.status.message, "move 1")) << p.status.message;
}

TEST(CellPlan, ProgramNeitherBranchNamesWhatEachHits) {
  Problem swing = scara_beside_fixture(Elbow::automatic);
  swing.cell->obstacles.push_back({"post", CircleShape{{0.17, 0.2}, 0.05}, {}});
  const auto program = program_beside_fixture(swing);
  const auto r = twolink::plan(program, with_method(Method::optimal));
  ASSERT_EQ(r.status.code, StatusCode::infeasible) << r.status.message;
  EXPECT_FALSE(r.has_motion());
  EXPECT_TRUE(contains(r.status.message, "neither branch keeps cell.clearance"))
      << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "positive: moves[1]: obstacle 'fixture'"))
      << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "negative: moves[0]: obstacle 'post'"))
      << r.status.message;
}

}  // namespace
