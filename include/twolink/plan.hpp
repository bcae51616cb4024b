// The whole pipeline in one call: inverse kinematics, joint splines, linear time
// scaling, speed fit, and the joint torques of the result.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/limits.hpp>
#include <twolink/profile.hpp>
#include <twolink/scaling.hpp>
#include <twolink/speed_fit.hpp>
#include <twolink/trajectory.hpp>

#include <numbers>
#include <optional>
#include <vector>

namespace twolink {

/// Everything a plan needs. Defaults: the paper's arm, tf = 8 pi, tight scaling.
struct PlanInput {
  ArmParams arm;
  Elbow elbow = Elbow::positive;
  std::vector<Vec2> knots;  // tip positions (y, z) [m], at least 2
  double tf = 8.0 * std::numbers::pi;  // [s] initial duration, before scaling
  JointLimits limits;
  LinearScalingVariant linear_scaling = LinearScalingVariant::tight;
  std::optional<SpeedProfile> profile;  // none: stop after linear scaling
  SpeedFitOptions speed_fit;
};

/// Throws InputError naming the first invalid item.
void validate(const PlanInput& input);

/// Peak joint rates of one trajectory, over the continuous spline.
struct TrajectoryPeaks {
  double tf = 0.0;          // [s]
  Vec2 max_velocity;        // [rad/s]   max |phi_j'|
  Vec2 max_acceleration;    // [rad/s^2] max |phi_j''|
};

/// A plan and every intermediate result.
struct Plan {
  PlanInput input;
  std::vector<Vec2> knot_angles;  // IK of the knots [rad], unwrapped

  JointTrajectory initial;  // evenly spaced knot times over input.tf
  TrajectoryPeaks initial_peaks;

  LinearScaling linear;
  JointTrajectory scaled;  // initial knot times times lambda

  std::optional<SpeedFitResult> speed_fit;  // present iff input.profile is

  JointTrajectory final;  // the selected iteration, or `scaled` without a profile
  TrajectoryPeaks final_peaks;
  std::optional<KnotSpeedError> final_speed_error;  // present iff input.profile is
  bool limits_ok = false;  // final peaks within the limits (relative slack kLimitCheckTolerance)
};

/// Runs the pipeline. Throws InputError on invalid input.
Plan plan_trajectory(const PlanInput& input);

/// One controller-rate sample of a plan's final trajectory.
struct Sample {
  double t;             // [s]
  Vec2 phi;             // [rad]
  Vec2 dphi;            // [rad/s]
  Vec2 ddphi;           // [rad/s^2]
  Vec2 tip;             // (y, z) [m]
  double speed;         // tip speed [m/s]
  std::optional<double> profile_speed;  // [m/s], when the plan has a profile
  Vec2 tau;             // joint torques [N m]
};

/// Samples at t = 0, 1/rate, 2/rate, ... and always at t = tf. rate > 0 [Hz].
std::vector<Sample> sample(const Plan& plan, double rate);

/// Sample times of sample(): k / rate below tf, then tf itself.
std::vector<double> sample_times(double tf, double rate);

/// max |tau_j| over the samples [N m].
Vec2 max_abs_torque(const std::vector<Sample>& samples);

}  // namespace twolink
