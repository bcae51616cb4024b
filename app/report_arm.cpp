#include "report_arm.hpp"

#include <fmt/format.h>

namespace twolink::app {

void print_ros_points(std::FILE* out, const io::SelectedPoints& points,
                      const io::PointBound& bound) {
  if (!bound.max_points && !bound.rate) return;
  const std::string what = bound.max_points ? fmt::format("max_points {}", *bound.max_points)
                                            : fmt::format("rate {} Hz", *bound.rate);
  fmt::print(out, "  ros: {} points ({})", points.points.size(), what);
  if (points.added > 0)
    fmt::print(out, "; {} added beyond the bound so that the controller's quintic holds the plan",
               points.added);
  fmt::print(out, "\n");
  if (!points.holds)
    fmt::print(out,
               "  ros: warning: an interval of the points could not be made to hold the plan\n");
}

}  // namespace twolink::app
