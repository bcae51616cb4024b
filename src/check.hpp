// Input checks shared by the library: one place that words the messages, so
// every error names the item and the value the same way.
#pragma once

#include <twolink/types.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace twolink::detail {

/// A number for a message: 6 significant digits, "nan"/"inf" spelled out.
inline std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

inline void require_finite(const std::string& item, double value) {
  if (!std::isfinite(value)) throw InputError(item + " must be finite, got " + num(value));
}

inline void require_positive(const std::string& item, double value) {
  require_finite(item, value);
  if (!(value > 0.0)) throw InputError(item + " must be positive, got " + num(value));
}

inline void require_non_negative(const std::string& item, double value) {
  require_finite(item, value);
  if (value < 0.0) throw InputError(item + " must be non-negative, got " + num(value));
}

}  // namespace twolink::detail
