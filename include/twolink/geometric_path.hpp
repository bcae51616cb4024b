// Geometric paths of the tip, known exactly: lines, circular arcs and elliptical
// arcs joined end to end. A path knows its length, the point at any arc length,
// the distance of any point to it, its corners, and where its initial knots lie.
// The planner places knots along it and refines them until the planned tip path
// stays within a tolerance of it (path_refinement).
#pragma once

#include <twolink/path.hpp>
#include <twolink/types.hpp>

#include <variant>
#include <vector>

namespace twolink {

/// `line: {to: [y, z]}`: a straight line from the current point.
struct LineTo {
  Vec2 to{0.0, 0.0};  // [m]
};
/// `arc: {center: [y, z], sweep_deg: d}`: a circular arc about `center` from the
/// current point (the radius is the distance to it); d > 0 counter-clockwise in y-z.
struct ArcAround {
  Vec2 center{0.0, 0.0};   // [m]
  double sweep_deg = 0.0;  // [deg]
};
using SegmentSpec = std::variant<LineTo, ArcAround>;

/// What the path does at one corner (a join where the tangent turns by more than
/// kCornerAngle): `path.corner: stop` or `{blend: R}`, or a segment's own `corner:`.
struct CornerRule {
  /// [m] 0: the corner stays (the tip stops there). R > 0: the corner is replaced by
  /// the circular fillet tangent to both sides whose tangent points lie at most R
  /// from the corner point (the fillet stays within R of it too).
  double blend = 0.0;
};

/// One piece of a geometric path: a line, or an arc of the ellipse
/// y = yc + a cos(theta), z = zc + b sin(theta) (a circle when a = b) with theta
/// running from theta0 to theta1 (either direction).
struct Segment {
  enum class Kind { line, ellipse };
  Kind kind = Kind::line;
  Vec2 from{0.0, 0.0}, to{0.0, 0.0};      // [m] ends (both kinds)
  Vec2 center{0.0, 0.0}, axes{0.0, 0.0};  // ellipse only [m]
  double theta0 = 0.0, theta1 = 0.0;      // ellipse only [rad]
  double length = 0.0;                    // [m]

  /// The point at arc length u in [0, length] from `from`.
  Vec2 point(double u) const;
  /// Unit tangent at arc length u, in the direction of travel.
  Vec2 tangent(double u) const;
  /// Arc length from `from` to the parameter theta (ellipse only).
  double length_to(double theta) const;
  /// Distance of p to the segment [m].
  double distance(const Vec2& p) const;

  // Internal: cumulative arc length of an ellipse that is not a circle, at
  // evenly spaced theta (inverted by Newton steps).
  std::vector<double> table;
  double theta_at(double u) const;
};

class GeometricPath {
 public:
  GeometricPath() = default;
  /// The path of `path.segments` from `start`. Its initial knots: every segment's
  /// ends, and each arc split into pieces of at most 90 degrees. Throws
  /// InputError naming the segment on a zero length, a zero radius or sweep, or
  /// non-finite values.
  ///
  /// `corners`: empty (every corner stays), or one rule per join, corners[i] for
  /// the join of segment i and i + 1. A blended corner becomes a circular arc
  /// segment between the trimmed sides; tangent joins ignore their rule. Throws
  /// InputError naming the corner and R when a blend is negative or not finite,
  /// at a corner that turns back on itself, or larger than its segments allow.
  static GeometricPath from_segments(const Vec2& start, const std::vector<SegmentSpec>& specs,
                                     const std::vector<CornerRule>& corners = {});
  /// The path of segments already joined end to end (each starting where the
  /// previous one ends, corners already blended), e.g. two paths' segments joined
  /// by blend_join. Its initial knots: as from_segments.
  static GeometricPath from_pieces(std::vector<Segment> segments);
  /// The path of `path.arcs`; its initial knots are exactly knots_from_arcs(arcs).
  static GeometricPath from_arcs(const std::vector<EllipticalArc>& arcs);

  double length() const { return starts_.empty() ? 0.0 : starts_.back(); }  // [m]
  /// The point at arc length sigma in [0, length()] (clamped).
  Vec2 point(double sigma) const;
  /// Distance of p to the whole path [m].
  double distance(const Vec2& p) const;
  /// Arc length of each corner: a segment end where the tangent turns by more
  /// than kCornerAngle.
  std::vector<double> corners() const;
  /// The segments from arc length `from` to `to` (both segment ends, e.g. corners)
  /// as a path of their own from arc length 0, with the knots that lie on them.
  GeometricPath between(double from, double to) const;

  const std::vector<Segment>& segments() const { return segments_; }
  /// The initial knots and their arc lengths (same size, increasing arc length).
  const std::vector<Vec2>& knots() const { return knots_; }
  const std::vector<double>& knot_arc_lengths() const { return knot_sigma_; }
  /// Replaces the knots (the planner's refinement): points on the path and
  /// their arc lengths, same size, arc lengths increasing.
  void set_knots(std::vector<Vec2> knots, std::vector<double> arc_lengths);

 private:
  std::size_t segment_at(double sigma) const;
  void add(Segment segment);

  std::vector<Segment> segments_;
  std::vector<double> starts_;  // arc length at each segment start, then the total
  std::vector<Vec2> knots_;
  std::vector<double> knot_sigma_;
};

/// Tangent turns at a segment end below this angle are round-off, not corners.
inline constexpr double kCornerAngle = 1e-6;  // [rad]

}  // namespace twolink
