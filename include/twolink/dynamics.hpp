// Dynamics of the two-link arm (method.md section 6, paper eqs. 1-3):
// M(phi) phi'' + Q(phi, phi') = tau, derived by Lagrange.
#pragma once

#include <twolink/arm.hpp>

namespace twolink {

/// The coefficients a_ij of the paper at one configuration.
struct DynamicsCoefficients {
  double a11, a12, a22, a13, a14, a24;
};

DynamicsCoefficients dynamics_coefficients(const ArmParams& arm, const Vec2& phi);

/// Mass matrix M(phi) [kg m^2], symmetric positive definite.
Mat2 mass_matrix(const ArmParams& arm, const Vec2& phi);

/// Coriolis, centrifugal and gravity torques Q(phi, phi') [N m].
Vec2 bias_torques(const ArmParams& arm, const Vec2& phi, const Vec2& dphi);

/// Joint torques tau = M phi'' + Q [N m] for a given motion.
Vec2 inverse_dynamics(const ArmParams& arm, const Vec2& phi, const Vec2& dphi, const Vec2& ddphi);

/// Joint accelerations phi'' = M^-1 (tau - Q) [rad/s^2] under given torques. Throws
/// std::domain_error where M is singular (an arm whose only mass is a tip point mass,
/// with the elbow straight or folded).
Vec2 forward_dynamics(const ArmParams& arm, const Vec2& phi, const Vec2& dphi, const Vec2& tau);

/// Kinetic energy 0.5 phi'^T M phi' and potential energy (zero at z = 0) [J].
double kinetic_energy(const ArmParams& arm, const Vec2& phi, const Vec2& dphi);
double potential_energy(const ArmParams& arm, const Vec2& phi);

}  // namespace twolink
