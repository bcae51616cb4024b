// Planning time of the time-optimal method: path H with 61, 1001 and 10001 knots
// (growth in the number of knots should be linear) and the paper example with
// its profile, and path H with torque limits.
#include <twolink/io/method_comparison.hpp>
#include <twolink/io/paper_example.hpp>

#include <twolink/planner.hpp>

#include "plan_loop.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace twolink;

void run(benchmark::State& state, const Problem& problem) {
  MethodOptions options;
  options.method = Method::optimal;
  bench::plan_repeatedly(state, problem, options);
}

void BM_OptimalH61(benchmark::State& state) { run(state, io::path_h_problem(61)); }
void BM_OptimalH1001(benchmark::State& state) { run(state, io::path_h_problem(1001)); }
void BM_OptimalH10001(benchmark::State& state) { run(state, io::path_h_problem(10001)); }
// Path H with torque limits: the torque constraints per stage and their check.
void BM_OptimalTorqueH61(benchmark::State& state) {
  Problem problem = io::path_h_problem(61);
  problem.limits.torque = Vec2(130.0, 75.0);
  run(state, problem);
}
void BM_OptimalPaper61(benchmark::State& state) {
  run(state, io::paper_example_config(61).problem);
}

BENCHMARK(BM_OptimalH61)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimalH1001)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimalH10001)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimalTorqueH61)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OptimalPaper61)->Unit(benchmark::kMicrosecond);

}  // namespace
