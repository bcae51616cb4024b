// End-to-end tests of the `twolink` binary (continued from tests/test_cli.cpp): the
// optimal method and its plan folder, the limits exit codes (3 limits exceeded,
// 4 infeasible) and the figures of `plan --plot` and `plot`.
#include "support/cli_fixture.hpp"

#include <gtest/gtest.h>

using namespace twolink::test::cli;

// ---- method: optimal ---------------------------------------------------------

namespace {

const std::string kTorqueLimits =
    "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], torque: [200, 100]}\n";

TEST_F(Cli, OptimalMethodWritesThePlanFolderAndWaypoints) {
  const Result r = plan(config("method: optimal\n" + kValid + kProfile));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "twolink plan (optimal)"));
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["method"], "optimal");
  EXPECT_TRUE(s["linear_scaling"].is_null());
  EXPECT_TRUE(s["speed_fit"].is_null());
  EXPECT_TRUE(s["final"]["limits_ok"].get<bool>());
  const double tf = s["final"]["tf"].get<double>();
  for (int j = 0; j < 2; ++j) {
    EXPECT_LE(s["final"]["max_velocity"][j].get<double>(),
              s["limits"]["velocity"][j].get<double>() * 1.001);
    EXPECT_LE(s["final"]["max_acceleration"][j].get<double>(),
              s["limits"]["acceleration"][j].get<double>() * 1.001);
  }
  // The profile is followed at the knots: the error norm is round-off.
  EXPECT_LT(s["final"]["error_norm"].get<double>(), 1e-6);
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  EXPECT_EQ(trajectory.header, kTrajectoryHeader);
  expect_sample_times(trajectory, 100.0, tf);
  const Csv knots = read_csv(out() / "knots.csv");
  ASSERT_EQ(knots.rows.size(), 3u);
  EXPECT_EQ(to_double(knots.text(2, "t")), tf);
  const Csv waypoints = read_csv(out() / "waypoints.csv");
  EXPECT_EQ(waypoints.header, "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2");
  ASSERT_GE(waypoints.rows.size(), 3u);
  EXPECT_EQ(to_double(waypoints.text(0, "t")), 0.0);
  // Whole nanoseconds, as in joint_trajectory.yaml.
  EXPECT_NEAR(to_double(waypoints.text(waypoints.rows.size() - 1, "t")), tf, 0.5e-9);
  EXPECT_EQ(to_double(waypoints.text(0, "dphi1")), 0.0);  // starts at rest
  // Only what the optimal method computed: no stages of the paper's method.
  for (const char* name : {"iterations.csv", "initial_trajectory.csv", "iteration_knots.csv"})
    EXPECT_FALSE(fs::exists(out() / name)) << name;
}

TEST_F(Cli, RosFlagWritesTheJointTrajectoryWithTheConfiguredJointNames) {
  for (const std::string method : {"paper", "optimal"}) {
    SCOPED_TRACE(method);
    const Result r =
        plan(config("method: " + method + "\njoints: [shoulder, elbow]\n" + kValid), {"--ros"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "joint_trajectory.yaml")) << r.out;
    std::ifstream in(out() / "joint_trajectory.yaml");
    std::stringstream text;
    text << in.rdbuf();
    // Names double-quoted, with YAML escapes for what is not printable.
    EXPECT_TRUE(contains(text.str(), "joint_names: [\"shoulder\", \"elbow\"]\n")) << text.str();
    EXPECT_TRUE(contains(text.str(), "time_from_start: {sec: 0, nanosec: 0}")) << text.str();
    // waypoints.csv: the same points, one row each.
    const Csv waypoints = read_csv(out() / "waypoints.csv");
    std::size_t points = 0;
    for (std::size_t at = 0; (at = text.str().find("- positions:", at)) != std::string::npos; ++at)
      ++points;
    EXPECT_EQ(waypoints.rows.size(), points);
  }
  // Without the flag, no such file.
  ASSERT_EQ(plan(config(kValid)).code, 0);
  EXPECT_FALSE(fs::exists(out() / "joint_trajectory.yaml"));
  EXPECT_FALSE(fs::exists(out() / "follow_joint_trajectory_goal.yaml"));
}

TEST_F(Cli, RosGoalAndABoundOnThePointsAreWrittenAndCounted) {
  const Result r =
      plan(config("method: optimal\nros: {max_points: 12}\n" + kValid), {"--ros-goal"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "follow_joint_trajectory_goal.yaml")) << r.out;
  EXPECT_TRUE(contains(r.out, "ros: ")) << r.out;
  EXPECT_TRUE(fs::exists(out() / "follow_joint_trajectory_goal.yaml"));
  EXPECT_FALSE(fs::exists(out() / "joint_trajectory.yaml"));
  const json s = read_json(out() / "summary.json");
  const auto points = s["ros"]["points"].get<std::size_t>();
  const auto added = s["ros"]["points_added"].get<std::size_t>();
  EXPECT_EQ(read_csv(out() / "waypoints.csv").rows.size(), points);
  EXPECT_TRUE(points <= 12 || points == 12 + added) << points << " " << added;
  // The report says when the guarantee added points beyond the bound.
  EXPECT_EQ(contains(r.out, "added beyond the bound"), added > 0) << r.out;
}

TEST_F(Cli, OptimalMethodKeepsTorqueLimits) {
  ASSERT_EQ(plan(config("method: optimal\n" + kPath + kTorqueLimits)).code, 0);
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["limits"]["torque"][0].get<double>(), 200.0);
  for (int j = 0; j < 2; ++j)
    EXPECT_LE(s["final"]["max_torque"][j].get<double>(),
              s["limits"]["torque"][j].get<double>() * 1.001);
  // The torques in trajectory.csv, from inverse dynamics, stay within them too.
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  for (std::size_t k = 0; k < trajectory.rows.size(); ++k) {
    EXPECT_LE(std::abs(to_double(trajectory.text(k, "tau1"))), 200.0 * 1.001) << "row " << k;
    EXPECT_LE(std::abs(to_double(trajectory.text(k, "tau2"))), 100.0 * 1.001) << "row " << k;
  }
}

TEST_F(Cli, PaperMethodReportsTorqueLimitsItDoesNotUse) {
  ASSERT_EQ(plan(config(kPath + kTorqueLimits)).code, 0);
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["method"], "paper");
  EXPECT_TRUE(s["final"]["torque_limits_ok"].get<bool>());
}

// Gravity alone needs more than 1 N m at the first knot: valid input, but no
// motion is possible (exit code 4, nothing written). The message itself:
// tests/test_config.cpp.
TEST_F(Cli, InfeasibleLimitsExitWith4AndWriteNothing) {
  write_text(work_ / "config.yaml",
             "method: optimal\n" + kPath +
                 "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], torque: [1, 1]}\n");
  expect_invalid({"plan", "config.yaml", "-o", "out"}, {"infeasible", "torque", "gravity"}, 4);
}

// The paper method reports torque limits it does not impose: a plan above them
// is still written, with exit code 3 and one `warning:` line naming the limit.
// (Above the gravity torques at rest at both ends, 118 and 22.7 N m: below them
// no method has a motion, exit 4.)
TEST_F(Cli, LimitsExceededExitsWith3AndWritesThePlan) {
  const Result r = plan(config(kPath + "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], "
                                       "torque: [120, 25]}\n"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(r.err.rfind("warning: limits_exceeded: ", 0) == 0) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(contains(r.err, "torque")) << r.err;
  const json s = read_json(out() / "summary.json");
  EXPECT_FALSE(s["final"]["limits_ok"].get<bool>());
  EXPECT_FALSE(s["final"]["torque_limits_ok"].get<bool>());
  for (const char* name : {"trajectory.csv", "knots.csv", "iterations.csv"})
    EXPECT_TRUE(fs::exists(out() / name)) << name;
}

}  // namespace

// ---- figures -----------------------------------------------------------------

namespace {

bool has_signature(const fs::path& file, const std::string& signature) {
  const std::string text = read_text(file);
  return text.size() > 1000 && text.compare(0, signature.size(), signature) == 0;
}

TEST_F(Cli, PlanWithPlotDrawsTheFiguresAndPlotRedrawsThem) {
  const Result r = plan(config(kValid), {"--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "and figures/"));
  for (const char* name : {"path", "joint_angles", "joint_velocities", "joint_accelerations",
                           "tip_speed", "joint_torques"}) {
    EXPECT_TRUE(has_signature(out() / "figures" / (std::string(name) + ".png"), "\x89PNG")) << name;
    EXPECT_TRUE(contains(read_text(out() / "figures" / (std::string(name) + ".svg")), "</svg>"))
        << name;
  }
  EXPECT_TRUE(has_signature(out() / "figures" / "motion.gif", "GIF89a"));
  // Without a profile there is no speed fit to draw.
  EXPECT_FALSE(fs::exists(out() / "figures" / "error_norm.png"));

  fs::remove_all(out() / "figures");
  const Result again = run({"plot", "out"});
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(contains(again.out, "wrote out/figures"));
  EXPECT_TRUE(has_signature(out() / "figures" / "tip_speed.png", "\x89PNG"));
}

TEST_F(Cli, PlotRefusesAFolderThatIsNotAPlan) {
  fs::create_directories(work_ / "notaplan");
  write_text(work_ / "notaplan" / "summary.json", "{}\n");
  expect_invalid({"plot", "notaplan"}, {"notaplan"});
  expect_invalid({"plot", "missing"}, {"missing"});
}

TEST_F(Cli, PlotWithoutGnuplotSaysWhatToInstall) {
  ASSERT_EQ(plan(config(kValid)).code, 0);
  const auto before = snapshot(work_);
  const Result r = run({"plot", "out"}, {}, "PATH=/nonexistent");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "gnuplot-nox")) << r.err;
  EXPECT_EQ(snapshot(work_), before);
  const Result p = run({"plan", "config.yaml", "-o", "out2", "--plot"}, {}, "PATH=/nonexistent");
  EXPECT_EQ(p.code, 2);
  EXPECT_TRUE(contains(p.err, "gnuplot-nox")) << p.err;
  EXPECT_FALSE(fs::exists(work_ / "out2"));
}

}  // namespace

namespace {

// A time-optimal plan folder draws too; it has no speed fit to draw.
TEST_F(Cli, OptimalPlanFolderCanBePlotted) {
  const Result r = plan(config("method: optimal\n" + kValid + kProfile), {"--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has_signature(out() / "figures" / "tip_speed.png", "\x89PNG"));
  EXPECT_TRUE(has_signature(out() / "figures" / "motion.gif", "GIF89a"));
  EXPECT_FALSE(fs::exists(out() / "figures" / "speed_fit_iterations.png"));
  const json plan_json = read_json(out() / "plan.json");
  EXPECT_EQ(plan_json["method"], "optimal");
  EXPECT_EQ(plan_json["final"]["tf"].get<double>(),
            read_json(out() / "summary.json")["final"]["tf"].get<double>());
}

}  // namespace

// ---- work cycles ---------------------------------------------------------------

namespace {

// The pick-and-place example: one plan folder for the cycle, a report line per
// move, the move column, the move records, one ROS file, and figures that mark
// the moves.
TEST_F(Cli, WorkCycleWritesOnePlanWithItsMoves) {
  const fs::path example =
      fs::path(TWOLINK_SOURCE_DIR) / "examples" / "work-cycle" / "pick-place.yaml";
  const Result r = plan(example, {"--ros", "--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* line : {"\nmove 0: t 0.0000 to ", "\nmove 1: ", "\nmove 2: ", "\nmove 3: "})
    EXPECT_TRUE(contains(r.out, line)) << line << "\n" << r.out;
  const json s = read_json(out() / "summary.json");
  ASSERT_EQ(s["moves"].size(), 4u);
  EXPECT_EQ(s["moves"][0]["dwell"].get<double>(), 0.15);
  EXPECT_EQ(s["moves"][1]["payload"].get<double>(), 1.2);
  // The retreat blends into the return: one shared instant, no dwell, both moving.
  EXPECT_EQ(s["moves"][2]["t_end"].get<double>(), s["moves"][3]["t_start"].get<double>());
  EXPECT_EQ(s["moves"][2]["dwell"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(s["final"]["tf"].get<double>(), s["moves"][3]["t_end"].get<double>());
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  EXPECT_EQ(trajectory.header, kTrajectoryHeader + ",move");
  EXPECT_EQ(trajectory.text(0, "move"), "0");
  EXPECT_EQ(trajectory.text(trajectory.rows.size() - 1, "move"), "3");
  const double blend_at = s["moves"][3]["t_start"].get<double>();
  double least = 1.0;  // [m/s] the tip speed near the shared instant
  for (std::size_t i = 0; i < trajectory.rows.size(); ++i)
    if (std::abs(trajectory.number(i, "t") - blend_at) < 0.02)
      least = std::min(least, trajectory.number(i, "speed"));
  EXPECT_GT(least, 0.1);  // the tip never stops between the two
  EXPECT_TRUE(fs::exists(out() / "joint_trajectory.yaml"));
  // The figures mark the moves: a label per move, a shaded rest per dwell.
  const std::string speed = read_text(out() / "figures" / "tip_speed.gp");
  EXPECT_TRUE(contains(speed, "\"move 3\"")) << speed;
  EXPECT_TRUE(contains(speed, "set object 101 rect")) << speed;
  // `twolink check` re-plays one arm: a program (a payload per move) is refused.
  const Result check = run({"check", out().string()});
  EXPECT_EQ(check.code, 2);
  EXPECT_TRUE(contains(check.err, "is the plan of a program")) << check.err;
}

}  // namespace
