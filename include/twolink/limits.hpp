// Joint limits (paper eqs. 10-11), and torque and jerk limits for methods that use them.
#pragma once

#include <twolink/types.hpp>

#include <array>
#include <limits>
#include <optional>

namespace twolink {

/// Velocity and acceleration limits have no default (NaN: a plan names the one
/// not set); paper_limits() are the paper's.
struct JointLimits {
  Vec2 velocity = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());      // [rad/s]
  Vec2 acceleration = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());  // [rad/s^2]
  std::optional<Vec2> torque;  // [N m]; imposed by optimal, reported by paper
  std::optional<Vec2> jerk;    // [rad/s^3]; imposed by optimal (jerk-limited), reported by paper
  /// [rad] position[j] = (lower, upper) of joint j+1, checked on the continuous
  /// path of both methods (a path that leaves them is an InputError).
  std::optional<std::array<Vec2, 2>> position;
};

/// Throws InputError unless every given limit is finite and positive, and every
/// position range finite with lower < upper.
void validate(const JointLimits& limits);

/// Bounds on the initial duration tf: below 1e-6 s or above 1e9 s (32 years) the
/// knot intervals and the spline coefficients (up to 1/dt^3) lose their digits or
/// overflow. Checked with detail::require_in_range("tf", tf, kMinTf, kMaxTf, "s").
inline constexpr double kMinTf = 1e-6;  // [s]
/// Largest joint limits accepted: far beyond any drive, small enough that the
/// dynamics of a motion at the limits stay finite.
inline constexpr double kMaxJointVelocity = 1e6;      // [rad/s]
inline constexpr double kMaxJointAcceleration = 1e9;  // [rad/s^2]
inline constexpr double kMaxTf = 1e9;                 // [s]

/// Relative slack allowed when checking a limit after planning: a binding limit
/// met with equality by construction may exceed it by round-off.
inline constexpr double kLimitCheckTolerance = 1e-9;

}  // namespace twolink
