// Arm model: parameters, forward kinematics, Jacobian, inverse kinematics
// (method.md section 1, paper eqs. 4-7). Frame: vertical y-z plane, shoulder at the
// origin, gravity along -z; phi1 from +y, phi2 relative to link 1. SI units, radians.
#pragma once

#include <twolink/types.hpp>

#include <limits>
#include <vector>

namespace twolink {

/// Physical parameters. The lengths, link masses and g have no default (NaN: a
/// plan names the one not set); paper_arm() is the paper's arm.
struct ArmParams {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double l1 = kUnset;   // [m] shoulder-elbow length
  double l2 = kUnset;   // [m] elbow-tip length
  double lc1 = kUnset;  // [m] shoulder to link 1 centre of mass
  double lc2 = kUnset;  // [m] elbow to link 2 centre of mass
  double m1 = kUnset;   // [kg] link 1
  double m2 = kUnset;   // [kg] link 2
  double ma = 0.0;      // [kg] point mass at the elbow
  double mb = 0.0;      // [kg] point mass at the tip (payload)
  double I1 = 0.0;      // [kg m^2] link 1 about its centre of mass
  double I2 = 0.0;      // [kg m^2] link 2 about its centre of mass
  double g = kUnset;    // [m/s^2] gravity, along -z (0 for a horizontal arm)
};

/// Which of the two inverse-kinematics solutions to take.
enum class Elbow {
  positive,   // phi2 in [0, pi]: the equations as printed in the paper
  negative,   // the mirror pose: phi2 in [-pi, 0]
  automatic,  // the planner's choice: positive unless only negative keeps
              // limits.position (inverse_kinematics needs positive or negative)
};

/// Bounds on the parameters: within them every term of the dynamics (up to about
/// m l^2 phi'^2 and m g l, 1e24 times the joint rates squared) stays far from
/// overflow; beyond them no arm is meant (a 1000 km link, a 1e12 kg payload).
inline constexpr double kMaxArmLength = 1e6;    // [m] l1, l2, lc1, lc2
inline constexpr double kMaxArmMass = 1e12;     // [kg] m1, m2, ma, mb
inline constexpr double kMaxArmInertia = 1e15;  // [kg m^2] I1, I2
inline constexpr double kMaxGravity = 1e6;      // [m/s^2] |g|

/// Throws InputError unless lengths are positive and finite, masses and inertias
/// non-negative and finite, g finite, and each within its bound above (the message
/// names the key, the value and "too large for the dynamics to be computed"); an
/// unset value (NaN) is named as not set.
void validate(const ArmParams& arm);

/// Tip position (y, z) [m] for joint angles phi [rad].
Vec2 forward_kinematics(const ArmParams& arm, const Vec2& phi);

/// d(y, z)/d(phi1, phi2).
Mat2 jacobian(const ArmParams& arm, const Vec2& phi);

/// Tip velocity (dy/dt, dz/dt) [m/s] = J(phi) dphi.
Vec2 tip_velocity(const ArmParams& arm, const Vec2& phi, const Vec2& dphi);

/// Joint angles placing the tip at (y, z). Throws InputError when the point is
/// out of reach (r > l1 + l2 or r < |l1 - l2|) or not finite.
Vec2 inverse_kinematics(const ArmParams& arm, const Vec2& tip, Elbow elbow = Elbow::positive);

/// Inverse kinematics of every knot, phi1 unwrapped along the path so consecutive
/// knots never jump by 2 pi. Error messages name the knot (1-based).
std::vector<Vec2> inverse_kinematics(const ArmParams& arm, const std::vector<Vec2>& knots,
                                     Elbow elbow = Elbow::positive);

}  // namespace twolink
