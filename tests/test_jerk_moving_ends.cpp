// Jerk-limited plans with moving ends: a plan ending at 0.3 m/s and one starting
// at 0.3 m/s along the same line join with one joint velocity (and one joint
// acceleration when both state the same tip acceleration there); a stated end
// acceleration is met; start_state continues a state sampled from a plan; the
// limits, jerk included, hold on a dense sampling of each.
#include <twolink/io/config.hpp>

#include <twolink/arm.hpp>
#include <twolink/planner.hpp>
#include <twolink/version.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace twolink;

constexpr double kDenseRate = 10000.0;  // [Hz]
// Relative slack of a limit on sampled values beyond the method's own tolerance.
constexpr double kLimitSlack = 1e-9;
// Two plans meeting at one speed along one tangent leave and enter with one
// joint velocity: phi_s is the exact tangent at unit tip speed on both sides.
constexpr double kJoinVelocity = 1e-9;  // [rad/s]
// The stated acceleration is a fixed bound of the NLP: met to round-off.
constexpr double kStatedAcceleration = 1e-6;  // relative

const std::string kHead =
    "method: optimal\n"
    "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.2,\n"
    "      I1: 0.035, I2: 0.016, g: 0.0}\n"
    "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0],\n"
    "         jerk: [200, 400]}\n"
    "optimal: {jerk: {time_limit: 60}}\n";  // generous: the shared CI machines are slow

Result plan_text(const std::string& body) {
  const io::Config c = io::parse_config(kHead + body, "moving.yaml");
  Result r = plan(c.problem, c.method);
  EXPECT_TRUE(r.has_motion()) << r.status.message;
  return r;
}

void expect_limits_hold(const Result& r) {
  const JointLimits& lim = r.problem.limits;
  const double slack = 1.0 + r.checks.tolerance + kLimitSlack;
  for (const Sample& s : sample(r, kDenseRate))
    for (int j = 0; j < 2; ++j) {
      ASSERT_LE(std::abs(s.dphi[j]), lim.velocity[j] * slack) << "t " << s.t;
      ASSERT_LE(std::abs(s.ddphi[j]), lim.acceleration[j] * slack) << "t " << s.t;
      ASSERT_LE(std::abs(s.dddphi[j]), (*lim.jerk)[j] * slack) << "t " << s.t;
      ASSERT_LE(std::abs(s.tau[j]), (*lim.torque)[j] * slack) << "t " << s.t;
    }
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

// The tip's acceleration along its velocity at t: t . (J ddphi + dJ/dt dphi).
double tip_acceleration_along(const Result& r, double t) {
  const JointState s = r.state(t);
  const ArmParams& arm = r.problem.arm;
  constexpr double kStep = 1e-6;  // [s] central difference of J along the motion
  const Mat2 djac =
      (jacobian(arm, s.phi + kStep * s.dphi) - jacobian(arm, s.phi - kStep * s.dphi)) /
      (2.0 * kStep);
  const Vec2 v = jacobian(arm, s.phi) * s.dphi;
  const Vec2 a = jacobian(arm, s.phi) * s.ddphi + djac * s.dphi;
  return v.normalized().dot(a);
}

// The interior-point transcription holds both ends at rest: a moving end is
// solved by the Ipopt fallback alone.
constexpr const char* kNeedsIpopt = "a moving end with limits.jerk needs the Ipopt fallback";

const std::string kFirst = "path: {start: [0.30, -0.10], segments: [{line: {to: [0.30, 0.0]}}], "
                           "end_speed: 0.3";
const std::string kSecond = "path: {start: [0.30, 0.0], segments: [{line: {to: [0.30, 0.10]}}], "
                            "start_speed: 0.3";

TEST(JerkMovingEnds, APlanEndingAtASpeedJoinsOneStartingAtIt) {
  if (!kWithIpopt) GTEST_SKIP() << kNeedsIpopt;
  const Result a = plan_text(kFirst + "}\n");
  const Result b = plan_text(kSecond + "}\n");
  EXPECT_NEAR(a.tip_speed(a.duration), 0.3, 1e-9);
  EXPECT_NEAR(b.tip_speed(0.0), 0.3, 1e-9);
  const JointState end = a.state(a.duration), start = b.state(0.0);
  EXPECT_LE((end.phi - start.phi).norm(), 1e-9);
  EXPECT_LE((end.dphi - start.dphi).norm(), kJoinVelocity);
  EXPECT_GT(end.dphi.norm(), 0.1);  // moving, not at rest
  expect_limits_hold(a);
  expect_limits_hold(b);
}

TEST(JerkMovingEnds, StatedEqualAccelerationsJoinWithOneJointAcceleration) {
  if (!kWithIpopt) GTEST_SKIP() << kNeedsIpopt;
  const double accel = 0.5;  // [m/s^2] along the path
  const Result a = plan_text(kFirst + ", end_acceleration: 0.5}\n");
  const Result b = plan_text(kSecond + ", start_acceleration: 0.5}\n");
  EXPECT_NEAR(tip_acceleration_along(a, a.duration), accel, kStatedAcceleration * accel);
  EXPECT_NEAR(tip_acceleration_along(b, 0.0), accel, kStatedAcceleration * accel);
  const JointState end = a.state(a.duration), start = b.state(0.0);
  EXPECT_LE((end.dphi - start.dphi).norm(), kJoinVelocity);
  EXPECT_LE((end.ddphi - start.ddphi).norm(), 1e-5 * end.ddphi.norm() + 1e-9);
  expect_limits_hold(a);
  expect_limits_hold(b);
}

TEST(JerkMovingEnds, StartStateContinuesASampledState) {
  if (!kWithIpopt) GTEST_SKIP() << kNeedsIpopt;
  const Result whole =
      plan_text("path: {start: [0.30, -0.10], segments: [{line: {to: [0.30, 0.10]}}]}\n");
  const double t = 0.4 * whole.duration;
  const JointState s = whole.state(t);
  const Vec2 tip = whole.tip(t);
  // The state written in full precision (std::to_string keeps 6 decimals only).
  char text[512];
  std::snprintf(text, sizeof text,
                "path: {start: [%.17g, %.17g], segments: [{line: {to: [0.30, 0.10]}}]}\n"
                "start_state: {phi: [%.17g, %.17g], dphi: [%.17g, %.17g]}\n",
                tip[0], tip[1], s.phi[0], s.phi[1], s.dphi[0], s.dphi[1]);
  const Result rest = plan_text(text);
  const JointState first = rest.state(0.0);
  EXPECT_LE((first.phi - s.phi).norm(), 1e-6);
  EXPECT_LE((first.dphi - s.dphi).norm(), 1e-6 * s.dphi.norm());
  EXPECT_LE(rest.tip_speed(rest.duration), 1e-9);  // ends at rest
  // The rest of the line takes no longer than the whole plan's rest of it (the
  // new plan may choose its acceleration at the start freely).
  EXPECT_LE(rest.duration, (whole.duration - t) * (1.0 + 1e-3));
  expect_limits_hold(rest);
}

// Without the fallback the plan is refused, naming the missing solver and what
// plans instead, and no motion is returned.
TEST(JerkMovingEnds, WithoutIpoptAMovingEndIsRefusedSayingWhy) {
  if (kWithIpopt) GTEST_SKIP() << "this build has the Ipopt fallback";
  const io::Config c = io::parse_config(kHead + kFirst + "}\n", "moving.yaml");
  std::string message;
  try {
    plan(c.problem, c.method);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("TWOLINK_WITH_IPOPT=OFF"), std::string::npos) << message;
  // The planner object returns the refusal as its status, with no motion.
  Planner planner;
  Result r;
  EXPECT_EQ(planner.plan(c.problem, c.method, r).code, StatusCode::invalid_input);
  EXPECT_FALSE(r.has_motion());
}

}  // namespace
