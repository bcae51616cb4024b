#include <twolink/geometric_path.hpp>

#include "check.hpp"
#include "corner_blend.hpp"
#include "path_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace twolink {

using detail::num;

namespace {

constexpr double kPi = std::numbers::pi;
// Arc-length table of a non-circular ellipse: intervals in theta, each integrated
// by 5-point Gauss-Legendre (exact to round-off for the smooth speed |e'(theta)|).
constexpr int kTableIntervals = 256;
// Newton steps inverting the arc length; each one squares the relative error.
constexpr int kNewtonSteps = 8;
// Samples of theta and golden-section steps for the distance to an ellipse arc.
constexpr int kEllipseSamples = 64;
constexpr int kGoldenSteps = 60;  // bracket shrinks by 0.618^60 ~ 3e-13
// Points per 90 degrees of arc among the initial knots of `segments`.
constexpr double kInitialArcPiece = 0.5 * kPi;  // [rad]
// A sweep of exactly 90 degrees must not round up to two pieces.
constexpr double kPieceRounding = 1e-9;

constexpr std::array<double, 5> kGaussX = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                           0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussW = {0.2369268850561891, 0.4786286704993665,
                                           0.5688888888888889, 0.4786286704993665,
                                           0.2369268850561891};

Vec2 ellipse_at(const Segment& s, double theta) {
  return {s.center[0] + s.axes[0] * std::cos(theta), s.center[1] + s.axes[1] * std::sin(theta)};
}
Vec2 ellipse_derivative(const Segment& s, double theta) {
  return {-s.axes[0] * std::sin(theta), s.axes[1] * std::cos(theta)};
}
bool is_circle(const Segment& s) { return s.axes[0] == s.axes[1]; }
double direction(const Segment& s) { return s.theta1 >= s.theta0 ? 1.0 : -1.0; }

// Arc length of the ellipse from theta a to theta b (a <= b or not).
double gauss_length(const Segment& s, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t k = 0; k < kGaussX.size(); ++k)
    sum += kGaussW[k] * ellipse_derivative(s, mid + half * kGaussX[k]).norm();
  return std::abs(half) * sum;
}

double line_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 d = b - a;
  const double r = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + r * d - p).norm();
}

}  // namespace

double Segment::length_to(double theta) const {
  if (is_circle(*this)) return axes[0] * std::abs(theta - theta0);
  const double h = (theta1 - theta0) / kTableIntervals;
  const double q = std::clamp((theta - theta0) / h, 0.0, static_cast<double>(kTableIntervals));
  const auto k =
      std::min(static_cast<std::size_t>(q), static_cast<std::size_t>(kTableIntervals - 1));
  const double start = theta0 + h * static_cast<double>(k);
  return table[k] + gauss_length(*this, start, theta);
}

double Segment::theta_at(double u) const {
  if (is_circle(*this)) return theta0 + direction(*this) * u / axes[0];
  const double uc = std::clamp(u, 0.0, length);
  const auto it = std::upper_bound(table.begin() + 1, table.end() - 1, uc);
  const auto k = static_cast<std::size_t>(it - (table.begin() + 1));
  const double h = (theta1 - theta0) / kTableIntervals;
  const double lo = theta0 + h * static_cast<double>(k);
  double t = lo + h * (uc - table[k]) / (table[k + 1] - table[k]);
  for (int i = 0; i < kNewtonSteps; ++i) {
    const double f = length_to(t) - uc;
    t -= direction(*this) * f / ellipse_derivative(*this, t).norm();
  }
  return t;
}

Vec2 Segment::point(double u) const {
  if (kind == Kind::line) return from + std::clamp(u / length, 0.0, 1.0) * (to - from);
  return ellipse_at(*this, theta_at(u));
}

Vec2 Segment::tangent(double u) const {
  if (kind == Kind::line) return (to - from).normalized();
  return (direction(*this) * ellipse_derivative(*this, theta_at(u))).normalized();
}

double Segment::distance(const Vec2& p) const {
  if (kind == Kind::line) return line_distance(from, to, p);
  const double ends = std::min((p - from).norm(), (p - to).norm());
  const double sweep = std::abs(theta1 - theta0);
  if (is_circle(*this)) {
    const Vec2 d = p - center;
    const double r = d.norm();
    if (r == 0.0) return axes[0];
    if (sweep >= 2.0 * kPi) return std::abs(r - axes[0]);
    // Angle of p from the arc's start, measured in the arc's direction.
    double a = direction(*this) * (std::atan2(d[1], d[0]) - theta0);
    a = std::fmod(a, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    return a <= sweep ? std::abs(r - axes[0]) : ends;
  }
  // Non-circular: sample theta, then refine the best sample by golden section.
  const auto dist = [&](double t) { return (ellipse_at(*this, t) - p).norm(); };
  const double h = (theta1 - theta0) / kEllipseSamples;
  int best = 0;
  double best_d = dist(theta0);
  for (int q = 1; q <= kEllipseSamples; ++q) {
    const double dq = dist(theta0 + h * q);
    if (dq < best_d) best_d = dq, best = q;
  }
  double a = theta0 + h * std::max(0, best - 1),
         b = theta0 + h * std::min(kEllipseSamples, best + 1);
  constexpr double kInvPhi = 0.6180339887498949;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = dist(c), fd = dist(d);
  for (int k = 0; k < kGoldenSteps; ++k) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - kInvPhi * (b - a);
      fc = dist(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + kInvPhi * (b - a);
      fd = dist(d);
    }
  }
  return std::min({best_d, fc, fd, ends});
}

void GeometricPath::add(Segment segment) {
  if (segment.kind == Segment::Kind::ellipse && !is_circle(segment)) {
    const double h = (segment.theta1 - segment.theta0) / kTableIntervals;
    segment.table.assign(kTableIntervals + 1, 0.0);
    for (int k = 0; k < kTableIntervals; ++k) {
      const double a = segment.theta0 + h * k;
      segment.table[k + 1] = segment.table[k] + gauss_length(segment, a, a + h);
    }
    segment.length = segment.table.back();
  }
  if (starts_.empty()) starts_.push_back(0.0);
  starts_.push_back(starts_.back() + segment.length);
  segments_.push_back(std::move(segment));
}

namespace {

// A segment shorter than this fraction of its ends' coordinates is round-off of
// them: knots that close make the joint splines swing between them, and no
// refinement meets a tolerance there.
constexpr double kMinSegmentRatio = 1e-9;

void require_resolvable(const std::string& item, const Segment& s) {
  const double scale = std::max(s.from.cwiseAbs().maxCoeff(), s.to.cwiseAbs().maxCoeff());
  const double shortest = kMinSegmentRatio * scale;
  if (s.length >= shortest) return;
  throw InputError(item + " is " + num(s.length) + " m long (from y=" + num(s.from[0]) +
                   ", z=" + num(s.from[1]) + " to y=" + num(s.to[0]) + ", z=" + num(s.to[1]) +
                   "), shorter than " + num(shortest) + " m (" + num(kMinSegmentRatio) +
                   " of its coordinates): a degenerate segment; remove it or make it longer");
}

}  // namespace

namespace {

// Segment i of `path.segments`, from `current`, checked.
Segment segment_from_spec(const std::string& item, const Vec2& current, const SegmentSpec& spec) {
  Segment s;
  s.from = current;
  if (const auto* line = std::get_if<LineTo>(&spec)) {
    detail::require_finite(item + ".line.to[0]", line->to[0]);
    detail::require_finite(item + ".line.to[1]", line->to[1]);
    s.to = line->to;
    s.length = (s.to - s.from).norm();
    if (!(s.length > 0.0))
      throw InputError(item + ".line.to (y=" + num(s.to[0]) + ", z=" + num(s.to[1]) +
                       ") is the current point: the line has zero length");
  } else {
    const auto& arc = std::get<ArcAround>(spec);
    detail::require_finite(item + ".arc.center[0]", arc.center[0]);
    detail::require_finite(item + ".arc.center[1]", arc.center[1]);
    detail::require_finite(item + ".arc.sweep_deg", arc.sweep_deg);
    const double radius = (current - arc.center).norm();
    if (!(radius > 0.0))
      throw InputError(item + ".arc.center (y=" + num(arc.center[0]) + ", z=" + num(arc.center[1]) +
                       ") is the current point: the radius is 0");
    if (arc.sweep_deg == 0.0 || std::abs(arc.sweep_deg) > 360.0)
      throw InputError(item + ".arc.sweep_deg must be non-zero and at most 360 in magnitude, got " +
                       num(arc.sweep_deg));
    s.kind = Segment::Kind::ellipse;
    s.center = arc.center;
    s.axes = {radius, radius};
    s.theta0 = std::atan2(current[1] - arc.center[1], current[0] - arc.center[0]);
    s.theta1 = s.theta0 + arc.sweep_deg * kPi / 180.0;
    s.to = ellipse_at(s, s.theta1);
    s.length = radius * std::abs(s.theta1 - s.theta0);
  }
  require_resolvable(item, s);
  return s;
}

}  // namespace

GeometricPath GeometricPath::from_segments(const Vec2& start, const std::vector<SegmentSpec>& specs,
                                           const std::vector<CornerRule>& corners) {
  detail::require_finite("path.start[0]", start[0]);
  detail::require_finite("path.start[1]", start[1]);
  if (specs.empty()) throw InputError("path.segments: needs at least one segment");
  std::vector<Segment> sides;
  Vec2 current = start;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    sides.push_back(
        segment_from_spec("path.segments[" + std::to_string(i) + "]", current, specs[i]));
    current = sides.back().to;
  }
  return from_pieces(detail::blend_corners(std::move(sides), corners));
}

GeometricPath GeometricPath::from_pieces(std::vector<Segment> segments) {
  if (segments.empty()) throw InputError("path: needs at least one segment");
  GeometricPath path;
  path.knots_.push_back(segments.front().from);
  path.knot_sigma_.push_back(0.0);
  for (Segment& s : segments) {
    // Lines have their ends as knots, arcs one more per 90 degrees.
    const int pieces =
        s.kind == Segment::Kind::line
            ? 1
            : std::max(1, static_cast<int>(std::ceil(
                              std::abs(s.theta1 - s.theta0) / kInitialArcPiece - kPieceRounding)));
    const double base = path.length();
    for (int q = 1; q <= pieces; ++q) {
      const double u = s.length * q / pieces;
      path.knots_.push_back(q == pieces ? s.to : s.point(u));
      path.knot_sigma_.push_back(base + u);
    }
    path.add(std::move(s));
  }
  return path;
}

GeometricPath GeometricPath::from_arcs(const std::vector<EllipticalArc>& arcs) {
  GeometricPath path;
  path.knots_ = knots_from_arcs(arcs);  // validates the arcs
  path.knot_sigma_.push_back(0.0);
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    const auto& arc = arcs[a];
    if (arc.from_deg == arc.to_deg)
      throw InputError("path.arcs[" + std::to_string(a) +
                       "] has zero length: from_deg = to_deg = " + num(arc.from_deg));
    Segment s;
    s.kind = Segment::Kind::ellipse;
    s.center = arc.center;
    s.axes = arc.axes;
    s.theta0 = arc.from_deg * kPi / 180.0;
    s.theta1 = arc.to_deg * kPi / 180.0;
    s.from = ellipse_at(s, s.theta0);
    s.to = ellipse_at(s, s.theta1);
    s.length = s.axes[0] * std::abs(s.theta1 - s.theta0);  // circles; add() sets the others
    const double base = path.length();
    path.add(s);
    const Segment& added = path.segments_.back();
    require_resolvable("path.arcs[" + std::to_string(a) + "]", added);
    for (int k = 1; k <= arc.intervals; ++k) {
      const double theta = added.theta0 + (added.theta1 - added.theta0) * k / arc.intervals;
      path.knot_sigma_.push_back(k == arc.intervals ? path.length()
                                                    : base + added.length_to(theta));
    }
  }
  return path;
}

void GeometricPath::set_knots(std::vector<Vec2> knots, std::vector<double> arc_lengths) {
  if (knots.size() != arc_lengths.size())
    throw InputError("geometric path: " + std::to_string(knots.size()) + " knots for " +
                     std::to_string(arc_lengths.size()) + " arc lengths");
  knots_ = std::move(knots);
  knot_sigma_ = std::move(arc_lengths);
}

std::size_t GeometricPath::segment_at(double sigma) const {
  const auto it = std::upper_bound(starts_.begin() + 1, starts_.end() - 1, sigma);
  return static_cast<std::size_t>(it - (starts_.begin() + 1));
}

Vec2 GeometricPath::point(double sigma) const {
  const double sc = std::clamp(sigma, 0.0, length());
  const std::size_t k = segment_at(sc);
  return segments_[k].point(sc - starts_[k]);
}

double GeometricPath::distance(const Vec2& p) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& s : segments_) d = std::min(d, s.distance(p));
  return d;
}

std::vector<double> GeometricPath::corners() const {
  std::vector<double> out;
  for (std::size_t k = 1; k < segments_.size(); ++k) {
    const Vec2 a = segments_[k - 1].tangent(segments_[k - 1].length);
    const Vec2 b = segments_[k].tangent(0.0);
    const double turn = std::atan2(a[0] * b[1] - a[1] * b[0], a.dot(b));
    if (std::abs(turn) > kCornerAngle) out.push_back(starts_[k]);
  }
  return out;
}

GeometricPath GeometricPath::between(double from, double to) const {
  // Segment ends and knots computed as sums of lengths may differ in the last bits.
  constexpr double kSameArcLength = 1e-12;  // relative to the path length
  const double eps = kSameArcLength * std::max(1.0, length());
  GeometricPath out;
  for (std::size_t k = 0; k < segments_.size(); ++k)
    if (starts_[k] >= from - eps && starts_[k + 1] <= to + eps) out.add(segments_[k]);
  for (std::size_t i = 0; i < knots_.size(); ++i)
    if (knot_sigma_[i] >= from - eps && knot_sigma_[i] <= to + eps) {
      out.knots_.push_back(knots_[i]);
      out.knot_sigma_.push_back(std::clamp(knot_sigma_[i] - from, 0.0, out.length()));
    }
  return out;
}

namespace detail {

double max_chord_deviation(const Result& result) {
  const auto& knots = result.problem.knots;
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    // One chord at a time: the distance to the whole polyline would cost O(N) a
    // sample. A chord too short to resolve (round-off of its knots) is skipped.
    try {
      const auto chord = GeometricPath::from_segments(knots[i], {LineTo{knots[i + 1]}});
      worst = std::max(worst, interval_deviation(result, chord, i));
    } catch (const InputError&) {
      continue;
    }
  }
  return worst;
}

}  // namespace detail

}  // namespace twolink
