#include <twolink/spline.hpp>

#include "check.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace twolink {

namespace {

using Type = BoundaryCondition::Type;

void check_data(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw InputError("spline: x has " + std::to_string(x.size()) + " values but y has " +
                     std::to_string(y.size()));
  if (x.size() < 2)
    throw InputError("spline: needs at least 2 points, got " + std::to_string(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    detail::require_finite("spline x[" + std::to_string(i) + "]", x[i]);
    detail::require_finite("spline y[" + std::to_string(i) + "]", y[i]);
    if (i > 0 && !(x[i] > x[i - 1]))
      throw InputError("spline: x must strictly increase, but x[" + std::to_string(i) +
                       "] = " + detail::num(x[i]) + " <= x[" + std::to_string(i - 1) +
                       "] = " + detail::num(x[i - 1]));
  }
}

// Thomas algorithm for a tridiagonal system: lower[i] multiplies s[i-1] in row i,
// upper[i] multiplies s[i+1]. O(n), in place on diag and rhs.
void solve_tridiagonal(const std::vector<double>& lower, std::vector<double>& diag,
                       const std::vector<double>& upper, std::vector<double>& rhs) {
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  rhs[n - 1] /= diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) rhs[i] = (rhs[i] - upper[i] * rhs[i + 1]) / diag[i];
}

}  // namespace

// The knot slopes, by the same equations as scipy.interpolate.CubicSpline.
std::vector<double> cubic_spline_slopes(const std::vector<double>& x, const std::vector<double>& y,
                                        BoundaryCondition start, BoundaryCondition end) {
  const std::size_t n = x.size();
  std::vector<double> dx(n - 1), slope(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    dx[i] = x[i + 1] - x[i];
    slope[i] = (y[i + 1] - y[i]) / dx[i];
  }
  // Two points leave not-a-knot undetermined; scipy takes the chord's slope.
  if (n == 2) {
    if (start.type == Type::not_a_knot) start = BoundaryCondition::clamped(slope[0]);
    if (end.type == Type::not_a_knot) end = BoundaryCondition::clamped(slope[0]);
  }
  // Three points with not-a-knot at both ends: the parabola through them.
  if (n == 3 && start.type == Type::not_a_knot && end.type == Type::not_a_knot) {
    Eigen::Matrix3d a;
    a << 1, 1, 0, dx[1], 2 * (dx[0] + dx[1]), dx[0], 0, 1, 1;
    const Eigen::Vector3d b(2 * slope[0], 3 * (dx[0] * slope[1] + dx[1] * slope[0]),
                            2 * slope[1]);
    const Eigen::Vector3d s = a.partialPivLu().solve(b);
    return {s[0], s[1], s[2]};
  }

  std::vector<double> lower(n, 0.0), diag(n, 0.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    lower[i] = dx[i];
    diag[i] = 2.0 * (dx[i - 1] + dx[i]);
    upper[i] = dx[i - 1];
    rhs[i] = 3.0 * (dx[i] * slope[i - 1] + dx[i - 1] * slope[i]);
  }
  switch (start.type) {
    case Type::not_a_knot: {
      const double d = x[2] - x[0];
      diag[0] = dx[1];
      upper[0] = d;
      rhs[0] = ((dx[0] + 2 * d) * dx[1] * slope[0] + dx[0] * dx[0] * slope[1]) / d;
      break;
    }
    case Type::first_derivative:
      diag[0] = 1.0;
      upper[0] = 0.0;
      rhs[0] = start.value;
      break;
    case Type::second_derivative:
      diag[0] = 2.0 * dx[0];
      upper[0] = dx[0];
      rhs[0] = -0.5 * start.value * dx[0] * dx[0] + 3.0 * (y[1] - y[0]);
      break;
  }
  switch (end.type) {
    case Type::not_a_knot: {
      const double d = x[n - 1] - x[n - 3];
      diag[n - 1] = dx[n - 3];
      lower[n - 1] = d;
      rhs[n - 1] =
          (dx[n - 2] * dx[n - 2] * slope[n - 3] + (2 * d + dx[n - 2]) * dx[n - 3] * slope[n - 2]) /
          d;
      break;
    }
    case Type::first_derivative:
      diag[n - 1] = 1.0;
      lower[n - 1] = 0.0;
      rhs[n - 1] = end.value;
      break;
    case Type::second_derivative:
      diag[n - 1] = 2.0 * dx[n - 2];
      lower[n - 1] = dx[n - 2];
      rhs[n - 1] = 0.5 * end.value * dx[n - 2] * dx[n - 2] + 3.0 * (y[n - 1] - y[n - 2]);
      break;
  }
  solve_tridiagonal(lower, diag, upper, rhs);
  return rhs;
}

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
                         BoundaryCondition end)
    : x_(std::move(x)), y_(std::move(y)) {
  check_data(x_, y_);
  detail::require_finite("spline start condition value", start.value);
  detail::require_finite("spline end condition value", end.value);
  slopes_ = cubic_spline_slopes(x_, y_, start, end);
  const std::size_t pieces = x_.size() - 1;
  c_.resize(pieces);
  for (std::size_t i = 0; i < pieces; ++i) {
    const double h = x_[i + 1] - x_[i];
    const double chord = (y_[i + 1] - y_[i]) / h;
    const double t = (slopes_[i] + slopes_[i + 1] - 2.0 * chord) / h;
    c_[i] = {t / h, (chord - slopes_[i]) / h - t, slopes_[i], y_[i]};
  }
}

std::size_t CubicSpline::piece_of(double x) const {
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, x);
  return static_cast<std::size_t>(it - (x_.begin() + 1));
}

double CubicSpline::operator()(double x, int derivative) const {
  const std::size_t i = piece_of(x);
  const auto& c = c_[i];
  const double u = x - x_[i];
  switch (derivative) {
    case 0: return ((c[0] * u + c[1]) * u + c[2]) * u + c[3];
    case 1: return (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2];
    case 2: return 6.0 * c[0] * u + 2.0 * c[1];
    case 3: return 6.0 * c[0];
    default:
      if (derivative > 3) return 0.0;
      throw InputError("spline: derivative order must be >= 0, got " +
                       std::to_string(derivative));
  }
}

std::vector<double> CubicSpline::operator()(const std::vector<double>& x, int derivative) const {
  std::vector<double> out(x.size());
  std::transform(x.begin(), x.end(), out.begin(),
                 [&](double xi) { return (*this)(xi, derivative); });
  return out;
}

std::vector<PieceExtrema> CubicSpline::derivative_extrema(int order) const {
  if (order != 1 && order != 2)
    throw InputError("spline: extrema are for derivative order 1 or 2, got " +
                     std::to_string(order));
  std::vector<PieceExtrema> out(c_.size());
  for (std::size_t i = 0; i < c_.size(); ++i) {
    const auto& c = c_[i];
    const double h = x_[i + 1] - x_[i];
    if (order == 2) {
      // phi'' is linear on the piece: its extremes are at the ends.
      const double a = 2.0 * c[1], b = 6.0 * c[0] * h + 2.0 * c[1];
      out[i] = {std::min(a, b), std::max(a, b)};
      continue;
    }
    // phi' is quadratic: the ends, and the vertex where it lies inside the piece.
    const auto d1 = [&](double u) { return (3.0 * c[0] * u + 2.0 * c[1]) * u + c[2]; };
    double lo = std::min(d1(0.0), d1(h)), hi = std::max(d1(0.0), d1(h));
    if (c[0] != 0.0) {
      const double vertex = -c[1] / (3.0 * c[0]);
      if (vertex > 0.0 && vertex < h) {
        lo = std::min(lo, d1(vertex));
        hi = std::max(hi, d1(vertex));
      }
    }
    out[i] = {lo, hi};
  }
  return out;
}

double CubicSpline::max_abs_derivative(int order) const {
  double peak = 0.0;
  for (const auto& e : derivative_extrema(order))
    peak = std::max({peak, std::abs(e.min), std::abs(e.max)});
  return peak;
}

}  // namespace twolink
