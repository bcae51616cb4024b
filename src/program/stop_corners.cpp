#include "program/stop_corners.hpp"

#include "check.hpp"

#include <algorithm>
#include <string>

namespace twolink::detail {

namespace {

// Knot arc lengths are sums of segment lengths: a corner's may differ in the last bits.
constexpr double kSameArcLength = 1e-12;  // relative to the path length

std::string point_text(const Vec2& p) { return "(y=" + num(p[0]) + ", z=" + num(p[1]) + ")"; }

// The whole's profile speed at arc length a, linear in arc length between its
// breakpoints (the speed a part without breakpoints of its own is given).
double speed_at(const Problem& whole, const std::vector<double>& sigma, double a) {
  const auto& bps = whole.profile->breakpoints;
  for (std::size_t b = 1; b < bps.size(); ++b) {
    const double s0 = sigma[static_cast<std::size_t>(bps[b - 1].knot - 1)];
    const double s1 = sigma[static_cast<std::size_t>(bps[b].knot - 1)];
    if (a > s1 && b + 1 < bps.size()) continue;
    const double r = s1 > s0 ? std::clamp((a - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
    return bps[b - 1].speed + r * (bps[b].speed - bps[b - 1].speed);
  }
  return bps.back().speed;
}

// The part's profile: rest (speed 0) at its first and last knot, and the whole's
// breakpoints on knots strictly inside it, in its own knot numbers. A part with
// none gets one at its middle knot (inserted where it has no interior knot) with
// the whole's speed there, interpolated in arc length.
SpeedProfile part_profile(const Problem& whole, const std::vector<double>& sigma, double from,
                          const GeometricPath& piece, std::vector<Vec2>& knots,
                          std::vector<double>& arc) {
  const double eps = kSameArcLength * std::max(1.0, sigma.back());
  const double to = from + piece.length();
  SpeedProfile out;
  out.breakpoints.push_back({1, 0.0});
  for (const ProfileBreakpoint& bp : whole.profile->breakpoints) {
    const double a = sigma[static_cast<std::size_t>(bp.knot - 1)];
    if (!(a > from + eps && a < to - eps)) continue;
    const auto it = std::lower_bound(arc.begin(), arc.end(), a - from - eps);
    out.breakpoints.push_back({static_cast<int>(it - arc.begin()) + 1, bp.speed});
  }
  if (out.breakpoints.size() == 1) {
    const double middle = 0.5 * piece.length();
    if (knots.size() == 2) {
      knots.insert(knots.begin() + 1, piece.point(middle));
      arc.insert(arc.begin() + 1, middle);
    }
    std::size_t k = 1;
    for (std::size_t i = 2; i + 1 < arc.size(); ++i)
      if (std::abs(arc[i] - middle) < std::abs(arc[k] - middle)) k = i;
    const double speed = speed_at(whole, sigma, from + arc[k]);
    if (!(speed > 0.0))
      throw InputError("speed_profile: the profile is 0 m/s between the stop corners at " +
                       point_text(piece.point(0.0)) + " and " + point_text(piece.point(to - from)) +
                       ": give that stretch a breakpoint with a speed");
    out.breakpoints.push_back({static_cast<int>(k) + 1, speed});
  }
  out.breakpoints.push_back({static_cast<int>(knots.size()), 0.0});
  return out;
}

}  // namespace

std::vector<Problem> split_at_stop_corners(const Problem& problem) {
  if (!problem.geometry) return {};
  const GeometricPath& g = *problem.geometry;
  const std::vector<double> corners = g.corners();
  if (corners.empty()) return {};
  std::vector<double> ends{0.0};
  ends.insert(ends.end(), corners.begin(), corners.end());
  ends.push_back(g.length());
  const std::vector<double>& sigma = g.knot_arc_lengths();
  std::vector<Problem> parts;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    Problem part = problem;
    GeometricPath piece = g.between(ends[k], ends[k + 1]);
    // The corners are knots of every path built from segments or arcs; a path
    // given other knots gets them here.
    std::vector<Vec2> knots = piece.knots();
    std::vector<double> arc = piece.knot_arc_lengths();
    // Arc lengths summed in another order may miss the part's ends by round-off:
    // such a knot is the end, not a second knot beside it.
    const double eps = kSameArcLength * std::max(1.0, g.length());
    if (!arc.empty() && arc.front() <= eps) arc.front() = 0.0;
    if (!arc.empty() && arc.back() >= piece.length() - eps) arc.back() = piece.length();
    if (arc.empty() || arc.front() > 0.0) {
      knots.insert(knots.begin(), piece.point(0.0));
      arc.insert(arc.begin(), 0.0);
    }
    if (arc.back() < piece.length()) {
      knots.push_back(piece.point(piece.length()));
      arc.push_back(piece.length());
    }
    part.arc_length_profile.reset();
    if (problem.profile) part.profile = part_profile(problem, sigma, ends[k], piece, knots, arc);
    piece.set_knots(knots, arc);
    part.knots = std::move(knots);
    part.geometry = std::move(piece);
    // A moving start or end belongs to the whole path: the parts meet at rest.
    if (k > 0) {
      part.start_speed = 0.0;
      part.start_acceleration.reset();
      part.start_state.reset();
    }
    if (k + 2 < ends.size()) {
      part.end_speed = 0.0;
      part.end_acceleration.reset();
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace twolink::detail
