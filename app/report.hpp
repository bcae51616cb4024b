// Human-readable summaries printed by the CLI.
#pragma once

#include <twolink/optimal.hpp>
#include <twolink/plan.hpp>

#include <cstdio>
#include <vector>

namespace twolink::app {

/// tf before and after, lambda, iterations, error norm, peaks against limits.
void print_plan_summary(std::FILE* out, const Plan& plan, const std::vector<Sample>& samples);

/// Duration, peaks against limits, profile tracking of a time-optimal plan.
void print_plan_summary(std::FILE* out, const OptimalPlan& plan);

/// `paper` and `optimal` side by side on the paper example and on path H.
void print_method_comparisons(std::FILE* out);

/// The paper's reported figures beside twolink's for one example plan.
void print_paper_comparison(std::FILE* out, int knot_count, const Plan& plan);

}  // namespace twolink::app
