// A brute-force time law along a planned path around moving obstacles, for the
// tests: dynamic programming over a grid of (s, sdot, t) with the joint velocity
// and acceleration limits and the tip-speed cap checked at both ends of every
// stage (constant sddot on it), rests at sdot = 0 on a grid of departure times,
// and the clearance sampled every millisecond. Independent of the planner's
// search: it keeps, per grid point, speed level and departure bin, the earliest
// arrival, and returns the earliest arrival at the end at rest.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/result.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace twolink::test {

struct BruteForceGrid {
  int stages = 30;       // in s
  int levels = 20;       // of sdot, 0 included, quadratic in sdot
  double bin = 0.005;    // [s] departure and arrival bins
  double horizon = 3.0;  // [s]
  double sample = 1e-3;  // [s] clearance sampling
};

/// The earliest end at rest of a law along `free`'s joint path that keeps
/// `clear(tip, t)` at every sample; nullopt when none ends within the horizon.
inline std::optional<double> brute_force_st(const Result& free,
                                            const std::function<bool(const Vec2&, double)>& clear,
                                            const BruteForceGrid& g = {}) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto& path = free.motion.path;
  const ArmParams& arm = free.problem.arm;
  const JointLimits& lim = free.problem.limits;
  const double s0 = path[0].x().front(), s1 = path[0].x().back();
  const int m = g.stages, levels = g.levels;
  const auto bins = static_cast<int>(g.horizon / g.bin);
  const double d = (s1 - s0) / m;
  const auto phi = [&](double s) { return Vec2(path[0](s), path[1](s)); };
  std::vector<Vec2> d1(static_cast<std::size_t>(m + 1)), d2(d1.size());
  std::vector<double> cap(d1.size());
  for (int i = 0; i <= m; ++i) {
    const double s = s0 + d * i;
    const auto k = static_cast<std::size_t>(i);
    d1[k] = {path[0](s, 1), path[1](s, 1)};
    d2[k] = {path[0](s, 2), path[1](s, 2)};
    double c = kInf;
    for (int j = 0; j < 2; ++j)
      if (d1[k][j] != 0.0) c = std::min(c, std::pow(lim.velocity[j] / d1[k][j], 2));
    if (free.problem.speed_limit)
      c = std::min(
          c, std::pow(*free.problem.speed_limit / tip_velocity(arm, phi(s), d1[k]).norm(), 2));
    cap[k] = c;
  }
  const double top = *std::max_element(cap.begin(), cap.end());
  std::vector<double> x(static_cast<std::size_t>(levels));
  for (int a = 0; a < levels; ++a)
    x[static_cast<std::size_t>(a)] = top * std::pow(a / (levels - 1.0), 2);
  const auto accel_ok = [&](std::size_t k, double u, double xk) {
    for (int j = 0; j < 2; ++j)
      if (std::abs(d1[k][j] * u + d2[k][j] * xk) > lim.acceleration[j]) return false;
    return true;
  };
  // best[i][a][b]: earliest arrival at grid point i, level a, in bin b.
  std::vector<double> best(static_cast<std::size_t>((m + 1) * levels * bins), kInf);
  const auto at = [&](int i, int a, int b) -> double& {
    return best[static_cast<std::size_t>((i * levels + a) * bins + b)];
  };
  at(0, 0, 0) = 0.0;
  std::vector<Vec2> tips;
  for (int i = 0; i <= m; ++i) {
    const Vec2 rest_tip = forward_kinematics(arm, phi(s0 + d * i));
    for (int b = 0; b + 1 < bins; ++b) {  // rests, bin to bin
      const double t = at(i, 0, b);
      if (!std::isfinite(t)) continue;
      const double until = (b + 1) * g.bin;
      bool ok = true;
      for (double tt = t; tt < until && ok; tt += g.sample) ok = clear(rest_tip, tt);
      if (ok && clear(rest_tip, until)) at(i, 0, b + 1) = std::min(at(i, 0, b + 1), until);
    }
    if (i == m) break;
    const auto k = static_cast<std::size_t>(i);
    for (int a = 0; a < levels; ++a)
      for (int c = 0; c < levels; ++c) {
        const double xa = x[static_cast<std::size_t>(a)], xc = x[static_cast<std::size_t>(c)];
        if (xa > cap[k] || xc > cap[k + 1] || xa + xc <= 0.0) continue;
        const double u = (xc - xa) / (2.0 * d);
        if (!accel_ok(k, u, xa) || !accel_ok(k + 1, u, xc)) continue;
        const double h = 2.0 * d / (std::sqrt(xa) + std::sqrt(xc));
        tips.clear();
        std::vector<double> times;
        for (double tau = 0.0;; tau = std::min(h, tau + g.sample)) {
          const double s = s0 + d * i + (std::sqrt(xa) + 0.5 * u * tau) * tau;
          tips.push_back(forward_kinematics(arm, phi(std::min(s, s0 + d * (i + 1)))));
          times.push_back(tau);
          if (tau >= h) break;
        }
        for (int b = 0; b < bins; ++b) {
          const double t = at(i, a, b);
          if (!std::isfinite(t)) continue;
          const int arrive_bin = static_cast<int>((t + h) / g.bin);
          if (arrive_bin >= bins || at(i + 1, c, arrive_bin) <= t + h) continue;
          bool ok = true;
          for (std::size_t q = 0; q < tips.size() && ok; ++q) ok = clear(tips[q], t + times[q]);
          if (ok) at(i + 1, c, arrive_bin) = t + h;
        }
      }
  }
  for (int b = 0; b < bins; ++b)
    if (std::isfinite(at(m, 0, b))) return at(m, 0, b);
  return std::nullopt;
}

}  // namespace twolink::test
