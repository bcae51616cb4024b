// The cell model: the distances between the arm's bodies and the obstacles
// against hand-computed values, the obstacles' motion, and the `cell:` keys of a
// configuration with every input error they can hold.
#include <twolink/cell.hpp>
#include <twolink/io/config.hpp>

#include "support/input_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace {

using twolink::Body;
using twolink::Cell;
using twolink::CircleShape;
using twolink::Obstacle;
using twolink::ObstacleMotion;
using twolink::ObstacleSet;
using twolink::PolygonShape;
using twolink::Vec2;
using twolink::test::input_error_message;

// [m] the distances are a few products and square roots of centimetres.
constexpr double kTol = 1e-12;

// The SCARA of the README: 0.325 m + 0.275 m, horizontal (g = 0).
twolink::ArmParams scara() {
  twolink::ArmParams arm;
  arm.l1 = 0.325;
  arm.l2 = 0.275;
  arm.lc1 = 0.16;
  arm.lc2 = 0.14;
  arm.m1 = 5.0;
  arm.m2 = 3.0;
  arm.g = 0.0;
  return arm;
}

Cell cell_with(Obstacle o, Vec2 link_radius = {0.03, 0.025}, double tool = 0.0) {
  Cell cell;
  cell.link_radius = link_radius;
  cell.tool_radius = tool;
  cell.obstacles.push_back(std::move(o));
  return cell;
}

TEST(CellDistance, LinkTangentToCircle) {
  // Arm stretched along +y: link 1 is the segment (0,0)-(0.325,0), radius 0.03.
  // A circle of radius 0.05 centred 0.08 above its middle touches the capsule's
  // top (z = 0.03) at z = 0.03: distance 0.
  const auto cell = cell_with({"disc", CircleShape{{0.15, 0.08}, 0.05}, {}});
  const auto c = twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 0.0);
  EXPECT_NEAR(c.distance, 0.0, kTol);
  EXPECT_EQ(c.body, Body::link1);
  EXPECT_EQ(c.obstacle, 0U);
  // Turned by phi1 = 0.7 rad with the circle turned with it: still tangent.
  const double a = 0.7;
  const Vec2 along(std::cos(a), std::sin(a));
  const Vec2 normal(-std::sin(a), std::cos(a));
  const auto turned = cell_with({"disc", CircleShape{0.15 * along + 0.08 * normal, 0.05}, {}});
  EXPECT_NEAR(twolink::clearance(scara(), turned, Vec2(a, 0.0), 0.0).distance, 0.0, kTol);
  // Moved 0.01 further out: 0.01 apart.
  const auto apart = cell_with({"disc", CircleShape{{0.15, 0.09}, 0.05}, {}});
  EXPECT_NEAR(twolink::clearance(scara(), apart, Vec2(0.0, 0.0), 0.0).distance, 0.01, kTol);
}

TEST(CellDistance, CapsuleEndOnPolygonCorner) {
  // Link 2 runs (0.325,0)-(0.6,0). A square whose nearest corner (0.63, 0.04) lies
  // beyond the tip: the nearest point of link 2's axis is its end, 0.05 away
  // (a 3-4-5 triangle), so the capsule (radius 0.025) is 0.025 from it.
  const PolygonShape square{{0.63, 0.04}, {0.73, 0.04}, {0.73, 0.14}, {0.63, 0.14}};
  const auto cell = cell_with({"box", square, {}});
  const auto& o = cell.obstacles[0];
  EXPECT_NEAR(twolink::body_distance(scara(), cell, Body::link2, Vec2(0.0, 0.0), o, 0.0), 0.025,
              kTol);
  // The tool disc (radius 0 here) at the same tip: 0.05.
  EXPECT_NEAR(twolink::body_distance(scara(), cell, Body::tool, Vec2(0.0, 0.0), o, 0.0), 0.05,
              kTol);
  // Link 1 ends at the elbow (0.325, 0): sqrt(0.305^2 + 0.04^2) - 0.03.
  EXPECT_NEAR(twolink::body_distance(scara(), cell, Body::link1, Vec2(0.0, 0.0), o, 0.0),
              std::hypot(0.305, 0.04) - 0.03, kTol);
  const auto c = twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 0.0);
  EXPECT_EQ(c.body, Body::link2);
  EXPECT_NEAR(c.distance, 0.025, kTol);
}

TEST(CellDistance, LinkCrossingPolygonEdge) {
  // A wall across link 1 (y in [0.1, 0.15]): the axis crosses two of its edges, so
  // the distance is minus the capsule's radius (overlap); link 2 is clear of it.
  const PolygonShape wall{{0.1, -0.05}, {0.15, -0.05}, {0.15, 0.05}, {0.1, 0.05}};
  const auto cell = cell_with({"wall", wall, {}});
  const auto c = twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 0.0);
  EXPECT_EQ(c.body, Body::link1);
  EXPECT_NEAR(c.distance, -0.03, kTol);
  EXPECT_NEAR(
      twolink::body_distance(scara(), cell, Body::link2, Vec2(0.0, 0.0), cell.obstacles[0], 0.0),
      0.325 - 0.15 - 0.025, kTol);
}

TEST(CellDistance, NonConvexPolygonNotch) {
  // A block y in [0.55, 0.75], z in [-0.1, 0.1] with a notch y in [0.55, 0.7],
  // z in [-0.04, 0.04] cut from the arm's side. Link 2's end lies in the notch:
  // 0.04 from its sides (its convex hull would hold the link: distance 0).
  const PolygonShape notched{{0.55, -0.1}, {0.75, -0.1}, {0.75, 0.1},  {0.55, 0.1},
                             {0.55, 0.04}, {0.7, 0.04},  {0.7, -0.04}, {0.55, -0.04}};
  const auto cell = cell_with({"notched", notched, {}}, {0.0, 0.0}, 0.0);
  const auto c = twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 0.0);
  EXPECT_NEAR(c.distance, 0.04, kTol);
  // The same polygon listed the other way round gives the same distance.
  const PolygonShape reversed(notched.rbegin(), notched.rend());
  const auto cw = cell_with({"notched", reversed, {}}, {0.0, 0.0}, 0.0);
  EXPECT_NEAR(twolink::clearance(scara(), cw, Vec2(0.0, 0.0), 0.0).distance, 0.04, kTol);
  // A tip inside the material (the block's lower arm, at (0.6, -0.07)) is at
  // distance 0 from it: an arm whose link 2 reaches there.
  const Vec2 target(0.6 - 0.325, -0.07);  // from the elbow (0.325, 0)
  const Vec2 phi(0.0, std::atan2(target[1], target[0]));
  twolink::ArmParams arm = scara();
  arm.l2 = target.norm();
  EXPECT_NEAR(twolink::body_distance(arm, cw, Body::tool, phi, cw.obstacles[0], 0.0), 0.0, kTol);
}

TEST(CellMotion, WaypointsLinearBetweenAndHeldOutside) {
  ObstacleMotion m;
  m.waypoints = {{1.0, 0.0, 0.0}, {3.0, 0.2, -0.4}};
  EXPECT_TRUE(m.offset_at(0.0).isApprox(Vec2(0.0, 0.0)));
  EXPECT_TRUE(m.offset_at(2.0).isApprox(Vec2(0.1, -0.2)));
  EXPECT_TRUE(m.offset_at(5.0).isApprox(Vec2(0.2, -0.4)));
  EXPECT_NEAR(m.max_speed(), std::hypot(0.1, 0.2), kTol);
  ObstacleMotion v;
  v.velocity = Vec2(0.0, 0.2);
  EXPECT_TRUE(v.offset_at(-1.0).isZero());
  EXPECT_TRUE(v.offset_at(1.5).isApprox(Vec2(0.0, 0.3)));
}

TEST(CellDistance, MovingObstacleAtTimeAndSets) {
  // A part moving up at 0.2 m/s from z = -0.3 crosses link 2 (z = 0) at t = 1.5 s.
  Cell cell =
      cell_with({"part", CircleShape{{0.5, -0.3}, 0.04}, ObstacleMotion{Vec2(0.0, 0.2), {}}},
                {0.0, 0.0}, 0.0);
  EXPECT_NEAR(twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 0.0).distance, 0.26, kTol);
  EXPECT_NEAR(twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 1.5).distance, -0.04, kTol);
  EXPECT_TRUE(cell.has_moving());
  EXPECT_FALSE(cell.has_static());
  EXPECT_TRUE(std::isinf(
      twolink::clearance(scara(), cell, Vec2(0.0, 0.0), 1.5, ObstacleSet::static_only).distance));
}

// --- The `cell:` keys --------------------------------------------------------

const std::string kTask = "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 5, m2: 3, g: 0}\n"
                          "path: {knots: [[0.4, 0.2], [0.2, 0.4]]}\n"
                          "limits: {velocity: [3, 3], acceleration: [10, 10]}\n";

std::string parse_error(const std::string& cell) {
  return input_error_message([&] { twolink::io::parse_config(kTask + cell, "c.yaml"); });
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(CellConfig, ReadsEveryKey) {
  const auto c = twolink::io::parse_config(
      kTask + "cell:\n"
              "  link_radius: [0.03, 0.025]\n"
              "  tool_radius: 0.04\n"
              "  clearance: 0.01\n"
              "  obstacles:\n"
              "    - {name: fixture, circle: {center: [0.35, 0.10], radius: 0.05}}\n"
              "    - {name: wall, polygon: [[0.0, -0.5], [0.05, -0.5], [0.05, 0.5], [0.0, 0.5]]}\n"
              "    - {name: part, circle: {center: [0.6, -0.3], radius: 0.04},\n"
              "       motion: {velocity: [0.0, 0.2]}}\n"
              "    - {name: cart, polygon: [[0.7, 0], [0.8, 0], [0.8, 0.1]],\n"
              "       motion: {waypoints: [[0.0, 0.0, 0.0], [2.0, 0.0, 0.3]]}}\n",
      "c.yaml");
  ASSERT_TRUE(c.problem.cell);
  const Cell& cell = *c.problem.cell;
  EXPECT_EQ(cell.link_radius, Vec2(0.03, 0.025));
  EXPECT_DOUBLE_EQ(cell.tool(), 0.04);
  EXPECT_DOUBLE_EQ(cell.clearance, 0.01);
  ASSERT_EQ(cell.obstacles.size(), 4U);
  EXPECT_EQ(cell.obstacles[1].name, "wall");
  EXPECT_EQ(std::get<PolygonShape>(cell.obstacles[1].shape).size(), 4U);
  EXPECT_FALSE(cell.obstacles[0].moves());
  EXPECT_TRUE(cell.obstacles[2].moves());
  EXPECT_TRUE(cell.obstacles[3].offset_at(1.0).isApprox(Vec2(0.0, 0.15)));
}

TEST(CellConfig, ToolRadiusDefaultsToLink2) {
  const auto c = twolink::io::parse_config(kTask + "cell: {link_radius: [0.03, 0.02]}\n", "c.yaml");
  EXPECT_DOUBLE_EQ(c.problem.cell->tool(), 0.02);
  EXPECT_FALSE(twolink::io::parse_config(kTask, "c.yaml").problem.cell);
}

TEST(CellConfig, SelfIntersectingPolygon) {
  const auto e = parse_error("cell: {obstacles: [{name: bowtie, polygon: [[0.5, 0], [0.6, 0.1], "
                             "[0.6, 0], [0.5, 0.1]]}]}\n");
  EXPECT_TRUE(contains(e, "c.yaml:4")) << e;
  EXPECT_TRUE(contains(e, "obstacle 'bowtie' polygon is not a simple polygon")) << e;
  EXPECT_TRUE(contains(e, "self-intersection")) << e;
}

TEST(CellConfig, NegativeRadius) {
  const auto e =
      parse_error("cell: {obstacles: [{name: post, circle: {center: [0.5, 0], radius: -0.05}}]}\n");
  EXPECT_TRUE(contains(e, "obstacle 'post' circle.radius must be a radius >= 0 m, got -0.05")) << e;
  EXPECT_TRUE(contains(parse_error("cell: {link_radius: [0.03, -0.01]}\n"),
                       "cell.link_radius[1] must be non-negative, got -0.01"));
  EXPECT_TRUE(contains(parse_error("cell: {clearance: -0.001}\n"),
                       "cell.clearance must be non-negative, got -0.001"));
}

TEST(CellConfig, MissingOrRepeatedName) {
  auto e = parse_error("cell: {obstacles: [{circle: {center: [0.5, 0], radius: 0.05}}]}\n");
  EXPECT_TRUE(contains(e, "cell.obstacles[0] needs the key 'name'")) << e;
  e = parse_error("cell: {obstacles: [{name: a, circle: {center: [0.5, 0], radius: 0.05}},\n"
                  "                   {name: a, circle: {center: [0.7, 0], radius: 0.05}}]}\n");
  EXPECT_TRUE(contains(e, "c.yaml:5: cell.obstacles[1].name 'a' is the name of an obstacle before"))
      << e;
}

TEST(CellConfig, UnknownOrMissingShapeKey) {
  auto e = parse_error("cell: {obstacles: [{name: crate, box: [0.5, 0, 0.1, 0.1]}]}\n");
  EXPECT_TRUE(contains(e, "unknown key 'cell.obstacles[0].box'")) << e;
  e = parse_error("cell: {obstacles: [{name: crate}]}\n");
  EXPECT_TRUE(contains(e, "obstacle 'crate' needs exactly one shape: 'circle' or 'polygon'")) << e;
  e = parse_error("cell: {obstacles: [{name: c, circle: {centre: [0.5, 0], radius: 0.1}}]}\n");
  EXPECT_TRUE(contains(e, "unknown key 'obstacle 'c' circle.centre'")) << e;
}

TEST(CellConfig, BadMotion) {
  auto e = parse_error("cell: {obstacles: [{name: cart, circle: {center: [0.5, 0], radius: 0.05},\n"
                       "       motion: {waypoints: [[0, 0, 0], [2, 0, 0.3], [2, 0, 0.5]]}}]}\n");
  EXPECT_TRUE(contains(e, "obstacle 'cart' motion.waypoints[2] has t = 2 s, not after the entry "
                          "before (t = 2 s)"))
      << e;
  e = parse_error("cell: {obstacles: [{name: cart, circle: {center: [0.5, 0], radius: 0.05},\n"
                  "       motion: {waypoints: [[0, 0, 0]]}}]}\n");
  EXPECT_TRUE(contains(e, "obstacle 'cart' motion.waypoints must be a list of at least 2")) << e;
  e = parse_error("cell: {obstacles: [{name: cart, circle: {center: [0.5, 0], radius: 0.05},\n"
                  "       motion: {velocity: [0, 1], waypoints: [[0, 0, 0], [1, 0, 0]]}}]}\n");
  EXPECT_TRUE(contains(e, "needs exactly one of 'velocity'")) << e;
}

TEST(CellValidate, LibraryChecksWithoutTheReader) {
  // A cell built in code (as the Python module does) gets the same checks.
  Cell cell;
  cell.obstacles.push_back(
      {"bowtie", PolygonShape{{0.5, 0}, {0.6, 0.1}, {0.6, 0}, {0.5, 0.1}}, {}});
  EXPECT_TRUE(contains(input_error_message([&] { twolink::validate(cell); }),
                       "obstacle 'bowtie' polygon is not a simple polygon"));
  cell.obstacles[0] = {"a", CircleShape{{0.5, 0.0}, 0.1}, {}};
  cell.obstacles.push_back(cell.obstacles[0]);
  EXPECT_TRUE(
      contains(input_error_message([&] { twolink::validate(cell); }), "the name 'a' is taken"));
  cell.obstacles.pop_back();
  cell.obstacles[0].motion = ObstacleMotion{{}, {{1.0, 0, 0}, {0.5, 0, 0}}};
  EXPECT_TRUE(
      contains(input_error_message([&] { twolink::validate(cell); }), "the times must increase"));
}

}  // namespace
