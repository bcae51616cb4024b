// "Your arm, your task": geometric paths kept within a tolerance by both
// methods (checked at 10 kHz against the exact line or circle), the tip-speed
// cap, joint position limits, elbow auto, tf auto, profiles by arc length and
// the final rescale of the paper method.
#include <twolink/io/config.hpp>
#include <twolink/paper_method.hpp>
#include "support/input_error.hpp"

#include <twolink/planner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using std::numbers::pi;

constexpr double kDenseRate = 10000.0;  // [Hz] the sampling every check below uses
constexpr double kTolerance = 1e-4;     // [m] the default path tolerance

// A SCARA-like horizontal arm: 0.4 m + 0.3 m, g = 0.
Problem scara() {
  Problem p;
  p.arm.l1 = 0.4;
  p.arm.l2 = 0.3;
  p.arm.lc1 = 0.2;
  p.arm.lc2 = 0.15;
  p.arm.m1 = 5.0;
  p.arm.m2 = 3.0;
  p.arm.ma = 2.0;
  p.arm.mb = 1.0;
  p.arm.I1 = 0.0667;
  p.arm.I2 = 0.0225;
  p.arm.g = 0.0;
  p.limits.velocity = {3.0, 5.0};
  p.limits.acceleration = {10.0, 20.0};
  return p;
}

Problem on(Problem p, const GeometricPath& g) {
  p.geometry = g;
  p.knots = g.knots();
  return p;
}

MethodOptions with(Method m) {
  MethodOptions o;
  o.method = m;
  return o;
}

double line_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double r = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + r * d - p).norm();
}

// Largest value of f(tip) over a 10 kHz sampling of the result.
template <class F>
double dense_max(const Result& r, F f) {
  double worst = 0.0;
  for (const auto& s : sample(r, kDenseRate)) worst = std::max(worst, f(s));
  return worst;
}

class BothMethods : public ::testing::TestWithParam<Method> {};

TEST_P(BothMethods, TwoKnotLineStaysWithinTheDefaultTolerance) {
  const Vec2 a{0.45, 0.10}, b{0.20, 0.45};
  const auto g = GeometricPath::from_segments(a, {LineTo{b}});
  ASSERT_EQ(g.knots().size(), 2u);
  const Result r = plan(on(scara(), g), with(GetParam()));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.max_path_deviation);
  const double dense = dense_max(r, [&](const Sample& s) { return line_distance(a, b, s.tip); });
  EXPECT_LE(dense, kTolerance);
  EXPECT_LE(dense, *r.max_path_deviation);  // the continuous measure bounds the samples
  EXPECT_LE(*r.max_path_deviation, kTolerance);
  EXPECT_GT(r.problem.knots.size(), 2u);  // two knots alone are far off the line
  EXPECT_GT(r.path_refinements, 0);
}

TEST_P(BothMethods, FullCircleStaysWithinTheDefaultTolerance) {
  const Vec2 center{0.40, 0.0};
  const double radius = 0.15;
  const auto g =
      GeometricPath::from_segments(center + Vec2(radius, 0.0), {ArcAround{center, 360.0}});
  EXPECT_NEAR(g.length(), 2.0 * pi * radius, 1e-12);
  const Result r = plan(on(scara(), g), with(GetParam()));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double dense =
      dense_max(r, [&](const Sample& s) { return std::abs((s.tip - center).norm() - radius); });
  EXPECT_LE(dense, kTolerance);
  EXPECT_LE(dense, *r.max_path_deviation);
  EXPECT_LE(*r.max_path_deviation, kTolerance);
}

TEST_P(BothMethods, TipSpeedCapHolds) {
  Problem p = on(scara(), GeometricPath::from_segments(
                              {0.45, 0.10}, {LineTo{{0.45, 0.30}}, ArcAround{{0.30, 0.30}, 180.0},
                                             LineTo{{0.15, 0.18}}}));
  constexpr double kCap = 0.1;  // [m/s] below what the joint limits allow
  p.speed_limit = kCap;
  const Result r = plan(p, with(GetParam()));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double dense = dense_max(r, [](const Sample& s) { return s.speed; });
  EXPECT_LE(dense, r.max_tip_speed());
  EXPECT_LE(dense, kCap * (1.0 + 1e-9)) << "dense tip speed " << dense;
  ASSERT_TRUE(r.checks.tip_speed_ratio);
  EXPECT_TRUE(r.checks.holds(LimitKind::speed_limit));
  EXPECT_GT(dense, kCap * 0.99);  // the cap binds
}

TEST_P(BothMethods, CapAlsoBoundsAProfileAboveIt) {
  Problem p = on(scara(), GeometricPath::from_segments({0.45, 0.10}, {LineTo{{0.45, 0.40}}}));
  p.speed_limit = 0.2;
  p.arc_length_profile = ArcLengthProfile{{{0.0, 0.0}, {0.05, 0.5}, {0.25, 0.5}, {0.30, 0.0}}};
  const Result r = plan(p, with(GetParam()));
  ASSERT_NE(r.status.code, StatusCode::invalid_input) << r.status.message;
  EXPECT_LE(dense_max(r, [](const Sample& s) { return s.speed; }), 0.2 * (1.0 + 1e-9));
  for (const auto& b : r.problem.profile->breakpoints) EXPECT_LE(b.speed, 0.2);
}

TEST_P(BothMethods, PositionLimitViolationNamesTheJoint) {
  Problem p = on(scara(), GeometricPath::from_segments({0.45, 0.10}, {LineTo{{0.20, 0.40}}}));
  p.limits.position = std::array<Vec2, 2>{Vec2(-2.6, 2.6), Vec2(-2.6, 1.5)};
  MethodOptions o = with(GetParam());
  const std::string message = test::input_error_message([&] { plan(p, o); });
  EXPECT_NE(message.find("limits.position[1] (joint 2)"), std::string::npos) << message;
  EXPECT_NE(message.find("above its upper limit 1.5"), std::string::npos) << message;
  EXPECT_NE(message.find("between knots"), std::string::npos) << message;
  EXPECT_NE(message.find("t = "), std::string::npos) << message;
  // Planner::plan reports it as invalid input (exit code 2 in the CLI).
  Planner planner;
  Result r;
  EXPECT_EQ(planner.plan(p, o, r).code, StatusCode::invalid_input);
}

TEST_P(BothMethods, ElbowAutoPicksTheBranchWithinThePositionLimits) {
  Problem p = on(scara(), GeometricPath::from_segments({0.45, 0.10}, {LineTo{{0.20, 0.40}}}));
  p.elbow = Elbow::automatic;
  const MethodOptions o = with(GetParam());
  EXPECT_EQ(plan(p, o).problem.elbow, Elbow::positive);  // no position limits: positive
  p.limits.position = std::array<Vec2, 2>{Vec2(-2.6, 2.6), Vec2(-2.6, 2.6)};
  EXPECT_EQ(plan(p, o).problem.elbow, Elbow::positive);  // both keep them: positive
  p.limits.position = std::array<Vec2, 2>{Vec2(-4.0, 4.0), Vec2(-2.6, -0.1)};
  const Result r = plan(p, o);
  EXPECT_EQ(r.problem.elbow, Elbow::negative);
  for (const auto& s : sample(r, kDenseRate)) EXPECT_LE(s.phi[1], -0.1);
  p.limits.position = std::array<Vec2, 2>{Vec2(-4.0, 4.0), Vec2(-0.1, 0.1)};
  const std::string message = test::input_error_message([&] { plan(p, o); });
  EXPECT_NE(message.find("neither branch"), std::string::npos) << message;
}

TEST_P(BothMethods, ArcLengthProfileInsertsKnotsAtItsBreakpoints) {
  Problem p = on(scara(), GeometricPath::from_segments({0.45, 0.10}, {LineTo{{0.45, 0.40}}}));
  p.tolerance.reset();  // only the profile's knots
  p.arc_length_profile = ArcLengthProfile{{{0.0, 0.0}, {0.1, 0.2}, {0.2, 0.2}, {0.3, 0.0}}};
  const Result r = plan(p, with(GetParam()));
  ASSERT_EQ(r.problem.knots.size(), 4u);
  const auto& bp = r.problem.profile->breakpoints;
  ASSERT_EQ(bp.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(bp[k].knot, k + 1);
  EXPECT_NEAR(r.problem.knots[1][1], 0.20, 1e-12);
  EXPECT_NEAR(r.problem.knots[2][1], 0.30, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Task, BothMethods, ::testing::Values(Method::paper, Method::optimal),
                         [](const auto& param_info) {
                           return std::string(to_string(param_info.param));
                         });

// 73 knots on a circle with a profile: the speed fit breaks the limits the
// linear scaling had met; the final rescale restores them unless disabled.
Problem circle_73() {
  Problem p = scara();
  for (int k = 0; k <= 72; ++k) {
    const double theta = 2.0 * pi * k / 72.0;
    p.knots.push_back(Vec2(0.40, 0.0) + 0.15 * Vec2(std::cos(theta), std::sin(theta)));
  }
  p.profile =
      SpeedProfile{{{1, 0.0}, {7, 0.6}, {30, 0.6}, {37, 0.2}, {44, 0.6}, {67, 0.6}, {73, 0.0}}};
  return p;
}

TEST(PaperRescale, KeepsTheLimitsAfterTheFitUnlessDisabled) {
  MethodOptions o;
  o.paper.enforce_limits = false;
  const Result exact = plan(circle_73(), o);
  ASSERT_EQ(exact.status.code, StatusCode::limits_exceeded) << exact.status.message;
  EXPECT_EQ(exact.details_as<PaperDetails>()->limit_rescale, 1.0);
  o.paper.enforce_limits = true;
  const Result kept = plan(circle_73(), o);
  ASSERT_TRUE(kept.status.ok()) << kept.status.message;
  EXPECT_GT(kept.details_as<PaperDetails>()->limit_rescale, 1.0);
  const double ratio =
      std::max(kept.checks.velocity_ratio.maxCoeff(), kept.checks.acceleration_ratio.maxCoeff());
  EXPECT_NEAR(ratio, 1.0, 1e-9);
  for (const auto& s : sample(kept, kDenseRate)) {
    EXPECT_LE((s.dphi.cwiseAbs().array() / kept.problem.limits.velocity.array()).maxCoeff(),
              1.0 + 1e-9);
    EXPECT_LE((s.ddphi.cwiseAbs().array() / kept.problem.limits.acceleration.array()).maxCoeff(),
              1.0 + 1e-9);
  }
}

TEST(PaperTfAuto, MeetsTheBindingLimitWithoutAProfile) {
  Problem p = circle_73();
  p.profile.reset();
  const Result r = plan(p);  // tf unset: auto
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double ratio =
      std::max(r.checks.velocity_ratio.maxCoeff(), r.checks.acceleration_ratio.maxCoeff());
  EXPECT_NEAR(ratio, 1.0, 1e-6);
}

TEST(PaperTipSpeedCap, IsTheThirdLinearFactor) {
  Problem p = circle_73();
  p.profile.reset();
  p.speed_limit = 0.1;
  const Result r = plan(p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(r.details_as<PaperDetails>()->linear.lambda,
            r.details_as<PaperDetails>()->linear.lambda3);
  EXPECT_NEAR(r.max_tip_speed(), 0.1, 1e-9);
}

// A corner used to be rounded off by the joint splines, and a tolerance of 1e-9 m
// ran out of knots there. It is a stop now: each side is planned on its own, the
// tip rests at the corner, and the tight tolerance is met.
TEST(GeometricPath, CornerIsAStopThatMeetsATightTolerance) {
  Problem p = on(scara(), GeometricPath::from_segments(
                              {0.45, 0.10}, {LineTo{{0.45, 0.40}}, LineTo{{0.15, 0.40}}}));
  EXPECT_EQ(p.geometry->corners().size(), 1u);
  p.tolerance = 1e-9;
  MethodOptions o;
  o.method = Method::optimal;
  const Result r = plan(p, o);
  ASSERT_TRUE(r.has_motion()) << r.status.message;
  ASSERT_TRUE(r.max_path_deviation);
  EXPECT_LE(*r.max_path_deviation, 1e-9);
  const auto corner =
      std::find_if(r.problem.knots.begin(), r.problem.knots.end(),
                   [](const Vec2& k) { return (k - Vec2(0.45, 0.40)).norm() < 1e-12; });
  ASSERT_NE(corner, r.problem.knots.end());
  const double t = r.knot_times[static_cast<std::size_t>(corner - r.problem.knots.begin())];
  EXPECT_LE(r.tip_speed(t), 1e-9);
}

TEST(GeometricPath, DistanceAndPointOfAnEllipticalArc) {
  const auto g = GeometricPath::from_arcs({{{0.3, 1.8}, {1.0, 2.82}, 360.0, 270.0, 30}});
  ASSERT_EQ(g.knots().size(), 31u);
  for (std::size_t k = 0; k < g.knots().size(); ++k) {
    EXPECT_LT((g.point(g.knot_arc_lengths()[k]) - g.knots()[k]).norm(), 1e-10) << "knot " << k + 1;
    EXPECT_LT(g.distance(g.knots()[k]), 1e-12);
  }
  EXPECT_NEAR(g.distance({0.3, 1.8 - 2.82 - 0.01}), 0.01, 1e-9);  // below the lowest point
}

// --- The configuration keys ----------------------------------------------------

const std::string kArm =
    "arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5, m2: 3, g: 0}\n"
    "limits: {velocity: [3, 5], acceleration: [10, 20], position: [[-2.6, 2.6], [-2.6, 2.6]]}\n";

TEST(TaskConfig, SegmentsToleranceCapAndAutoKeys) {
  const auto c =
      io::parse_config(kArm + "elbow: auto\ntf: auto\nspeed_limit: 0.5\n"
                              "speed_fit: {enforce_limits: false}\n"
                              "path:\n  start: [0.45, 0.10]\n  segments:\n"
                              "    - line: {to: [0.45, 0.30]}\n"
                              "    - arc: {center: [0.30, 0.30], sweep_deg: 180}\n"
                              "  tolerance: 2.0e-4\n"
                              "speed_profile: {arc_length: [[0, 0], [0.05, 0.3], [0.6712, 0]]}\n",
                       "task.yaml");
  EXPECT_EQ(c.problem.elbow, Elbow::automatic);
  EXPECT_FALSE(c.method.paper.tf);
  EXPECT_FALSE(c.method.paper.enforce_limits);
  EXPECT_EQ(c.problem.speed_limit, 0.5);
  EXPECT_EQ(c.problem.tolerance, 2.0e-4);
  ASSERT_TRUE(c.problem.geometry);
  EXPECT_NEAR(c.problem.geometry->length(), 0.2 + 0.15 * pi, 1e-12);
  EXPECT_EQ(c.problem.knots.size(), 4u);  // the line's ends and two quarter arcs
  ASSERT_TRUE(c.problem.limits.position);
  EXPECT_EQ((*c.problem.limits.position)[1][0], -2.6);
  ASSERT_TRUE(c.problem.arc_length_profile);
  const Result r = plan(c.problem, c.method);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
}

TEST(TaskConfig, AbsentTfIsAutoAndANumberKeepsThePaperRule) {
  const std::string path = "path: {knots: [[0.45, 0.1], [0.3, 0.3], [0.2, 0.4]]}\n";
  EXPECT_FALSE(io::parse_config(kArm + path, "a.yaml").method.paper.tf);
  EXPECT_EQ(io::parse_config(kArm + path + "tf: 3\n", "b.yaml").method.paper.tf, 3.0);
}

TEST(TaskConfig, PaperExamplesKeepTheirDuration) {
  for (const char* file : {"paper-61.yaml", "paper-121.yaml"}) {
    const auto c = io::load_config_file(std::string(TWOLINK_SOURCE_DIR) + "/data/" + file);
    ASSERT_TRUE(c.method.paper.tf) << file;
    EXPECT_EQ(*c.method.paper.tf, 8.0 * pi) << file;
    EXPECT_FALSE(c.problem.geometry) << file;  // tolerance: none keeps the paper's knots
    EXPECT_FALSE(c.method.paper.enforce_limits) << file;
  }
}

TEST(TaskConfig, MessagesNameTheKeyAndValue) {
  const auto message = [](const std::string& text) {
    return test::input_error_message([&] { io::parse_config(text, "bad.yaml"); });
  };
  EXPECT_NE(message(kArm + "path: {start: [0.45, 0.1], segments: [{line: {to: [0.45, 0.1]}}]}\n")
                .find("path.segments[0].line.to (y=0.45, z=0.1) is the current point"),
            std::string::npos);
  EXPECT_NE(
      message(
          kArm +
          "path: {start: [0.45, 0.1], segments: [{arc: {center: [0.3, 0.1], sweep_deg: 400}}]}\n")
          .find("path.segments[0].arc.sweep_deg must be non-zero and at most 360 in magnitude, got "
                "400"),
      std::string::npos);
  EXPECT_NE(message(kArm + "path: {knots: [[0.45, 0.1], [0.3, 0.3]], tolerance: 1e-4}\n")
                .find("path.tolerance"),
            std::string::npos);
  EXPECT_NE(message(kArm + "path: {knots: [[0.45, 0.1], [0.3, 0.3]]}\nspeed_limit: -1\n")
                .find("speed_limit must be positive, got -1"),
            std::string::npos);
  EXPECT_NE(message(kArm + "path: {knots: [[0.45, 0.1], [0.3, 0.3]]}\nelbow: up\n").find("'auto'"),
            std::string::npos);
}

}  // namespace
