// Tests of the closed-form dynamics M(phi) phi'' + Q(phi, phi') = tau (method.md
// section 6): structure of M, the paper's printed coefficients, forward/inverse
// consistency, energy conservation of an unforced motion (Boost.Odeint), and
// hand-derived static and centrifugal cases. Agreement with Orocos KDL is in
// test_dynamics_kdl.cpp.
#include <twolink/dynamics.hpp>
#include <twolink/paper_arm.hpp>

#include "support/random.hpp"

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

// ---- 1. Mass matrix structure ------------------------------------------------

void expect_spd(const ArmParams& arm, const Vec2& phi) {
  const Mat2 m = twolink::mass_matrix(arm, phi);
  EXPECT_EQ(m(0, 1), m(1, 0)) << "phi = " << phi.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat2> eig(m);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "phi = " << phi.transpose();
  EXPECT_EQ(m.llt().info(), Eigen::Success) << "phi = " << phi.transpose();

  // Independent check of the determinant: with A = m1 lc1^2 + I1 + (ma+m2+mb) l1^2,
  // a11 = A + B + 2h c2, a12 = B + h c2, a22 = B, so det M = A B - h^2 c2^2.
  const double k2 = arm.m2 * arm.lc2 + arm.mb * arm.l2;
  const double h = arm.l1 * k2;
  const double b = arm.m2 * arm.lc2 * arm.lc2 + arm.I2 + arm.mb * arm.l2 * arm.l2;
  const double a =
      arm.m1 * arm.lc1 * arm.lc1 + arm.I1 + (arm.ma + arm.m2 + arm.mb) * arm.l1 * arm.l1;
  const double c2 = std::cos(phi[1]);
  const double det = a * b - h * h * c2 * c2;
  EXPECT_NEAR(m.determinant(), det, 1e-12 * a * b) << "phi = " << phi.transpose();
}

TEST(MassMatrix, SymmetricPositiveDefiniteForPaperArm) {
  std::mt19937 rng(kSeed);
  const ArmParams arm = twolink::paper_arm();
  for (int i = 0; i < kSamples; ++i) expect_spd(arm, random_vec(rng, 2.0 * kPi));
  // The stretched and folded poses are where det M is smallest (|cos phi2| = 1).
  expect_spd(arm, {0.0, 0.0});
  expect_spd(arm, {0.3, kPi});
}

TEST(MassMatrix, SymmetricPositiveDefiniteForRandomArms) {
  std::mt19937 rng(kSeed + 1);
  for (int i = 0; i < kSamples; ++i) {
    const ArmParams arm = random_arm(rng);
    expect_spd(arm, random_vec(rng, 2.0 * kPi));
    expect_spd(arm, {uniform(rng, -kPi, kPi), 0.0});
  }
}

// ---- 2. The paper's printed coefficients ---------------------------------------

TEST(DynamicsCoefficients, PaperArmClosedForm) {
  std::mt19937 rng(kSeed + 2);
  const ArmParams arm = twolink::paper_arm();  // defaults are the paper's arm
  for (int i = 0; i < kSamples; ++i) {
    const Vec2 phi = random_vec(rng, 2.0 * kPi);
    const double c1 = std::cos(phi[0]);
    const double c2 = std::cos(phi[1]);
    const double c12 = std::cos(phi[0] + phi[1]);
    const auto a = twolink::dynamics_coefficients(arm, phi);
    EXPECT_NEAR(a.a11, 26.88 + 23.04 * c2, kCoeffTol);
    EXPECT_NEAR(a.a12, 10.88 + 11.52 * c2, kCoeffTol);
    EXPECT_NEAR(a.a22, 10.88, kCoeffTol);
    EXPECT_NEAR(a.a13, 11.52 * std::sin(phi[1]), kCoeffTol);
    EXPECT_NEAR(a.a14, 10.4 * c1 + 7.2 * c12, kCoeffTol);
    EXPECT_NEAR(a.a24, 7.2 * c12, kCoeffTol);
  }
}

// ---- 3. Forward and inverse dynamics are inverses ------------------------------

TEST(Dynamics, ForwardUndoesInverse) {
  std::mt19937 rng(kSeed + 3);
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ArmParams arm = (i % 2 == 0) ? twolink::paper_arm() : random_arm(rng);
    const Vec2 phi = random_vec(rng, 2.0 * kPi);
    const Vec2 dphi = random_vec(rng, 3.0);
    const Vec2 ddphi = random_vec(rng, 10.0);
    const Vec2 tau = twolink::inverse_dynamics(arm, phi, dphi, ddphi);
    const double err = scaled_error(twolink::forward_dynamics(arm, phi, dphi, tau), ddphi);
    worst = std::max(worst, err);
    ASSERT_LE(err, kRoundTripTol) << "phi = " << phi.transpose() << ", dphi = " << dphi.transpose();
  }
  ::testing::Test::RecordProperty("max_scaled_error", std::to_string(worst));
}

TEST(Dynamics, InverseUndoesForward) {
  std::mt19937 rng(kSeed + 4);
  for (int i = 0; i < kSamples; ++i) {
    const ArmParams arm = (i % 2 == 0) ? twolink::paper_arm() : random_arm(rng);
    const Vec2 phi = random_vec(rng, 2.0 * kPi);
    const Vec2 dphi = random_vec(rng, 3.0);
    const Vec2 tau = random_vec(rng, 300.0);
    const Vec2 ddphi = twolink::forward_dynamics(arm, phi, dphi, tau);
    const double err = scaled_error(twolink::inverse_dynamics(arm, phi, dphi, ddphi), tau);
    ASSERT_LE(err, kRoundTripTol) << "phi = " << phi.transpose() << ", dphi = " << dphi.transpose();
  }
}

// ---- 5. Energy conservation of an unforced motion (Boost.Odeint) ---------------

using JointState = std::array<double, 4>;  // phi1, phi2, phi1', phi2'

struct EnergyTrace {
  double ke_min, ke_max;  // kinetic energy range [J]
  double drift;           // max |E(t) - E(0)| with the model's potential [J]
  double wrong_drift;     // the same with the potential's sign flipped [J]
  double t_last;          // last observed time [s]
};

EnergyTrace integrate_unforced(const ArmParams& arm, const Vec2& phi0, const Vec2& dphi0,
                               double t_end) {
  namespace odeint = boost::numeric::odeint;
  // A wrong model can make M indefinite and the motion blow up: throw rather than let
  // the adaptive stepper shrink its step forever (the test then fails, not hangs).
  const auto rhs = [&arm](const JointState& x, JointState& dxdt, double /*t*/) {
    const Vec2 ddphi =
        twolink::forward_dynamics(arm, {x[0], x[1]}, {x[2], x[3]}, Vec2::Zero());  // tau = 0
    if (!ddphi.allFinite()) throw std::runtime_error("non-finite acceleration");
    dxdt = {x[2], x[3], ddphi[0], ddphi[1]};
  };

  // integrate_times observes exactly at these times, including t_end (integrate_const
  // would stop at the last whole step before it).
  constexpr double kObserveDt = 0.01;
  std::vector<double> times;
  for (int k = 0; k * kObserveDt < t_end; ++k) times.push_back(k * kObserveDt);
  times.push_back(t_end);

  const auto energy = [&arm](const JointState& x, double sign) {
    const Vec2 phi{x[0], x[1]};
    return twolink::kinetic_energy(arm, phi, {x[2], x[3]}) +
           sign * twolink::potential_energy(arm, phi);
  };
  JointState x{phi0[0], phi0[1], dphi0[0], dphi0[1]};
  const double e0 = energy(x, 1.0);
  const double wrong0 = energy(x, -1.0);
  EnergyTrace trace{1e300, -1e300, 0.0, 0.0, 0.0};
  const auto observe = [&](const JointState& s, double t) {
    const double ke = twolink::kinetic_energy(arm, {s[0], s[1]}, {s[2], s[3]});
    trace.ke_min = std::min(trace.ke_min, ke);
    trace.ke_max = std::max(trace.ke_max, ke);
    trace.drift = std::max(trace.drift, std::abs(energy(s, 1.0) - e0));
    trace.wrong_drift = std::max(trace.wrong_drift, std::abs(energy(s, -1.0) - wrong0));
    trace.t_last = t;
  };
  constexpr double kOdeTol = 1e-12;
  auto stepper =
      odeint::make_controlled(kOdeTol, kOdeTol, odeint::runge_kutta_dopri5<JointState>());
  // A correct model needs well under 100 steps per observation interval here.
  constexpr int kMaxStepsPerInterval = 2000;
  odeint::integrate_times(stepper, rhs, x, times.begin(), times.end(), 1e-4, observe,
                          odeint::max_step_checker(kMaxStepsPerInterval));
  return trace;
}

void expect_energy_conserved(const ArmParams& arm, const Vec2& phi0, const Vec2& dphi0) {
  constexpr double kDuration = 4.0;  // [s] several swings of the paper arm
  EnergyTrace tr{};
  try {
    tr = integrate_unforced(arm, phi0, dphi0, kDuration);
  } catch (const std::exception& e) {
    FAIL() << "integration failed: " << e.what();
  }
  EXPECT_DOUBLE_EQ(tr.t_last, kDuration) << "integration stopped short of the end";

  // Non-trivial: the arm really falls, so energy moves between KE and PE on a scale
  // comparable to the total, and a wrong potential sign would show a huge "drift".
  const double scale = tr.ke_max;
  ASSERT_GT(tr.ke_max - tr.ke_min, 0.5 * scale) << "the arm barely moved";
  EXPECT_GT(tr.wrong_drift, 0.5 * scale) << "energy check would not catch a wrong potential";

  const double rel = tr.drift / scale;
  EXPECT_LE(rel, kEnergyRelTol) << "max |E - E0| = " << tr.drift << " J, KE peak " << scale << " J";
  std::printf("[ energy   ] phi0 = (%.2f, %.2f): KE in [%.3g, %.3g] J, drift %.3g J (%.2g rel), "
              "flipped-potential drift %.3g J\n",
              phi0[0], phi0[1], tr.ke_min, tr.ke_max, tr.drift, rel, tr.wrong_drift);
}

TEST(EnergyConservation, PaperArmFallsFromHorizontalRest) {
  expect_energy_conserved(twolink::paper_arm(), {0.0, 0.0}, {0.0, 0.0});
}

TEST(EnergyConservation, PaperArmFromMovingBentPose) {
  expect_energy_conserved(twolink::paper_arm(), {0.4, -1.2}, {1.0, -2.0});
}

TEST(EnergyConservation, ArmWithInertiasAndOffsetCentres) {
  const ArmParams arm{.l1 = 1.0,
                      .l2 = 0.7,
                      .lc1 = 0.3,
                      .lc2 = 0.55,
                      .m1 = 2.0,
                      .m2 = 1.5,
                      .ma = 0.5,
                      .mb = 0.8,
                      .I1 = 0.2,
                      .I2 = 0.05,
                      .g = 9.81};
  expect_energy_conserved(arm, {2.5, 0.7}, {0.0, 0.5});
}

// ---- 6. Hand-derived cases -----------------------------------------------------

// Arm stretched horizontally along +y at rest, phi = (0, 0). Nothing moves, so the
// joints only hold the weights against gravity (-z). Each weight m g at horizontal
// distance d from a joint needs a holding torque m g d about it (counter-clockwise,
// i.e. positive phi). From the shoulder: m1 at lc1, ma at l1, m2 at l1 + lc2, mb at
// l1 + l2, so
//   tau1 = g (m1 lc1 + (ma + m2 + mb) l1 + m2 lc2 + mb l2);
// from the elbow only link 2's masses count: m2 at lc2 and mb at l2,
//   tau2 = g (m2 lc2 + mb l2).
// Paper arm: tau1 = 9.81 * 17.6 = 172.656 N m, tau2 = 9.81 * 7.2 = 70.632 N m.
TEST(HandDerived, HorizontalArmAtRestHoldsItsWeight) {
  const ArmParams arm = twolink::paper_arm();
  const Vec2 tau = twolink::inverse_dynamics(arm, {0.0, 0.0}, Vec2::Zero(), Vec2::Zero());
  EXPECT_NEAR(tau[0], 172.656, kHandTol);
  EXPECT_NEAR(tau[1], 70.632, kHandTol);

  // Inertias play no part at rest.
  const ArmParams other{.l1 = 1.0,
                        .l2 = 0.5,
                        .lc1 = 0.3,
                        .lc2 = 0.4,
                        .m1 = 2.0,
                        .m2 = 3.0,
                        .ma = 0.5,
                        .mb = 1.5,
                        .I1 = 0.7,
                        .I2 = 0.2,
                        .g = 9.81};
  const double g = other.g;
  const Vec2 t2 = twolink::inverse_dynamics(other, {0.0, 0.0}, Vec2::Zero(), Vec2::Zero());
  EXPECT_NEAR(t2[0], g * (2.0 * 0.3 + 0.5 * 1.0 + 3.0 * 1.4 + 1.5 * 1.5), kHandTol);
  EXPECT_NEAR(t2[1], g * (3.0 * 0.4 + 1.5 * 0.5), kHandTol);
}

// Pointing straight up, phi = (pi/2, 0): every weight is on the vertical through
// both joints, so gravity has no lever arm and the static torques vanish.
TEST(HandDerived, UprightArmNeedsNoTorque) {
  const Vec2 tau =
      twolink::inverse_dynamics(twolink::paper_arm(), {kPi / 2.0, 0.0}, Vec2::Zero(), Vec2::Zero());
  EXPECT_NEAR(tau[0], 0.0, kHandTol);
  EXPECT_NEAR(tau[1], 0.0, kHandTol);
}

// Link 1 up, link 2 pointing along -y, phi = (pi/2, pi/2): link 2's weights hang at
// horizontal distances lc2 and l2 on the negative side of both joints (link 1 adds
// no lever arm), so both joints hold -g (m2 lc2 + mb l2) = -70.632 N m.
TEST(HandDerived, ElbowBentBackwardsHoldsLinkTwo) {
  const Vec2 tau = twolink::inverse_dynamics(twolink::paper_arm(), {kPi / 2.0, kPi / 2.0},
                                             Vec2::Zero(), Vec2::Zero());
  EXPECT_NEAR(tau[0], -70.632, kHandTol);
  EXPECT_NEAR(tau[1], -70.632, kHandTol);
}

// No gravity, link 1 along +y, link 2 along +z (phi2 = pi/2), the whole arm spinning
// rigidly at phi1' = w (phi2' = 0, no angular acceleration). Every point p moves on a
// circle, acceleration -w^2 p, so the needed force on a mass m at p is -m w^2 p, and
// its torque about the shoulder p x F = 0: tau1 = 0. About the elbow, a mass of link 2
// at p = (l1, d) (arm r = (0, d) from the elbow) needs r_y F_z - r_z F_y = m w^2 l1 d:
// tau2 = w^2 l1 (m2 lc2 + mb l2) = w^2 * 11.52 for the paper arm (the centrifugal a13).
TEST(HandDerived, RigidSpinNeedsOnlyElbowTorque) {
  ArmParams arm = twolink::paper_arm();
  arm.g = 0.0;
  constexpr double w = 1.5;
  const Vec2 tau = twolink::inverse_dynamics(arm, {0.0, kPi / 2.0}, {w, 0.0}, Vec2::Zero());
  EXPECT_NEAR(tau[0], 0.0, kHandTol);
  EXPECT_NEAR(tau[1], w * w * 11.52, kHandTol);
}

}  // namespace

namespace {

// Regression: with all mass at the tip, M is singular at phi2 = 0; forward
// dynamics used to return a finite, meaningless answer there.
TEST(Dynamics, ForwardDynamicsRefusesASingularMassMatrix) {
  twolink::ArmParams arm = twolink::paper_arm();
  arm.m1 = arm.m2 = arm.ma = arm.I1 = arm.I2 = 0.0;
  arm.mb = 2.0;
  EXPECT_THROW(twolink::forward_dynamics(arm, {0.3, 0.0}, {0, 0}, {1, 1}), std::domain_error);
  EXPECT_NO_THROW(twolink::forward_dynamics(arm, {0.3, 1.0}, {0, 0}, {1, 1}));
}

}  // namespace
