// The paper's method, step by step (docs/method.md sections 1-5): inverse
// kinematics, clamped joint splines on evenly spaced knot times, one linear time
// scaling factor, the iterative speed fit. What it computed beyond the common
// result is kept in PaperDetails.
#pragma once

#include <twolink/options.hpp>
#include <twolink/problem.hpp>
#include <twolink/scaling.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/trajectory.hpp>

#include <optional>

namespace twolink {

/// Peak joint rates of one trajectory, over the continuous spline.
struct TrajectoryPeaks {
  double tf = 0.0;                       // [s]
  Vec2 max_velocity = Vec2::Zero();      // [rad/s]   max |phi_j'|
  Vec2 max_acceleration = Vec2::Zero();  // [rad/s^2] max |phi_j''|
};

/// Every intermediate result of the paper's method.
struct PaperDetails {
  PaperOptions options;
  double initial_tf = 0.0;  // [s] options.tf, or the auto choice

  JointTrajectory initial;  // evenly spaced knot times over initial_tf
  TrajectoryPeaks initial_peaks;

  LinearScaling linear;
  JointTrajectory scaled;  // initial knot times times lambda

  std::optional<SpeedFitResult> speed_fit;  // present iff the problem has a profile

  /// The selected iteration (or `scaled` without a profile), before any rescale.
  JointTrajectory fitted;
  TrajectoryPeaks fitted_peaks;
  /// The factor (> 1) of the final linear rescale that restored the limits the
  /// speed fit broke; 1 when none was needed or options.enforce_limits is false.
  double limit_rescale = 1.0;

  JointTrajectory final;  // the motion: `fitted`, rescaled by limit_rescale
  TrajectoryPeaks final_peaks;
};

}  // namespace twolink
