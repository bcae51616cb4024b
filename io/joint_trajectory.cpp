#include <twolink/io/joint_trajectory.hpp>

#include <twolink/io/plan_folder.hpp>

#include <twolink/dynamics.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace twolink::io {

namespace {

std::int64_t to_ns(double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); }

struct Selector {
  const Result& r;
  const PointSelectionOptions& o;
  Vec2 offset = Vec2::Zero();  // ramp offsets so far, carried by every later point
  std::vector<TrajectoryPoint> out;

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
    p.effort = inverse_dynamics(r.problem.arm, p.positions, p.velocities, p.accelerations);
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

  // Largest deviation and limit excess of the quintic over [a, b].
  bool holds(const TrajectoryPoint& a, const TrajectoryPoint& b) const {
    const auto& lim = r.problem.limits;
    const int n = o.samples_per_interval;
    for (int k = 1; k < n; ++k) {
      const double t = a.t + (b.t - a.t) * static_cast<double>(k) / n;
      const QuinticState q = quintic_at(a, b, t);
      const JointState s = plan(t);
      for (int j = 0; j < 2; ++j) {
        if (std::abs(q.p[j] - (s.phi[j] + offset[j])) > o.position_tolerance) return false;
        const double vr = std::abs(q.v[j]) / lim.velocity[j];
        const double ar = std::abs(q.a[j]) / lim.acceleration[j];
        const double vplan = std::abs(s.dphi[j]) / lim.velocity[j];
        const double aplan = std::abs(s.ddphi[j]) / lim.acceleration[j];
        if (vr > std::max(1.0, vplan) + o.limit_slack) return false;
        if (ar > std::max(1.0, aplan) + o.limit_slack) return false;
      }
    }
    return true;
  }

  // Appends the points after `a` up to and including `b`, halving where needed.
  void refine(const TrajectoryPoint& a, const TrajectoryPoint& b, int depth) {
    if (depth < o.max_halvings && b.nanoseconds - a.nanoseconds > 2 && !holds(a, b)) {
      const TrajectoryPoint mid = smooth_point((a.nanoseconds + b.nanoseconds) / 2);
      refine(a, mid, depth + 1);
      refine(mid, b, depth + 1);
      return;
    }
    out.push_back(b);
  }
};

}  // namespace

QuinticState quintic_at(const TrajectoryPoint& a, const TrajectoryPoint& b, double t) {
  // The coefficients a controller computes for quintic interpolation.
  const double h = b.t - a.t;
  const double u = t - a.t;
  QuinticState s;
  for (int j = 0; j < 2; ++j) {
    const double p0 = a.positions[j], v0 = a.velocities[j], a0 = a.accelerations[j];
    const double p1 = b.positions[j], v1 = b.velocities[j], a1 = b.accelerations[j];
    const double h2 = h * h, h3 = h2 * h, h4 = h3 * h, h5 = h4 * h;
    const double c3 =
        (20.0 * (p1 - p0) - (8.0 * v1 + 12.0 * v0) * h - (3.0 * a0 - a1) * h2) / (2.0 * h3);
    const double c4 =
        (30.0 * (p0 - p1) + (14.0 * v1 + 16.0 * v0) * h + (3.0 * a0 - 2.0 * a1) * h2) / (2.0 * h4);
    const double c5 = (12.0 * (p1 - p0) - 6.0 * (v1 + v0) * h - (a0 - a1) * h2) / (2.0 * h5);
    s.p[j] = p0 + u * (v0 + u * (0.5 * a0 + u * (c3 + u * (c4 + u * c5))));
    s.v[j] = v0 + u * (a0 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)));
    s.a[j] = a0 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5));
  }
  return s;
}

std::vector<TrajectoryPoint> joint_trajectory_points(const Result& r,
                                                     const PointSelectionOptions& o) {
  const auto b = r.breaks();
  if (b.size() < 2 || !(r.duration > 0.0)) return {};
  // Where the points go: the ends, every smooth break, both sides of every jump.
  struct Anchor {
    std::int64_t ns;
    bool ramp_end;
  };
  std::vector<Anchor> anchors{{0, false}};
  const double jump_tol = 1e-7 * r.problem.limits.acceleration.maxCoeff();
  for (std::size_t i = 1; i + 1 < b.size(); ++i) {
    const double g = b[i];
    const double before = g - b[i - 1], after = b[i + 1] - g;
    const Vec2 left = r.state(g - 1e-9 * before).ddphi;
    const Vec2 right = r.state(g).ddphi;
    if ((left - right).cwiseAbs().maxCoeff() <= jump_tol) {
      anchors.push_back({to_ns(g), false});
      continue;
    }
    const double d = std::min({o.jump_window, 0.25 * before, 0.25 * after});
    anchors.push_back({to_ns(g - d), false});
    anchors.push_back({to_ns(g + d), true});
  }
  anchors.push_back({to_ns(r.duration), false});

  Selector sel{r, o, Vec2::Zero(), {}};
  sel.out.push_back(sel.smooth_point(0));
  for (std::size_t k = 1; k < anchors.size(); ++k) {
    const Anchor& an = anchors[k];
    if (an.ns <= sel.out.back().nanoseconds) continue;  // pieces shorter than 1 ns
    const TrajectoryPoint left = sel.out.back();
    if (an.ramp_end) {
      sel.out.push_back(sel.ramp_point(an.ns, left));
    } else {
      sel.refine(left, sel.smooth_point(an.ns), 0);
    }
  }
  return sel.out;
}

namespace {

// The shortest round-trip form, spelt so that YAML 1.1 readers (PyYAML, which
// `ros2 topic pub` uses) take it as a float: a '.' in the mantissa, a signed exponent.
std::string yaml_float(double v) {
  std::string s = fmt::format("{}", v);
  const auto e = s.find_first_of("eE");
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e + 1);
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
  if (exponent.empty()) return mantissa;
  if (exponent[0] != '-' && exponent[0] != '+') exponent = "+" + exponent;
  return mantissa + "e" + exponent;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string joint_trajectory_yaml(const std::vector<TrajectoryPoint>& points,
                                  const std::array<std::string, 2>& names) {
  std::string y;
  y += "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: ''\n";
  y += "joint_names: [" + quoted(names[0]) + ", " + quoted(names[1]) + "]\n";
  if (points.empty()) return y + "points: []\n";
  y += "points:\n";
  for (const auto& p : points) {
    const std::int64_t sec = p.nanoseconds / 1000000000;
    const std::int64_t nsec = p.nanoseconds % 1000000000;
    y += fmt::format(
        "  - positions: [{}, {}]\n    velocities: [{}, {}]\n    accelerations: [{}, {}]\n"
        "    effort: [{}, {}]\n    time_from_start: {{sec: {}, nanosec: {}}}\n",
        yaml_float(p.positions[0]), yaml_float(p.positions[1]), yaml_float(p.velocities[0]),
        yaml_float(p.velocities[1]), yaml_float(p.accelerations[0]), yaml_float(p.accelerations[1]),
        yaml_float(p.effort[0]), yaml_float(p.effort[1]), sec, nsec);
  }
  return y;
}

std::string joint_trajectory_yaml(const Result& result, const std::array<std::string, 2>& names) {
  return joint_trajectory_yaml(joint_trajectory_points(result), names);
}

std::string waypoints_csv(const std::vector<TrajectoryPoint>& points) {
  std::string csv = std::string(plan_folder::kWaypoints.header) + "\n";
  for (const auto& w : points)
    csv += fmt::format("{},{},{},{},{},{},{}\n", w.t, w.positions[0], w.positions[1],
                       w.velocities[0], w.velocities[1], w.accelerations[0], w.accelerations[1]);
  return csv;
}

}  // namespace twolink::io
