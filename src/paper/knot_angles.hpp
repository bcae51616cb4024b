// The inverse kinematics of the knots, kept from one plan to the next: a Planner
// that plans the same path again (new limits, a new profile, or a controller's
// replanning loop) does not solve it again.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/problem.hpp>

#include <cstring>
#include <vector>

namespace twolink::detail {

class KnotAngleCache {
 public:
  /// inverse_kinematics(problem.arm, problem.knots, problem.elbow), solved only when
  /// a link length, the elbow or a knot differs from the last call. Inverse
  /// kinematics reads nothing else of the problem.
  const std::vector<Vec2>& of(const Problem& problem) {
    const ArmParams& arm = problem.arm;
    if (valid_ && arm.l1 == l1_ && arm.l2 == l2_ && problem.elbow == elbow_ &&
        same_bits(problem.knots, knots_))
      return angles_;
    // Invalid first: a throw leaves no stale entry behind.
    valid_ = false;
    angles_ = inverse_kinematics(arm, problem.knots, problem.elbow);
    knots_ = problem.knots;
    l1_ = arm.l1;
    l2_ = arm.l2;
    elbow_ = problem.elbow;
    valid_ = true;
    return angles_;
  }

  /// Bit for bit: -0 and +0 compare equal but give shoulder angles 2 pi apart
  /// (atan2 of a knot on the negative y axis).
  static bool same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0);
  }

 private:
  bool valid_ = false;
  double l1_ = 0.0, l2_ = 0.0;  // [m]
  Elbow elbow_ = Elbow::positive;
  std::vector<Vec2> knots_;   // [m] (y, z) of each knot
  std::vector<Vec2> angles_;  // [rad] their joint angles
};

}  // namespace twolink::detail
