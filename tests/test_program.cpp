// Work cycles: stop corners (the tip rests exactly at every corner of a
// rectangle and stays within the tolerance of it, checked at 10 kHz), and
// programs of moves with dwells and per-move payloads (the torques checked by
// inverse dynamics with each move's arm, the trajectory continuous across the
// moves), read from `moves:` and written with the move column and records.
#include <twolink/io/config.hpp>
#include <twolink/io/plan_writer.hpp>
#include "support/input_error.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/optimal.hpp>
#include <twolink/planner.hpp>
#include <twolink/program.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace twolink;

constexpr double kDenseRate = 10000.0;  // [Hz] the sampling every check below uses
constexpr double kTolerance = 1e-4;     // [m] path.tolerance of the cases
constexpr double kRest = 1e-9;          // [m/s] "the tip is at rest"
// Relative slack of a limit on sampled values, beyond the method's own check
// tolerance (the optimal method's grid keeps limits to kOptimalLimitTolerance).
constexpr double kLimitSlack = 1e-9;

// A SCARA: 0.325 m + 0.275 m, g = 0.
const char* const kArm =
    "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.2,\n"
    "      I1: 0.035, I2: 0.016, g: 0.0}\n"
    "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0]}\n";

io::Config parse(const std::string& body) {
  return io::parse_config(std::string(kArm) + body, "test.yaml");
}

const std::string kRectangle = "path:\n"
                               "  start: [0.30, -0.10]\n"
                               "  segments:\n"
                               "    - line: {to: [0.30, 0.10]}\n"
                               "    - line: {to: [0.20, 0.10]}\n"
                               "    - line: {to: [0.20, -0.10]}\n"
                               "    - line: {to: [0.30, -0.10]}\n"
                               "  tolerance: 1.0e-4\n";

const std::vector<Vec2> kCorners = {{0.30, 0.10}, {0.20, 0.10}, {0.20, -0.10}};

// Every limit of the problem holds on the dense samples.
void expect_limits_hold(const Result& r) {
  const JointLimits& lim = r.problem.limits;
  const double slack = r.checks.tolerance + kLimitSlack;
  for (const Sample& s : sample(r, kDenseRate)) {
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.dphi[j]), lim.velocity[j] * (1.0 + slack)) << "t " << s.t;
      ASSERT_LE(std::abs(s.ddphi[j]), lim.acceleration[j] * (1.0 + slack)) << "t " << s.t;
      ASSERT_LE(std::abs(s.tau[j]), (*lim.torque)[j] * (1.0 + slack)) << "t " << s.t;
    }
  }
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

// The joined plan's velocity and acceleration maxima (the parts' own): never
// below the dense sampling, and the largest of every part (within the sampling's
// reach of a peak between samples).
void expect_maxima_bound_the_samples(const Result& r) {
  Vec2 velocity = Vec2::Zero(), acceleration = Vec2::Zero();
  for (const Sample& s : sample(r, kDenseRate)) {
    velocity = velocity.cwiseMax(s.dphi.cwiseAbs());
    acceleration = acceleration.cwiseMax(s.ddphi.cwiseAbs());
  }
  for (int j = 0; j < 2; ++j) {
    EXPECT_GE(r.maxima.velocity[j], velocity[j]) << "joint " << j;
    EXPECT_LE(r.maxima.velocity[j], velocity[j] * (1.0 + 1e-3)) << "joint " << j;
    EXPECT_GE(r.maxima.acceleration[j], acceleration[j]) << "joint " << j;
    EXPECT_LE(r.maxima.acceleration[j], acceleration[j] * (1.0 + 1e-2)) << "joint " << j;
  }
}

class StopCorners : public ::testing::TestWithParam<const char*> {};

// The rectangle from four lines: with stop corners (the default) the tip rests
// exactly at each corner and never leaves the rectangle by more than the
// tolerance. A C2 joint spline through the corners (the old behaviour) rounds
// them off, passing them at speed.
TEST_P(StopCorners, RectangleRestsAtEveryCornerAndStaysOnIt) {
  io::Config c = parse(std::string("method: ") + GetParam() + "\n" + kRectangle);
  const GeometricPath rectangle = *c.problem.geometry;
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.has_motion()) << r.status.message;
  for (const Sample& s : sample(r, kDenseRate))
    ASSERT_LE(rectangle.distance(s.tip), kTolerance) << "t " << s.t;
  // The corners are knots of the joined result; the tip rests there.
  for (const Vec2& corner : kCorners) {
    const auto it = std::find_if(r.problem.knots.begin(), r.problem.knots.end(),
                                 [&](const Vec2& k) { return (k - corner).norm() < 1e-12; });
    ASSERT_NE(it, r.problem.knots.end());
    const double t = r.knot_times[static_cast<std::size_t>(it - r.problem.knots.begin())];
    EXPECT_LE(r.tip_speed(t), kRest) << "corner (" << corner[0] << ", " << corner[1] << ")";
    EXPECT_LE((r.tip(t) - corner).norm(), kTolerance);
    // Just before and after, it moves: a stop, not a standstill.
    EXPECT_GT(r.tip_speed(t - 0.01), 1e-3);
    EXPECT_GT(r.tip_speed(t + 0.01), 1e-3);
  }
  ASSERT_TRUE(r.max_path_deviation);
  EXPECT_LE(*r.max_path_deviation, kTolerance);
  expect_limits_hold(r);
  expect_maxima_bound_the_samples(r);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, StopCorners, ::testing::Values("optimal", "paper"));

TEST(StopCorners, TangentJoinsAreNoCorners) {
  // A line into a tangent arc: one part, the motion as before (no rest inside).
  io::Config c =
      parse("method: optimal\npath:\n  start: [0.45, 0.10]\n  segments:\n"
            "    - line: {to: [0.45, 0.20]}\n    - arc: {center: [0.35, 0.20], sweep_deg: 90}\n");
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.has_motion());
  EXPECT_NE(r.details_as<OptimalDetails>(), nullptr);
}

// A three-move pick-and-place program: pick, carry along an arc, return empty.
const std::string kProgram =
    "method: optimal\n"
    "speed_limit: 1.0\n"
    "moves:\n"
    "  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}\n"
    "    dwell: 0.15\n"
    "    payload: 0.0\n"
    "  - path: {segments: [{arc: {center: [0.20, 0.05], sweep_deg: 90}},\n"
    "                      {line: {to: [0.10, 0.15]}}]}\n"
    "    payload: 1.2\n"
    "    speed_limit: 0.8\n"
    "    dwell: 0.10\n"
    "  - path: {segments: [{line: {to: [0.30, -0.20]}}]}\n";

TEST(Program, ThreeMovesWithDwellsPayloadsAndOneContinuousTrajectory) {
  const io::Config c = parse(kProgram);
  ASSERT_EQ(c.program.moves.size(), 3u);
  EXPECT_EQ(c.program.moves[0].problem.arm.mb, 0.0);
  EXPECT_EQ(c.program.moves[1].problem.arm.mb, 1.2);
  EXPECT_EQ(c.program.moves[2].problem.arm.mb, 0.2);  // the top-level arm.mb
  EXPECT_EQ(c.program.moves[1].problem.speed_limit, 0.8);
  EXPECT_EQ(c.program.moves[2].problem.speed_limit, 1.0);
  const Result r = plan(c.program, c.method);
  ASSERT_TRUE(r.has_motion()) << r.status.message;
  ASSERT_EQ(r.moves.size(), 3u);

  // The timeline: each move starts after the previous one's dwell; tf includes them.
  EXPECT_EQ(r.moves[0].t_start, 0.0);
  EXPECT_NEAR(r.moves[1].t_start, r.moves[0].t_end + 0.15, 1e-12);
  EXPECT_NEAR(r.moves[2].t_start, r.moves[1].t_end + 0.10, 1e-12);
  EXPECT_NEAR(r.duration, r.moves[2].t_end, 1e-12);
  for (const MoveRecord& m : r.moves) {
    EXPECT_GT(m.duration(), 0.0);
    EXPECT_FALSE(m.binding_limit.empty());
    ASSERT_TRUE(m.max_path_deviation);
    EXPECT_LE(*m.max_path_deviation, kTolerance);
  }
  // The dwells: at rest, in place, for their whole length.
  for (std::size_t k = 0; k < 2; ++k) {
    const MoveRecord& m = r.moves[k];
    const JointState a = r.state(m.t_end);
    for (double f : {0.0, 0.3, 0.7, 1.0}) {
      const double t = m.t_end + f * m.dwell;
      const JointState s = r.state(t);
      EXPECT_LE((s.phi - a.phi).norm(), 1e-12) << "move " << k << " t " << t;
      EXPECT_LE(r.tip_speed(t), kRest) << "move " << k << " t " << t;
    }
  }
  // The torques are each move's arm's: inverse dynamics with its payload, which
  // the top-level arm (mb 0.2 kg) would get wrong while the arm moves.
  const auto samples = sample(r, kDenseRate);
  double payload_effect = 0.0;
  for (const Sample& s : samples) {
    const std::size_t k = r.move_at(s.t);
    ASSERT_EQ(s.move, k);
    ArmParams arm = r.problem.arm;
    arm.mb = c.program.moves[k].problem.arm.mb;
    const Vec2 tau = inverse_dynamics(arm, s.phi, s.dphi, s.ddphi);
    EXPECT_LE((s.tau - tau).norm(), 1e-9) << "t " << s.t;
    ArmParams top = arm;
    top.mb = 0.2;  // the top-level arm.mb
    payload_effect =
        std::max(payload_effect, (inverse_dynamics(top, s.phi, s.dphi, s.ddphi) - tau).norm());
  }
  EXPECT_GT(payload_effect, 0.1);  // [N m] the payloads change the torques
  // Continuous: no sample jumps farther than the velocity limit allows.
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dt = samples[i].t - samples[i - 1].t;
    const Vec2 step = (samples[i].phi - samples[i - 1].phi).cwiseAbs();
    const double slack = 1.0 + r.checks.tolerance;
    ASSERT_LE(step[0], 3.0 * dt * slack + 1e-12) << "t " << samples[i].t;
    ASSERT_LE(step[1], 5.0 * dt * slack + 1e-12) << "t " << samples[i].t;
  }
  // Each move's boundaries: the joint state at rest at both ends.
  for (const MoveRecord& m : r.moves) {
    EXPECT_LE(r.state(m.t_start).dphi.norm(), 1e-12);
    EXPECT_LE(r.state(m.t_end).dphi.norm(), 1e-12);
  }
  // The second move's own cap, 0.8 m/s, holds within it.
  for (const Sample& s : samples) {
    if (s.move == 1) {
      ASSERT_LE(s.speed, 0.8 * (1.0 + r.checks.tolerance));
    }
  }
  expect_limits_hold(r);
  expect_maxima_bound_the_samples(r);
}

TEST(Program, WritesTheMoveColumnAndTheMoveRecords) {
  const io::Config c = parse(kProgram);
  const Result r = plan(c.program, c.method);
  const auto samples = sample(r, 100.0);
  const std::string csv = io::trajectory_csv(samples, true);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.substr(header.rfind(',') + 1), "move");
  std::size_t rows = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_EQ(std::stoul(line.substr(line.rfind(',') + 1)), r.move_at(t)) << line;
  }
  EXPECT_EQ(rows, samples.size());
  const auto s = nlohmann::json::parse(io::summary_json(r, samples, 100.0));
  EXPECT_NEAR(s["final"]["tf"].get<double>(), r.moves.back().t_end, 1e-12);
  ASSERT_EQ(s["moves"].size(), 3u);
  const std::vector<std::string> fields = {"index",         "t_start",           "t_end",
                                           "dwell",         "payload",           "duration",
                                           "binding_limit", "max_path_deviation"};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& m = s["moves"][k];
    EXPECT_EQ(m.size(), fields.size());
    for (const auto& f : fields) EXPECT_TRUE(m.contains(f)) << f;
    EXPECT_EQ(m["index"].get<int>(), static_cast<int>(k));
    EXPECT_NEAR(m["duration"].get<double>(), m["t_end"].get<double>() - m["t_start"].get<double>(),
                1e-12);
  }
  EXPECT_EQ(s["moves"][0]["dwell"].get<double>(), 0.15);
  EXPECT_EQ(s["moves"][1]["payload"].get<double>(), 1.2);
}

TEST(Program, BadProgramsNameTheMove) {
  EXPECT_THAT(test::input_error_message([&] {
                (void)parse("moves:\n  - path: {start: [0.30, -0.20], segments: [{line: {to: "
                            "[0.30, 0.05]}}]}\n  - path: {start: [0.31, 0.05], segments: "
                            "[{line: {to: [0.30, -0.20]}}]}\n");
              }),
              ::testing::HasSubstr("moves[1].path starts at (y=0.31, z=0.05)"));
  EXPECT_THAT(test::input_error_message([&] {
                (void)parse(kRectangle + "moves:\n  - path: {knots: [[0.3, 0.0], [0.2, 0.0]]}\n");
              }),
              ::testing::HasSubstr("path and 'moves' exclude each other"));
  EXPECT_THAT(
      test::input_error_message([&] {
        (void)parse("moves:\n  - path: {knots: [[0.3, 0.0], [0.2, 0.0]]}\n    dwell: -1\n");
      }),
      ::testing::HasSubstr("moves[0].dwell must be a finite number of seconds >= 0, got -1"));
  EXPECT_THAT(test::input_error_message([&] {
                (void)parse("moves:\n  - path: {knots: [[0.3, 0.0], [0.2, 0.0]]}\n    wait: 1\n");
              }),
              ::testing::HasSubstr("unknown key 'moves[0].wait'"));
  EXPECT_THAT(test::input_error_message([&] { (void)parse("moves: []\n"); }),
              ::testing::HasSubstr("moves must be a non-empty list"));
}

}  // namespace
