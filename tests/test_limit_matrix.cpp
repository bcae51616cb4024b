// Every method against every limit kind, as the method table declares it
// (imposes, follows, reports or refuses): each kind set so that it binds (the
// peak within 1 % of it), checked on a dense sampling of the motion. The
// jerk-limited solve's row is tests/test_jerk_limits.cpp.
#include <twolink/dynamics.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using namespace twolink;

constexpr double kRate = 2e3;    // [Hz] dense sampling
constexpr double kSlack = 1e-3;  // relative, over a limit on the dense sampling
constexpr double kBinds = 0.99;  // a binding limit: the peak within 1 % of it
constexpr double kBelow = 0.9;   // a limit below the free motion's peak binds
constexpr double kLoose = 1e3;   // a factor that takes a limit out of play

Problem path_h() {
  std::vector<Vec2> tips;
  for (int k = 0; k <= 30; ++k) {
    const double theta = std::numbers::pi * k / 30.0;
    tips.push_back({2.0 * std::cos(theta), 1.0 + std::sin(theta)});
  }
  return paper_problem(std::move(tips));
}

struct Peaks {
  Vec2 velocity = Vec2::Zero(), acceleration = Vec2::Zero(), torque = Vec2::Zero();
  Vec2 low = Vec2::Constant(1e300), high = Vec2::Constant(-1e300);  // joint angles
  double tip_speed = 0.0;
};

Peaks dense(const Result& r) {
  Peaks p;
  const int n = static_cast<int>(std::ceil(r.duration * kRate));
  for (int k = 0; k <= n; ++k) {
    const JointState s = r.state(r.duration * k / n);
    p.velocity = p.velocity.cwiseMax(s.dphi.cwiseAbs());
    p.acceleration = p.acceleration.cwiseMax(s.ddphi.cwiseAbs());
    p.torque =
        p.torque.cwiseMax(inverse_dynamics(r.problem.arm, s.phi, s.dphi, s.ddphi).cwiseAbs());
    p.low = p.low.cwiseMin(s.phi);
    p.high = p.high.cwiseMax(s.phi);
    p.tip_speed = std::max(p.tip_speed, tip_velocity(r.problem.arm, s.phi, s.dphi).norm());
  }
  return p;
}

Result plan_with(const Method& m, const Problem& p) {
  MethodOptions o;
  o.method = m;
  Planner planner;
  Result r;
  planner.plan(p, o, r);
  return r;
}

// The largest joint ratio is within the slack of 1 and binds.
void expect_binds(const std::string& what, const Vec2& peak, const Vec2& limit) {
  const double ratio = (peak.array() / limit.array()).maxCoeff();
  EXPECT_LE(ratio, 1.0 + kSlack) << what;
  EXPECT_GE(ratio, kBinds) << what << " does not bind";
}

class LimitMatrix : public ::testing::TestWithParam<Method> {};

// Velocity binds where acceleration is out of play, and the other way round.
TEST_P(LimitMatrix, VelocityAndAccelerationBind) {
  const Method& m = GetParam();
  ASSERT_EQ(method_entry(m).handling(LimitKind::velocity), LimitHandling::imposes);
  Problem p = path_h();
  p.limits.acceleration *= kLoose;
  Result r = plan_with(m, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  expect_binds("velocity", dense(r).velocity, p.limits.velocity);
  p = path_h();
  p.limits.velocity *= kLoose;
  r = plan_with(m, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  expect_binds("acceleration", dense(r).acceleration, p.limits.acceleration);
}

TEST_P(LimitMatrix, SpeedLimitBinds) {
  const Method& m = GetParam();
  ASSERT_EQ(method_entry(m).handling(LimitKind::speed_limit), LimitHandling::imposes);
  Problem p = path_h();
  const double free = dense(plan_with(m, p)).tip_speed;
  p.speed_limit = kBelow * free;
  const Result r = plan_with(m, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double ratio = dense(r).tip_speed / *p.speed_limit;
  EXPECT_LE(ratio, 1.0 + kSlack);
  EXPECT_GE(ratio, kBinds);
}

// Torque: imposed (optimal) or reported (paper: a plan beyond it is limits_exceeded,
// naming it; one within it holds).
TEST_P(LimitMatrix, TorqueIsImposedOrReported) {
  const Method& m = GetParam();
  Problem p = path_h();
  const Vec2 free = dense(plan_with(m, p)).torque;
  // Gravity alone needs most of the torque: the limit sits between it and the peak.
  p.limits.torque = 0.98 * free;
  const Result r = plan_with(m, p);
  if (method_entry(m).handling(LimitKind::torque) == LimitHandling::imposes) {
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    expect_binds("torque", dense(r).torque, *p.limits.torque);
  } else {
    ASSERT_EQ(method_entry(m).handling(LimitKind::torque), LimitHandling::reports);
    EXPECT_EQ(r.status.code, StatusCode::limits_exceeded);
    EXPECT_NE(r.status.message.find("torque"), std::string::npos) << r.status.message;
    EXPECT_GT(r.checks.torque_ratio->maxCoeff(), 1.0);
    p.limits.torque = (1.0 + 1e-3) * free;
    const Result within = plan_with(m, p);
    ASSERT_TRUE(within.status.ok()) << within.status.message;
    expect_binds("torque (reported)", dense(within).torque, *p.limits.torque);
  }
}

// Jerk: reported by the paper's method (its splines' jerk is what it is).
TEST_P(LimitMatrix, JerkIsReportedByThePaperMethod) {
  const Method& m = GetParam();
  if (method_entry(m).handling(LimitKind::jerk) != LimitHandling::reports)
    GTEST_SKIP() << "imposed: tests/test_jerk_limits.cpp";
  Problem p = path_h();
  const Vec2 free = plan_with(m, p).max_jerk();
  p.limits.jerk = kBelow * free;
  const Result r = plan_with(m, p);
  EXPECT_EQ(r.status.code, StatusCode::limits_exceeded);
  EXPECT_NE(r.status.message.find("jerk"), std::string::npos) << r.status.message;
  p.limits.jerk = (1.0 + 1e-6) * free;
  EXPECT_TRUE(plan_with(m, p).status.ok());
}

// Position: a range just around the path's own holds on the dense sampling; one
// the path leaves is an input error naming it, for every method.
TEST_P(LimitMatrix, PositionHoldsOrIsAnInputError) {
  const Method& m = GetParam();
  Problem p = path_h();
  const Peaks free = dense(plan_with(m, p));
  const double margin = 1e-3;  // [rad]
  p.limits.position = {{Vec2(free.low[0] - margin, free.high[0] + margin),
                        Vec2(free.low[1] - margin, free.high[1] + margin)}};
  const Result r = plan_with(m, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Peaks within = dense(r);
  for (int j = 0; j < 2; ++j) {
    const Vec2& range = (*p.limits.position)[static_cast<std::size_t>(j)];
    EXPECT_GE(within.low[j], range[0]);
    EXPECT_LE(within.high[j], range[1]);
    EXPECT_LE(within.high[j], range[1]);
  }
  (*p.limits.position)[0][1] = free.high[0] - 0.05;
  const Result out = plan_with(m, p);
  EXPECT_EQ(out.status.code, StatusCode::invalid_input);
  EXPECT_NE(out.status.message.find("limits.position[0]"), std::string::npos) << out.status.message;
}

// The profile: imposed as an upper bound on the tip speed (optimal), followed by
// the speed fit (paper: the knot speeds it reports are the motion's).
TEST_P(LimitMatrix, SpeedProfileIsImposedOrFollowed) {
  const Method& m = GetParam();
  Problem p = path_h();
  const double free = dense(plan_with(m, p)).tip_speed;
  p.profile = SpeedProfile{{{1, 0.0}, {8, 0.5 * free}, {24, 0.5 * free}, {31, 0.0}}};
  const Result r = plan_with(m, p);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_TRUE(r.knot_speed_error);
  if (method_entry(m).handling(LimitKind::speed_profile) == LimitHandling::imposes) {
    double worst = -1e300, top = 0.0;
    const int n = static_cast<int>(std::ceil(r.duration * kRate));
    for (int k = 0; k <= n; ++k) {
      const double t = r.duration * k / n;
      worst = std::max(worst, r.tip_speed(t) - *r.profile_speed(t));
      top = std::max(top, r.tip_speed(t));
    }
    EXPECT_LE(worst, 1e-3) << "above the profile [m/s]";
    EXPECT_GE(top, kBinds * 0.5 * free) << "the profile's plateau does not bind";
  } else {
    ASSERT_EQ(method_entry(m).handling(LimitKind::speed_profile), LimitHandling::follows);
    for (std::size_t i = 0; i < r.knot_times.size(); ++i)
      EXPECT_NEAR(r.tip_speed(r.knot_times[i]), r.knot_speed_error->speed[i], 1e-9)
          << "knot " << i + 1;
    EXPECT_LT(r.knot_speed_error->error_norm, 0.1);
  }
}

INSTANTIATE_TEST_SUITE_P(BothMethods, LimitMatrix,
                         ::testing::Values(Method::paper, Method::optimal),
                         [](const auto& case_info) { return case_info.param.name(); });

}  // namespace
