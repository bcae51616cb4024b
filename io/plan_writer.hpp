// A plan folder: summary.json, trajectory.csv, knots.csv, iterations.csv.
// Every number is written in the shortest form that reads back exactly.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/plan.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace twolink::io {

inline constexpr const char* kTrajectoryHeader =
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,y,z,speed,profile_speed,tau1,tau2";
inline constexpr const char* kKnotsHeader =
    "knot,t,y,z,phi1,phi2,dphi1,dphi2,speed,profile_speed,error";
inline constexpr const char* kIterationsHeader = "iteration,tf,error_norm,lambda_norm";
inline constexpr const char* kWaypointsHeader = "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2";

/// The summary of a plan as JSON text (the content of summary.json).
std::string summary_json(const Plan& plan, const std::vector<Sample>& samples, double rate);

/// Writes the four files of a plan into `dir` (which must exist).
void write_plan_files(const std::filesystem::path& dir, const Plan& plan,
                      const std::vector<Sample>& samples, double rate);

/// The summary of a time-optimal plan (method: optimal).
std::string summary_json(const OptimalPlan& plan, double rate, std::size_t sample_count);

/// Writes the files of a time-optimal plan into `dir`: the four files of the paper
/// method (iterations.csv holds its header only) plus waypoints.csv.
void write_plan_files(const std::filesystem::path& dir, const OptimalPlan& plan,
                      const std::vector<Sample>& samples, double rate);

}  // namespace twolink::io
