// The timed loop of every benchmark: one problem planned again and again through
// a reused Planner, as a controller would, with the duration and whether the
// limits hold as counters. A problem that yields no plan is the benchmark's error
// (it would time the wrong thing); a plan over its limits is still a plan (the
// paper's method on the resampled paths, whose fit leaves the limits).
#pragma once

#include <twolink/planner.hpp>

#include <benchmark/benchmark.h>

namespace twolink::bench {

/// Plans `problem` once per iteration; returns the last result for more counters.
inline Result plan_repeatedly(benchmark::State& state, const Problem& problem,
                              const MethodOptions& options) {
  Planner planner;
  Result result;
  for (auto _ : state) {
    planner.plan(problem, options, result);
    // The plan writes into `result`; DoNotOptimize on a non-const double
    // member miscompiles here (an "+r" operand), so clobber memory instead.
    benchmark::ClobberMemory();
  }
  state.counters["tf_s"] = result.duration;
  state.counters["limits_ok"] = result.checks.all_hold() ? 1.0 : 0.0;
  const StatusCode code = result.status.code;
  if (code != StatusCode::ok && code != StatusCode::limits_exceeded)
    state.SkipWithError(result.status.message.c_str());
  return result;
}

}  // namespace twolink::bench
