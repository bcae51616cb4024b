// A feasible start for the NLP: a 7-segment rest-to-rest profile of s itself,
// with speed, acceleration and jerk of s small enough that every joint limit
// holds everywhere on the path (bounded by the worst |phi_s|, |phi_ss|,
// |phi_sss| of the grid), sampled at the grid points; raised to the end speeds
// where an end moves.
#include "jerk/detail.hpp"
#include "outcomes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twolink::jerk {

namespace {

constexpr double kShrink = 0.7;       // factor on the s limits while they admit no jerk or torque
constexpr int kMaxShrinks = 200;      // 0.7^200 ~ 1e-31: a path no motion fits
constexpr double kStartMargin = 0.9;  // the start stays this far inside every limit
// Bisections of a grid point's time in its phase: 2^-80 of a phase is below the
// last bit of any time in it (the search stops once lo and hi are adjacent doubles).
constexpr int kBisections = 80;

// Piecewise-constant jerk of s: durations and jerks of the (up to) 7 phases.
struct Phases {
  std::array<double, 7> dt{}, jerk{};
};

Phases seven_segment(double distance, double V, double A, double J) {
  const double a2j = A * A / J;
  const auto ramp = [&](double w) { return w >= a2j ? w / A + A / J : 2.0 * std::sqrt(w / J); };
  double w = V;
  if (distance < V * ramp(V)) {
    const double w_small = std::cbrt(distance * distance * J / 4.0);
    w = w_small < a2j ? w_small
                      : 0.5 * A * (-A / J + std::sqrt(A * A / (J * J) + 4.0 * distance / A));
  }
  const double tj = w >= a2j ? A / J : std::sqrt(w / J);
  const double ta = w >= a2j ? w / A - A / J : 0.0;
  const double tv = std::max(0.0, (distance - w * ramp(w)) / w);
  return {{tj, ta, tj, tv, tj, ta, tj}, {J, 0.0, -J, 0.0, -J, 0.0, J}};
}

// A start for a moving end: the rest-to-rest profile raised towards the end
// speeds (linear in s between them, below kStartMargin of every node's cap), the
// stage durations from the mean speed of each stage, the accelerations from the
// speeds' differences (an end's as stated, where it is). Not feasible in general:
// it only starts Ipopt near a law that leaves and reaches the ends moving.
void add_end_speeds(const Problem& problem, const Grid& grid, double& duration, Iterate& it) {
  const std::size_t n = grid.stages();
  const auto& ends = problem.ends;
  const double s0 = grid.nodes.front().s, length = grid.nodes.back().s - s0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double r = (grid.nodes[i].s - s0) / length;
    const double raised = std::max(it.sdot[i], ends.sdot[0] * (1.0 - r) + ends.sdot[1] * r);
    it.sdot[i] = std::min(raised, kStartMargin * grid.nodes[i].cap);
  }
  it.sdot.front() = ends.sdot[0];
  it.sdot.back() = ends.sdot[1];
  duration = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    it.h[k] = 2.0 * grid.step(k) / (it.sdot[k] + it.sdot[k + 1]);
    duration += it.h[k];
  }
  for (std::size_t i = 1; i < n; ++i)
    it.sddot[i] = (it.sdot[i + 1] - it.sdot[i - 1]) / (it.h[i - 1] + it.h[i]);
  it.sddot.front() = ends.moving(0) ? ends.sddot[0].value_or(it.sddot[1]) : 0.0;
  it.sddot.back() = ends.moving(1) ? ends.sddot[1].value_or(it.sddot[n - 1]) : 0.0;
  for (std::size_t k = 0; k < n; ++k) it.v[k] = (it.sddot[k + 1] - it.sddot[k]) / it.h[k];
}

}  // namespace

void feasible_start(const Problem& problem, const Grid& grid, double& duration, bool torque,
                    Iterate& it) {
  const std::size_t n = grid.stages();
  Vec2 d1 = Vec2::Zero(), d2 = Vec2::Zero(), d3 = Vec2::Zero();
  double cap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i <= n; ++i) {
    d1 = d1.cwiseMax(grid.nodes[i].d1.cwiseAbs());
    d2 = d2.cwiseMax(grid.nodes[i].d2.cwiseAbs());
    if (i > 0 && i < n) cap = std::min(cap, grid.nodes[i].cap);
    if (i < n) d3 = d3.cwiseMax(grid.d3[i].cwiseAbs());
  }
  const auto& lim = problem.limits;
  double V = kStartMargin * cap, A = 0.0, J = 0.0;
  for (int round = 0;; ++round) {
    if (round == kMaxShrinks || !(V > 0.0))
      throw detail::Infeasible{
          "the limits admit no motion along the path (no speed of s keeps them)"};
    A = std::numeric_limits<double>::infinity();
    J = A;
    for (int j = 0; j < 2; ++j) {
      if (d1[j] == 0.0) continue;
      A = std::min(A, kStartMargin * (lim.acceleration[j] - d2[j] * V * V) / d1[j]);
    }
    if (torque && lim.torque) {
      for (std::size_t i = 0; i <= n; ++i)
        for (int j = 0; j < 2; ++j) {
          const Node& p = grid.nodes[i];
          const double room = (*lim.torque)[j] - std::abs(p.g[j]) - std::abs(p.B[j]) * V * V;
          if (p.A[j] != 0.0)
            A = std::min(A, kStartMargin * room / std::abs(p.A[j]));
          else if (room < 0.0)
            A = -1.0;
        }
    }
    if (A > 0.0 && std::isfinite(A)) {
      for (int j = 0; j < 2; ++j) {
        if (d1[j] == 0.0) continue;
        J = std::min(
            J, kStartMargin * (problem.jerk[j] - 3.0 * d2[j] * V * A - d3[j] * V * V * V) / d1[j]);
      }
      if (J > 0.0 && std::isfinite(J)) break;
    }
    V *= kShrink;
  }
  const double length = grid.nodes.back().s - grid.nodes.front().s;
  const Phases ph = seven_segment(length, V, A, J);
  // The phase boundaries' states, then each grid point's time by bisection in its phase.
  std::array<double, 8> t{}, s{}, sd{}, u{};
  for (int p = 0; p < 7; ++p) {
    const double h = ph.dt[p], v = ph.jerk[p];
    t[p + 1] = t[p] + h;
    s[p + 1] = s[p] + ((v * h / 6.0 + 0.5 * u[p]) * h + sd[p]) * h;
    sd[p + 1] = sd[p] + (0.5 * v * h + u[p]) * h;
    u[p + 1] = u[p] + v * h;
  }
  duration = t[7];
  it.sdot.assign(n + 1, 0.0);
  it.sddot.assign(n + 1, 0.0);
  it.h.resize(n);
  it.v.resize(n);
  double time_before = 0.0;  // [s] of the grid point before
  const double s_end = s[7];
  for (std::size_t i = 1; i < n; ++i) {
    const double target = (grid.nodes[i].s - grid.nodes[0].s) / length * s_end;
    int p = 0;
    while (p < 6 && s[p + 1] < target) ++p;
    const auto at = [&](double tau, double& speed, double& acc) {
      const double v = ph.jerk[p];
      speed = sd[p] + (0.5 * v * tau + u[p]) * tau;
      acc = u[p] + v * tau;
      return s[p] + ((v * tau / 6.0 + 0.5 * u[p]) * tau + sd[p]) * tau;
    };
    double lo = 0.0, hi = ph.dt[p], speed = 0.0, acc = 0.0;
    for (int b = 0; b < kBisections; ++b) {
      const double mid = 0.5 * (lo + hi);
      const bool adjacent = mid == lo || mid == hi;  // no double between them
      (at(mid, speed, acc) < target ? lo : hi) = mid;
      // Every later step would repeat this one (or find lo == hi): done.
      if (adjacent) break;
    }
    at(0.5 * (lo + hi), speed, acc);
    const double time = t[p] + 0.5 * (lo + hi);
    it.h[i - 1] = std::max(time - time_before, 0.0);
    time_before = time;
    it.sdot[i] = speed;
    it.sddot[i] = acc;
  }
  it.h[n - 1] = std::max(duration - time_before, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    it.v[k] = it.h[k] > 0.0 ? (it.sddot[k + 1] - it.sddot[k]) / it.h[k] : 0.0;
  if (problem.ends.moving()) add_end_speeds(problem, grid, duration, it);
}

}  // namespace twolink::jerk
