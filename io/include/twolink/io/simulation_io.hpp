// The tracking simulation of a plan as the CLI and Python run it: the `simulate:`
// keys, and its outputs simulation.csv, simulation.json and figures.
//
//   simulate:
//     arm: {mb: 3.0}            # the real arm, overriding the planned one (default: the same)
//     rate: 1000                # [Hz] controller rate, zero-order hold (0: continuous)
//     bandwidth: 30             # [rad/s] PD gains, critically damped (or kp: [..], kd: [..])
//     feedforward: true         # inverse dynamics of the planned arm along the plan
//     encoder_resolution: 0     # [rad] position quantisation (0: none)
#pragma once

#include <twolink/io/config.hpp>
#include <twolink/io/figures.hpp>

#include <twolink/simulation.hpp>

#include <filesystem>
#include <string>

namespace twolink::io {

inline constexpr std::string_view kSimulationCsvHeader =
    "t,phi1,phi2,dphi1,dphi2,tau1_cmd,tau2_cmd,tau1_applied,tau2_applied,y,z,path_distance,e1,e2";

/// The simulation options for a plan of `planned_arm` over `duration`, starting at
/// `start` (the gains of `bandwidth` use its mass matrix), torques saturated at
/// `torque_limit`, from `KEY=VALUE` assignments of the `simulate:` keys (KEY with or
/// without the `simulate.` prefix). Throws InputError naming the key.
SimulationOptions simulation_options(const ArmParams& planned_arm,
                                     const std::optional<Vec2>& torque_limit, double duration,
                                     const Vec2& start, const Overrides& assignments);

std::string simulation_csv(const SimulationResult& result);
/// Maximum tip distance from the path and from the plan, joint errors, saturated
/// cycles, the error at the end, and the options simulated.
std::string simulation_json(const SimulationResult& result, const SimulationOptions& options);

/// Figures into `figures_dir` (created): simulation_path (planned and executed tip),
/// simulation_errors (joint tracking errors, tip distance), simulation_torques
/// (commanded and applied, with the limits). `planned_tip` at each sample's time.
PlotResult plot_simulation(const std::filesystem::path& figures_dir, const SimulationResult& result,
                           const std::vector<Vec2>& planned_tip, const SimulationOptions& options);

}  // namespace twolink::io
