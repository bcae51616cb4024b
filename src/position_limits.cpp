#include "position_limits.hpp"

#include <twolink/arm.hpp>

#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace twolink::detail {

namespace {

struct Extreme {
  double x;      // abscissa (time or s) of the extreme
  double value;  // [rad]
};

// Smallest and largest value of c0 u^3 + c1 u^2 + c2 u + c3 on [0, h].
void piece_extremes(const std::array<double, 4>& c, double x0, double h, Extreme& lo, Extreme& hi) {
  const auto value = [&](double u) { return ((c[0] * u + c[1]) * u + c[2]) * u + c[3]; };
  const auto consider = [&](double u) {
    if (!(u >= 0.0 && u <= h)) return;
    const double v = value(u);
    if (v < lo.value) lo = {x0 + u, v};
    if (v > hi.value) hi = {x0 + u, v};
  };
  consider(0.0);
  consider(h);
  // Roots of 3 c0 u^2 + 2 c1 u + c2, in the form free of cancellation.
  const double a = 3.0 * c[0], b = 2.0 * c[1], cc = c[2];
  if (a == 0.0) {
    if (b != 0.0) consider(-cc / b);
    return;
  }
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q != 0.0) consider(cc / q);
  consider(q / a);
}

}  // namespace

void check_position_limits(const Result& r) {
  const auto& limits = r.problem.limits.position;
  if (!limits || !r.has_motion()) return;
  for (std::size_t j = 0; j < 2; ++j) {
    const CubicSpline& spline = r.motion.path[j];
    const Vec2& range = (*limits)[j];
    for (std::size_t i = 0; i < spline.piece_count(); ++i) {
      Extreme lo{0.0, HUGE_VAL}, hi{0.0, -HUGE_VAL};
      const double x0 = spline.x()[i];
      piece_extremes(spline.coefficients()[i], x0, spline.x()[i + 1] - x0, lo, hi);
      const bool below = lo.value<range[0], above = hi.value> range[1];
      if (!below && !above) continue;
      const Extreme& e = below ? lo : hi;
      const double t = r.motion.time_at(e.x);
      const Vec2 phi = r.state(t).phi;
      const Vec2 tip = forward_kinematics(r.problem.arm, phi);
      throw PositionLimitError(
          "limits.position[" + std::to_string(j) + "] (joint " + std::to_string(j + 1) + "): the " +
          std::string(to_string(r.method)) + " path reaches " + num(e.value) + " rad, " +
          (below ? "below its lower limit " + num(range[0])
                 : "above its upper limit " + num(range[1])) +
          " rad, between knots " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
          " (of " + std::to_string(r.problem.knots.size()) + ")" + " at tip (y=" + num(tip[0]) +
          ", z=" + num(tip[1]) + ") and t = " + num(t) +
          " s (the angle as planned, not taken modulo 2 pi: the shoulder angle runs on "
          "continuously from the first knot's)");
    }
  }
}

}  // namespace twolink::detail
