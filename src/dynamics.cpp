#include <twolink/dynamics.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace twolink {

DynamicsCoefficients dynamics_coefficients(const ArmParams& arm, const Vec2& phi) {
  return dynamics_coefficients(arm, std::sin(phi[1]), std::cos(phi[1]), std::cos(phi[0]),
                               std::cos(phi[0] + phi[1]));
}

Mat2 mass_matrix(const ArmParams& arm, const Vec2& phi) {
  const auto a = dynamics_coefficients(arm, phi);
  Mat2 m;
  m << a.a11, a.a12, a.a12, a.a22;
  return m;
}

Vec2 bias_torques(const ArmParams& arm, const Vec2& phi, const Vec2& dphi) {
  const auto a = dynamics_coefficients(arm, phi);
  return {-a.a13 * (2.0 * dphi[0] + dphi[1]) * dphi[1] + a.a14 * arm.g,
          a.a13 * dphi[0] * dphi[0] + a.a24 * arm.g};
}

Vec2 inverse_dynamics(const ArmParams& arm, const Vec2& phi, const Vec2& dphi, const Vec2& ddphi) {
  // One set of coefficients for M ddphi and the bias (mass_matrix and
  // bias_torques would each take the sines and cosines again).
  const auto a = dynamics_coefficients(arm, phi);
  const Vec2 bias(-a.a13 * (2.0 * dphi[0] + dphi[1]) * dphi[1] + a.a14 * arm.g,
                  a.a13 * dphi[0] * dphi[0] + a.a24 * arm.g);
  return Vec2(a.a11 * ddphi[0] + a.a12 * ddphi[1], a.a12 * ddphi[0] + a.a22 * ddphi[1]) + bias;
}

Vec2 forward_dynamics(const ArmParams& arm, const Vec2& phi, const Vec2& dphi, const Vec2& tau) {
  // M is positive definite unless det M = A B - h^2 cos^2 phi2 vanishes, as it does
  // for an arm whose only mass is at the tip with the elbow straight or folded.
  const Mat2 m = mass_matrix(arm, phi);
  constexpr double kSingularDeterminant = 1e-12;  // relative to a11 a22
  const Eigen::LLT<Mat2> llt(m);
  if (llt.info() != Eigen::Success || !(m.determinant() > kSingularDeterminant * m(0, 0) * m(1, 1)))
    throw std::domain_error("forward_dynamics: the mass matrix is singular at phi = (" +
                            std::to_string(phi[0]) + ", " + std::to_string(phi[1]) +
                            "): the arm needs mass or inertia on its links, not only at the tip");
  return llt.solve(tau - bias_torques(arm, phi, dphi));
}

double kinetic_energy(const ArmParams& arm, const Vec2& phi, const Vec2& dphi) {
  return 0.5 * dphi.dot(mass_matrix(arm, phi) * dphi);
}

double potential_energy(const ArmParams& arm, const Vec2& phi) {
  // V with dV/dphi1 = a14 g and dV/dphi2 = a24 g.
  const double k2 = arm.m2 * arm.lc2 + arm.mb * arm.l2;
  const double k1 = arm.m1 * arm.lc1 + (arm.ma + arm.m2 + arm.mb) * arm.l1;
  return arm.g * (k1 * std::sin(phi[0]) + k2 * std::sin(phi[0] + phi[1]));
}

}  // namespace twolink
