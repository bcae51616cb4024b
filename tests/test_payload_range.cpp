// Payload ranges (`arm.mb: [lightest, heaviest]`): the plan keeps every limit for
// every payload between the ends, checked by inverse dynamics on a dense sampling
// at payloads inside the range, not only at the two ends the planner constrains.
#include "support/dense.hpp"

#include <twolink/dynamics.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/plan_writer.hpp>
#include <twolink/optimal.hpp>
#include <twolink/planner.hpp>
#include <twolink/program.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace twolink;

std::string lift_config(const std::string& mb) {
  std::ifstream in(std::string(TWOLINK_SOURCE_DIR) + "/examples/vertical-lift/vertical-lift.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "mb: 2.0";
  yaml.replace(yaml.find(from), from.size(), "mb: " + mb);
  return yaml;
}

Result plan_lift(const std::string& mb) {
  const io::Config c = io::parse_config(lift_config(mb), "lift");
  Result r;
  Planner().plan(c.problem, c.method, r);
  return r;
}

// The largest |tau_j| over a 10 kHz sampling with tip payload `payload`.
Vec2 dense_torque(const Result& r, double payload) {
  ArmParams arm = r.problem.arm;
  arm.mb = payload;
  Vec2 worst = Vec2::Zero();
  JointState s;
  for (const double t : test::times_at_rate(r.duration, 1e4)) {
    r.at_time(t, s);
    worst = worst.cwiseMax(inverse_dynamics(arm, s.phi, s.dphi, s.ddphi).cwiseAbs());
  }
  return worst;
}

TEST(PayloadRange, ConfigReadsBothEndsAndTakesTheHeaviestAsArmMb) {
  const io::Config c = io::parse_config(lift_config("[0.5, 4.0]"), "lift");
  ASSERT_TRUE(c.problem.payload_range);
  EXPECT_EQ(c.problem.payload_range->lightest, 0.5);
  EXPECT_EQ(c.problem.payload_range->heaviest, 4.0);
  EXPECT_EQ(c.problem.arm.mb, 4.0);
  EXPECT_EQ(payloads_to_check(c.problem), (std::vector<double>{0.5, 4.0}));
  EXPECT_FALSE(io::parse_config(lift_config("2.0"), "lift").problem.payload_range);
}

TEST(PayloadRange, BadRangesAreNamed) {
  const auto message = [](const std::string& mb) {
    try {
      Result r = plan_lift(mb);
      return std::string("planned: ") + std::string(r.status.name());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_NE(message("[4.0, 1.0]").find("lightest <= heaviest"), std::string::npos)
      << message("[4.0, 1.0]");
  EXPECT_NE(message("[-1.0, 1.0]").find("arm.mb[0] (lightest)"), std::string::npos)
      << message("[-1.0, 1.0]");
  EXPECT_NE(message("[0.0, 1.0, 2.0]").find("arm.mb must have 2 entries"), std::string::npos)
      << message("[0.0, 1.0, 2.0]");
  Problem p = io::parse_config(lift_config("[0.0, 4.0]"), "lift").problem;
  p.arm.mb = 5.0;  // outside its own range (only through the API)
  EXPECT_THROW(validate(p), InputError);
}

TEST(PayloadRange, OptimalPlanHoldsTheTorqueLimitsForEveryPayloadBetween) {
  const io::Config c = io::parse_config(lift_config("[0.0, 5.0]"), "lift");
  const Vec2 limit = *c.problem.limits.torque;
  const double allowed = 1.0 + kOptimalLimitTolerance;
  // arm.mb is only the payload of the written torques: with it at either end the
  // plan is the same and holds at every payload between.
  std::vector<double> durations;
  for (const double nominal : {5.0, 0.0}) {
    Problem p = c.problem;
    p.arm.mb = nominal;
    Result r;
    Planner().plan(p, c.method, r);
    ASSERT_EQ(r.status.code, StatusCode::ok) << r.status.message;
    durations.push_back(r.duration);
    for (const double payload : {0.0, 0.7, 1.5, 2.0, 3.1, 4.4, 5.0}) {
      const Vec2 tau = dense_torque(r, payload);
      for (int j = 0; j < 2; ++j)
        EXPECT_LE(tau[j], limit[j] * allowed)
            << "arm.mb " << nominal << ", payload " << payload << ", joint " << j + 1;
    }
    // Every reported maximum bounds the dense sampling at its payload.
    for (const double payload : {0.0, 5.0}) {
      const Vec2 reported = r.max_torque_at(payload);
      const Vec2 dense = dense_torque(r, payload);
      for (int j = 0; j < 2; ++j) EXPECT_GE(reported[j], dense[j] * (1.0 - 1e-12));
    }
    // The planner's own maxima (from its stage checks) agree with the ends'.
    const Vec2 ends = r.max_torque_at(0.0).cwiseMax(r.max_torque_at(5.0));
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(r.max_torque()[j], ends[j], 1e-4 * ends[j]);
  }
  EXPECT_NEAR(durations[0], durations[1], 1e-9 * durations[0]);
  // The plan for the lightest payload alone breaks a limit at the heaviest, so
  // the range is a real constraint, and the ranged plan is slower.
  const Result light = plan_lift("0.0");
  ASSERT_EQ(light.status.code, StatusCode::ok);
  EXPECT_GT(dense_torque(light, 5.0).cwiseQuotient(limit).maxCoeff(), allowed);
  EXPECT_GT(durations[0], light.duration);
}

TEST(PayloadRange, PaperMethodReportsTheLargerEndAndExceedsWhenEitherDoes) {
  std::string yaml = lift_config("[0.0, 5.0]");
  yaml.replace(yaml.find("method: optimal"), 15, "method: paper");
  const io::Config c = io::parse_config(yaml, "lift");
  Result r;
  Planner().plan(c.problem, c.method, r);
  ASSERT_TRUE(r.has_motion());
  const Vec2 both = r.max_torque_at(0.0).cwiseMax(r.max_torque_at(5.0));
  ASSERT_TRUE(r.maxima.torque);
  EXPECT_TRUE(r.maxima.torque->isApprox(both)) << r.maxima.torque->transpose();
  const bool within =
      (both.array() <= c.problem.limits.torque->array() * (1.0 + kLimitCheckTolerance)).all();
  EXPECT_EQ(r.checks.holds(LimitKind::torque), within);
}

TEST(PayloadRange, SummaryReportsTheTorqueMaximaAtBothEnds) {
  const Result r = plan_lift("[0.0, 5.0]");
  ASSERT_EQ(r.status.code, StatusCode::ok);
  const auto s = nlohmann::json::parse(io::summary_json(r, {}, 100.0));
  EXPECT_EQ(s["payload_range"], nlohmann::json::array({0.0, 5.0}));
  const auto& ends = s["final"]["max_torque_at_payload"];
  ASSERT_EQ(ends.size(), 2U);
  for (std::size_t e = 0; e < 2; ++e) {
    const double payload = e == 0 ? 0.0 : 5.0;
    EXPECT_EQ(ends[e]["payload"].get<double>(), payload);
    const Vec2 at = r.max_torque_at(payload);
    EXPECT_EQ(ends[e]["max_torque"][0].get<double>(), at[0]);
    EXPECT_EQ(ends[e]["max_torque"][1].get<double>(), at[1]);
  }
  const auto single = nlohmann::json::parse(io::summary_json(plan_lift("2.0"), {}, 100.0));
  EXPECT_FALSE(single["final"].contains("max_torque_at_payload"));
  EXPECT_FALSE(single.contains("payload_range"));
}

TEST(PayloadRange, JerkLimitedSolveRefusesARangeWithTorqueLimits) {
  std::string yaml = lift_config("[0.0, 5.0]");
  yaml.replace(yaml.find("torque: [90.0, 30.0]"), 20,
               "torque: [90.0, 30.0]\n  jerk: [200.0, 300.0]");
  const io::Config c = io::parse_config(yaml, "lift");
  Result r;
  Planner().plan(c.problem, c.method, r);
  EXPECT_EQ(r.status.code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("not kept by the jerk-limited solve"), std::string::npos)
      << r.status.message;
  EXPECT_FALSE(r.has_motion());
}

// In a program, a move without its own payload takes the arm's range; a move
// with one keeps it.
TEST(PayloadRange, AProgramMoveWithoutItsOwnPayloadTakesTheArmsRange) {
  const std::string yaml =
      "method: optimal\n"
      "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5,\n"
      "      mb: [0.0, 3.0], I1: 0.035, I2: 0.016, g: 0.0}\n"
      "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0]}\n"
      "moves:\n"
      "  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}\n"
      "    dwell: 0.1\n"
      "  - path: {segments: [{line: {to: [0.30, -0.20]}}]}\n"
      "    payload: 1.0\n";
  const io::Config c = io::parse_config(yaml, "program");
  ASSERT_EQ(c.program.moves.size(), 2U);
  ASSERT_TRUE(c.program.moves[0].problem.payload_range);
  EXPECT_FALSE(c.program.moves[1].problem.payload_range);
  EXPECT_EQ(c.program.moves[1].problem.arm.mb, 1.0);
  const Result r = plan(c.program, c.method);
  ASSERT_EQ(r.status.code, StatusCode::ok) << r.status.message;
  ASSERT_EQ(r.moves.size(), 2U);
  ASSERT_TRUE(r.moves[0].payload_range);
  const auto s = nlohmann::json::parse(io::summary_json(r, {}, 100.0));
  EXPECT_EQ(s["moves"][0]["payload"], nlohmann::json::array({0.0, 3.0}));
  EXPECT_EQ(s["moves"][1]["payload"].get<double>(), 1.0);
  // The first move holds its torque limits at every payload of the range (by
  // inverse dynamics at 10 kHz); the second with its own 1 kg.
  const Vec2 limit = *c.problem.limits.torque;
  const double allowed = 1.0 + kOptimalLimitTolerance;
  JointState state;
  for (const double t : test::times_at_rate(r.duration, 1e4)) {
    r.at_time(t, state);
    const std::size_t k = r.move_at(t);
    for (const double payload :
         k == 0 ? std::vector<double>{0.0, 1.3, 3.0} : std::vector<double>{1.0}) {
      ArmParams arm = r.moves[k].arm;
      arm.mb = payload;
      const Vec2 tau = inverse_dynamics(arm, state.phi, state.dphi, state.ddphi).cwiseAbs();
      for (int j = 0; j < 2; ++j)
        ASSERT_LE(tau[j], limit[j] * allowed) << "t " << t << ", payload " << payload;
    }
  }
  // max_torque_at changes the payload of the first move only.
  const Vec2 light = r.max_torque_at(0.0), heavy = r.max_torque_at(3.0);
  EXPECT_GT(heavy.maxCoeff(), light.maxCoeff());
}

}  // namespace
