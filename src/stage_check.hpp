// One stage of a continuous result, checked between its grid points: the maxima
// and their ratios to the limits. Shared by the time-optimal method's check
// (src/optimal/continuous_check.cpp) and the jerk-limited solve's (src/jerk/check.cpp).
#pragma once

#include <twolink/types.hpp>

#include <algorithm>
#include <limits>

namespace twolink::detail {

struct StageCheck {
  Vec2 velocity = Vec2::Zero();      // max |phi'| [rad/s]
  Vec2 acceleration = Vec2::Zero();  // max |phi''| [rad/s^2]
  Vec2 torque = Vec2::Zero();        // max |tau| [N m]
  Vec2 jerk = Vec2::Zero();          // max |phi'''| [rad/s^3] (jerk-limited only)
  // Largest ratios to the limits, per kind (0 for a limit not given).
  double velocity_ratio = 0.0, acceleration_ratio = 0.0, torque_ratio = 0.0, jerk_ratio = 0.0;
  double profile_excess =
      -std::numeric_limits<double>::infinity();  // [m/s] max (tip speed - profile bound)
  double profile_ratio = 0.0;  // tip speed / profile bound (optimal: where the excess is largest)
  // The joint limits only; the time-optimal method judges the profile by its
  // absolute excess, the jerk-limited solve by its ratio.
  double worst() const {
    return std::max({velocity_ratio, acceleration_ratio, torque_ratio, jerk_ratio});
  }
};

}  // namespace twolink::detail
