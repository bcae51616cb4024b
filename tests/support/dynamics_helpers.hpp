// Shared by tests/test_dynamics.cpp and tests/test_dynamics_kdl.cpp: fixed seed,
// sample count, tolerances, random states and arms.
#pragma once

#include "random.hpp"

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

namespace {

using twolink::ArmParams;
using twolink::Mat2;
using twolink::Vec2;

constexpr double kPi = std::numbers::pi;
// The tests' one seed (fixed unless TWOLINK_SEED is set: every run sees the same
// states) and the number of random states per test (TWOLINK_CASES, TWOLINK_CASE_SCALE).
inline const auto kSeed = static_cast<unsigned>(twolink::test::seed());
inline const int kSamples = twolink::test::cases(2000);

// Tolerances, each with the reason for its size.
constexpr double kCoeffTol = 1e-12;      // paper numbers are exact decimals; ~1e-14 rounding
constexpr double kRoundTripTol = 1e-10;  // relative to (1 + |value|); M's condition is modest
constexpr double kKdlTol = 1e-9;         // N m; measured agreement is ~1e-12 on torques up to ~1e3
constexpr double kEnergyRelTol = 1e-8;   // drift relative to the peak kinetic energy
constexpr double kHandTol = 1e-12;       // N m, hand-derived torques of size ~1e2

// ---- Random states and arms --------------------------------------------------

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Vec2 random_vec(std::mt19937& rng, double range) {
  return {uniform(rng, -range, range), uniform(rng, -range, range)};
}

// Positive lengths, centres of mass anywhere on their link (lc != l/2 in general),
// non-negative point masses and inertias. Both links carry mass beyond their joint
// (m1, m2 > 0, lc > 0): with nothing on link 1, or only a tip point mass, M is
// singular whenever the arm is stretched (det M = A B - h^2 cos^2 phi2 below).
inline ArmParams random_arm(std::mt19937& rng) {
  ArmParams arm = twolink::paper_arm();
  arm.l1 = uniform(rng, 0.2, 3.0);
  arm.l2 = uniform(rng, 0.2, 3.0);
  arm.lc1 = uniform(rng, 0.05, 1.0) * arm.l1;
  arm.lc2 = uniform(rng, 0.05, 1.0) * arm.l2;
  arm.m1 = uniform(rng, 0.1, 5.0);
  arm.m2 = uniform(rng, 0.1, 5.0);
  arm.ma = uniform(rng, 0.0, 5.0);
  arm.mb = uniform(rng, 0.0, 5.0);
  arm.I1 = uniform(rng, 0.0, 1.0);
  arm.I2 = uniform(rng, 0.0, 1.0);
  arm.g = uniform(rng, 1.0, 20.0);
  return arm;
}

inline double scaled_error(const Vec2& got, const Vec2& want) {
  return ((got - want).array().abs() / (1.0 + want.array().abs())).maxCoeff();
}

}  // namespace
