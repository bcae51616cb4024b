// The grid in s of the jerk-limited method and the jerk-free bound that starts it.
#include "jerk/detail.hpp"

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
  static_cast<detail::PathPoint&>(p) = detail::path_point(problem.arm, problem.path, piece, s);
  p.cap = kInf;
  for (int j = 0; j < 2; ++j)
    if (p.d1[j] != 0.0) p.cap = std::min(p.cap, problem.limits.velocity[j] / std::abs(p.d1[j]));
  if (problem.profile && p.w > 0.0) p.cap = std::min(p.cap, (*problem.profile)(s) / p.w);
  return p;
}

void make_grid(const Problem& problem, int min_stages, int end_grading,
               std::vector<std::pair<std::size_t, double>>& points, Grid& grid) {
  const auto& knots = problem.path[0].x();
  const std::size_t pieces = knots.size() - 1;
  const double max_step = (knots.back() - knots.front()) / min_stages;
  points.clear();  // (piece, s) of the even grid
  for (std::size_t k = 0; k < pieces; ++k) {
    const double len = knots[k + 1] - knots[k];
    const double m = std::max(1.0, std::ceil(len / max_step));
    for (double q = 0.0; q < m; ++q) points.emplace_back(k, knots[k] + len * q / m);
  }
  points.emplace_back(pieces - 1, knots.back());
  // Geometric grading of the end stages: s0 + d 2^-g, g = end_grading..1.
  grid.nodes.clear();
  const auto add = [&](std::size_t piece, double s) {
    grid.nodes.push_back(make_node(problem, piece, s));
  };
  const auto first = points[0], second = points[1];
  add(first.first, first.second);
  for (int g = end_grading; g >= 1; --g)
    add(first.first, first.second + (second.second - first.second) * std::ldexp(1.0, -g));
  for (std::size_t q = 1; q + 1 < points.size(); ++q) add(points[q].first, points[q].second);
  const auto before = points[points.size() - 2], last = points.back();
  for (int g = 1; g <= end_grading; ++g)
    add(before.first, last.second - (last.second - before.second) * std::ldexp(1.0, -g));
  add(last.first, last.second);
  grid.d3.resize(grid.nodes.size() - 1);
  for (std::size_t k = 0; k + 1 < grid.nodes.size(); ++k)
    for (int j = 0; j < 2; ++j)
      grid.d3[k][j] =
          6.0 * problem.path[static_cast<std::size_t>(j)].coefficients()[grid.nodes[k].piece][0];
}

void jerk_free_bound(const Problem& problem, const Grid& grid, JerkFreeBound& b) {
  const std::size_t n = grid.stages();
  std::vector<double>& x = b.sdot;  // sdot^2 first, in place
  x.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) x[k] = grid.nodes[k].cap * grid.nodes[k].cap;
  x[0] = problem.ends.sdot[0] * problem.ends.sdot[0];
  x[n] = problem.ends.sdot[1] * problem.ends.sdot[1];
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
  for (std::size_t k = 0; k <= n; ++k) b.sdot[k] = std::sqrt(std::max(x[k], 0.0));
  b.duration = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    b.duration += 2.0 * grid.step(k) / (b.sdot[k] + b.sdot[k + 1]);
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
