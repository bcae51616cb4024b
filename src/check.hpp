// Input checks shared by the library: one place that words the messages, so
// every error names the item and the value the same way.
#pragma once

#include <twolink/types.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

namespace twolink::detail {

/// A number for a message: 6 significant digits, "nan"/"inf" spelled out.
inline std::string num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

/// An item's name for a message: a string, or a callable that builds it, so a
/// check that passes (the usual case, in loops too) builds no string at all.
template <class Item>
std::string name_of(const Item& item) {
  if constexpr (std::is_invocable_v<const Item&>) return item();
  else return std::string(item);
}

template <class Item>
void require_finite(const Item& item, double value) {
  if (!std::isfinite(value)) throw InputError(name_of(item) + " must be finite, got " + num(value));
}

template <class Item>
void require_positive(const Item& item, double value) {
  require_finite(item, value);
  if (!(value > 0.0)) throw InputError(name_of(item) + " must be positive, got " + num(value));
}

template <class Item>
void require_non_negative(const Item& item, double value) {
  require_finite(item, value);
  if (value < 0.0) throw InputError(name_of(item) + " must be non-negative, got " + num(value));
}

}  // namespace twolink::detail
