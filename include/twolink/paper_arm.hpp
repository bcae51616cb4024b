// The paper's example arm, limits and problem, one call away (docs/method.md
// section 7). The paper's path and profile are data: io/paper_example.hpp reads them.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/limits.hpp>
#include <twolink/problem.hpp>

#include <vector>

namespace twolink {

/// The paper's arm: l1 = l2 = 1.6 m, lc1 = lc2 = 0.8 m, m1 = m2 = 1 kg, ma = 1 kg,
/// mb = 4 kg, no link inertia about the centres of mass, g = 9.81 m/s^2.
ArmParams paper_arm();

/// The paper's limits: VL = (0.35, 0.5) rad/s, AL = (0.4, 0.8) rad/s^2.
JointLimits paper_limits();

/// The paper's arm and limits with the given knots, no profile.
Problem paper_problem(std::vector<Vec2> knots);

}  // namespace twolink
