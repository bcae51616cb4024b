// End-to-end tests of the cell through the `twolink` binary: the example of the
// SCARA beside a fixture (examples/cell/), summary.json's final.min_clearance and
// elbow_choice, trajectory.csv's clearance column, exit 4 for a branch through
// the fixture, exit 2 naming the obstacle or key for bad `cell:` input and for
// moving obstacles the method refuses, and `twolink check --set cell.*` (exit 3
// naming the clearance when it is not kept).
#include "support/cli_fixture.hpp"

#include <twolink/io/plan_folder.hpp>

#include <gtest/gtest.h>

using namespace twolink::test::cli;

namespace {

fs::path example() { return kSourceDir / "examples" / "cell" / "scara_fixture.yaml"; }

TEST_F(Cli, CellExampleTakesTheBranchThatClearsAndReportsTheClearance) {
  const Result r = plan(example());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "elbow: auto took the negative branch")) << r.out;
  EXPECT_TRUE(contains(r.out, "clearance ")) << r.out;
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["elbow"], "negative");
  EXPECT_TRUE(contains(s["elbow_choice"].get<std::string>(), "obstacle 'fixture'"));
  const json& c = s["final"]["min_clearance"];
  ASSERT_TRUE(c.is_object()) << s.dump(2);
  EXPECT_GE(c["distance"].get<double>(), 0.01);
  EXPECT_TRUE(c["obstacle"] == "fixture" || c["obstacle"] == "wall") << c;
  EXPECT_TRUE(c["body"] == "link1" || c["body"] == "link2" || c["body"] == "tool") << c;
  EXPECT_GE(c["t"].get<double>(), 0.0);
  EXPECT_GE(c["s"].get<double>(), 0.0);
  EXPECT_EQ(s["cell"]["clearance"].get<double>(), 0.01);
  // The clearance column: never below the continuous minimum, which is a bound.
  const Csv t = read_csv(out() / "trajectory.csv");
  EXPECT_EQ(t.header, std::string(twolink::io::plan_folder::kCellTrajectory.header));
  double least = 1e9;
  for (std::size_t k = 0; k < t.rows.size(); ++k) least = std::min(least, t.number(k, "clearance"));
  EXPECT_GE(least, c["distance"].get<double>());
  EXPECT_LT(least, c["distance"].get<double>() + 0.01);
}

TEST_F(Cli, CellBranchThroughTheFixtureIsInfeasible) {
  const Result r = plan(example(), {"--set", "elbow=positive"});
  EXPECT_EQ(r.code, 4) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "error: infeasible: obstacle 'fixture'")) << r.err;
  EXPECT_TRUE(contains(r.err, "closer than cell.clearance 0.01 m")) << r.err;
  EXPECT_TRUE(contains(r.err, "arc length s = ")) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(Cli, CellInputErrorsNameTheObstacleOrKey) {
  const std::string task = "arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 5, m2: 3, g: 0}\n"
                           "path: {knots: [[0.35, 0.3], [0.55, 0.0]]}\n"
                           "limits: {velocity: [3, 3], acceleration: [10, 10]}\nmethod: optimal\n";
  expect_invalid_config(
      task + "cell: {obstacles: [{name: bowtie, polygon: [[0.5, 0], [0.6, 0.1], [0.6, 0], [0.5, "
             "0.1]]}]}\n",
      {"obstacle 'bowtie' polygon is not a simple polygon"});
  expect_invalid_config(
      task + "cell: {obstacles: [{name: post, circle: {center: [0.5, 0], radius: -1}}]}\n",
      {"obstacle 'post' circle.radius must be a radius >= 0 m, got -1"});
  expect_invalid_config(task + "cell: {obstacles: [{name: crate, box: 1}]}\n",
                        {"unknown key 'cell.obstacles[0].box'"});
  std::string paper = task;
  paper.replace(paper.find("method: optimal"), 15, "method: paper");
  expect_invalid_config(
      paper + "cell: {obstacles: [{name: part, circle: {center: [0.6, -0.3], radius: 0.04}, "
              "motion: {velocity: [0, 0.2]}}]}\n",
      {"method 'paper' cannot honour moving obstacles: obstacle 'part' moves"});
}

TEST_F(Cli, CheckTakesCellKeys) {
  ASSERT_EQ(plan(example()).code, 0);
  const std::string dir = out().string();
  Result r = run({"check", dir});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "clearance ")) << r.out;
  // A larger clearance than the plan keeps: a limit exceeded, naming it.
  r = run({"check", dir, "--set", "cell.clearance=0.2"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "limits exceeded: cell.clearance 0.2 m")) << r.out;
  // The fixture moved into the elbow's sweep.
  r = run({"check", dir, "--set",
           "cell.obstacles=[{name: fixture, circle: {center: [0.3, 0.25], radius: 0.05}}]"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "obstacle 'fixture'")) << r.out;
  // A key the cell does not have.
  r = run({"check", dir, "--set", "cell.clearence=0.2"});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "unknown key 'cell.clearence'")) << r.err;
}

}  // namespace

namespace {

TEST_F(Cli, CellFiguresDrawTheObstaclesAndTheClearance) {
  if (!fs::exists("/usr/bin/gnuplot")) GTEST_SKIP() << "no gnuplot";
  const Result r = plan(example(), {"--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path figures = out() / "figures";
  for (const char* f : {"clearance.png", "clearance.svg", "path.png", "motion.gif"})
    EXPECT_TRUE(fs::exists(figures / f)) << f;
  const std::string path = read_text(figures / "path.dat");
  EXPECT_TRUE(contains(path, "# [obstacles]")) << path.substr(0, 200);
  EXPECT_TRUE(contains(path, "# [capsules]"));
  EXPECT_TRUE(contains(read_text(figures / "path.gp"), "link capsules"));
  EXPECT_TRUE(contains(read_text(figures / "clearance.gp"), "cell.clearance = 0.01 m"));
  EXPECT_TRUE(contains(read_text(figures / "motion.dat"), "# [obstacles]"));
}

}  // namespace

namespace {

// A plan around moving obstacles holds its rests and delay under "cell" in
// summary.json: reading the folder back (plot, check) takes the cell without them.
TEST_F(Cli, PlanAroundMovingObstaclesPlotsAndChecksFromItsFolder) {
  const fs::path conveyor = kSourceDir / "examples" / "cell" / "conveyor.yaml";
  ASSERT_EQ(run({"plan", conveyor.string(), "-o", out().string()}).code, 0);
  const std::string dir = out().string();
  Result r = run({"check", dir});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "clearance ")) << r.out;
  // The conveyor's part moved so that it meets the motion: a clearance not kept.
  r = run({"check", dir, "--set",
           "cell.obstacles=[{name: part, circle: {center: [0.15, -0.05], radius: 0.03}, "
           "motion: {waypoints: [[0.0, 0.0, 0.0], [4.0, 0.0, 1.0]]}}]"});
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "obstacle 'part'")) << r.out;
  if (!fs::exists("/usr/bin/gnuplot")) GTEST_SKIP() << "no gnuplot";
  r = run({"plot", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(read_text(out() / "figures" / "motion.dat"), "# [obstacles]"));
}

}  // namespace
