// Cubic spline over non-uniform knots, with the interface of scipy's
// CubicSpline: clamped, natural and not-a-knot ends, the same coefficients
// (solved in O(N) on the tridiagonal system for the knot slopes).
#pragma once

#include <twolink/types.hpp>

#include <array>
#include <vector>

namespace twolink {

/// One end condition of a cubic spline.
struct BoundaryCondition {
  enum class Type {
    first_derivative,   // given slope at the end ("clamped" when 0)
    second_derivative,  // given curvature at the end ("natural" when 0)
    not_a_knot,         // the third derivative is continuous at the second knot
  };
  Type type = Type::first_derivative;
  double value = 0.0;

  static BoundaryCondition clamped(double slope = 0.0) { return {Type::first_derivative, slope}; }
  static BoundaryCondition natural(double curvature = 0.0) {
    return {Type::second_derivative, curvature};
  }
  static BoundaryCondition not_a_knot() { return {Type::not_a_knot, 0.0}; }
};

/// Extremes of one derivative on one piece [x_i, x_{i+1}].
struct PieceExtrema {
  double min;
  double max;
};

/// Reusable scratch space of the spline solve, for many splines or many calls.
struct SplineWorkspace {
  std::vector<double> dx, factor, diag, upper;
};

/// Piecewise cubic y(x) with y(x_i) = y_i, twice continuously differentiable.
/// Piece i is c[i][0] u^3 + c[i][1] u^2 + c[i][2] u + c[i][3], u = x - x_i
/// (scipy's coefficient order). Outside [x_0, x_n] the end pieces extrapolate.
class CubicSpline {
 public:
  CubicSpline() = default;
  /// x strictly increasing and finite, at least 2 points. Throws InputError otherwise.
  CubicSpline(std::vector<double> x, std::vector<double> y,
              BoundaryCondition start = BoundaryCondition::clamped(),
              BoundaryCondition end = BoundaryCondition::clamped());
  /// The same with caller-owned scratch space (no allocation beyond the spline's
  /// own once `workspace` has grown to N).
  CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
              BoundaryCondition end, SplineWorkspace& workspace);
  CubicSpline(std::vector<double> x, std::vector<double> y, BoundaryCondition start,
              BoundaryCondition end, SplineWorkspace&& workspace);

  /// The piecewise cubic with y(x_i) = y_i and y'(x_i) = slopes_i (a cubic Hermite
  /// spline, as scipy's CubicHermiteSpline): twice continuously differentiable
  /// when the slopes come from a spline solve, as in JointTrajectory.
  static CubicSpline hermite(std::vector<double> x, std::vector<double> y,
                             std::vector<double> slopes);
  /// The piecewise cubic of the given pieces (scipy's coefficient order, piece i
  /// in u = x - x_i), as they are: no continuity is imposed, so a joined path may
  /// have a kink where two plans meet. x strictly increasing, one piece fewer.
  /// knot_slopes() are the pieces' slopes at their starts (the last piece's at its end).
  static CubicSpline from_pieces(std::vector<double> x,
                                 std::vector<std::array<double, 4>> coefficients);

  /// The derivative of order `derivative` (0..3) at x.
  double operator()(double x, int derivative = 0) const;
  /// The same over many x at once.
  std::vector<double> operator()(const std::vector<double>& x, int derivative = 0) const;

  /// Exact minimum and maximum of the first (order 1) or second (order 2)
  /// derivative on each piece: a quadratic's vertex and ends, a line's ends.
  std::vector<PieceExtrema> derivative_extrema(int order) const;
  /// max over the whole spline of |derivative of order 1 or 2|.
  double max_abs_derivative(int order) const;
  /// {max_abs_derivative(1), max_abs_derivative(2)} in one pass over the pieces.
  std::array<double, 2> max_abs_derivatives() const;

  /// The spline of y(x / factor), factor > 0: the same as refitting on the knots
  /// factor x_i when the end conditions are zero slopes or curvatures or
  /// not-a-knot (time scaling of a trajectory).
  CubicSpline scaled_in_x(double factor) const;
  /// The same into `out` (which may be this spline), its storage reused.
  void scaled_in_x(double factor, CubicSpline& out) const;

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  /// y'(x_i): the slopes solved for at the knots.
  const std::vector<double>& knot_slopes() const { return slopes_; }
  const std::vector<std::array<double, 4>>& coefficients() const { return c_; }
  std::size_t piece_count() const { return c_.size(); }
  /// Index of the piece holding x (end pieces for x outside).
  std::size_t piece_of(double x) const;

 private:
  friend class JointTrajectory;  // refits both joints' splines in place
  PieceExtrema piece_derivative_extrema(std::size_t i, int order) const;
  void build_coefficients();  // c_ from x_, y_, slopes_

  std::vector<double> x_, y_, slopes_;
  std::vector<std::array<double, 4>> c_;
};

/// Knot slopes y'(x_i) of the cubic spline, without building the pieces: the
/// O(N) tridiagonal solve alone.
std::vector<double> cubic_spline_slopes(const std::vector<double>& x, const std::vector<double>& y,
                                        BoundaryCondition start, BoundaryCondition end);

/// Knot slopes of several splines that share x and the end condition types: one
/// spline per column of y (N x k), slopes written to `slopes` (N x k). The
/// tridiagonal matrix depends on x only, so it is factored once for all columns;
/// no allocation once `workspace` has grown to N.
void cubic_spline_slopes(const std::vector<double>& x, const Eigen::Ref<const Eigen::MatrixXd>& y,
                         BoundaryCondition start, BoundaryCondition end,
                         Eigen::Ref<Eigen::MatrixXd> slopes, SplineWorkspace& ws);

}  // namespace twolink
