#include <twolink/io/joint_trajectory.hpp>

#include <twolink/dynamics.hpp>

#include <algorithm>
#include <cmath>

namespace twolink::io {

namespace {

std::int64_t to_ns(double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); }

/// Share of the position tolerance one jump's ramp offset may take, so that the
/// offsets of many jumps (their signs alternate on a bang-bang law) stay inside it.
constexpr double kRampOffsetShare = 1.0 / 64.0;
/// Acceleration jumps below this share of the largest acceleration limit are no jumps.
constexpr double kJumpTolerance = 1e-7;
/// The coarsest bounded selection is tried again with fewer evenly spaced points
/// this often when the guarantee's additions took it over max_points.
constexpr int kMaxPointsRetries = 8;

// The quintic's coefficients of one joint on [0, h]: p(u) = sum c_k u^k.
struct Coeffs {
  double c0, c1, c2, c3, c4, c5;
};
Coeffs coeffs(const TrajectoryPoint& a, const TrajectoryPoint& b, int j) {
  // The coefficients a controller computes for quintic interpolation.
  const double h = b.t - a.t;
  const double p0 = a.positions[j], v0 = a.velocities[j], a0 = a.accelerations[j];
  const double p1 = b.positions[j], v1 = b.velocities[j], a1 = b.accelerations[j];
  const double h2 = h * h, h3 = h2 * h, h4 = h3 * h, h5 = h4 * h;
  return {
      p0,
      v0,
      0.5 * a0,
      (20.0 * (p1 - p0) - (8.0 * v1 + 12.0 * v0) * h - (3.0 * a0 - a1) * h2) / (2.0 * h3),
      (30.0 * (p0 - p1) + (14.0 * v1 + 16.0 * v0) * h + (3.0 * a0 - 2.0 * a1) * h2) / (2.0 * h4),
      (12.0 * (p1 - p0) - 6.0 * (v1 + v0) * h - (a0 - a1) * h2) / (2.0 * h5)};
}

struct Jump {
  double g;  // [s] the break where the acceleration jumps
  double d;  // [s] largest half-width of its window
  std::int64_t ns;
};

struct Anchor {
  std::int64_t ns;
  std::int64_t jump_half_width = 0;  // > 0: a jump at ns, crossed by a window this wide [ns]
};

struct Selector {
  const Result& r;
  const PointSelectionOptions& o;
  std::vector<Jump> jumps;
  Vec2 velocity_bound, acceleration_bound;  // largest ratios to the limits allowed
  Vec2 offset = Vec2::Zero();               // ramp offsets so far, carried by every later point
  std::vector<TrajectoryPoint> out;
  bool holds_all = true;

  JointState plan(double t) const {
    // The last point is the motion's end, whatever the nanosecond rounding.
    return r.state(std::min(t, r.duration));
  }

  TrajectoryPoint make(std::int64_t ns, const JointState& s, const Vec2& positions) const {
    TrajectoryPoint p;
    p.nanoseconds = ns;
    p.t = static_cast<double>(ns) * 1e-9;
    p.positions = positions;
    p.velocities = s.dphi;
    p.accelerations = s.ddphi;
    p.effort = inverse_dynamics(r.arm_at(p.t), p.positions, p.velocities, p.accelerations);
    return p;
  }

  TrajectoryPoint smooth_point(std::int64_t ns) const {
    const JointState s = plan(static_cast<double>(ns) * 1e-9);
    return make(ns, s, s.phi + offset);
  }

  // The right end of a window around a jump: the plan's velocity and acceleration,
  // the position of the quintic whose acceleration is the ramp between the two
  // sides plus the least parabola that keeps the plan's velocity change.
  TrajectoryPoint ramp_point(std::int64_t ns, const TrajectoryPoint& left) {
    const JointState s = plan(static_cast<double>(ns) * 1e-9);
    const double h = static_cast<double>(ns - left.nanoseconds) * 1e-9;
    const Vec2 alpha =
        6.0 * ((s.dphi - left.velocities) / h - 0.5 * (left.accelerations + s.ddphi));
    const Vec2 p = left.positions + left.velocities * h +
                   h * h * (left.accelerations / 3.0 + s.ddphi / 6.0 + alpha / 12.0);
    offset = p - s.phi;
    return make(ns, s, p);
  }

  // Within the tolerance of the plan itself, and within each limit (or the plan's
  // own ratio where the plan is over it) plus the slack.
  bool holds_at(const QuinticState& q, double t) const {
    const auto& lim = r.problem.limits;
    const Vec2 phi = plan(t).phi;
    for (int j = 0; j < 2; ++j) {
      if (std::abs(q.p[j] - phi[j]) > o.position_tolerance) return false;
      if (std::abs(q.v[j]) / lim.velocity[j] > velocity_bound[j]) return false;
      if (std::abs(q.a[j]) / lim.acceleration[j] > acceleration_bound[j]) return false;
    }
    return true;
  }

  // The quintic over [a, b] against the plan: at evenly spaced samples and where
  // its acceleration (a cubic) peaks, exactly.
  bool holds(const TrajectoryPoint& a, const TrajectoryPoint& b) const {
    const int n = o.samples_per_interval;
    const double h = b.t - a.t;
    for (int k = 1; k < n; ++k) {
      const double t = a.t + h * static_cast<double>(k) / n;
      if (!holds_at(quintic_at(a, b, t), t)) return false;
    }
    for (int j = 0; j < 2; ++j) {
      const Coeffs c = coeffs(a, b, j);
      // a'(u) = 6 c3 + 24 c4 u + 60 c5 u^2 = 0
      const double qa = 60.0 * c.c5, qb = 24.0 * c.c4, qc = 6.0 * c.c3;
      double roots[2];
      int count = 0;
      if (std::abs(qa) > 0.0) {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
          roots[count++] = (-qb + std::sqrt(disc)) / (2.0 * qa);
          roots[count++] = (-qb - std::sqrt(disc)) / (2.0 * qa);
        }
      } else if (std::abs(qb) > 0.0) {
        roots[count++] = -qc / qb;
      }
      for (int i = 0; i < count; ++i)
        if (roots[i] > 0.0 && roots[i] < h &&
            !holds_at(quintic_at(a, b, a.t + roots[i]), a.t + roots[i]))
          return false;
    }
    return true;
  }

  // A jump strictly inside (lo, hi), nearest the middle, with its window fitted inside.
  // (the jump's time, the half-width of its window) [ns]
  std::optional<std::pair<std::int64_t, std::int64_t>> jump_inside(std::int64_t lo,
                                                                   std::int64_t hi) const {
    const auto first = std::upper_bound(jumps.begin(), jumps.end(), lo,
                                        [](std::int64_t v, const Jump& j) { return v < j.ns; });
    const double mid = 0.5 * static_cast<double>(lo + hi);
    std::optional<std::pair<std::int64_t, std::int64_t>> best;
    double best_distance = 0.0;
    for (auto it = first; it != jumps.end() && it->ns < hi; ++it) {
      const auto room = std::min(it->ns - lo, hi - it->ns) / 4;
      const auto d = std::min<std::int64_t>(to_ns(it->d), room);
      if (d < 1) continue;
      const double distance = std::abs(static_cast<double>(it->ns) - mid);
      if (!best || distance < best_distance) {
        best = std::pair{it->ns, d};
        best_distance = distance;
      }
    }
    return best;
  }

  // Appends the points after out.back() up to and including the one at `hi`,
  // splitting at a jump inside or in half where the quintic does not hold.
  void refine(std::int64_t hi, int depth) {
    const TrajectoryPoint a = out.back();
    const TrajectoryPoint b = smooth_point(hi);
    if (holds(a, b)) {
      out.push_back(b);
      return;
    }
    if (depth >= o.max_depth || hi - a.nanoseconds <= 2) {
      holds_all = false;
      out.push_back(b);
      return;
    }
    if (const auto jump = jump_inside(a.nanoseconds, hi)) {
      cross_jump(jump->first, jump->second, depth + 1);
      refine(hi, depth + 1);
      return;
    }
    refine((a.nanoseconds + hi) / 2, depth + 1);
    refine(hi, depth + 1);
  }

  // Appends the points up to the right end of the window [g - d, g + d] around a
  // jump; where the ramp across it does not hold (the plan's acceleration is not
  // constant enough on both sides, near a corner), the window is halved.
  void cross_jump(std::int64_t g, std::int64_t d, int depth) {
    const std::size_t size = out.size();
    const Vec2 saved_offset = offset;
    for (;;) {
      refine(g - d, depth);
      const TrajectoryPoint left = out.back();
      const TrajectoryPoint right = ramp_point(g + d, left);
      if (holds(left, right)) {
        out.push_back(right);
        return;
      }
      if (d <= 1) {
        holds_all = false;
        out.push_back(right);
        return;
      }
      out.resize(size);
      offset = saved_offset;
      d /= 2;
    }
  }

  void run(const std::vector<Anchor>& anchors) {
    out.push_back(smooth_point(0));
    for (const Anchor& an : anchors) {
      if (an.ns <= out.back().nanoseconds) continue;  // pieces shorter than 1 ns
      if (an.jump_half_width > 0)
        cross_jump(an.ns, an.jump_half_width, 0);
      else
        refine(an.ns, 0);
    }
  }
};

// Every break where the acceleration jumps, with its window's half-width.
std::vector<Jump> find_jumps(const Result& r, const PointSelectionOptions& o,
                             std::vector<std::int64_t>* smooth_breaks) {
  const auto b = r.breaks();
  std::vector<Jump> jumps;
  const double jump_tol = kJumpTolerance * r.problem.limits.acceleration.maxCoeff();
  for (std::size_t i = 1; i + 1 < b.size(); ++i) {
    const double g = b[i];
    const double before = g - b[i - 1], after = b[i + 1] - g;
    const Vec2 left = r.state(g - 1e-9 * before).ddphi;
    const Vec2 right = r.state(g).ddphi;
    const double jump = (left - right).cwiseAbs().maxCoeff();
    if (jump <= jump_tol) {
      if (smooth_breaks) smooth_breaks->push_back(to_ns(g));
      continue;
    }
    // The ramp's offset |jump| d^2 / 6 stays within its share of the tolerance.
    const double d_offset = std::sqrt(6.0 * kRampOffsetShare * o.position_tolerance / jump);
    jumps.push_back(
        {g, std::min({o.jump_window, 0.25 * before, 0.25 * after, d_offset}), to_ns(g)});
  }
  return jumps;
}

SelectedPoints run_selector(const Result& r, const PointSelectionOptions& o,
                            const std::vector<Jump>& jumps, const std::vector<Anchor>& anchors) {
  Selector sel{r, o, jumps, {}, {}, Vec2::Zero(), {}, true};
  const Vec2 slack = Vec2::Constant(o.limit_slack);
  sel.velocity_bound = r.checks.velocity_ratio.cwiseMax(Vec2::Ones()) + slack;
  sel.acceleration_bound = r.checks.acceleration_ratio.cwiseMax(Vec2::Ones()) + slack;
  sel.run(anchors);
  return {std::move(sel.out), 0, sel.holds_all};
}

// Evenly spaced times (none inside a jump's window: one point there cannot hold).
std::vector<Anchor> even_anchors(const std::vector<double>& times, const std::vector<Jump>& jumps,
                                 double window) {
  std::vector<Anchor> anchors;
  for (const double t : times) {
    std::int64_t ns = to_ns(t);
    const auto it = std::lower_bound(jumps.begin(), jumps.end(), t - window,
                                     [](const Jump& j, double v) { return j.g < v; });
    for (auto j = it; j != jumps.end() && j->g <= t + window; ++j)
      if (std::abs(j->g - t) <= j->d) ns = to_ns(j->g - j->d);
    if (anchors.empty() || ns > anchors.back().ns) anchors.push_back({ns});
  }
  return anchors;
}

}  // namespace

QuinticState quintic_at(const TrajectoryPoint& a, const TrajectoryPoint& b, double t) {
  const double u = t - a.t;
  QuinticState s;
  for (int j = 0; j < 2; ++j) {
    const Coeffs c = coeffs(a, b, j);
    s.p[j] = c.c0 + u * (c.c1 + u * (c.c2 + u * (c.c3 + u * (c.c4 + u * c.c5))));
    s.v[j] = c.c1 + u * (2.0 * c.c2 + u * (3.0 * c.c3 + u * (4.0 * c.c4 + u * 5.0 * c.c5)));
    s.a[j] = 2.0 * c.c2 + u * (6.0 * c.c3 + u * (12.0 * c.c4 + u * 20.0 * c.c5));
  }
  return s;
}

SelectedPoints select_points(const Result& r, const PointBound& bound,
                             const PointSelectionOptions& o) {
  const auto b = r.breaks();
  if (b.size() < 2 || !(r.duration > 0.0)) return {};
  std::vector<std::int64_t> smooth;
  const std::vector<Jump> jumps = find_jumps(r, o, &smooth);
  const std::int64_t end = to_ns(r.duration);
  if (!bound.rate && !bound.max_points) {
    // Every smooth break, and both sides of every jump.
    std::vector<Anchor> anchors;
    std::size_t k = 0;
    for (const Jump& j : jumps) {
      for (; k < smooth.size() && smooth[k] < j.ns; ++k) anchors.push_back({smooth[k]});
      anchors.push_back({j.ns, std::max<std::int64_t>(1, to_ns(j.d))});
    }
    for (; k < smooth.size(); ++k) anchors.push_back({smooth[k]});
    anchors.push_back({end});
    return run_selector(r, o, jumps, anchors);
  }
  if (bound.rate) {
    const auto anchors = even_anchors(sample_times(r.duration, *bound.rate), jumps, o.jump_window);
    SelectedPoints s = run_selector(r, o, jumps, anchors);
    s.added = s.points.size() - std::min(s.points.size(), anchors.size() + 1);
    return s;
  }
  // max_points: evenly spaced, fewer again when the guarantee's additions went over.
  const std::size_t n_max = std::max<std::size_t>(2, *bound.max_points);
  std::size_t n = n_max;
  SelectedPoints best;
  for (int attempt = 0; attempt <= kMaxPointsRetries; ++attempt) {
    std::vector<double> times(n);
    for (std::size_t i = 0; i < n; ++i)
      times[i] = r.duration * static_cast<double>(i) / static_cast<double>(n - 1);
    times.erase(times.begin());  // the selector starts at 0 itself
    SelectedPoints s = run_selector(r, o, jumps, even_anchors(times, jumps, o.jump_window));
    const bool better = best.points.empty() || (s.holds && !best.holds) ||
                        (s.holds == best.holds && s.points.size() < best.points.size());
    if (better) best = std::move(s);
    if (best.points.size() <= n_max || n == 2) break;
    const std::size_t excess = best.points.size() - n_max;
    n = excess + 2 >= n ? 2 : n - excess;
  }
  best.added = best.points.size() - std::min(best.points.size(), n_max);
  return best;
}

std::vector<TrajectoryPoint> joint_trajectory_points(const Result& r,
                                                     const PointSelectionOptions& o) {
  return select_points(r, {}, o).points;
}

}  // namespace twolink::io
