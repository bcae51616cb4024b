#include "program/stop_corners.hpp"

#include "check.hpp"

#include <algorithm>
#include <string>

namespace twolink::detail {

namespace {

// Knot arc lengths are sums of segment lengths: a corner's may differ in the last bits.
constexpr double kSameArcLength = 1e-12;  // relative to the path length

std::string point_text(const Vec2& p) { return "(y=" + num(p[0]) + ", z=" + num(p[1]) + ")"; }

// The part's profile: the whole's breakpoints on knots strictly inside it, in
// its own knot numbers, and rest (speed 0) at its first and last knot.
SpeedProfile part_profile(const Problem& whole, const std::vector<double>& sigma, double from,
                          double to, std::size_t first_knot, std::size_t knot_count,
                          const GeometricPath& g) {
  SpeedProfile out;
  out.breakpoints.push_back({1, 0.0});
  for (const ProfileBreakpoint& bp : whole.profile->breakpoints) {
    const auto k = static_cast<std::size_t>(bp.knot - 1);
    const double eps = kSameArcLength * std::max(1.0, g.length());
    if (!(sigma[k] > from + eps && sigma[k] < to - eps)) continue;
    out.breakpoints.push_back({static_cast<int>(k - first_knot) + 1, bp.speed});
  }
  if (out.breakpoints.size() == 1)
    throw InputError("speed_profile: no breakpoint between the stop corners at " +
                     point_text(g.point(from)) + " and " + point_text(g.point(to)) +
                     ": the tip rests at every corner, so each stretch between two needs a "
                     "breakpoint of its own; add one, or blend the corner");
  out.breakpoints.push_back({static_cast<int>(knot_count), 0.0});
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
  std::size_t first_knot = 0;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    Problem part = problem;
    GeometricPath piece = g.between(ends[k], ends[k + 1]);
    // The corners are knots of every path built from segments or arcs; a path
    // given other knots gets them here.
    std::vector<Vec2> knots = piece.knots();
    std::vector<double> arc = piece.knot_arc_lengths();
    if (arc.empty() || arc.front() > 0.0) {
      knots.insert(knots.begin(), piece.point(0.0));
      arc.insert(arc.begin(), 0.0);
    }
    if (arc.back() < piece.length()) {
      knots.push_back(piece.point(piece.length()));
      arc.push_back(piece.length());
    }
    piece.set_knots(knots, arc);
    part.knots = std::move(knots);
    part.geometry = std::move(piece);
    part.arc_length_profile.reset();
    if (problem.profile) {
      // The whole's knot at the start of the part: the first at or after its start.
      const double eps = kSameArcLength * std::max(1.0, g.length());
      while (first_knot < sigma.size() && sigma[first_knot] < ends[k] - eps) ++first_knot;
      part.profile =
          part_profile(problem, sigma, ends[k], ends[k + 1], first_knot, part.knots.size(), g);
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace twolink::detail
