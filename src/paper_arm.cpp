#include <twolink/paper_arm.hpp>

#include <utility>

namespace twolink {

ArmParams paper_arm() {
  ArmParams arm;
  arm.l1 = arm.l2 = 1.6;
  arm.lc1 = arm.lc2 = 0.8;
  arm.m1 = arm.m2 = 1.0;
  arm.ma = 1.0;
  arm.mb = 4.0;
  arm.I1 = arm.I2 = 0.0;
  arm.g = 9.81;
  return arm;
}

JointLimits paper_limits() {
  JointLimits limits;
  limits.velocity = {0.35, 0.5};
  limits.acceleration = {0.4, 0.8};
  return limits;
}

Problem paper_problem(std::vector<Vec2> knots) {
  Problem p;
  p.arm = paper_arm();
  p.limits = paper_limits();
  p.knots = std::move(knots);
  return p;
}

}  // namespace twolink
