// The YAML configuration of `twolink plan`: the problem, the method and its
// options, and the output options. Strict: unknown keys, wrong types and wrong
// vector sizes are errors that name the key (and the line).
#pragma once

#include <twolink/io/joint_trajectory.hpp>

#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/program.hpp>

#include <array>
#include <string>
#include <vector>

namespace twolink::io {

struct OutputOptions {
  double rate = 100.0;  // [Hz] sampling rate of trajectory.csv
};

/// What reading the path noticed, for the report: nothing of it changes the plan.
struct PathNotes {
  std::string source;                       // the points file read (empty: none)
  std::size_t repeated_points_dropped = 0;  // consecutive repeats in that file
  /// One line each, without the "warning: " prefix (e.g. knots that turn sharply).
  std::vector<std::string> warnings;
};

struct Config {
  /// The arm keys default to the paper's arm (paper_arm()); limits and path are
  /// required.
  Problem problem;
  /// `moves:` instead of `path:`: the work cycle, and `problem` is its first move.
  /// Empty for a configuration with `path:`.
  Program program;
  MethodOptions method;
  OutputOptions output;
  /// Joint names of the ROS JointTrajectory output (key `joints: [shoulder, elbow]`,
  /// or `joints: [{name: shoulder, offset: 1.5708, direction: -1}, ...]`).
  std::array<std::string, 2> joints{"joint1", "joint2"};
  /// The real arm's joint q_j = joint_direction_j * phi_j + joint_offset_j, in the ROS
  /// files and waypoints.csv (every other output is in the model's frame).
  Vec2 joint_offset = Vec2::Zero();     // [rad]
  Vec2 joint_direction = Vec2::Ones();  // +1 or -1
  /// `ros: {max_points: N}` or `ros: {rate: HZ}`: the points written (at most one).
  PointBound ros;
  /// Points dropped and warnings from reading `path`.
  PathNotes path_notes;

  /// The ROS output this configuration asks for.
  RosOutput ros_output() const { return {{joints, joint_offset, joint_direction}, ros}; }
};

/// Overrides applied after reading, before any check: each "KEY=VALUE" with KEY
/// a dotted path such as `arm.mb` or `limits.velocity` and VALUE YAML text
/// (`0.5`, `[1, 2]`, `{to: [0, 1]}`). Missing mappings on the way are created.
using Overrides = std::vector<std::string>;

/// Parses a configuration file; "-" reads standard input. Relative
/// `path.knots_file` entries are resolved against the file's folder (the current
/// folder for standard input). Throws InputError.
Config load_config_file(const std::string& file, const Overrides& overrides = {});

/// Parses configuration text; `source` names it in messages, `base_dir` resolves
/// relative knot files. Throws InputError.
Config parse_config(const std::string& text, const std::string& source,
                    const std::string& base_dir = ".", const Overrides& overrides = {});

}  // namespace twolink::io
