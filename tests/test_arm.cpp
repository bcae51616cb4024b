// Arm kinematics: FK/IK round trips on both elbows, the Jacobian against finite
// differences, the workspace checks with their messages, phi1 unwrapping.
#include <twolink/arm.hpp>
#include <twolink/paper_arm.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include "support/input_error.hpp"

#include <cmath>
#include <numbers>

namespace {

using namespace twolink;
using testing::HasSubstr;

constexpr double kPositionTolerance = 1e-12;  // [m]

// A random arm and a random reachable tip point, away from the workspace
// boundary where IK is ill-conditioned.
struct Case {
  ArmParams arm = paper_arm();
  Vec2 tip;
};

rc::Gen<Case> reachable_case() {
  return rc::gen::map(rc::gen::tuple(rc::gen::inRange(1, 400), rc::gen::inRange(1, 400),
                                     rc::gen::inRange(1, 999), rc::gen::inRange(0, 3600)),
                      [](const std::tuple<int, int, int, int>& v) {
                        Case c;
                        c.arm.l1 = 0.01 * std::get<0>(v);
                        c.arm.l2 = 0.01 * std::get<1>(v);
                        const double inner = std::abs(c.arm.l1 - c.arm.l2);
                        const double outer = c.arm.l1 + c.arm.l2;
                        const double w = 0.001 * std::get<2>(v);  // (0, 1)
                        const double r = inner + w * (outer - inner);
                        const double angle = std::get<3>(v) * std::numbers::pi / 1800.0;
                        c.tip = {r * std::cos(angle), r * std::sin(angle)};
                        return c;
                      });
}

RC_GTEST_PROP(ArmProperty, InverseThenForwardIsIdentityOnBothElbows, ()) {
  const Case c = *reachable_case();
  for (Elbow elbow : {Elbow::positive, Elbow::negative}) {
    const Vec2 phi = inverse_kinematics(c.arm, c.tip, elbow);
    RC_ASSERT((forward_kinematics(c.arm, phi) - c.tip).norm() <
              kPositionTolerance * 10 * (c.arm.l1 + c.arm.l2));
    // The branch: phi2 in [0, pi] for positive, [-pi, 0] for negative.
    if (elbow == Elbow::positive)
      RC_ASSERT(phi[1] >= 0.0);
    else
      RC_ASSERT(phi[1] <= 0.0);
  }
}

RC_GTEST_PROP(ArmProperty, JacobianMatchesCentralDifferences, ()) {
  const Case c = *reachable_case();
  const Vec2 phi = inverse_kinematics(c.arm, c.tip);
  const Mat2 j = jacobian(c.arm, phi);
  // Central differences: error O(h^2); with h = 1e-6 about 1e-12 of the lengths.
  constexpr double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Vec2 dp = Vec2::Zero();
    dp[k] = h;
    const Vec2 fd =
        (forward_kinematics(c.arm, phi + dp) - forward_kinematics(c.arm, phi - dp)) / (2 * h);
    RC_ASSERT((fd - j.col(k)).norm() < 1e-8 * (c.arm.l1 + c.arm.l2));
  }
}

TEST(Arm, ForwardKinematicsHandCases) {
  const ArmParams arm = paper_arm();  // l1 = l2 = 1.6
  // Stretched along +y, then folded straight up at the elbow.
  EXPECT_LT((forward_kinematics(arm, {0, 0}) - Vec2(3.2, 0)).norm(), 1e-15);
  EXPECT_LT((forward_kinematics(arm, {0, std::numbers::pi / 2}) - Vec2(1.6, 1.6)).norm(), 1e-15);
  // tip_velocity is J phi': turning the stretched arm at the shoulder moves the tip up.
  EXPECT_LT((tip_velocity(arm, {0, 0}, {1, 0}) - Vec2(0, 3.2)).norm(), 1e-15);
}

TEST(Arm, InverseKinematicsFollowsThePrintedEquations) {
  const ArmParams arm = paper_arm();
  // Tip at (1.6, 1.6): elbow-up pose phi = (0, pi/2) with the positive elbow, and
  // the mirror pose (pi/2, -pi/2) with the negative one.
  const Vec2 positive = inverse_kinematics(arm, {1.6, 1.6}, Elbow::positive);
  EXPECT_NEAR(positive[0], 0.0, 1e-15);
  EXPECT_NEAR(positive[1], std::numbers::pi / 2, 1e-15);
  const Vec2 negative = inverse_kinematics(arm, {1.6, 1.6}, Elbow::negative);
  EXPECT_NEAR(negative[0], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(negative[1], -std::numbers::pi / 2, 1e-15);
}

TEST(Arm, BoundaryOfTheWorkspaceGivesNoNaN) {
  // acos(1 + 1e-16) would be NaN: the fully stretched arm must still solve.
  ArmParams arm = paper_arm();
  arm.l1 = 0.1;
  arm.l2 = 0.2;
  const double r = 0.3;
  for (double a : {0.1, 1.0, 2.5}) {
    const Vec2 phi = inverse_kinematics(arm, {r * std::cos(a), r * std::sin(a)});
    EXPECT_TRUE(std::isfinite(phi[0]) && std::isfinite(phi[1]));
    EXPECT_NEAR(phi[1], 0.0, 1e-7);
  }
}

TEST(Arm, OutOfReachNamesKnotPositionDistanceAndReach) {
  const ArmParams arm = paper_arm();
  try {
    inverse_kinematics(arm, std::vector<Vec2>{{1.0, 1.0}, {3.41, 0.2}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("knot 2 (y=3.41, z=0.2) is out of reach"));
    EXPECT_THAT(e.what(), HasSubstr("distance 3.41586 m > l1+l2 = 3.2 m"));
  }
  ArmParams unequal = paper_arm();
  unequal.l2 = 1.0;  // inner radius 0.6
  EXPECT_THROW(inverse_kinematics(unequal, Vec2{0.3, 0.0}), InputError);
  EXPECT_THROW(inverse_kinematics(arm, Vec2{0.0, 0.0}), InputError);
  EXPECT_THROW(inverse_kinematics(arm, Vec2{std::nan(""), 0.0}), InputError);
}

TEST(Arm, ShoulderAngleIsUnwrappedAlongThePath) {
  // A circle around the shoulder crossing the -y axis: atan2 jumps from +pi to
  // -pi there, the unwrapped phi1 must not.
  const ArmParams arm = paper_arm();
  std::vector<Vec2> knots;
  for (int k = 0; k <= 40; ++k) {
    const double a = 0.5 * std::numbers::pi + k * std::numbers::pi / 40.0;  // 90 .. 270 deg
    knots.emplace_back(2.0 * std::cos(a), 2.0 * std::sin(a));
  }
  const auto phi = inverse_kinematics(arm, knots);
  for (std::size_t i = 1; i < phi.size(); ++i)
    EXPECT_LT(std::abs(phi[i][0] - phi[i - 1][0]), 0.2) << "knot " << i + 1;
}

TEST(Arm, ValidateNamesTheParameter) {
  ArmParams arm = paper_arm();
  arm.l2 = -1.0;
  EXPECT_EQ(test::input_error_message([&] { validate(arm); }), "arm.l2 must be positive, got -1");
  arm = {};
  arm.mb = -0.5;
  EXPECT_THROW(validate(arm), InputError);
  arm = {};
  arm.I1 = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(arm), InputError);
  EXPECT_NO_THROW(validate(paper_arm()));
}

}  // namespace
