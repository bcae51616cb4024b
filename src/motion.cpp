#include <twolink/motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twolink {

namespace {

// Position and derivatives of one cubic piece c0 u^3 + c1 u^2 + c2 u + c3 at u.
struct Cubic {
  double p, d1, d2, d3;
};
Cubic cubic_at(const std::array<double, 4>& c, double u) {
  return {((c[0] * u + c[1]) * u + c[2]) * u + c[3], (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2],
          6.0 * c[0] * u + 2.0 * c[1], 6.0 * c[0]};
}

// Index i with v[i] <= x < v[i+1], clamped to the first and last interval.
std::size_t interval_of(const std::vector<double>& v, double x) {
  const auto it = std::upper_bound(v.begin() + 1, v.end() - 1, x);
  return static_cast<std::size_t>(it - (v.begin() + 1));
}

// Largest |q'(u)| of the quadratic q'(u) = 3 c0 u^2 + 2 c1 u + c2 on [a, b].
double max_abs_slope(const std::array<double, 4>& c, double a, double b) {
  const auto d1 = [&](double u) { return (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2]; };
  double top = std::max(std::abs(d1(a)), std::abs(d1(b)));
  if (c[0] != 0.0) {
    const double vertex = -c[1] / (3.0 * c[0]);
    if (vertex > a && vertex < b) top = std::max(top, std::abs(d1(vertex)));
  }
  return top;
}

}  // namespace

TimeLaw::Point TimeLaw::at(double time) const {
  const double tc = std::clamp(time, 0.0, t.back());
  const std::size_t i = interval_of(t, tc);
  const double tau = tc - t[i], j = sdddot[i];
  const double a = sddot[i] + j * tau;
  const double v = sdot[i] + (sddot[i] + 0.5 * j * tau) * tau;
  const double pos = s[i] + (sdot[i] + (0.5 * sddot[i] + j * tau / 6.0) * tau) * tau;
  return {std::clamp(pos, s[i], s[i + 1]), std::max(0.0, v), a, j};
}

Motion Motion::in_time(const std::array<CubicSpline, 2>& splines) {
  Motion m;
  in_time(splines[0], splines[1], m);
  return m;
}

void Motion::in_time(const CubicSpline& joint0, const CubicSpline& joint1, Motion& out) {
  out.path[0] = joint0;
  out.path[1] = joint1;
  const auto& x = joint0.x();
  const std::size_t n = x.size();
  auto& law = out.law;
  law.s = x;
  law.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) law.t[i] = x[i] - x.front();
  law.sdot.assign(n, 1.0);
  law.sddot.assign(n - 1, 0.0);
  law.sdddot.assign(n - 1, 0.0);
}

std::size_t Motion::piece_at(double t) const { return interval_of(law.t, t); }

void Motion::on_piece(std::size_t stage, double t, JointState& out) const {
  const double tau = t - law.t[stage];
  const double j = law.sdddot[stage];
  const double a = law.sddot[stage] + j * tau;
  // Round-off must not take s out of its stage or make the speed negative.
  const double v = std::max(0.0, law.sdot[stage] + (law.sddot[stage] + 0.5 * j * tau) * tau);
  const double s = std::clamp(
      law.s[stage] + (law.sdot[stage] + (0.5 * law.sddot[stage] + j * tau / 6.0) * tau) * tau,
      law.s[stage], law.s[stage + 1]);
  // Knots are grid points, so the stage's midpoint names its path piece.
  const std::size_t piece = path[0].piece_of(0.5 * (law.s[stage] + law.s[stage + 1]));
  for (int k = 0; k < 2; ++k) {
    const CubicSpline& spline = path[static_cast<std::size_t>(k)];
    const Cubic q = cubic_at(spline.coefficients()[piece], s - spline.x()[piece]);
    out.phi[k] = q.p;
    out.dphi[k] = q.d1 * v;
    out.ddphi[k] = q.d1 * a + q.d2 * v * v;
    out.dddphi[k] = q.d1 * j + 3.0 * q.d2 * v * a + q.d3 * v * v * v;
  }
}

void Motion::at_time(double t, JointState& out) const {
  if (empty()) {
    out = JointState{};
    return;
  }
  if (std::isnan(t)) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    out.phi.setConstant(nan);
    out.dphi.setConstant(nan);
    out.ddphi.setConstant(nan);
    out.dddphi.setConstant(nan);
    return;
  }
  const double end = duration();
  if (t < 0.0 || t > end) {  // at rest at an end
    on_piece(t > end ? piece_count() - 1 : 0, t > end ? end : 0.0, out);
    out.dphi.setZero();
    out.ddphi.setZero();
    out.dddphi.setZero();
    return;
  }
  on_piece(t >= end ? piece_count() - 1 : piece_at(t), t, out);
}

double Motion::piece_speed_bound(std::size_t stage) const {
  const double s0 = law.s[stage], s1 = law.s[stage + 1];
  const std::size_t piece = path[0].piece_of(0.5 * (s0 + s1));
  double slope = 0.0;
  for (const CubicSpline& spline : path) {
    const double x0 = spline.x()[piece];
    slope = std::max(slope, max_abs_slope(spline.coefficients()[piece], s0 - x0, s1 - x0));
  }
  // sdot is a quadratic in t on the stage: its ends and its vertex.
  const double h = law.t[stage + 1] - law.t[stage];
  const double v0 = law.sdot[stage], a0 = law.sddot[stage], j = law.sdddot[stage];
  double speed = std::max(v0, law.sdot[stage + 1]);
  if (j != 0.0) {
    const double vertex = -a0 / j;
    if (vertex > 0.0 && vertex < h) speed = std::max(speed, v0 + 0.5 * a0 * vertex);
  }
  return slope * speed;
}

double Motion::time_at(double s) const {
  if (empty()) return 0.0;
  const double sc = std::clamp(s, law.s.front(), law.s.back());
  const std::size_t k = interval_of(law.s, sc);
  // s(t) increases on the stage: bisection on its cubic (used for messages only).
  double lo = law.t[k], hi = law.t[k + 1];
  const auto s_at = [&](double t) {
    const double tau = t - law.t[k];
    return law.s[k] + (law.sdot[k] + (0.5 * law.sddot[k] + law.sdddot[k] * tau / 6.0) * tau) * tau;
  };
  constexpr int kBisections = 60;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (s_at(mid) < sc ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace twolink
