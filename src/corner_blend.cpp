#include "corner_blend.hpp"

#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

namespace twolink::detail {

namespace {

constexpr double kPi = std::numbers::pi;
// Doublings of the first fillet radius while its tangent points are nearer than R.
constexpr int kGrowSteps = 60;
// Bisection steps on the fillet radius: the bracket shrinks by 2^-80, far below
// round-off of the radius.
constexpr int kBisectionSteps = 80;
// A side shorter than this fraction of its length after trimming is used up: the
// blend leaves no segment there.
constexpr double kMinRemainingRatio = 1e-9;
// A corner turning by more than pi minus this angle turns back on itself: no
// fillet tangent to both sides lies in front of the corner.
constexpr double kReversalAngle = 1e-9;  // [rad]

Vec2 left_of(const Vec2& d) { return {-d[1], d[0]}; }
double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }
bool is_line(const Segment& s) { return s.kind == Segment::Kind::line; }
double travel(const Segment& s) { return s.theta1 >= s.theta0 ? 1.0 : -1.0; }  // +1: ccw

// The side's curve offset by h to the left of travel: a line (point, direction)
// or a circle (center, radius).
struct Offset {
  Vec2 point, direction;  // line
  Vec2 center;            // circle
  double radius = 0.0;
};

Offset offset(const Segment& s, double h) {
  if (is_line(s)) {
    const Vec2 d = (s.to - s.from).normalized();
    return {s.from + h * left_of(d), d, Vec2::Zero(), 0.0};
  }
  // Left of counter-clockwise travel is towards the center.
  return {Vec2::Zero(), Vec2::Zero(), s.center, s.axes[0] - travel(s) * h};
}

// The intersections of two offset curves.
std::vector<Vec2> intersections(const Segment& a, const Offset& oa, const Segment& b,
                                const Offset& ob) {
  std::vector<Vec2> out;
  if (is_line(a) && is_line(b)) {
    const double det = cross(oa.direction, ob.direction);
    if (det == 0.0) return out;
    const double t = cross(ob.point - oa.point, ob.direction) / det;
    out.push_back(oa.point + t * oa.direction);
    return out;
  }
  if (is_line(a) != is_line(b)) {
    const Offset& line = is_line(a) ? oa : ob;
    const Offset& circle = is_line(a) ? ob : oa;
    if (!(circle.radius > 0.0)) return out;
    const Vec2 w = line.point - circle.center;
    const double half_b = line.direction.dot(w);
    const double disc = half_b * half_b - (w.squaredNorm() - circle.radius * circle.radius);
    if (disc < 0.0) return out;
    for (const double sign : {-1.0, 1.0})
      out.push_back(line.point + (-half_b + sign * std::sqrt(disc)) * line.direction);
    return out;
  }
  if (!(oa.radius > 0.0) || !(ob.radius > 0.0)) return out;
  const Vec2 d = ob.center - oa.center;
  const double dist = d.norm();
  if (dist == 0.0) return out;
  const double along = (oa.radius * oa.radius - ob.radius * ob.radius + dist * dist) / (2.0 * dist);
  const double h2 = oa.radius * oa.radius - along * along;
  if (h2 < 0.0) return out;
  const Vec2 u = d / dist, mid = oa.center + along * u;
  for (const double sign : {-1.0, 1.0}) out.push_back(mid + sign * std::sqrt(h2) * left_of(u));
  return out;
}

// The point of the side's curve nearest the fillet center x.
Vec2 foot(const Segment& s, const Vec2& x) {
  if (is_line(s)) {
    const Vec2 d = (s.to - s.from).normalized();
    return s.from + (x - s.from).dot(d) * d;
  }
  return s.center + s.axes[0] * (x - s.center).normalized();
}

// Signed arc length from the corner p to q on the side's curve, positive in the
// direction of travel (q near p).
double along(const Segment& s, const Vec2& p, const Vec2& q) {
  if (is_line(s)) return (q - p).dot((s.to - s.from).normalized());
  const Vec2 a = p - s.center, b = q - s.center;
  return travel(s) * std::atan2(cross(a, b), a.dot(b)) * s.axes[0];
}

struct Fillet {
  Vec2 center, in, out;  // tangent points on the incoming and outgoing side
  double radius = 0.0;
  double trim_in = 0.0, trim_out = 0.0;  // [m] arc length taken from each side
  double reach = 0.0;                    // [m] the farther tangent point from the corner
};

// The fillet of radius r at the corner p between a (ending at p) and b (starting
// there), turning to the side `turn` (+1 left); nullopt where none is tangent to
// both sides in front of the corner.
std::optional<Fillet> fillet(const Segment& a, const Segment& b, const Vec2& p, double turn,
                             double r) {
  const auto centers = intersections(a, offset(a, turn * r), b, offset(b, turn * r));
  if (centers.empty()) return std::nullopt;
  const Vec2 x = *std::min_element(
      centers.begin(), centers.end(),
      [&](const Vec2& u, const Vec2& v) { return (u - p).squaredNorm() < (v - p).squaredNorm(); });
  Fillet f{x, foot(a, x), foot(b, x), r};
  f.trim_in = -along(a, p, f.in);
  f.trim_out = along(b, p, f.out);
  if (!(f.trim_in >= 0.0) || !(f.trim_out >= 0.0)) return std::nullopt;
  f.reach = std::max((f.in - p).norm(), (f.out - p).norm());
  return f;
}

std::string corner_name(const CornerNames& names, std::size_t k, const Vec2& p) {
  const std::string name =
      names.corner ? names.corner(k)
                   : "the corner at the end of path.segments[" + std::to_string(k) + "]";
  return name + " (y=" + num(p[0]) + ", z=" + num(p[1]) + ")";
}

std::string side_name(const CornerNames& names, std::size_t i) {
  return names.side ? names.side(i) : "path.segments[" + std::to_string(i) + "]";
}

// The fillet at the corner between a and b whose farther tangent point is R
// from the corner: its radius by bisection (the reach grows with it).
Fillet fit_fillet(const Segment& a, const Segment& b, std::size_t k, double blend,
                  const CornerNames& names) {
  const Vec2 p = a.to;
  const Vec2 ta = a.tangent(a.length), tb = b.tangent(0.0);
  const double angle = std::atan2(cross(ta, tb), ta.dot(tb));
  if (std::abs(angle) > kPi - kReversalAngle)
    throw InputError(names.key + ": " + corner_name(names, k, p) +
                     " turns back on itself (180 degrees): a blend of R = " + num(blend) +
                     " m cannot round it; stop there instead");
  const double turn = angle > 0.0 ? 1.0 : -1.0;
  // Two lines: this radius puts both tangent points exactly R from the corner.
  double lo = 0.0, hi = blend / std::tan(0.5 * std::abs(angle));
  std::optional<Fillet> best;
  for (int i = 0; i < kGrowSteps; ++i) {
    const auto f = fillet(a, b, p, turn, hi);
    if (!f || f->reach >= blend) break;
    best = f;
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    const auto f = fillet(a, b, p, turn, mid);
    if (f && f->reach <= blend) {
      best = f;
      lo = mid;
    } else {
      hi = mid;
    }
  }
  if (!best)
    throw InputError(names.key + ": no circular blend of R = " + num(blend) + " m fits " +
                     corner_name(names, k, p) + "; make the blend smaller or stop there");
  return *best;
}

// The side s with `from_start` [m] of arc length taken from its start (ending at
// `new_from`) and `from_end` from its end (ending at `new_to`).
void trim(Segment& s, double from_start, const Vec2& new_from, double from_end,
          const Vec2& new_to) {
  if (!is_line(s)) {
    const double dir = travel(s), rho = s.axes[0];
    s.theta0 += dir * from_start / rho;
    s.theta1 -= dir * from_end / rho;
    s.length = rho * std::abs(s.theta1 - s.theta0);
  } else {
    s.length = (new_to - new_from).norm();
  }
  s.from = new_from;
  s.to = new_to;
}

Segment arc_of(const Fillet& f, double turn) {
  Segment s;
  s.kind = Segment::Kind::ellipse;
  s.center = f.center;
  s.axes = {f.radius, f.radius};
  const Vec2 a = f.in - f.center, b = f.out - f.center;
  double sweep = turn * std::atan2(cross(a, b), a.dot(b));
  if (sweep < 0.0) sweep += 2.0 * kPi;
  s.theta0 = std::atan2(a[1], a[0]);
  s.theta1 = s.theta0 + turn * sweep;
  s.from = f.in;
  s.to = f.out;
  s.length = f.radius * sweep;
  return s;
}

}  // namespace

std::vector<Segment> blend_corners(std::vector<Segment> sides, const std::vector<CornerRule>& rules,
                                   const CornerNames& names) {
  if (rules.empty()) return sides;
  if (rules.size() + 1 != sides.size())
    throw InputError(names.key + ": " + std::to_string(rules.size()) + " corner rules for " +
                     std::to_string(sides.size()) +
                     " segments (one per join: " + std::to_string(sides.size() - 1) + ")");
  std::vector<std::optional<Fillet>> fillets(rules.size());
  std::vector<double> turns(rules.size(), 0.0);
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const double blend = rules[k].blend;
    if (!std::isfinite(blend) || blend < 0.0)
      throw InputError(names.key + ": the blend at " + corner_name(names, k, sides[k].to) +
                       " must be finite and at least 0 m, got R = " + num(blend));
    const Vec2 ta = sides[k].tangent(sides[k].length), tb = sides[k + 1].tangent(0.0);
    const double angle = std::atan2(cross(ta, tb), ta.dot(tb));
    if (blend == 0.0 || std::abs(angle) <= kCornerAngle) continue;  // kept, or no corner
    fillets[k] = fit_fillet(sides[k], sides[k + 1], k, blend, names);
    turns[k] = angle > 0.0 ? 1.0 : -1.0;
  }
  std::vector<Segment> out;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    Segment s = sides[i];
    const auto& before = i > 0 ? fillets[i - 1] : std::nullopt;
    const auto& after = i < fillets.size() ? fillets[i] : std::nullopt;
    const double cut_start = before ? before->trim_out : 0.0;
    const double cut_end = after ? after->trim_in : 0.0;
    if (cut_start + cut_end > s.length * (1.0 - kMinRemainingRatio)) {
      const std::size_t k = after ? i : i - 1;
      throw InputError(names.key + ": the blend of R = " + num(rules[k].blend) + " m at " +
                       corner_name(names, k, sides[k].to) + " needs " + num(cut_start + cut_end) +
                       " m of " + side_name(names, i) + ", which is " + num(s.length) +
                       " m long: make the blend smaller or the segment longer");
    }
    trim(s, cut_start, before ? before->out : s.from, cut_end, after ? after->in : s.to);
    out.push_back(std::move(s));
    if (after) out.push_back(arc_of(*after, turns[i]));
  }
  return out;
}

BlendedJoin blend_join(std::vector<Segment> first, const std::vector<Segment>& second, double blend,
                       const CornerNames& names) {
  if (first.empty() || second.empty()) throw InputError(names.key + ": a path has no segments");
  const std::size_t join = first.size() - 1;
  for (const Segment* s : {&std::as_const(first).back(), &second.front()})
    if (!is_line(*s) && s->axes[0] != s->axes[1])
      throw InputError(names.key + ": " + corner_name(names, join, first.back().to) +
                       " has an elliptical arc on one side: a blend needs lines or circular arcs "
                       "there");
  const Vec2 ta = first.back().tangent(first.back().length), tb = second.front().tangent(0.0);
  const bool corner = std::abs(std::atan2(cross(ta, tb), ta.dot(tb))) > kCornerAngle;
  std::vector<CornerRule> rules(first.size() + second.size() - 1);
  rules[join].blend = blend;
  first.insert(first.end(), second.begin(), second.end());
  BlendedJoin out{blend_corners(std::move(first), rules, names), std::nullopt};
  if (corner && blend > 0.0) out.fillet = join + 1;  // inserted after the first's last side
  return out;
}

}  // namespace twolink::detail
