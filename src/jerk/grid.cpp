// The grid in s of the jerk-limited method and the jerk-free bound that starts it.
#include "jerk/detail.hpp"

#include <twolink/dynamics.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace twolink::jerk {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The range of sddot [m/s^2] the acceleration and torque limits allow at node p
// with sdot^2 = x; lo > hi when none does.
std::pair<double, double> sddot_range(const Problem& problem, const Node& p, double x) {
  double lo = -kInf, hi = kInf;
  const auto row = [&](double a, double b, double lower,
                       double upper) {  // lower <= a u + b x <= upper
    if (a == 0.0) return;
    double l = (lower - b * x) / a, u = (upper - b * x) / a;
    if (a < 0.0) std::swap(l, u);
    lo = std::max(lo, l);
    hi = std::min(hi, u);
  };
  const auto& lim = problem.limits;
  for (int j = 0; j < 2; ++j) {
    row(p.d1[j], p.d2[j], -lim.acceleration[j], lim.acceleration[j]);
    if (lim.torque) row(p.A[j], p.B[j], -(*lim.torque)[j] - p.g[j], (*lim.torque)[j] - p.g[j]);
  }
  return {lo, hi};
}

}  // namespace

Node make_node(const Problem& problem, std::size_t piece, double s) {
  Node p;
  p.s = s;
  p.piece = piece;
  for (int j = 0; j < 2; ++j) {
    const auto& c = problem.path[static_cast<std::size_t>(j)].coefficients()[piece];
    const double r = s - problem.path[static_cast<std::size_t>(j)].x()[piece];
    p.phi[j] = ((c[0] * r + c[1]) * r + c[2]) * r + c[3];
    p.d1[j] = (3.0 * c[0] * r + 2.0 * c[1]) * r + c[2];
    p.d2[j] = 6.0 * c[0] * r + 2.0 * c[1];
  }
  const ArmParams& arm = problem.arm;
  p.w = tip_velocity(arm, p.phi, p.d1).norm();
  // tau = M (d1 u + d2 x) + Q(phi, d1 sdot): Q's velocity part is quadratic in sdot.
  const Mat2 m = mass_matrix(arm, p.phi);
  p.g = bias_torques(arm, p.phi, Vec2::Zero());
  p.A = m * p.d1;
  p.B = m * p.d2 + (bias_torques(arm, p.phi, p.d1) - p.g);
  p.cap = kInf;
  for (int j = 0; j < 2; ++j)
    if (p.d1[j] != 0.0) p.cap = std::min(p.cap, problem.limits.velocity[j] / std::abs(p.d1[j]));
  if (problem.profile && p.w > 0.0) p.cap = std::min(p.cap, (*problem.profile)(s) / p.w);
  return p;
}

Grid make_grid(const Problem& problem, const JerkLimitedOptions& options) {
  const auto& knots = problem.path[0].x();
  const std::size_t pieces = knots.size() - 1;
  const double max_step = (knots.back() - knots.front()) / options.min_stages;
  std::vector<std::pair<std::size_t, double>> points;  // (piece, s)
  for (std::size_t k = 0; k < pieces; ++k) {
    const double len = knots[k + 1] - knots[k];
    const double m = std::max(1.0, std::ceil(len / max_step));
    for (double q = 0.0; q < m; ++q) points.emplace_back(k, knots[k] + len * q / m);
  }
  points.emplace_back(pieces - 1, knots.back());
  // Geometric grading of the end stages: s0 + d 2^-g, g = end_grading..1.
  std::vector<std::pair<std::size_t, double>> graded;
  const auto first = points[0], second = points[1];
  graded.push_back(first);
  for (int g = options.end_grading; g >= 1; --g)
    graded.emplace_back(first.first,
                        first.second + (second.second - first.second) * std::ldexp(1.0, -g));
  graded.insert(graded.end(), points.begin() + 1, points.end() - 1);
  const auto before = points[points.size() - 2], last = points.back();
  for (int g = 1; g <= options.end_grading; ++g)
    graded.emplace_back(before.first,
                        last.second - (last.second - before.second) * std::ldexp(1.0, -g));
  graded.push_back(last);

  Grid grid;
  grid.nodes.reserve(graded.size());
  for (const auto& [piece, s] : graded) grid.nodes.push_back(make_node(problem, piece, s));
  grid.d3.resize(graded.size() - 1);
  for (std::size_t k = 0; k + 1 < graded.size(); ++k)
    for (int j = 0; j < 2; ++j)
      grid.d3[k][j] =
          6.0 * problem.path[static_cast<std::size_t>(j)].coefficients()[grid.nodes[k].piece][0];
  return grid;
}

JerkFreeBound jerk_free_bound(const Problem& problem, const Grid& grid) {
  const std::size_t n = grid.stages();
  std::vector<double> x(n + 1);
  for (std::size_t k = 0; k <= n; ++k) x[k] = grid.nodes[k].cap * grid.nodes[k].cap;
  x[0] = 0.0;
  x[n] = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto [lo, hi] = sddot_range(problem, grid.nodes[k], x[k]);
    const double u = lo <= hi ? std::max(hi, 0.0) : 0.0;
    x[k + 1] = std::min(x[k + 1], x[k] + 2.0 * grid.step(k) * u);
  }
  for (std::size_t k = n; k-- > 0;) {
    const auto [lo, hi] = sddot_range(problem, grid.nodes[k + 1], x[k + 1]);
    const double u = lo <= hi ? std::min(lo, 0.0) : 0.0;
    x[k] = std::min(x[k], x[k + 1] - 2.0 * grid.step(k) * u);
  }
  JerkFreeBound b;
  b.sdot.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) b.sdot[k] = std::sqrt(std::max(x[k], 0.0));
  for (std::size_t k = 0; k < n; ++k)
    b.duration += 2.0 * grid.step(k) / (b.sdot[k] + b.sdot[k + 1]);
  return b;
}

void ScaledPath::assign(const Grid& grid, double length, double time_scale) {
  const double L = length, T = time_scale;
  const std::size_t nodes = grid.nodes.size();
  d1.resize(nodes), d2.resize(nodes), A.resize(nodes), B.resize(nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const Node& p = grid.nodes[i];
    d1[i] = p.d1 * L;
    d2[i] = p.d2 * (L * L);
    A[i] = p.A * (L / (T * T));
    B[i] = p.B * (L * L / (T * T));
  }
  d3.resize(grid.stages());
  for (std::size_t k = 0; k < d3.size(); ++k) d3[k] = grid.d3[k] * (L * L * L);
}

}  // namespace twolink::jerk
