#include <twolink/limits.hpp>

#include "check.hpp"

#include <string>

namespace twolink {

void validate(const JointLimits& limits) {
  for (int j = 0; j < 2; ++j) {
    const auto item = [j](const char* limit) {  // built only for a message
      return [j, limit] {
        return std::string(limit) + "[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) +
               ")";
      };
    };
    detail::require_positive(item("limits.velocity"), limits.velocity[j]);
    detail::require_positive(item("limits.acceleration"), limits.acceleration[j]);
    if (limits.torque) detail::require_positive(item("limits.torque"), (*limits.torque)[j]);
    if (limits.jerk) detail::require_positive(item("limits.jerk"), (*limits.jerk)[j]);
    // Beyond these the torques of a motion at the limits overflow.
    detail::require_computable(item("limits.velocity"), limits.velocity[j], kMaxJointVelocity,
                               "rad/s");
    detail::require_computable(item("limits.acceleration"), limits.acceleration[j],
                               kMaxJointAcceleration, "rad/s^2");
    if (limits.position) {
      const Vec2& range = (*limits.position)[static_cast<std::size_t>(j)];
      const std::string name =
          "limits.position[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) + ")";
      detail::require_finite(name + " lower", range[0]);
      detail::require_finite(name + " upper", range[1]);
      if (!(range[0] < range[1]))
        throw InputError(name + " must have lower < upper, got [" + detail::num(range[0]) + ", " +
                         detail::num(range[1]) + "]");
    }
  }
}

}  // namespace twolink
