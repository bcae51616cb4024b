// The files a plan folder holds for its figures (issue 3), beside the four of
// plan_writer.hpp, so `twolink plot DIR` can draw any plan folder from its files
// alone:
//   initial_trajectory.csv  the initial trajectory (evenly spaced knot times over
//                           the configured tf), sampled like trajectory.csv
//   iteration_knots.csv     every speed-fit iteration's knot times and knot tip
//                           speeds (header only when the plan has no profile)
//   plan.json               arm, elbow, limits, rate, the three durations, the
//                           initial knot times, the profile's breakpoints with
//                           their knot times, the selected iteration
// Every number is written in the shortest form that reads back exactly.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/plan.hpp>

#include <filesystem>
#include <string>

namespace twolink::io {

inline constexpr const char* kInitialTrajectoryHeader =
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,y,z,speed,tau1,tau2";
inline constexpr const char* kIterationKnotsHeader =
    "iteration,knot,t,speed,profile_speed,error";

/// Version of plan.json's layout ("figure_data_version").
inline constexpr int kFigureDataVersion = 1;

/// The content of plan.json.
std::string plan_json(const Plan& plan, double rate);

/// Writes initial_trajectory.csv (sampled at `rate` [Hz]), iteration_knots.csv and
/// plan.json into `dir` (which must exist).
void write_figure_data(const std::filesystem::path& dir, const Plan& plan, double rate);

/// The same for a time-optimal plan: its "initial" trajectory is the paper's
/// (evenly spaced knot times over input.tf), drawn for comparison; it has no
/// speed-fit iterations (iteration_knots.csv holds its header only).
std::string plan_json(const OptimalPlan& plan, double rate);
void write_figure_data(const std::filesystem::path& dir, const OptimalPlan& plan, double rate);

}  // namespace twolink::io
