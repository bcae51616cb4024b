// The CLI's lines about the real arm: the ROS points written.
#pragma once

#include <twolink/io/joint_trajectory.hpp>

#include <cstdio>

namespace twolink::app {

/// "ros: N points (bound ...; M added to hold the plan)" when a bound was set or
/// points were added; nothing otherwise.
void print_ros_points(std::FILE* out, const io::SelectedPoints& points,
                      const io::PointBound& bound);

}  // namespace twolink::app
