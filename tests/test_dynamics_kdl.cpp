// The closed-form dynamics (method.md section 6) against an independent recursive
// Newton-Euler solver (Orocos KDL).
#include <twolink/dynamics.hpp>
#include <twolink/paper_arm.hpp>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/dynamics_helpers.hpp"

namespace {

// ---- 4. Against Orocos KDL's recursive Newton-Euler ----------------------------

// The arm as a KDL chain in KDL's x-y plane: our y -> KDL x, our z -> KDL y, joints
// about KDL z, so phi1 (from our +y) is measured from KDL +x and angles map 1:1.
// Each segment's inertia is expressed in its tip frame: the link's
// COM sits at (lc - l) on the x axis, its point mass at the tip itself.
KDL::Chain kdl_chain(const ArmParams& arm) {
  const auto link = [](double l, double lc, double m, double inertia, double tip_mass) {
    const KDL::RigidBodyInertia body(m, KDL::Vector(lc - l, 0.0, 0.0),
                                     KDL::RotationalInertia(inertia, inertia, inertia));
    const KDL::RigidBodyInertia point(tip_mass, KDL::Vector::Zero(),
                                      KDL::RotationalInertia::Zero());
    return KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(l, 0.0, 0.0)),
                        body + point);
  };
  KDL::Chain chain;
  chain.addSegment(link(arm.l1, arm.lc1, arm.m1, arm.I1, arm.ma));  // elbow mass at link 1's tip
  chain.addSegment(link(arm.l2, arm.lc2, arm.m2, arm.I2, arm.mb));  // payload at link 2's tip
  return chain;
}

Vec2 kdl_torques(const ArmParams& arm, const Vec2& phi, const Vec2& dphi, const Vec2& ddphi) {
  const KDL::Chain chain = kdl_chain(arm);
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(0.0, -arm.g, 0.0));
  KDL::JntArray q(2), qd(2), qdd(2), tau(2);
  for (unsigned j = 0; j < 2; ++j) {
    q(j) = phi[j];
    qd(j) = dphi[j];
    qdd(j) = ddphi[j];
  }
  const KDL::Wrenches no_external(chain.getNrOfSegments(), KDL::Wrench::Zero());
  const int rc = solver.CartToJnt(q, qd, qdd, no_external, tau);
  EXPECT_GE(rc, 0) << "KDL ChainIdSolver_RNE failed";
  return {tau(0), tau(1)};
}

void compare_with_kdl(std::mt19937& rng, bool random_arms, const char* label) {
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ArmParams arm = random_arms ? random_arm(rng) : twolink::paper_arm();
    const Vec2 phi = random_vec(rng, 2.0 * kPi);
    const Vec2 dphi = random_vec(rng, 3.0);
    const Vec2 ddphi = random_vec(rng, 10.0);
    const Vec2 ours = twolink::inverse_dynamics(arm, phi, dphi, ddphi);
    const Vec2 kdl = kdl_torques(arm, phi, dphi, ddphi);
    const double err = (ours - kdl).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    ASSERT_LE(err, kKdlTol) << "ours " << ours.transpose() << " vs KDL " << kdl.transpose()
                            << " at phi = " << phi.transpose() << ", dphi = " << dphi.transpose()
                            << ", ddphi = " << ddphi.transpose();
  }
  std::printf("[ KDL      ] %s: max |tau - tau_KDL| = %.3g N m over %d states\n", label, worst,
              kSamples);
  ::testing::Test::RecordProperty("max_abs_error_Nm", std::to_string(worst));
}

TEST(DynamicsVsKdl, PaperArm) {
  std::mt19937 rng(kSeed + 5);
  compare_with_kdl(rng, false, "paper arm");
}

TEST(DynamicsVsKdl, RandomArms) {
  std::mt19937 rng(kSeed + 6);
  compare_with_kdl(rng, true, "random arms");
}

// The gravity and velocity terms separately, so a wrong term cannot hide behind a
// large inertial one.
TEST(DynamicsVsKdl, BiasTorquesAlone) {
  std::mt19937 rng(kSeed + 7);
  for (int i = 0; i < kSamples; ++i) {
    const ArmParams arm = random_arm(rng);
    const Vec2 phi = random_vec(rng, 2.0 * kPi);
    const Vec2 dphi = random_vec(rng, 3.0);
    const Vec2 zero = Vec2::Zero();
    ASSERT_LE((twolink::bias_torques(arm, phi, dphi) - kdl_torques(arm, phi, dphi, zero))
                  .cwiseAbs()
                  .maxCoeff(),
              kKdlTol);
    ASSERT_LE((twolink::bias_torques(arm, phi, zero) - kdl_torques(arm, phi, zero, zero))
                  .cwiseAbs()
                  .maxCoeff(),
              kKdlTol);
  }
}
}  // namespace
