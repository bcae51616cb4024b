#include "optimal/constraints.hpp"

#include <limits>

namespace twolink::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
double square(double v) { return v * v; }
}  // namespace

SquaredProfile::SquaredProfile(const SpeedProfile& profile,
                               const std::vector<double>& knot_arc_length) {
  for (const auto& b : profile.breakpoints) {
    sigma_.push_back(knot_arc_length[static_cast<std::size_t>(b.knot - 1)]);
    v2_.push_back(b.speed * b.speed);
  }
}

StageConstraints::StageConstraints(const Problem& problem, const JointPath& path,
                                   const std::vector<std::size_t>& knot_grid, OptimalWorkspace& ws)
    : problem_(problem), path_(path), ws_(ws), n_(ws.points.size() - 1) {
  if (const auto& range = problem_.payload_range) {
    payload_shift_ = {range->lightest - problem_.arm.mb, range->heaviest - problem_.arm.mb};
    payload_ends_ = 2;
    // The per-kg coefficients only the rows and checks of a range read.
    for (PathPoint& p : ws_.points) add_payload_coefficients(problem_.arm, p);
  }
  if (problem_.limits.torque) lim_rows_ = 4 * (1 + static_cast<int>(payload_ends_));
  // The stage midpoints, once per grid and not once per check round, where the
  // torque check needs them; here already where the tip arc length needs them too.
  const bool torque = problem_.limits.torque.has_value();
  ws_.mid_points.clear();
  if (torque && (problem_.profile || problem_.speed_limit)) add_mid_points();
  // Tip arc length and mid-stage path speed (only the profile and the cap need them).
  ws_.sigma.assign(n_ + 1, 0.0);
  ws_.mid_w.assign(n_, 0.0);
  if ((problem_.profile || problem_.speed_limit) && torque) {
    for (std::size_t i = 0; i < n_; ++i) {
      ws_.mid_w[i] = ws_.mid_points[i].w;
      ws_.sigma[i + 1] =
          simpson_arc_step(ws_.sigma[i], step(i), grid(i).w, ws_.mid_w[i], grid(i + 1).w);
    }
  } else if (problem_.profile || problem_.speed_limit) {
    tip_arc_length(problem_.arm, path_, ws_.points, ws_.mid_w, ws_.sigma);
  }
  if (problem_.profile) {
    std::vector<double> knot_sigma(knot_grid.size());
    for (std::size_t k = 0; k < knot_grid.size(); ++k) knot_sigma[k] = ws_.sigma[knot_grid[k]];
    profile_.emplace(*problem_.profile, knot_sigma);
  }
  ws_.cap.resize(n_ + 1);
  for (std::size_t k = 0; k <= n_; ++k) ws_.cap[k] = base_x_cap(k);
  ws_.c3.resize(2 * n_);
  for (std::size_t i = 0; i < n_; ++i)
    for (std::size_t j = 0; j < 2; ++j)
      ws_.c3[2 * i + j] = path_[j].coefficients()[grid(i).piece][0];
  ws_.tight_acceleration.assign(n_, 1.0);
  ws_.tight_torque.assign(n_, 1.0);
  ws_.tight_cap.assign(n_ + 1, kInf);
  // The lines are read stage by stage only: they grow and never shrink, so that
  // the refined grid after the base one does not zero them again in every plan.
  if (const auto lines = n_ * static_cast<std::size_t>(lim_rows_); ws_.line_q.size() < lines) {
    ws_.line_q.resize(lines);
    ws_.line_pl.resize(lines);
    ws_.line_pu.resize(lines);
  }
  ws_.k.resize(n_ + 1);
  ws_.x.resize(n_ + 1);
  ws_.u.resize(n_);
  ws_.checks.resize(n_);
}

void StageConstraints::add_mid_points() const {
  // push_back, not resize: a resize would first zero every point.
  ws_.mid_points.clear();
  ws_.mid_points.reserve(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    ws_.mid_points.push_back(path_point(problem_.arm, path_, grid(i).piece, mid_s(i)));
    if (payload_ends_ == 2) add_payload_coefficients(problem_.arm, ws_.mid_points.back());
  }
}

double StageConstraints::base_x_cap(std::size_t k) const {
  const PathPoint& p = grid(k);
  double c = kInf;
  for (int j = 0; j < 2; ++j)
    if (p.d1[j] != 0.0) c = std::min(c, square(problem_.limits.velocity[j] / p.d1[j]));
  if (profile_ && p.w > 0.0) c = std::min(c, (*profile_)(ws_.sigma[k]) / (p.w * p.w));
  // The tip-speed cap: w^2 x <= cap^2.
  if (const auto cap = speed_cap(); cap && p.w > 0.0) c = std::min(c, square(*cap / p.w));
  return c;
}

}  // namespace twolink::detail
