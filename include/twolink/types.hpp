// Shared vocabulary of twolink: 2-vectors for joint and tip quantities, and the
// exception every input check throws.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace twolink {

using Vec2 = Eigen::Vector2d;  // (joint 1, joint 2) or (y, z)
using Mat2 = Eigen::Matrix2d;

/// Thrown for invalid input (a knot out of reach, a NaN, a non-positive limit, ...).
/// The message names the item and its value; the CLI maps it to exit code 2.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace twolink
