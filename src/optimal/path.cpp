#include "optimal/path.hpp"

#include <twolink/dynamics.hpp>

#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace twolink::detail {

PathPoint path_point(const ArmParams& arm, const JointPath& path, std::size_t piece, double s) {
  PathPoint p;  // every field is set below (a zeroing store first stalls the ones that follow)
  p.s = s;
  p.piece = piece;
  const double r = s - path[0].x()[piece];
  for (int j = 0; j < 2; ++j) {
    const auto& c = path[static_cast<std::size_t>(j)].coefficients()[piece];
    p.phi[j] = ((c[0] * r + c[1]) * r + c[2]) * r + c[3];
    p.d1[j] = (3.0 * c[0] * r + 2.0 * c[1]) * r + c[2];
    p.d2[j] = 6.0 * c[0] * r + 2.0 * c[1];
  }
  // jacobian() and dynamics_coefficients() of the library, from one sine and
  // cosine per joint (they cost eight trigonometric calls; this point is
  // evaluated for every grid point, so it dominates the planning time). The
  // tests check the torques against inverse_dynamics on the dense result.
  const double s1 = std::sin(p.phi[0]), c1 = std::cos(p.phi[0]);
  const double s2 = std::sin(p.phi[1]), c2 = std::cos(p.phi[1]);
  const double s12 = s1 * c2 + c1 * s2, c12 = c1 * c2 - s1 * s2;
  // Scalars, not Eigen's 2-vector products: those pack pairs of scalars through
  // memory, and each such load stalls on the two stores before it. The sums are
  // formed in Eigen's order (J phi_s, then M phi_s and M phi_ss column by column).
  const double p1 = p.d1[0], p2 = p.d1[1], q1 = p.d2[0], q2 = p.d2[1];
  const double tip_y = -(arm.l1 * s1 + arm.l2 * s12) * p1 - arm.l2 * s12 * p2;
  const double tip_z = (arm.l1 * c1 + arm.l2 * c12) * p1 + arm.l2 * c12 * p2;
  p.w = std::sqrt(tip_y * tip_y + tip_z * tip_z);
  // method.md section 6 with phi' = phi_s sdot and phi'' = phi_s u + phi_ss x; the
  // velocity-quadratic part of Q is then (-a13 (2 p1 + p2) p2, a13 p1^2) x.
  const auto a = dynamics_coefficients(arm, s2, c2, c1, c12);
  p.A = Vec2(a.a11 * p1 + a.a12 * p2, a.a12 * p1 + a.a22 * p2);
  p.B = Vec2((a.a11 * q1 + a.a12 * q2) + -a.a13 * (2.0 * p1 + p2) * p2,
             (a.a12 * q1 + a.a22 * q2) + a.a13 * p1 * p1);
  p.g = Vec2(a.a14 * arm.g, a.a24 * arm.g);
  // The payload's share stays zero unless a payload range asks for it
  // (add_payload_coefficients): most plans have none, and it costs a second set
  // of dynamics coefficients per point.
  p.Ap = p.Bp = p.gp = Vec2::Zero();
  return p;
}

void add_payload_coefficients(const ArmParams& arm, PathPoint& p) {
  ArmParams per_kg{};  // the payload's share of the coefficients: 1 kg at the tip, nothing else
  per_kg.l1 = arm.l1;
  per_kg.l2 = arm.l2;
  per_kg.lc1 = per_kg.lc2 = per_kg.m1 = per_kg.m2 = 0.0;
  per_kg.mb = 1.0;
  // The sines and cosines as path_point forms them, so the sums round alike.
  const double s1 = std::sin(p.phi[0]), c1 = std::cos(p.phi[0]);
  const double s2 = std::sin(p.phi[1]), c2 = std::cos(p.phi[1]);
  const auto ap = dynamics_coefficients(per_kg, s2, c2, c1, c1 * c2 - s1 * s2);
  Mat2 m;
  m << ap.a11, ap.a12, ap.a12, ap.a22;
  p.Ap = m * p.d1;
  p.Bp = m * p.d2 + Vec2(-ap.a13 * (2.0 * p.d1[0] + p.d1[1]) * p.d1[1], ap.a13 * p.d1[0] * p.d1[0]);
  p.gp = Vec2(ap.a14, ap.a24) * arm.g;
}

void build_path(const std::vector<Vec2>& knots, const std::vector<Vec2>& knot_angles,
                std::vector<double>& knot_s, JointPath& path, const EndSlopes& slopes) {
  const std::size_t n_knots = knots.size();
  knot_s.assign(n_knots, 0.0);
  for (std::size_t k = 1; k < n_knots; ++k)
    knot_s[k] = knot_s[k - 1] + (knots[k] - knots[k - 1]).norm();
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<double> angle(n_knots);
    for (std::size_t k = 0; k < n_knots; ++k)
      angle[k] = knot_angles[k][static_cast<Eigen::Index>(j)];
    const auto end = [&](const std::optional<Vec2>& slope) {
      return slope ? BoundaryCondition::clamped((*slope)[static_cast<Eigen::Index>(j)])
                   : BoundaryCondition::not_a_knot();
    };
    path[j] = CubicSpline(knot_s, std::move(angle), end(slopes[0]), end(slopes[1]));
  }
}

void base_grid(const ArmParams& arm, const JointPath& path, const std::vector<double>& knot_s,
               double max_step, std::vector<PathPoint>& points) {
  const std::size_t n_knots = knot_s.size();
  points.clear();
  for (std::size_t k = 0; k + 1 < n_knots; ++k) {
    const double len = knot_s[k + 1] - knot_s[k];
    const double m = std::max(1.0, std::ceil(len / max_step));
    for (double q = 0.0; q < m; ++q)
      points.push_back(path_point(arm, path, k, knot_s[k] + len * q / m));
  }
  points.push_back(path_point(arm, path, n_knots - 2, knot_s.back()));
}

void find_knots(const std::vector<PathPoint>& points, std::size_t n_knots,
                std::vector<std::size_t>& knot_grid) {
  knot_grid.assign(n_knots, 0);
  for (std::size_t q = 1; q < points.size(); ++q)
    if (points[q].piece != points[q - 1].piece) knot_grid[points[q].piece] = q;
  knot_grid.back() = points.size() - 1;
}

bool refine_grid(const ArmParams& arm, const JointPath& path, double fine_step,
                 const std::function<bool(std::size_t)>& binding, std::vector<PathPoint>& points,
                 std::vector<PathPoint>& scratch) {
  scratch.clear();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const PathPoint& p = points[i];
    scratch.push_back(p);
    if (!binding(i)) continue;
    const double d = points[i + 1].s - p.s, m = std::ceil(d / fine_step);
    for (double q = 1.0; q < m; ++q)
      scratch.push_back(path_point(arm, path, p.piece, p.s + d * q / m));
  }
  scratch.push_back(points.back());
  if (scratch.size() <= points.size()) return false;
  std::swap(points, scratch);
  return true;
}

void tip_arc_length(const ArmParams& arm, const JointPath& path,
                    const std::vector<PathPoint>& points, std::vector<double>& mid_w,
                    std::vector<double>& sigma) {
  const std::size_t n = points.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double step = points[i + 1].s - points[i].s;
    mid_w[i] = path_point(arm, path, points[i].piece, 0.5 * (points[i].s + points[i + 1].s)).w;
    sigma[i + 1] = simpson_arc_step(sigma[i], step, points[i].w, mid_w[i], points[i + 1].w);
  }
}

std::size_t knot_interval(const std::vector<double>& knot_s, double s) {
  const auto it = std::upper_bound(knot_s.begin() + 1, knot_s.end() - 1, s);
  return static_cast<std::size_t>(it - (knot_s.begin() + 1));
}

std::string tip_at(const ArmParams& arm, const Vec2& phi) {
  const Vec2 p = forward_kinematics(arm, phi);
  return "(y=" + num(p[0]) + ", z=" + num(p[1]) + ")";
}

std::string where(const ArmParams& arm, const std::vector<double>& knot_s, const PathPoint& p) {
  const std::size_t ki = knot_interval(knot_s, p.s);
  return "at s = " + num(p.s) + " m (between knots " + std::to_string(ki + 1) + " and " +
         std::to_string(ki + 2) + ", tip " + tip_at(arm, p.phi) + ")";
}

}  // namespace twolink::detail
