// The largest value of a smooth function over an interval, from samples and a
// one-dimensional search about every sampled local peak. The maxima that twolink
// reports (tip speed, path deviation, velocity, acceleration, torque, jerk) are
// found this way, so that a dense sampling of the motion never finds more.
#pragma once

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <span>

namespace twolink::detail {

// The largest value of f on [a, b] found by Brent's method (parabolic steps with
// golden-section fallback). The search runs on r = (t - a) / (b - a) in [0, 1]:
// its tolerance is relative to the coordinate, and t itself (a time of tens of
// seconds) would loosen it by that magnitude. The ends themselves may be missed
// by up to the tolerance: callers sample them.
//
// `bits`: the search stops when r is known to 2^(1 - bits). The default, half the
// digits of a double, is the most a function flat to first order at its peak can
// resolve; the value there is then exact to about 1e-16 relative. A check that
// needs the peak to a part in 1e7 only can stop far earlier.
inline constexpr int kFullPeakBits = std::numeric_limits<double>::digits / 2;

// Where on [a, b] the largest value of f was found, and the value.
struct Peak {
  double at, value;
};

template <class F>
Peak bracket_peak(F&& f, double a, double b, int bits = kFullPeakBits) {
  if (!(b > a)) return {a, f(a)};
  const auto negated = [&](double r) { return -f(a + r * (b - a)); };
  const auto [r, value] = boost::math::tools::brent_find_minima(negated, 0.0, 1.0, bits);
  return {a + r * (b - a), -value};
}

template <class F>
double bracket_max(F&& f, double a, double b, int bits = kFullPeakBits) {
  return bracket_peak(f, a, b, bits).value;
}

// Whether sample k of n (value(i) gives sample i) is a sampled local peak: no
// lower than its neighbours, an end counting when its one neighbour is lower (a
// peak just inside the interval shows only as a larger end sample). The rule of
// every peak search here.
template <class V>
bool is_sampled_peak(const V& value, std::size_t k, std::size_t n) {
  const double v = value(k);
  return !((k > 0 && v < value(k - 1)) || (k + 1 < n && v < value(k + 1)));
}

// Refines every sampled local peak of f (is_sampled_peak): value[k] = f(t[k]) at
// increasing t, each peak searched between its neighbours. Returns the largest
// value found, samples included.
template <class F>
double refine_sampled_peaks(F&& f, std::span<const double> t, std::span<const double> value) {
  const std::size_t n = t.size();
  double peak = 0.0;
  for (std::size_t k = 0; k < n; ++k) peak = std::max(peak, value[k]);
  const auto at = [&](std::size_t i) { return value[i]; };
  for (std::size_t k = 0; k < n; ++k) {
    if (!is_sampled_peak(at, k, n)) continue;
    peak = std::max(peak, bracket_max(f, t[k > 0 ? k - 1 : 0], t[k + 1 < n ? k + 1 : n - 1]));
  }
  return peak;
}

// The largest value of f on [a, b]: f at Intervals + 1 evenly spaced points,
// then every sampled local peak refined (refine_sampled_peaks).
template <int Intervals, class F>
double sampled_max(F&& f, double a, double b) {
  static_assert(Intervals >= 1);
  std::array<double, Intervals + 1> t{}, value{};
  for (std::size_t k = 0; k < t.size(); ++k) {
    t[k] = a + (b - a) * static_cast<double>(k) / Intervals;
    value[k] = f(t[k]);
  }
  return refine_sampled_peaks(f, t, value);
}

}  // namespace twolink::detail
