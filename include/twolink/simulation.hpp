// Executing a plan on an arm: the forward dynamics M(phi) phi'' = tau - Q(phi, phi')
// of the real arm under a joint controller (PD on the tracking error plus the
// planned arm's inverse dynamics as feed-forward), at a controller rate with
// zero-order hold or continuous, torques saturated at the limits, positions
// quantised by an encoder; integrated by Boost.Odeint (Dormand-Prince 5(4),
// adaptive, error-controlled). The plant, the controller and the integrator are
// apart: the reference is any function of time.
#pragma once

#include <twolink/arm.hpp>
#include <twolink/result.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace twolink {

/// The motion to follow: the joint state at time t [s] (model frame).
using Reference = std::function<JointState(double t)>;

struct ControllerGains {
  Vec2 kp = Vec2::Zero();  // [N m / rad]
  Vec2 kd = Vec2::Zero();  // [N m s / rad]
};

/// Critically damped PD gains of bandwidth w [rad/s] for each joint on its own:
/// kp = m w^2, kd = 2 m w with m the diagonal of the mass matrix at phi.
ControllerGains critically_damped_gains(const ArmParams& arm, const Vec2& phi, double bandwidth);

struct SimulationOptions {
  ArmParams real_arm;                // the arm that moves
  ArmParams planned_arm;             // the arm of the feed-forward (the plan's)
  double duration = 0.0;             // [s] simulated from 0 to this
  double rate = 1000.0;              // [Hz] controller rate, zero-order hold; 0: continuous
  ControllerGains gains;             // PD on plan - measured
  bool feedforward = true;           // inverse dynamics of planned_arm along the reference
  double encoder_resolution = 0.0;   // [rad] position quantisation (0: none)
  std::optional<Vec2> torque_limit;  // [N m] commanded torques saturate here
  /// Samples written: every controller cycle; continuous: at this rate [Hz].
  double continuous_output_rate = 1000.0;
  double tolerance = 1e-11;  // absolute and relative error per step of the integrator
  /// The start state; nullopt: the reference's at t = 0.
  std::optional<JointState> initial_state;
};

struct SimulationSample {
  double t = 0.0;                   // [s]
  Vec2 phi = Vec2::Zero();          // [rad] executed
  Vec2 dphi = Vec2::Zero();         // [rad/s]
  Vec2 tau_cmd = Vec2::Zero();      // [N m] commanded by the controller
  Vec2 tau_applied = Vec2::Zero();  // [N m] after saturation
  Vec2 tip = Vec2::Zero();          // (y, z) [m] executed
  double tip_error = 0.0;           // [m] from the planned tip at the same time
  double path_distance = 0.0;       // [m] from the planned tip path (nearest point)
  Vec2 error = Vec2::Zero();        // [rad] plan - executed
  bool saturated = false;           // a commanded torque beyond its limit
};

struct SimulationResult {
  std::vector<SimulationSample> samples;
  double max_tip_error = 0.0;           // [m] same-time distance from the planned tip
  double max_path_distance = 0.0;       // [m] distance from the planned tip path
  Vec2 max_joint_error = Vec2::Zero();  // [rad] max |plan - executed| per joint
  std::size_t saturated_cycles = 0;     // cycles (continuous: samples) with a saturated torque
  std::size_t cycles = 0;               // controller cycles (continuous: samples)
  Vec2 final_error = Vec2::Zero();      // [rad] plan - executed at the end
  double final_tip_error = 0.0;         // [m] at the end
};

/// Simulates the real arm following `reference`. Throws InputError for invalid
/// options (naming them) and std::runtime_error when the integrator cannot keep
/// its tolerance (a step below round-off, e.g. a diverging arm).
SimulationResult simulate(const Reference& reference, const SimulationOptions& options);

/// The reference of a result: its state at t (the end held at rest after it).
Reference reference_of(const Result& result);

}  // namespace twolink
