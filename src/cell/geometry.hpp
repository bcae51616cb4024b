// Internal: the Boost.Geometry types of the cell's distances and checks, kept
// out of the public header (the core library's users need no Boost).
#pragma once

#include <twolink/cell.hpp>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

namespace twolink::cell {

using BgPoint = boost::geometry::model::d2::point_xy<double>;
using BgSegment = boost::geometry::model::segment<BgPoint>;
using BgPolygon = boost::geometry::model::polygon<BgPoint>;  // clockwise, closed

/// The polygon moved by `offset`, closed and turned clockwise as
/// Boost.Geometry's default polygon expects (the input may turn either way).
inline BgPolygon to_polygon(const PolygonShape& points, const Vec2& offset) {
  BgPolygon polygon;
  auto& ring = polygon.outer();
  ring.reserve(points.size() + 1);
  for (const Vec2& p : points) ring.emplace_back(p[0] + offset[0], p[1] + offset[1]);
  boost::geometry::correct(polygon);
  return polygon;
}

}  // namespace twolink::cell
