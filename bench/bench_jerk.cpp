// Planning time of the jerk-limited method (Method::optimal with limits.jerk):
// path H with 61 and 1001 knots, jerk limits (0.5, 1.0) rad/s^3 (growth in the
// number of knots should be linear). The jerk-free TOPP-RA pass it starts from
// is included.
#include <twolink/io/method_comparison.hpp>
#include <twolink/optimal.hpp>

#include <twolink/planner.hpp>

#include "plan_loop.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace twolink;

void run(benchmark::State& state, int knots, const Vec2& jerk = Vec2(0.5, 1.0)) {
  Problem problem = io::path_h_problem(knots);
  problem.limits.jerk = jerk;
  MethodOptions options;
  options.method = Method::optimal;
  const Result result = bench::plan_repeatedly(state, problem, options);
  if (const auto* d = result.details_as<OptimalDetails>(); d && d->jerk)
    state.counters["iterations"] = d->jerk->iterations, state.counters["rounds"] = d->refinements,
    state.counters["ratio"] = d->limit_ratio;
}

void BM_OptimalJerkH61(benchmark::State& state) { run(state, 61); }
void BM_OptimalJerkH1001(benchmark::State& state) { run(state, 1001); }
// The low and high jerk limits of the tests, which need tightening rounds.
void BM_OptimalJerkH61Low(benchmark::State& state) { run(state, 61, Vec2(0.1, 0.2)); }
void BM_OptimalJerkH61High(benchmark::State& state) { run(state, 61, Vec2(2.0, 4.0)); }

BENCHMARK(BM_OptimalJerkH61)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimalJerkH1001)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimalJerkH61Low)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimalJerkH61High)->Unit(benchmark::kMillisecond);

}  // namespace
