// The continuous check of a jerk-limited law: on each stage s(t) is a cubic and
// phi', phi'', phi''' and the torques are smooth functions of t, so samples
// (both ends included, with the stage's own spline piece: the one-sided values
// at knots) and a search between the largest sample's neighbours bound them
// closely.
#include "jerk/detail.hpp"
#include "peak_search.hpp"

#include <twolink/dynamics.hpp>

#include <algorithm>
#include <cmath>

namespace twolink::jerk {

namespace {

constexpr int kSamples = 16;    // intervals per stage
constexpr int kQuantities = 9;  // velocity, acceleration, jerk, torque per joint; profile ratio
// The search about the largest sample stops when the peak's place is known to
// 2^-9 of two sample intervals, about 0.4 % of one (Brent's parabolic steps
// usually land far closer): the refined maximum is then below the true one by a
// part in 1e7 or less.
constexpr int kPeakBits = 10;
// On one stage (one cubic of t, one spline piece) every quantity is smooth, and
// with kSamples intervals its peak between samples exceeds the largest sample by
// far less than this (relative): a stage whose largest sample, so widened, stays
// below both the limit and the largest value found so far cannot change a ratio
// that tightens, the largest ratio or a reported maximum, and is not searched.
constexpr double kSearchBand = 1e-2;

// The law and the path at time tau into stage k: what every quantity is made of.
struct StageState {
  double s, sd, u, v;  // s and its derivatives
  Vec2 phi, d1, d2, d3;
};

StageState state_at(const Problem& problem, const Grid& grid, const TimeLaw& law, std::size_t k,
                    double tau) {
  StageState st;
  const double v = law.sdddot[k], u0 = law.sddot[k], sd0 = law.sdot[k];
  st.s = std::clamp(law.s[k] + ((v * tau / 6.0 + 0.5 * u0) * tau + sd0) * tau, grid.nodes[k].s,
                    grid.nodes[k + 1].s);
  st.sd = std::max(0.0, sd0 + (0.5 * v * tau + u0) * tau);
  st.u = u0 + v * tau;
  st.v = v;
  const std::size_t piece = grid.nodes[k].piece;
  for (int j = 0; j < 2; ++j) {
    const auto& spline = problem.path[static_cast<std::size_t>(j)];
    const auto& c = spline.coefficients()[piece];
    const double r = st.s - spline.x()[piece];
    st.phi[j] = ((c[0] * r + c[1]) * r + c[2]) * r + c[3];
    st.d1[j] = (3.0 * c[0] * r + 2.0 * c[1]) * r + c[2];
    st.d2[j] = 6.0 * c[0] * r + 2.0 * c[1];
    st.d3[j] = 6.0 * c[0];
  }
  return st;
}

// Quantity c (absolute value) of the order of quantities() below. Velocity,
// acceleration and jerk are polynomials of the state; only the torque and the
// tip speed need the arm's trigonometry, so a search after one of the first six
// never pays for it.
double quantity(const Problem& problem, const StageState& st, int c) {
  const int j = c % 2;
  const double vel = st.d1[j] * st.sd;
  if (c < 2) return std::abs(vel);
  const double acc = st.d1[j] * st.u + st.d2[j] * (st.sd * st.sd);
  if (c < 4) return std::abs(acc);
  if (c < 6)
    return std::abs(st.d1[j] * st.v + 3.0 * st.d2[j] * (st.sd * st.u) +
                    st.d3[j] * (st.sd * st.sd * st.sd));
  const Vec2 vel2 = st.d1 * st.sd;
  if (c < 8) {
    const Vec2 acc2 = st.d1 * st.u + st.d2 * (st.sd * st.sd);
    return std::abs(inverse_dynamics(problem.arm, st.phi, vel2, acc2)[j]);
  }
  if (!problem.profile) return 0.0;
  const double speed = tip_velocity(problem.arm, st.phi, vel2).norm();
  const double bound = (*problem.profile)(st.s);
  return bound > 0.0 ? speed / bound : (speed > 0.0 ? HUGE_VAL : 0.0);
}

// Every checked quantity (absolute values) at time tau into stage k: velocity,
// acceleration, jerk, torque per joint, then the tip speed over its bound.
std::array<double, kQuantities> quantities(const Problem& problem, const Grid& grid,
                                           const TimeLaw& law, std::size_t k, double tau) {
  const StageState st = state_at(problem, grid, law, k, tau);
  const Vec2 vel = st.d1 * st.sd, acc = st.d1 * st.u + st.d2 * (st.sd * st.sd);
  const Vec2 jerk = st.d1 * st.v + 3.0 * st.d2 * (st.sd * st.u) + st.d3 * (st.sd * st.sd * st.sd);
  const Vec2 tau_j = inverse_dynamics(problem.arm, st.phi, vel, acc);
  return {std::abs(vel[0]),   std::abs(vel[1]),   std::abs(acc[0]),
          std::abs(acc[1]),   std::abs(jerk[0]),  std::abs(jerk[1]),
          std::abs(tau_j[0]), std::abs(tau_j[1]), quantity(problem, st, kQuantities - 1)};
}

}  // namespace

void check_law(const Problem& problem, const Grid& grid, const TimeLaw& law,
               std::vector<detail::StageCheck>& out) {
  const std::size_t n = grid.stages();
  out.resize(n);
  std::array<std::array<double, kQuantities>, kSamples + 1> q{};
  const auto& lim = problem.limits;
  // Each quantity's limit (the tip speed's ratio: 1; none: infinite) and the
  // largest value found on the stages before.
  constexpr double kNone = HUGE_VAL;
  std::array<double, kQuantities> limit{}, found{};
  for (int j = 0; j < 2; ++j) {
    limit[j] = lim.velocity[j];
    limit[2 + j] = lim.acceleration[j];
    limit[4 + j] = problem.jerk[j];
    limit[6 + j] = lim.torque ? (*lim.torque)[j] : kNone;
  }
  limit[8] = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = law.t[k + 1] - law.t[k];
    for (int i = 0; i <= kSamples; ++i) q[i] = quantities(problem, grid, law, k, h * i / kSamples);
    std::array<double, kQuantities> best{};
    for (int c = 0; c < kQuantities; ++c) {
      int arg = 0;
      for (int i = 0; i <= kSamples; ++i) {
        if (q[i][c] > q[arg][c]) arg = i;
      }
      best[c] = q[arg][c];
      const bool none = c == kQuantities - 1 && !problem.profile;  // 0 everywhere
      if (none || best[c] * (1.0 + kSearchBand) < std::min(limit[c], found[c])) continue;
      // The maximum between the largest sample's neighbours.
      const auto value = [&](double tau) {
        return quantity(problem, state_at(problem, grid, law, k, tau), c);
      };
      best[c] = std::max(
          q[arg][c], detail::bracket_max(value, h * std::max(arg - 1, 0) / kSamples,
                                         h * std::min(arg + 1, kSamples) / kSamples, kPeakBits));
      found[c] = std::max(found[c], best[c]);
    }
    detail::StageCheck& m = out[k];
    m = detail::StageCheck{};
    for (int j = 0; j < 2; ++j) {
      m.velocity[j] = best[j];
      m.acceleration[j] = best[2 + j];
      m.jerk[j] = best[4 + j];
      m.torque[j] = best[6 + j];
      m.velocity_ratio = std::max(m.velocity_ratio, best[j] / lim.velocity[j]);
      m.acceleration_ratio = std::max(m.acceleration_ratio, best[2 + j] / lim.acceleration[j]);
      m.jerk_ratio = std::max(m.jerk_ratio, best[4 + j] / problem.jerk[j]);
      if (lim.torque) m.torque_ratio = std::max(m.torque_ratio, best[6 + j] / (*lim.torque)[j]);
    }
    m.profile_ratio = best[8];
  }
}

}  // namespace twolink::jerk
