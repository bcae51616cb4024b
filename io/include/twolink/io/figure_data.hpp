// What `twolink plot DIR` needs beyond the plan's own outputs, so any plan
// folder can be drawn from its files alone: plan.json holds the arm, elbow,
// limits, rate, the durations, the knot times, the profile's breakpoints with
// their times, and the method's stages (null where it has none; the paper's
// method adds initial_trajectory.csv and iteration_knots.csv as report tables).
#pragma once

#include <twolink/report.hpp>
#include <twolink/result.hpp>

#include <string>

namespace twolink::io {

/// The content of plan.json.
std::string plan_json(const Result& result, double rate);
/// The same with the method's report made already.
std::string plan_json(const Result& result, const MethodReport& report, double rate);

}  // namespace twolink::io
