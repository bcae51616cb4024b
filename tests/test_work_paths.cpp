// Paths of a work cell: corners blended by circular fillets (exact geometry, the
// tip never stops and stays within the tolerance of the blended path, checked at
// 10 kHz), polylines, points files as CAD/CAM tools write them, the warning on
// knots that turn sharply, moving ends and starts from a moving arm, and the
// default method.
#include <twolink/io/config.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/planner.hpp>
#include <twolink/version.hpp>

#include "support/cli_fixture.hpp"
#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using std::numbers::pi;
using test::input_error_message;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kDenseRate = 10000.0;  // [Hz] the sampling every check below uses
constexpr double kBlend = 0.005;        // [m] the blend of the rectangle's corners
constexpr double kTolerance = 1e-4;     // [m] path.tolerance of the plans below
// Round-off of the fillet's construction (bisection on its radius, trigonometry).
constexpr double kGeometryRoundOff = 1e-12;  // [m]

// A SCARA (0.325 m + 0.275 m, g = 0) and its limits, as configuration text.
const std::string kArm =
    "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.0, mb: 0.5, "
    "I1: 0.035, I2: 0.016, g: 0.0}\n"
    "limits: {velocity: [3.0, 5.0], acceleration: [20.0, 40.0]}\n";
const std::vector<Vec2> kRectangle = {
    {0.30, -0.10}, {0.30, 0.10}, {0.20, 0.10}, {0.20, -0.10}, {0.30, -0.10}};
const std::string kRectanglePoints =
    "[[0.30, -0.10], [0.30, 0.10], [0.20, 0.10], [0.20, -0.10], [0.30, -0.10]]";

io::Config config(const std::string& yaml, const std::string& dir = ".") {
  return io::parse_config(kArm + yaml, "test.yaml", dir);
}

GeometricPath rectangle(double blend) {
  std::vector<SegmentSpec> lines;
  for (std::size_t i = 1; i < kRectangle.size(); ++i) lines.emplace_back(LineTo{kRectangle[i]});
  return GeometricPath::from_segments(kRectangle.front(), lines,
                                      std::vector<CornerRule>(lines.size() - 1, {blend}));
}

// --- Blend geometry ------------------------------------------------------------

TEST(CornerBlend, RectangleCornersBecomeQuarterCirclesOfRadiusR) {
  const GeometricPath g = rectangle(kBlend);
  EXPECT_TRUE(g.corners().empty());
  EXPECT_EQ(rectangle(0.0).corners().size(), 3u);
  // Two perpendicular lines: the fillet's radius is R, its tangent points R from
  // the corner; each corner trades 2 R of line for a quarter circle of radius R.
  ASSERT_EQ(g.segments().size(), 7u);
  for (std::size_t k = 1; k < 7; k += 2) {
    const Segment& arc = g.segments()[k];
    ASSERT_EQ(arc.kind, Segment::Kind::ellipse);
    EXPECT_NEAR(arc.axes[0], kBlend, kGeometryRoundOff);
    EXPECT_NEAR(std::abs(arc.theta1 - arc.theta0), 0.5 * pi, 1e-12);
    const Vec2 corner = kRectangle[(k + 1) / 2];
    EXPECT_NEAR((arc.from - corner).norm(), kBlend, kGeometryRoundOff);
    EXPECT_NEAR((arc.to - corner).norm(), kBlend, kGeometryRoundOff);
    for (int q = 0; q <= 100; ++q)
      EXPECT_LE((arc.point(arc.length * q / 100.0) - corner).norm(), kBlend + kGeometryRoundOff);
  }
  const double perimeter = 0.2 + 0.1 + 0.2 + 0.1;
  EXPECT_NEAR(g.length(), perimeter - 3 * 2 * kBlend + 3 * 0.5 * pi * kBlend, 1e-12);
  // The knots lie on the path, the fillets' ends among them.
  for (const Vec2& k : g.knots()) EXPECT_LE(g.distance(k), kGeometryRoundOff);
}

TEST(CornerBlend, LineIntoArcIsTangentAndWithinR) {
  // A line up (+z), then a counter-clockwise quarter circle that starts going +y:
  // a right turn of 90 degrees between a line and an arc; then a line that turns
  // left by 135 degrees off the arc's end.
  const Vec2 start{0.30, -0.20}, corner{0.30, 0.05}, center{0.30, 0.15};
  const std::vector<SegmentSpec> specs = {LineTo{corner}, ArcAround{center, 90.0},
                                          LineTo{{0.30, 0.25}}};
  const double blend = 0.01;
  EXPECT_EQ(GeometricPath::from_segments(start, specs).corners().size(), 2u);
  const GeometricPath g = GeometricPath::from_segments(start, specs, {{blend}, {0.0}});
  EXPECT_EQ(g.corners().size(), 1u);  // the second corner is kept (rule 0)
  ASSERT_EQ(g.segments().size(), 4u);
  const Segment& fillet = g.segments()[1];
  const double reach = std::max((fillet.from - corner).norm(), (fillet.to - corner).norm());
  EXPECT_NEAR(reach, blend, 1e-9 * blend);
  for (int q = 0; q <= 100; ++q)
    EXPECT_LE((fillet.point(fillet.length * q / 100.0) - corner).norm(), blend * (1.0 + 1e-9));
  // Tangent continuity at both ends of the fillet, which lies on the trimmed sides' ends.
  for (std::size_t k = 1; k < 3; ++k) {
    const Segment& a = g.segments()[k - 1];
    const Segment& b = g.segments()[k];
    EXPECT_LE((a.to - b.from).norm(), 1e-12);
    EXPECT_LE((a.tangent(a.length) - b.tangent(0.0)).norm(), 1e-9);
  }
  // The arc's trimmed part is still on its circle, and ends where it did.
  const Segment& arc = g.segments()[2];
  EXPECT_NEAR((arc.from - center).norm(), 0.10, 1e-12);
  EXPECT_LE((arc.to - Vec2(0.40, 0.15)).norm(), 1e-12);
  // Both corners blended: arc into line too, within R of its corner.
  const GeometricPath both = GeometricPath::from_segments(start, specs, {{blend}, {blend}});
  EXPECT_TRUE(both.corners().empty());
  ASSERT_EQ(both.segments().size(), 5u);
  const Segment& second = both.segments()[3];
  EXPECT_LE((second.from - Vec2(0.40, 0.15)).norm(), blend * (1.0 + 1e-9));
  EXPECT_LE((second.to - Vec2(0.40, 0.15)).norm(), blend * (1.0 + 1e-9));
  for (const Vec2& k : both.knots()) EXPECT_LE(both.distance(k), kGeometryRoundOff);
}

TEST(CornerBlend, TooLargeForItsSegmentsNamesTheCornerAndR) {
  EXPECT_THAT(input_error_message([] { rectangle(0.15); }),
              AllOf(HasSubstr("path.corner"), HasSubstr("R = 0.15 m"), HasSubstr("(y=0.2, z=0.1)"),
                    HasSubstr("needs 0.3 m of path.segments[1]"), HasSubstr("0.1 m long"),
                    HasSubstr("make the blend smaller")));
  EXPECT_THAT(input_error_message([] { rectangle(-0.01); }),
              AllOf(HasSubstr("R = -0.01"), HasSubstr("at least 0")));
  // A corner that turns back on itself has no fillet in front of it.
  EXPECT_THAT(input_error_message([] {
                GeometricPath::from_segments({0.3, 0.0}, {LineTo{{0.3, 0.1}}, LineTo{{0.3, 0.0}}},
                                             {{0.01}});
              }),
              AllOf(HasSubstr("turns back on itself"), HasSubstr("R = 0.01")));
}

TEST(CornerBlend, ConfigurationKeysAndTheirErrors) {
  const auto c = config("path: {polyline: " + kRectanglePoints + ", corner: {blend: 0.005}}\n");
  ASSERT_TRUE(c.problem.geometry);
  EXPECT_TRUE(c.problem.geometry->corners().empty());
  EXPECT_EQ(c.problem.knots, c.problem.geometry->knots());
  // A segment's own corner overrides path.corner.
  const auto s = config(
      "path: {start: [0.3, -0.2], corner: {blend: 0.01}, segments: [{line: {to: [0.3, 0.05]}, "
      "corner: stop}, {line: {to: [0.1, 0.05]}, corner: {blend: 0.02}}, {line: {to: [0.1, "
      "0.2]}}]}\n");
  EXPECT_EQ(s.problem.geometry->corners().size(), 1u);
  EXPECT_THAT(input_error_message([] {
                config("path: {polyline: " + kRectanglePoints + ", corner: {blend: 0.15}}\n");
              }),
              AllOf(HasSubstr("path.polyline"), HasSubstr("R = 0.15 m"),
                    HasSubstr("(y=0.2, z=0.1)"), HasSubstr("the polyline's segment [1]")));
  EXPECT_THAT(input_error_message([] {
                config("path: {polyline: " + kRectanglePoints + ", corner: {blend: 0}}\n");
              }),
              AllOf(HasSubstr("path.corner.blend"), HasSubstr("positive"), HasSubstr("stop")));
  EXPECT_THAT(input_error_message(
                  [] { config("path: {polyline: " + kRectanglePoints + ", corner: round}\n"); }),
              AllOf(HasSubstr("path.corner"), HasSubstr("'round'")));
  EXPECT_THAT(input_error_message(
                  [] { config("path: {knots: " + kRectanglePoints + ", corner: stop}\n"); }),
              HasSubstr("path.corner needs path.segments, path.polyline"));
  EXPECT_THAT(input_error_message([] {
                config("path: {start: [0.3, -0.2], segments: [{line: {to: [0.3, 0.05]}, corner: "
                       "stop}]}\n");
              }),
              HasSubstr("path.segments[0].corner is the corner at the end of the last segment"));
}

// The plan of the rectangle with blended corners, sampled at 10 kHz.
TEST(CornerBlend, TheTipNeverStopsAndStaysWithinTheBlendedPath) {
  const auto c = config("path: {polyline: " + kRectanglePoints +
                        ", corner: {blend: 0.005}, tolerance: 1.0e-4}\n");
  EXPECT_EQ(c.method.method, Method::optimal);
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(r.checks.all_hold());
  const GeometricPath& blended = *c.problem.geometry;
  const auto samples = sample(r, kDenseRate);
  std::array<double, 3> nearest{1.0, 1.0, 1.0};
  double slowest = 1e9, farthest = 0.0;
  // Away from the start and end (rest there), the tip keeps moving.
  constexpr double kEndWindow = 0.05;  // [s]
  for (const auto& s : samples) {
    farthest = std::max(farthest, blended.distance(s.tip));
    for (std::size_t k = 0; k < 3; ++k)
      nearest[k] = std::min(nearest[k], (s.tip - kRectangle[k + 1]).norm());
    if (s.t > kEndWindow && s.t < r.duration - kEndWindow) slowest = std::min(slowest, s.speed);
  }
  EXPECT_LE(farthest, kTolerance * (1.0 + 1e-6));
  for (double d : nearest) EXPECT_LE(d, kBlend);
  // A stop at a corner would bring this to 0; a quarter circle of 5 mm is taken at
  // speed (0.13 m/s here).
  EXPECT_GT(slowest, 0.05);
}

// --- Points files ----------------------------------------------------------------

class PointsFiles : public test::TempFolderTest {
 protected:
  PointsFiles() : TempFolderTest("points") {}
  std::string put(const std::string& name, const std::string& text) {
    test::cli::write_text(root_ / name, text);
    return (root_ / name).string();
  }
};

TEST_F(PointsFiles, EveryCsvVariantReadsTheSamePoints) {
  const std::vector<Vec2> want = {{0.30, -0.10}, {0.30, 0.10}, {0.20, 0.10}};
  const auto header = io::read_points_csv(put("a.csv", "y,z\n0.30,-0.10\n0.30,0.10\n0.20,0.10\n"));
  const auto bare = io::read_points_csv(put("b.csv", "0.30,-0.10\n0.30,0.10\n0.20,0.10\n"));
  io::PointColumns xy;
  xy.names = {"x", "y"};
  xy.named = true;
  const auto named = io::read_points_csv(
      put("c.csv", "id,x,y,feed\n1,0.30,-0.10,5\n2,0.30,0.10,5\n3,0.20,0.10,5\n"), xy);
  io::PointColumns mm;
  mm.scale = 1e-3;
  // Millimetres, and every segment's end repeated as the next one's start.
  const auto cad =
      io::read_points_csv(put("d.csv", "300,-100\n300,100\n300,100\n200,100\n200,100\n"), mm);
  EXPECT_EQ(cad.repeated_dropped, 2u);
  for (const auto* read : {&header, &bare, &named, &cad}) {
    ASSERT_EQ(read->points.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i)
      EXPECT_LE((read->points[i] - want[i]).norm(), 1e-15);
  }
  EXPECT_EQ(header.repeated_dropped, 0u);
}

TEST_F(PointsFiles, ConfigurationKeysReadThemAndCountTheRepeats) {
  put("cad.csv", "X,Y,Z\n300,-100,0\n300,100,0\n300,100,0\n200,100,0\n200,-100,0\n200,-100,0\n"
                 "300,-100,0\n");
  const auto c =
      config("path: {polyline_file: cad.csv, columns: [X, Y], unit: mm, corner: {blend: 0.005}}\n",
             root_.string());
  EXPECT_EQ(c.path_notes.repeated_points_dropped, 2u);
  EXPECT_EQ(c.path_notes.source, (root_ / "cad.csv").string());
  const auto inline_polyline =
      config("path: {polyline: " + kRectanglePoints + ", corner: {blend: 0.005}}\n");
  ASSERT_EQ(c.problem.knots.size(), inline_polyline.problem.knots.size());
  for (std::size_t i = 0; i < c.problem.knots.size(); ++i)
    EXPECT_LE((c.problem.knots[i] - inline_polyline.problem.knots[i]).norm(), 1e-15);
  // knots_file reads the same way, its repeats dropped too.
  put("k.csv", "1,1\n1,1\n1.5,1.5\n2,1\n");
  const auto k = io::parse_config("path: {knots_file: k.csv}\n"
                                  "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n",
                                  "t.yaml", root_.string());
  EXPECT_EQ(k.problem.knots.size(), 3u);
  EXPECT_EQ(k.path_notes.repeated_points_dropped, 1u);
}

TEST_F(PointsFiles, MessagesNameTheFileAndTheColumn) {
  const std::string f = put("e.csv", "a,b\n1,2\n2,3\n");
  EXPECT_EQ(input_error_message([&] { io::read_points_csv(f); }),
            f + ":1: expected the columns 'y,z' in the header, got 'a,b' (no column 'y'; "
                "path.columns: [Y, Z] names the columns to read)");
  io::PointColumns named;
  named.names = {"x", "y"};
  named.named = true;
  const std::string g = put("g.csv", "1,2\n2,3\n");
  EXPECT_THAT(input_error_message([&] { io::read_points_csv(g, named); }),
              AllOf(HasSubstr(g + ":1"), HasSubstr("path.columns"), HasSubstr("no header")));
  EXPECT_THAT(input_error_message(
                  [&] { config("path: {polyline_file: g.csv, unit: inch}\n", root_.string()); }),
              AllOf(HasSubstr("path.unit"), HasSubstr("'inch'")));
  EXPECT_THAT(input_error_message([&] { config("path: {polyline: [[0.3, 0.1]], unit: mm}\n"); }),
              HasSubstr("path.unit needs path.knots_file or path.polyline_file"));
}

// --- Knots that turn sharply -------------------------------------------------------

TEST(KnotCorners, TheFiveKnotRectangleWarnsAndReportsItsChordDeviation) {
  const auto c = config("path: {knots: " + kRectanglePoints + "}\n");
  ASSERT_EQ(c.path_notes.warnings.size(), 1u);
  const std::string& w = c.path_notes.warnings.front();
  EXPECT_THAT(w,
              AllOf(HasSubstr("path.knots"), HasSubstr("30 degrees"),
                    HasSubstr("knot 2 (y=0.3, z=0.1, 90.0 deg)"), HasSubstr("knot 3"),
                    HasSubstr("knot 4"), HasSubstr("path.polyline"), HasSubstr("path.segments")));
  EXPECT_THAT(w, ::testing::Not(HasSubstr("knot 5")));
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  // The splines leave the chords by centimetres at 90 degree corners.
  const auto chord_deviation = r.max_chord_deviation();
  ASSERT_TRUE(chord_deviation);
  EXPECT_GT(*chord_deviation, 0.01);
  double dense = 0.0;
  for (const auto& s : sample(r, kDenseRate)) {
    double d = 1e9;
    for (std::size_t i = 0; i + 1 < kRectangle.size(); ++i) {
      const Vec2 a = kRectangle[i], b = kRectangle[i + 1], e = b - a;
      const double u = std::clamp((s.tip - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      d = std::min(d, (a + u * e - s.tip).norm());
    }
    dense = std::max(dense, d);
  }
  // Measured per chord, it is at least the distance to the nearest chord.
  EXPECT_GE(*chord_deviation, dense * (1.0 - 1e-9));
  // Gentle knots and exact geometries do not warn.
  EXPECT_TRUE(config("path: {knots: [[0.3, 0.0], [0.31, 0.05], [0.3, 0.1]]}\n")
                  .path_notes.warnings.empty());
  const auto poly = config("path: {polyline: " + kRectanglePoints + "}\n");
  EXPECT_TRUE(poly.path_notes.warnings.empty());
  EXPECT_FALSE(plan(poly.problem, poly.method).max_chord_deviation());
}

// --- Moving ends ------------------------------------------------------------------

const std::string kLineUp = "path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]";
const std::string kLineOn = "path: {start: [0.30, 0.05], segments: [{line: {to: [0.30, 0.20]}}]";

TEST(MovingEnds, APlanEndingAtASpeedJoinsOneStartingAtIt) {
  const auto a = config(kLineUp + ", end_speed: 0.3}\n");
  const auto b = config(kLineOn + ", start_speed: 0.3}\n");
  const Result ra = plan(a.problem, a.method), rb = plan(b.problem, b.method);
  ASSERT_TRUE(ra.status.ok()) << ra.status.message;
  ASSERT_TRUE(rb.status.ok()) << rb.status.message;
  EXPECT_TRUE(ra.checks.all_hold());
  EXPECT_TRUE(rb.checks.all_hold());
  const JointState end = ra.state(ra.duration), start = rb.state(0.0);
  EXPECT_LE((end.phi - start.phi).norm(), 1e-9);
  // Both are the joint velocity of 0.3 m/s along the line, up to the planned
  // paths' direction there (within path.tolerance of the line).
  EXPECT_GT(end.dphi.norm(), 0.1);
  EXPECT_LE((end.dphi - start.dphi).norm(), 1e-3 * end.dphi.norm());
  EXPECT_NEAR(ra.tip_speed(ra.duration), 0.3, 1e-9);
  EXPECT_NEAR(rb.tip_speed(0.0), 0.3, 1e-9);
  // At rest by default.
  EXPECT_NEAR(ra.tip_speed(0.0), 0.0, 1e-12);
  EXPECT_NEAR(rb.tip_speed(rb.duration), 0.0, 1e-12);
}

TEST(MovingEnds, AStartStateSampledMidPlanContinuesThePlan) {
  const auto a = config(kLineUp + "}\n");
  const Result ra = plan(a.problem, a.method);
  ASSERT_TRUE(ra.status.ok()) << ra.status.message;
  const double t_mid = 0.5 * ra.duration;
  const JointState mid = ra.state(t_mid);
  const Vec2 tip = forward_kinematics(a.problem.arm, mid.phi);
  io::Config b = config(kLineUp + "}\n");
  b.problem.geometry = GeometricPath::from_segments(tip, {LineTo{{0.30, 0.05}}});
  b.problem.knots = b.problem.geometry->knots();
  b.problem.start_state = StartState{mid.phi, mid.dphi};
  const Result rb = plan(b.problem, b.method);
  ASSERT_TRUE(rb.status.ok()) << rb.status.message;
  EXPECT_NEAR(rb.problem.start_speed, (jacobian(a.problem.arm, mid.phi) * mid.dphi).norm(), 1e-12);
  const JointState first = rb.state(0.0);
  EXPECT_LE((first.phi - mid.phi).norm(), 1e-9);
  EXPECT_LE((first.dphi - mid.dphi).norm(), 2e-3 * mid.dphi.norm());
  // The rest of the time-optimal plan is time-optimal from its middle on.
  EXPECT_NEAR(rb.duration, ra.duration - t_mid, 0.01 * ra.duration);
  for (double f : {0.25, 0.5, 0.75}) {
    const double tau = f * rb.duration;
    EXPECT_LE((rb.state(tau).phi - ra.state(t_mid + tau).phi).norm(), 0.01);
  }
}

TEST(MovingEnds, StartStateMustBeOnThePathAndAlongIt) {
  io::Config c = config(kLineUp + "}\n");
  const Vec2 phi = inverse_kinematics(c.problem.arm, {0.30, -0.20});
  const Mat2 jinv = jacobian(c.problem.arm, phi).inverse();
  // Moving the tip sideways (along +y) while the path goes along +z: 90 degrees.
  c.problem.start_state = StartState{phi, jinv * Vec2(0.2, 0.0)};
  EXPECT_THAT(input_error_message([&] { plan(c.problem, c.method); }),
              AllOf(HasSubstr("start_state.dphi"), HasSubstr("1.5708 rad"), HasSubstr("90 deg"),
                    HasSubstr("tangent")));
  c.problem.start_state = StartState{phi + Vec2(0.01, 0.0), jinv * Vec2(0.0, 0.2)};
  EXPECT_THAT(input_error_message([&] { plan(c.problem, c.method); }),
              AllOf(HasSubstr("start_state.phi"), HasSubstr("from the path's start")));
  // Through the configuration, with the key's line.
  const std::string yaml = kLineUp + "}\nstart_state: {phi: [" + std::to_string(phi[0]) + ", " +
                           std::to_string(phi[1]) + "], dphi: [0.1]}\n";
  EXPECT_THAT(input_error_message([&] { config(yaml); }),
              AllOf(HasSubstr("start_state.dphi"), HasSubstr("2 entries")));
}

TEST(MovingEnds, ThePaperMethodRefusesThemByName) {
  for (const std::string key : {"start_speed: 0.2", "end_speed: 0.2"}) {
    const auto c = config("method: paper\n" + kLineUp + ", " + key + "}\n");
    EXPECT_THAT(
        input_error_message([&] { plan(c.problem, c.method); }),
        AllOf(HasSubstr("method 'paper'"), HasSubstr("path." + key.substr(0, key.find(':')))));
  }
  const auto jerk = config(kLineUp + ", end_speed: 0.2}\n", ".");
  io::Config j = jerk;
  j.problem.limits.jerk = Vec2(1000.0, 1000.0);
  // Generous: a moving end is solved by Ipopt, slow under the sanitizers.
  j.method.optimal.jerk.time_limit = 120.0;
  // With a jerk limit the optimal method plans a moving end too (test_jerk_moving_ends),
  // on the Ipopt fallback: a build without it refuses, naming the missing solver.
  if (kWithIpopt) {
    const Result moving = plan(j.problem, j.method);
    ASSERT_TRUE(moving.has_motion()) << moving.status.message;
    EXPECT_NEAR(moving.tip_speed(moving.duration), 0.2, 1e-9);
  } else {
    EXPECT_THAT(input_error_message([&] { plan(j.problem, j.method); }),
                HasSubstr("TWOLINK_WITH_IPOPT=OFF"));
  }
  EXPECT_THAT(input_error_message([] { config(kLineUp + ", end_speed: -1}\n"); }),
              AllOf(HasSubstr("path.end_speed"), HasSubstr("-1")));
}

TEST(MovingEnds, AnEndSpeedBeyondTheLimitsIsInfeasible) {
  const auto c = config(kLineUp + ", end_speed: 50}\n");
  const Result r = plan(c.problem, c.method);
  EXPECT_EQ(r.status.code, StatusCode::infeasible);
  EXPECT_THAT(r.status.message, HasSubstr("path.end_speed 50 m/s"));
}

// --- The default method ----------------------------------------------------------

TEST(DefaultMethod, OptimalUnlessTheFileSaysPaper) {
  EXPECT_EQ(config("path: {knots: [[0.3, 0.0], [0.3, 0.1]]}\n").method.method, Method::optimal);
  EXPECT_EQ(config("method: paper\npath: {knots: [[0.3, 0.0], [0.3, 0.1]]}\n").method.method,
            Method::paper);
  EXPECT_EQ(io::paper_example_config(61).method.method, Method::paper);
  EXPECT_EQ(io::paper_example_config(121).method.method, Method::paper);
  for (const char* file : {"data/paper-61.yaml", "data/paper-121.yaml", "docs/own-arm.yaml",
                           "examples/scara/scara.yaml"})
    EXPECT_EQ(io::load_config_file(std::string(TWOLINK_SOURCE_DIR) + "/" + file).method.method,
              Method::paper)
        << file;
}

// --- The command line: warnings only beside a written plan -----------------------

class WorkPathsCli : public test::cli::Cli {};

TEST_F(WorkPathsCli, KnotWarningOnlyWhenAPlanIsWritten) {
  config("method: optimal\n" + kArm + "path: {knots: " + kRectanglePoints + "}\n");
  const auto ok = run({"plan", "config.yaml", "-o", "out"});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_THAT(ok.err, AllOf(::testing::StartsWith("warning: path.knots"), HasSubstr("knot 2")));
  EXPECT_EQ(std::count(ok.err.begin(), ok.err.end(), '\n'), 1);
  const auto summary = test::cli::read_json(out() / "summary.json");
  EXPECT_GT(summary["final"]["max_chord_deviation"].get<double>(), 0.01);
  // Invalid input: the one error line.
  const auto bad = run({"plan", "config.yaml", "-o", "out2", "--set", "speed_limit=-1"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, ::testing::StartsWith("error: "));
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
}

TEST_F(WorkPathsCli, TheReportCountsTheRepeatedPoints) {
  file("cad.csv", "300,-100\n300,100\n300,100\n200,100\n");
  config("method: optimal\n" + kArm +
         "path: {polyline_file: cad.csv, unit: mm, corner: {blend: 0.005}}\n");
  const auto r = run({"plan", "config.yaml", "-o", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("path: 1 repeated points dropped from"));
  EXPECT_EQ(r.err, "");
  // summary.json counts them too, and --json prints the same summary.
  const auto summary = test::cli::read_json(out() / "summary.json");
  EXPECT_EQ(summary["path"]["repeated_points_dropped"].get<int>(), 1);
  EXPECT_THAT(summary["path"]["file"].get<std::string>(), HasSubstr("cad.csv"));
  const auto js = run({"plan", "config.yaml", "--json"});
  ASSERT_EQ(js.code, 0) << js.err;
  EXPECT_THAT(js.out, HasSubstr("\"repeated_points_dropped\": 1"));
  // A path without a points file has no such entry.
  config("method: optimal\n" + kArm + "path: {polyline: [[0.3, -0.1], [0.3, 0.1]]}\n");
  ASSERT_EQ(run({"plan", "config.yaml", "-o", "out3"}).code, 0);
  EXPECT_FALSE(
      test::cli::read_json(out().parent_path() / "out3" / "summary.json").contains("path"));
}

}  // namespace
