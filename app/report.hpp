// Human-readable summaries printed by the CLI.
#pragma once

#include <twolink/plan.hpp>

#include <cstdio>
#include <vector>

namespace twolink::app {

/// tf before and after, lambda, iterations, error norm, peaks against limits.
void print_plan_summary(std::FILE* out, const Plan& plan, const std::vector<Sample>& samples);

/// The paper's reported figures beside twolink's for one example plan.
void print_paper_comparison(std::FILE* out, int knot_count, const Plan& plan);

}  // namespace twolink::app
