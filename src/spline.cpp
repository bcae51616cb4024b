#include <twolink/spline.hpp>

#include "check.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <string>

namespace twolink {

namespace {
using Type = BoundaryCondition::Type;
}  // namespace

// The knot slopes, by the same equations as scipy.interpolate.CubicSpline: row i
// of the tridiagonal system is lower_i s_{i-1} + diag_i s_i + upper_i s_{i+1} = rhs_i,
// solved by the Thomas algorithm. The elimination factors depend on x only and are
// shared by all columns; no allocation once the workspace has grown.
void cubic_spline_slopes(const std::vector<double>& x, const Eigen::Ref<const Eigen::MatrixXd>& y,
                         BoundaryCondition start, BoundaryCondition end,
                         Eigen::Ref<Eigen::MatrixXd> slopes, SplineWorkspace& ws) {
  const std::size_t n = x.size();
  const std::size_t m = n - 1;  // index of the last knot
  ws.dx.resize(m);
  double* dx = ws.dx.data();
  for (std::size_t i = 0; i < m; ++i) dx[i] = x[i + 1] - x[i];

  // Three points with not-a-knot at both ends: the parabola through them.
  if (n == 3 && start.type == Type::not_a_knot && end.type == Type::not_a_knot) {
    Eigen::Matrix3d a;
    a << 1, 1, 0, dx[1], 2 * (dx[0] + dx[1]), dx[0], 0, 1, 1;
    const auto lu = a.partialPivLu();
    for (Eigen::Index c = 0; c < y.cols(); ++c) {
      const double c0 = (y(1, c) - y(0, c)) / dx[0], c1 = (y(2, c) - y(1, c)) / dx[1];
      slopes.col(c) = lu.solve(Eigen::Vector3d(2 * c0, 3 * (dx[0] * c1 + dx[1] * c0), 2 * c1));
    }
    return;
  }
  // Two points leave not-a-knot undetermined; scipy takes the chord's slope.
  const bool chord_start = n == 2 && start.type == Type::not_a_knot;
  const bool chord_end = n == 2 && end.type == Type::not_a_knot;
  const bool slope_start = chord_start || start.type == Type::first_derivative;
  const bool slope_end = chord_end || end.type == Type::first_derivative;

  // Matrix and elimination in one pass: factor_i = lower_i / diag_{i-1}.
  ws.factor.resize(n);
  ws.diag.resize(n);
  ws.upper.resize(n);
  double* factor = ws.factor.data();
  double* diag = ws.diag.data();
  double* upper = ws.upper.data();
  if (slope_start) {
    diag[0] = 1.0;
    upper[0] = 0.0;
  } else if (start.type == Type::not_a_knot) {
    diag[0] = dx[1];
    upper[0] = x[2] - x[0];
  } else {
    diag[0] = 2.0 * dx[0];
    upper[0] = dx[0];
  }
  for (std::size_t i = 1; i < m; ++i) {
    factor[i] = dx[i] / diag[i - 1];
    diag[i] = 2.0 * (dx[i - 1] + dx[i]) - factor[i] * upper[i - 1];
    upper[i] = dx[i - 1];
  }
  double lower_end;
  if (slope_end) {
    diag[m] = 1.0;
    lower_end = 0.0;
  } else if (end.type == Type::not_a_knot) {
    diag[m] = dx[n - 3];
    lower_end = x[m] - x[n - 3];
  } else {
    diag[m] = 2.0 * dx[m - 1];
    lower_end = dx[m - 1];
  }
  factor[m] = lower_end / diag[m - 1];
  diag[m] -= factor[m] * upper[m - 1];

  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    const double* yc = y.col(c).data();
    double* r = slopes.col(c).data();
    const auto chord = [&](std::size_t i) { return (yc[i + 1] - yc[i]) / dx[i]; };
    if (chord_start) {
      r[0] = chord(0);
    } else if (start.type == Type::first_derivative) {
      r[0] = start.value;
    } else if (start.type == Type::not_a_knot) {
      const double d = x[2] - x[0];
      r[0] = ((dx[0] + 2 * d) * dx[1] * chord(0) + dx[0] * dx[0] * chord(1)) / d;
    } else {
      r[0] = -0.5 * start.value * dx[0] * dx[0] + 3.0 * (yc[1] - yc[0]);
    }
    // Interior right-hand sides with forward elimination, chords carried along.
    double previous_chord = m > 1 ? chord(0) : 0.0;
    for (std::size_t i = 1; i < m; ++i) {
      const double next_chord = chord(i);
      r[i] = 3.0 * (dx[i] * previous_chord + dx[i - 1] * next_chord) - factor[i] * r[i - 1];
      previous_chord = next_chord;
    }
    if (chord_end) {
      r[m] = chord(0);
    } else if (end.type == Type::first_derivative) {
      r[m] = end.value;
    } else if (end.type == Type::not_a_knot) {
      const double d = x[m] - x[n - 3];
      r[m] =
          (dx[m - 1] * dx[m - 1] * chord(n - 3) + (2 * d + dx[m - 1]) * dx[n - 3] * chord(m - 1)) /
          d;
    } else {
      r[m] = 0.5 * end.value * dx[m - 1] * dx[m - 1] + 3.0 * (yc[m] - yc[m - 1]);
    }
    r[m] = (r[m] - factor[m] * r[m - 1]) / diag[m];
    for (std::size_t i = m; i-- > 0;) r[i] = (r[i] - upper[i] * r[i + 1]) / diag[i];
  }
}

std::vector<double> cubic_spline_slopes(const std::vector<double>& x, const std::vector<double>& y,
                                        BoundaryCondition start, BoundaryCondition end) {
  detail::check_spline_data(x, y);
  std::vector<double> slopes(x.size());
  SplineWorkspace ws;
  cubic_spline_slopes(
      x, Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size())), start,
      end, Eigen::Map<Eigen::VectorXd>(slopes.data(), static_cast<Eigen::Index>(slopes.size())),
      ws);
  return slopes;
}

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
                         BoundaryCondition end)
    : CubicSpline(std::move(x), std::move(y), start, end, SplineWorkspace{}) {}

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
                         BoundaryCondition end, SplineWorkspace&& workspace)
    : CubicSpline(std::move(x), std::move(y), start, end, workspace) {}

CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
                         BoundaryCondition end, SplineWorkspace& workspace)
    : x_(std::move(x)), y_(std::move(y)) {
  detail::check_spline_data(x_, y_);
  detail::require_finite("spline start condition value", start.value);
  detail::require_finite("spline end condition value", end.value);
  slopes_.resize(x_.size());
  const auto count = static_cast<Eigen::Index>(x_.size());
  cubic_spline_slopes(x_, Eigen::Map<const Eigen::VectorXd>(y_.data(), count), start, end,
                      Eigen::Map<Eigen::VectorXd>(slopes_.data(), count), workspace);
  build_coefficients();
}

CubicSpline CubicSpline::hermite(std::vector<double> x, std::vector<double> y,
                                 std::vector<double> slopes) {
  detail::check_spline_data(x, y);
  if (slopes.size() != x.size())
    throw InputError("spline: x has " + std::to_string(x.size()) + " values but slopes has " +
                     std::to_string(slopes.size()));
  bool finite = true;
  for (double s : slopes) finite &= std::isfinite(s);
  for (std::size_t i = 0; !finite && i < slopes.size(); ++i)
    detail::require_finite([i] { return "spline slope[" + std::to_string(i) + "]"; }, slopes[i]);
  CubicSpline out;
  out.x_ = std::move(x);
  out.y_ = std::move(y);
  out.slopes_ = std::move(slopes);
  out.build_coefficients();
  return out;
}

CubicSpline CubicSpline::from_pieces(std::vector<double> x,
                                     std::vector<std::array<double, 4>> coefficients) {
  if (coefficients.empty() || coefficients.size() + 1 != x.size())
    throw InputError("spline: " + std::to_string(x.size()) + " breakpoints for " +
                     std::to_string(coefficients.size()) + " pieces");
  CubicSpline out;
  out.y_.reserve(x.size());
  out.slopes_.reserve(x.size());
  for (const auto& c : coefficients) {
    for (double v : c) detail::require_finite("spline coefficient", v);
    out.y_.push_back(c[3]);
    out.slopes_.push_back(c[2]);
  }
  const auto& last = coefficients.back();
  const double h = x[x.size() - 1] - x[x.size() - 2];
  out.y_.push_back(((last[0] * h + last[1]) * h + last[2]) * h + last[3]);
  out.slopes_.push_back((3.0 * last[0] * h + 2.0 * last[1]) * h + last[2]);
  detail::check_spline_data(x, out.y_);
  out.x_ = std::move(x);
  out.c_ = std::move(coefficients);
  return out;
}

void CubicSpline::build_coefficients() {
  const std::size_t pieces = x_.size() - 1;
  c_.resize(pieces);
  // One division a piece, in a loop of its own so that they go several at a time;
  // the inverse widths wait in the pieces' first coefficient.
  for (std::size_t i = 0; i < pieces; ++i) c_[i][0] = 1.0 / (x_[i + 1] - x_[i]);
  for (std::size_t i = 0; i < pieces; ++i) {
    const double inverse_h = c_[i][0];
    const double chord = (y_[i + 1] - y_[i]) * inverse_h;
    const double t = (slopes_[i] + slopes_[i + 1] - 2.0 * chord) * inverse_h;
    c_[i] = {t * inverse_h, (chord - slopes_[i]) * inverse_h - t, slopes_[i], y_[i]};
  }
}

CubicSpline CubicSpline::scaled_in_x(double factor) const {
  CubicSpline out;
  scaled_in_x(factor, out);
  return out;
}

void CubicSpline::scaled_in_x(double factor, CubicSpline& out) const {
  detail::require_positive("spline scale factor", factor);
  // y(x / factor): the knots move to factor x_i, the k-th derivative scales by
  // factor^-k. Exactly the spline a refit on the scaled knots gives (the end
  // conditions scale the same way), without solving again. Element by element,
  // so that `out` may be this spline.
  out.x_.resize(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) out.x_[i] = factor * x_[i];
  out.y_ = y_;
  const double f1 = 1.0 / factor, f2 = f1 * f1, f3 = f2 * f1;
  out.slopes_.resize(slopes_.size());
  for (std::size_t i = 0; i < slopes_.size(); ++i) out.slopes_[i] = slopes_[i] * f1;
  out.c_.resize(c_.size());
  for (std::size_t i = 0; i < c_.size(); ++i)
    out.c_[i] = {c_[i][0] * f3, c_[i][1] * f2, c_[i][2] * f1, c_[i][3]};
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
      throw InputError("spline: derivative order must be >= 0, got " + std::to_string(derivative));
  }
}

std::vector<double> CubicSpline::operator()(const std::vector<double>& x, int derivative) const {
  std::vector<double> out(x.size());
  std::transform(x.begin(), x.end(), out.begin(),
                 [&](double xi) { return (*this)(xi, derivative); });
  return out;
}

PieceExtrema CubicSpline::piece_derivative_extrema(std::size_t i, int order) const {
  const auto& c = c_[i];
  const double h = x_[i + 1] - x_[i];
  if (order == 2) {
    // phi'' is linear on the piece: its extremes are at the ends.
    const double a = 2.0 * c[1], b = 6.0 * c[0] * h + 2.0 * c[1];
    return {std::min(a, b), std::max(a, b)};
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
  return {lo, hi};
}

namespace {
void check_extrema_order(int order) {
  if (order != 1 && order != 2)
    throw InputError("spline: extrema are for derivative order 1 or 2, got " +
                     std::to_string(order));
}
}  // namespace

std::vector<PieceExtrema> CubicSpline::derivative_extrema(int order) const {
  check_extrema_order(order);
  std::vector<PieceExtrema> out(c_.size());
  for (std::size_t i = 0; i < c_.size(); ++i) out[i] = piece_derivative_extrema(i, order);
  return out;
}

double CubicSpline::max_abs_derivative(int order) const {
  check_extrema_order(order);
  return max_abs_derivatives()[static_cast<std::size_t>(order - 1)];
}

std::array<double, 2> CubicSpline::max_abs_derivatives() const {
  // The extrema of piece_derivative_extrema, without its division per piece:
  // phi' has its vertex inside a piece exactly where phi'' changes sign there,
  // and phi'' is linear on a piece (its extrema at the ends).
  double peak1 = 0.0, peak2 = 0.0;
  for (std::size_t i = 0; i < c_.size(); ++i) {
    const auto& c = c_[i];
    const double h = x_[i + 1] - x_[i];
    const double dd0 = 2.0 * c[1], dd1 = 6.0 * c[0] * h + 2.0 * c[1];  // phi'' at the ends
    peak2 = std::max({peak2, std::abs(dd0), std::abs(dd1)});
    const double d1 = (3.0 * c[0] * h + 2.0 * c[1]) * h + c[2];
    peak1 = std::max({peak1, std::abs(c[2]), std::abs(d1)});
    if (dd0 * dd1 < 0.0) {
      const double u = -c[1] / (3.0 * c[0]);
      peak1 = std::max(peak1, std::abs((3.0 * c[0] * u + 2.0 * c[1]) * u + c[2]));
    }
  }
  return {peak1, peak2};
}

}  // namespace twolink
