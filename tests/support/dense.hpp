// Test helper: the largest joint rates, jerk and torques of a result over a dense
// set of times, from Result::at_time and inverse_dynamics alone (independent of the
// maxima the planners report), with a hook for a test's own per-sample checks.
#pragma once

#include <twolink/dynamics.hpp>
#include <twolink/result.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace twolink::test {

/// Largest absolute values over the sampled times, per joint.
struct DenseMaxima {
  Vec2 velocity = Vec2::Zero();      // [rad/s]
  Vec2 acceleration = Vec2::Zero();  // [rad/s^2]
  Vec2 jerk = Vec2::Zero();          // [rad/s^3]
  Vec2 torque = Vec2::Zero();        // [N m]
};

/// `samples` + 1 evenly spaced times from 0 to `duration`: duration k / samples.
inline std::vector<double> evenly_spaced_times(double duration, int samples) {
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(samples) + 1);
  for (int k = 0; k <= samples; ++k) times.push_back(duration * k / samples);
  return times;
}

/// The times k / rate from 0, the last one clamped to `duration` (a controller's clock).
inline std::vector<double> times_at_rate(double duration, double rate) {
  const auto n = static_cast<long>(std::ceil(duration * rate));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(n) + 1);
  for (long i = 0; i <= n; ++i) times.push_back(std::min(duration, static_cast<double>(i) / rate));
  return times;
}

/// The maxima over `times`; `each(i, t, state)` runs on every sample.
template <class Each>
DenseMaxima dense_maxima(const Result& r, const std::vector<double>& times, Each&& each) {
  DenseMaxima d;
  JointState s;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    r.at_time(t, s);
    d.velocity = d.velocity.cwiseMax(s.dphi.cwiseAbs());
    d.acceleration = d.acceleration.cwiseMax(s.ddphi.cwiseAbs());
    d.jerk = d.jerk.cwiseMax(s.dddphi.cwiseAbs());
    d.torque =
        d.torque.cwiseMax(inverse_dynamics(r.problem.arm, s.phi, s.dphi, s.ddphi).cwiseAbs());
    each(i, t, s);
  }
  return d;
}

inline DenseMaxima dense_maxima(const Result& r, const std::vector<double>& times) {
  return dense_maxima(r, times, [](std::size_t, double, const JointState&) {});
}

}  // namespace twolink::test
