// Moves joined by a blend: the pick-and-place cycle with `blend: 0.005` on the
// carrying move goes on into the return without stopping, within 5 mm of the
// corner where the two meet, the two moves sharing one boundary instant; the
// limits hold and the torques follow the payload on a 10 kHz sampling; a payload
// change across a blend is refused naming both moves.
#include <twolink/io/config.hpp>
#include <twolink/io/plan_writer.hpp>
#include "support/input_error.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/program.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using namespace twolink;
using ::testing::HasSubstr;

constexpr double kDenseRate = 10000.0;  // [Hz]
constexpr double kBlend = 0.005;        // [m] the blend of the carrying move
// Relative slack of a limit on sampled values beyond the method's own tolerance.
constexpr double kLimitSlack = 1e-9;
// [m/s] the tip's least speed through the blend is far above this: a stop there
// (the moves meeting at rest) would reach 0. The fillet of 5 mm turning about
// 120 degrees takes the tip at about 0.07 m/s under the acceleration limits.
constexpr double kMovingSpeed = 0.03;

// The pick-and-place program: approach empty, carry 1.2 kg along an arc and a
// line, blend into the return with the part still held (arm.mb 1.2 kg).
std::string program(double return_payload_mb) {
  return "method: optimal\n"
         "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: " +
         std::to_string(return_payload_mb) +
         ",\n      I1: 0.035, I2: 0.016, g: 0.0}\n"
         "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0]}\n"
         "speed_limit: 1.0\n"
         "moves:\n"
         "  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}\n"
         "    dwell: 0.15\n"
         "    payload: 0.0\n"
         "  - path: {segments: [{arc: {center: [0.20, 0.05], sweep_deg: 90}}, "
         "{line: {to: [0.10, 0.15]}}]}\n"
         "    payload: 1.2\n"
         "    speed_limit: 0.8\n"
         "    blend: 0.005\n"
         "  - path: {segments: [{line: {to: [0.30, -0.20]}}]}\n"
         "    dwell: 0.10\n";
}

const Vec2 kJoin{0.10, 0.15};  // [m] where the carrying move ends and the return starts

TEST(ProgramBlend, GoesOnIntoTheNextMoveWithoutStopping) {
  const io::Config c = io::parse_config(program(1.2), "blend.yaml");
  ASSERT_EQ(c.program.moves[1].blend, kBlend);
  const Result r = plan(c.program, c.method);
  ASSERT_TRUE(r.has_motion()) << r.status.message;
  ASSERT_EQ(r.moves.size(), 3u);
  const MoveRecord &carry = r.moves[1], &back = r.moves[2];
  // One boundary instant inside the blend; no dwell between.
  EXPECT_EQ(carry.t_end, back.t_start);
  EXPECT_EQ(carry.dwell, 0.0);
  EXPECT_EQ(back.dwell, 0.10);
  EXPECT_NEAR(r.duration, back.t_end + back.dwell, 1e-12);
  EXPECT_GT(carry.duration(), 0.0);
  EXPECT_GT(back.duration(), 0.0);
  EXPECT_EQ(carry.arm.mb, 1.2);
  EXPECT_EQ(back.arm.mb, 1.2);
  // The boundary is where the tip passes nearest the join point, within R of it.
  const double at_boundary = (r.tip(carry.t_end) - kJoin).norm();
  EXPECT_LE(at_boundary, kBlend);
  const auto samples = sample(r, kDenseRate);
  double nearest = 1.0, least_speed = 1.0;
  for (const Sample& s : samples) {
    const double d = (s.tip - kJoin).norm();
    nearest = std::min(nearest, d);
    // Within the blend (the tip inside R of the join point) it moves.
    if (d <= kBlend) least_speed = std::min(least_speed, s.speed);
  }
  EXPECT_GE(nearest, at_boundary - 1e-6);  // no sample comes nearer than the boundary
  EXPECT_GT(nearest, 0.0);                 // the fillet cuts the corner off
  EXPECT_GT(least_speed, kMovingSpeed);
  EXPECT_GT(r.tip_speed(carry.t_end), kMovingSpeed);
  // The tip stays within R of the join point from where it enters the fillet
  // until it leaves it: samples near the boundary instant in time.
  for (const Sample& s : samples) {
    if (std::abs(s.t - carry.t_end) < 0.01) {
      EXPECT_LE((s.tip - kJoin).norm(), kBlend * (1.0 + 1e-9)) << "t " << s.t;
    }
  }

  const JointLimits& lim = r.problem.limits;
  const double slack = 1.0 + r.checks.tolerance + kLimitSlack;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& s = samples[i];
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.dphi[j]), lim.velocity[j] * slack) << "t " << s.t;
      ASSERT_LE(std::abs(s.ddphi[j]), lim.acceleration[j] * slack) << "t " << s.t;
      ASSERT_LE(std::abs(s.tau[j]), (*lim.torque)[j] * slack) << "t " << s.t;
    }
    // The torques follow each move's payload (inverse dynamics).
    ArmParams arm = r.problem.arm;
    arm.mb = c.program.moves[s.move].problem.arm.mb;
    ASSERT_LE((s.tau - inverse_dynamics(arm, s.phi, s.dphi, s.ddphi)).norm(), 1e-9) << s.t;
    // The blended moves share a cap: the lower one, 0.8 m/s.
    if (s.move >= 1) {
      ASSERT_LE(s.speed, 0.8 * slack) << "t " << s.t;
    }
    // Joint velocity continuous: no step beyond what the acceleration limit allows.
    if (i > 0) {
      const double dt = s.t - samples[i - 1].t;
      const Vec2 dv = (s.dphi - samples[i - 1].dphi).cwiseAbs();
      ASSERT_LE(dv[0], lim.acceleration[0] * dt * slack + 1e-9) << "t " << s.t;
      ASSERT_LE(dv[1], lim.acceleration[1] * dt * slack + 1e-9) << "t " << s.t;
    }
  }
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
  for (const MoveRecord& m : r.moves) {
    EXPECT_FALSE(m.binding_limit.empty());
    ASSERT_TRUE(m.max_path_deviation);
    EXPECT_LE(*m.max_path_deviation, 1e-4);
  }
  // The summary reports the shared instant too.
  const auto js = nlohmann::json::parse(io::summary_json(r, sample(r, 100.0), 100.0));
  EXPECT_EQ(js["moves"][1]["t_end"].get<double>(), js["moves"][2]["t_start"].get<double>());
  EXPECT_EQ(js["moves"][1]["dwell"].get<double>(), 0.0);
}

TEST(ProgramBlend, AChainOfBlendsIntoAMoveWithADwell) {
  // Three lines blended into one another, the last resting 0.2 s.
  const io::Config c = io::parse_config(
      "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.5,\n"
      "      I1: 0.035, I2: 0.016, g: 0.0}\n"
      "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}\n"
      "moves:\n"
      "  - {path: {polyline: [[0.30, -0.10], [0.30, 0.10]]}, blend: 0.01}\n"
      "  - {path: {segments: [{line: {to: [0.20, 0.10]}}]}, blend: 0.01}\n"
      "  - {path: {segments: [{line: {to: [0.20, -0.10]}}]}, dwell: 0.2}\n"
      "  - path: {segments: [{line: {to: [0.30, -0.10]}}]}\n",
      "chain.yaml");
  const Result r = plan(c.program, c.method);
  ASSERT_TRUE(r.has_motion()) << r.status.message;
  ASSERT_EQ(r.moves.size(), 4u);
  EXPECT_EQ(r.moves[0].t_end, r.moves[1].t_start);
  EXPECT_EQ(r.moves[1].t_end, r.moves[2].t_start);
  EXPECT_NEAR(r.moves[3].t_start, r.moves[2].t_end + 0.2, 1e-12);
  for (const Vec2& corner : {Vec2(0.30, 0.10), Vec2(0.20, 0.10)}) {
    const std::size_t k = corner[0] == 0.30 ? 0 : 1;
    const double t = r.moves[k].t_end;
    EXPECT_LE((r.tip(t) - corner).norm(), 0.01);
    EXPECT_GT(r.tip_speed(t), kMovingSpeed) << "corner " << k;
  }
  EXPECT_LE(r.tip_speed(r.moves[2].t_end), 1e-9);  // the dwell's move ends at rest
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

TEST(ProgramBlend, RefusesAPayloadChangeAndOtherBadBlends) {
  // The return with the top-level arm.mb 0.2 kg: the payload would change mid-blend.
  EXPECT_THAT(test::input_error_message([&] {
                const io::Config c = io::parse_config(program(0.2), "blend.yaml");
                (void)plan(c.program, c.method);
              }),
              HasSubstr("moves[1].blend: moves[1] carries a payload of 1.2 kg and moves[2] one "
                        "of 0.2 kg"));
  const std::string head =
      "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.5,\n"
      "      I1: 0.035, I2: 0.016, g: 0.0}\n"
      "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}\n"
      "moves:\n";
  const auto message = [&](const std::string& moves) {
    return test::input_error_message([&] {
      const io::Config k = io::parse_config(head + moves, "bad.yaml");
      (void)plan(k.program, k.method);
    });
  };
  EXPECT_THAT(message("  - {path: {start: [0.3, 0.0], segments: [{line: {to: [0.2, 0.0]}}]}, "
                      "blend: 0.01}\n"),
              HasSubstr("moves[0].blend: the last move has no next move to blend into"));
  EXPECT_THAT(message("  - {path: {start: [0.3, 0.0], segments: [{line: {to: [0.2, 0.0]}}]}, "
                      "blend: 0.01, dwell: 0.1}\n"
                      "  - path: {segments: [{line: {to: [0.2, 0.1]}}]}\n"),
              HasSubstr("moves[0]: blend and dwell exclude each other"));
  EXPECT_THAT(message("  - {path: {knots: [[0.3, 0.0], [0.25, 0.01], [0.2, 0.0]]}, blend: 0.01}\n"
                      "  - path: {segments: [{line: {to: [0.2, 0.1]}}]}\n"),
              HasSubstr("moves[0].blend: a blend joins moves[0] and moves[1] by a fillet"));
  EXPECT_THAT(message("  - {path: {start: [0.3, 0.0], segments: [{line: {to: [0.2, 0.0]}}]}, "
                      "blend: 0.2}\n"
                      "  - path: {segments: [{line: {to: [0.2, 0.1]}}]}\n"),
              HasSubstr("moves[0].blend: "));
  EXPECT_THAT(message("  - {path: {start: [0.3, 0.0], segments: [{line: {to: [0.2, 0.0]}}]}, "
                      "blend: -1}\n"
                      "  - path: {segments: [{line: {to: [0.2, 0.1]}}]}\n"),
              HasSubstr("moves[0].blend"));
}

}  // namespace
