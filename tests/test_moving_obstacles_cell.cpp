// Moving obstacles of a cell (cell: in the configuration) in the optimal
// method: the conveyor example waits no longer than the wait-at-start bound and
// keeps the clearance at every instant of a 10 kHz sampling; a part that never
// meets the plan changes nothing; a part parked on the path is infeasible
// naming it; a program meets the obstacles on its own timeline; and the CLI
// writes cell.waits and cell.delay_s.
#include <twolink/io/config.hpp>

#include <twolink/cell.hpp>
#include <twolink/planner.hpp>
#include <twolink/program.hpp>

#include "support/cli_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace {

using namespace twolink;
namespace cli = twolink::test::cli;

constexpr double kSampleRate = 1e4;     // [Hz] the clearance sampling
constexpr double kBoundStep = 1e-3;     // [s] the start delays the bound tries
constexpr double kSameDuration = 1e-3;  // relative

// `text` with its first `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const cli::fs::path kConveyor = cli::kSourceDir / "examples" / "cell" / "conveyor.yaml";

const std::string kConveyorMotion = "[[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]";
const std::string kParkedMotion = "[[0.0, 0.0, 0.0], [0.2, 0.12, 0.17]]";

io::Config conveyor(const std::string& extra = "") {
  return io::parse_config(cli::read_text(kConveyor) + extra, kConveyor.string());
}

// The least distance to the moving obstacles at t over the motion, sampled at `rate`.
double least_moving_distance(const Result& r, double rate = kSampleRate) {
  const Cell& cell = *r.problem.cell;
  double least = std::numeric_limits<double>::infinity();
  const auto n = static_cast<long>(std::ceil(r.duration * rate));
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(r.duration, static_cast<double>(k) / rate);
    least = std::min(
        least, clearance(r.arm_at(t), cell, r.state(t).phi, t, ObstacleSet::moving_only).distance);
  }
  return least;
}

// The same problem with its moving obstacles taken out.
Problem without_moving(Problem p) {
  auto& obstacles = p.cell->obstacles;
  obstacles.erase(std::remove_if(obstacles.begin(), obstacles.end(),
                                 [](const Obstacle& o) { return o.moves(); }),
                  obstacles.end());
  return p;
}

// "Wait at the start until the free plan, started then, is clear", on a grid of
// start delays, each checked at 1 kHz.
double wait_at_start_bound(const Result& free, const Cell& cell) {
  for (double start = 0.0; start < 5.0; start += kBoundStep) {
    bool clear = true;
    for (double t = 0.0; t <= start + free.duration && clear; t += 1e-3)
      clear = clearance(free.problem.arm, cell, free.state(std::max(0.0, t - start)).phi, t,
                        ObstacleSet::moving_only)
                  .distance >= cell.clearance;
    if (clear) return start + free.duration;
  }
  return std::numeric_limits<double>::infinity();
}

TEST(MovingCell, ConveyorWaitsNoLongerThanTheBoundAndKeepsTheClearance) {
  const io::Config c = conveyor();
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Result free = plan(without_moving(c.problem), c.method);
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  // The free plan meets the part; the plan does not.
  const Result free_in_cell = [&] {
    Result f = free;
    f.problem.cell = c.problem.cell;
    return f;
  }();
  ASSERT_LT(least_moving_distance(free_in_cell), c.problem.cell->clearance);
  EXPECT_GE(least_moving_distance(r), c.problem.cell->clearance);
  EXPECT_GT(r.duration, free.duration);
  EXPECT_LE(r.duration, wait_at_start_bound(free, *c.problem.cell) + kBoundStep);
  EXPECT_NEAR(r.cell_delay, r.duration - free.duration, 1e-9);
  ASSERT_FALSE(r.cell_waits.empty());
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

// With the feeder pushing the next part up behind the arm, waiting at the start
// is not possible: the plan sets off at once and rests on the path.
TEST(MovingCell, FeederBehindTheArmMakesItRestOnThePath) {
  const cli::fs::path file = cli::kSourceDir / "examples" / "cell" / "conveyor_feeder.yaml";
  const io::Config c = io::parse_config(cli::read_text(file), file.string());
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const Result free = plan(without_moving(c.problem), c.method);
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  EXPECT_FALSE(std::isfinite(wait_at_start_bound(free, *c.problem.cell)));
  EXPECT_GE(least_moving_distance(r), c.problem.cell->clearance);
  ASSERT_FALSE(r.cell_waits.empty());
  for (const CellWait& w : r.cell_waits) {
    EXPECT_GT(w.s, 0.0);
    EXPECT_GT(w.t_start, 0.0);
    EXPECT_LT(r.tip_speed(0.5 * (w.t_start + w.t_end)), 1e-9);
  }
  EXPECT_GT(r.duration, free.duration);
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

TEST(MovingCell, PartThatNeverMeetsThePlanChangesNothing) {
  // The conveyor 0.4 m further out, beyond the arm's reach.
  const std::string yaml =
      replaced(cli::read_text(kConveyor), "center: [0.15, -0.05]", "center: [0.75, -0.05]");
  const io::Config c = io::parse_config(yaml, "far.yaml");
  const Result r = plan(c.problem, c.method);
  const Result free = plan(without_moving(c.problem), c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.duration, free.duration, kSameDuration * free.duration);
  EXPECT_TRUE(r.cell_waits.empty());
  EXPECT_EQ(r.cell_delay, 0.0);
}

TEST(MovingCell, PartParkedOnThePathForEverIsInfeasibleNamingIt) {
  // The part rides up to the arc's middle in 0.2 s and stays there.
  const std::string yaml = replaced(cli::read_text(kConveyor), kConveyorMotion, kParkedMotion);
  const io::Config c = io::parse_config(yaml, "parked.yaml");
  const Result r = plan(c.problem, c.method);
  EXPECT_EQ(r.status.code, StatusCode::infeasible) << r.status.message;
  EXPECT_NE(r.status.message.find("'part'"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("for ever"), std::string::npos) << r.status.message;
}

// A program of three moves; the part crosses above the second move's end, at
// program time 1.2 s or so. Planned on the program's clock the second move
// waits; the same move planned on its own clock (from 0) meets nothing.
const std::string kProgram = R"(
method: optimal
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.2,
      I1: 0.035, I2: 0.016, g: 0.0}
limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0]}
speed_limit: 1.0
moves:
  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}
    dwell: 0.15
  - path: {segments: [{arc: {center: [0.20, 0.05], sweep_deg: 90}}, {line: {to: [0.10, 0.15]}}]}
    dwell: 0.10
  - path: {segments: [{line: {to: [0.30, -0.20]}}]}
cell:
  link_radius: [0.03, 0.025]
  tool_radius: 0.04
  clearance: 0.01
  obstacles:
    - {name: part, circle: {center: [0.63, 0.22], radius: 0.03},
       motion: {waypoints: [[0.0, 0.0, 0.0], [3.0, -1.2, 0.0]]}}
)";

TEST(MovingCell, ProgramMeetsTheObstaclesOnItsOwnTimeline) {
  const io::Config c = io::parse_config(kProgram, "program.yaml");
  const Result r = plan(c.program, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  ASSERT_EQ(r.moves.size(), 3u);
  ASSERT_FALSE(r.cell_waits.empty());
  // The rests lie inside the second move, on the program's clock.
  for (const CellWait& w : r.cell_waits) {
    EXPECT_GE(w.t_start, r.moves[1].t_start - 1e-12);
    EXPECT_LE(w.t_end, r.moves[1].t_end);
    EXPECT_LT(r.tip_speed(0.5 * (w.t_start + w.t_end)), 1e-9);
  }
  EXPECT_GT(r.cell_delay, 0.0);
  EXPECT_GE(least_moving_distance(r), c.program.moves[1].problem.cell->clearance);
  // The second move on a clock of its own.
  const Result alone = plan(c.program.moves[1].problem, c.method);
  ASSERT_TRUE(alone.status.ok()) << alone.status.message;
  EXPECT_TRUE(alone.cell_waits.empty());
  EXPECT_LT(alone.duration, r.moves[1].duration());
}

class MovingCellCli : public cli::Cli {};

TEST_F(MovingCellCli, SummaryHasTheWaitsAndTheDelay) {
  const cli::Result run = this->run({"plan", kConveyor.string(), "-o", out().string()});
  ASSERT_EQ(run.code, 0) << run.err;
  const cli::json s = cli::read_json(out() / "summary.json");
  ASSERT_TRUE(s["cell"]["waits"].is_array());
  ASSERT_FALSE(s["cell"]["waits"].empty());
  const auto& w = s["cell"]["waits"][0];
  EXPECT_LT(w["t_start"].get<double>(), w["t_end"].get<double>());
  EXPECT_GE(w["s"].get<double>(), 0.0);
  EXPECT_GT(s["cell"]["delay_s"].get<double>(), 0.0);
  // The delay against the same plan without the part.
  const std::string yaml = cli::read_text(kConveyor);
  const auto cut = yaml.find("    - {name: part");
  const auto cfg = file("free.yaml", yaml.substr(0, cut));
  ASSERT_EQ(this->run({"plan", cfg.string(), "-o", (work_ / "free").string()}).code, 0);
  const cli::json f = cli::read_json(work_ / "free" / "summary.json");
  EXPECT_NEAR(s["cell"]["delay_s"].get<double>(),
              s["final"]["tf"].get<double>() - f["final"]["tf"].get<double>(), 1e-9);
  EXPECT_FALSE(f.contains("cell") && f["cell"].contains("waits"));
}

TEST_F(MovingCellCli, ParkedPartExitsFourNamingIt) {
  const std::string yaml = replaced(cli::read_text(kConveyor), kConveyorMotion, kParkedMotion);
  const cli::Result run =
      this->run({"plan", file("parked.yaml", yaml).string(), "-o", out().string()});
  EXPECT_EQ(run.code, 4) << run.err;
  EXPECT_TRUE(cli::contains(run.err, "'part'")) << run.err;
  EXPECT_FALSE(cli::fs::exists(out() / "summary.json"));
}

}  // namespace
