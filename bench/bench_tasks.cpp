// Planning time of the time-optimal method on geometric tasks (lines and arcs
// within path.tolerance): a pick-and-place of four segments, the same with jerk
// limits, a rectangle of four lines with corners, a vertical lift of
// line-arc-line with torque limits and a circle. Each should take at most a few
// tens of BM_OptimalH61, whatever the geometry.
#include <twolink/io/config.hpp>

#include <twolink/planner.hpp>

#include "plan_loop.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace twolink;

// Four lines with four corners, where the tip stops (the default corner).
const std::string kRectangle = R"(
method: optimal
arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0, I1: 0.0667,
      I2: 0.0225, g: 0.0}
path:
  start: [0.30, 0.10]
  segments:
    - line: {to: [0.50, 0.10]}
    - line: {to: [0.50, 0.30]}
    - line: {to: [0.30, 0.30]}
    - line: {to: [0.30, 0.12]}
  tolerance: 1.0e-4
limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}
)";

// A whole circle of radius 0.15 m in front of a SCARA-like arm.
const std::string kCircle = R"(
method: optimal
arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0, I1: 0.0667,
      I2: 0.0225, g: 0.0}
path:
  start: [0.55, 0.0]
  segments:
    - arc: {center: [0.40, 0.0], sweep_deg: 360}
  tolerance: 1.0e-4
limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}
)";

// The example files the benchmarks share with the tests.
std::string example(const char* relative) {
  return std::string(TWOLINK_SOURCE_DIR) + "/" + relative;
}
const char* const kPickPlace = "examples/pick-place/pick-place.yaml";
// A 2 kg payload lifted against gravity with torque limits.
const char* const kLift = "examples/vertical-lift/vertical-lift.yaml";

// The pick-and-place in its cell: a fixture below the path that the elbow
// clears, and a part on a conveyor crossing the workspace upwards at y = 0.15 m
// that meets the free plan's end: the arm waits for it.
const char* const kPickPlaceCell = R"(
cell:
  link_radius: [0.03, 0.025]
  tool_radius: 0.04
  clearance: 0.01
  obstacles:
    - {name: fixture, circle: {center: [0.45, -0.30], radius: 0.04}}
    - {name: part, circle: {center: [0.15, -0.05], radius: 0.03},
       motion: {waypoints: [[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]}}
)";

// Plans `config` repeatedly, with the grid and the refinement rounds as counters.
void run(benchmark::State& state, const io::Config& config) {
  const Result result = bench::plan_repeatedly(state, config.problem, config.method);
  state.counters["grid"] = static_cast<double>(result.motion.law.s.size());
  state.counters["path_rounds"] = result.path_refinements;
}
void run_text(benchmark::State& state, const std::string& yaml) {
  run(state, io::parse_config(yaml, "benchmark", "."));
}
void run_file(benchmark::State& state, const char* file, const io::Overrides& overrides = {}) {
  run(state, io::load_config_file(example(file), overrides));
}

void BM_PickPlaceOptimal(benchmark::State& state) { run_file(state, kPickPlace); }
void BM_PickPlaceJerk(benchmark::State& state) {
  run_file(state, kPickPlace, {"limits.jerk=[500, 800]"});
}
// The pick-and-place example's text with the cell above appended.
void BM_PickPlaceCell(benchmark::State& state) {
  std::ifstream file(example(kPickPlace));
  std::stringstream text;
  text << file.rdbuf() << kPickPlaceCell;
  const io::Config config = io::parse_config(text.str(), "benchmark", ".");
  const Result result = bench::plan_repeatedly(state, config.problem, config.method);
  state.counters["delay_s"] = result.cell_delay;
  state.counters["waits"] = static_cast<double>(result.cell_waits.size());
}
void BM_RectangleOptimal(benchmark::State& state) { run_text(state, kRectangle); }
void BM_LiftOptimal(benchmark::State& state) { run_file(state, kLift); }
void BM_CircleOptimal(benchmark::State& state) { run_text(state, kCircle); }

BENCHMARK(BM_PickPlaceOptimal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PickPlaceJerk)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PickPlaceCell)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RectangleOptimal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LiftOptimal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CircleOptimal)->Unit(benchmark::kMillisecond);

}  // namespace
