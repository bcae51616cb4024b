// End-to-end tests of the `twolink` binary, the process contract only: exit codes
// (0 ok, 2 invalid input, 3 limits exceeded with the folder written, 4 infeasible
// with nothing written), the single `error:` line of a failure, nothing written on
// failure, help and version, the output-folder rules, the files of a plan folder,
// `paper` and plotting. Each test runs the real binary in its own folder under
// temp_directory_path(). What the messages of invalid input say is tested on the
// parser and the library directly (tests/test_config.cpp); two representative
// invalid configurations below prove the mapping of an InputError to exit 2.
// The optimal method, the limits exit codes and the figures: tests/test_cli_outputs.cpp.
#include "support/cli_fixture.hpp"

#include <twolink/version.hpp>

#include <gtest/gtest.h>

using namespace twolink::test::cli;

namespace {

// --- Sanity: the base configurations the invalid cases vary are valid ----------

TEST_F(Cli, BaseConfigurationsAreValid) {
  for (const std::string& yaml : {kValid, kValid + kProfile}) {
    const Result r = plan(config(yaml));
    EXPECT_EQ(r.code, 0) << yaml << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(fs::exists(out() / "summary.json"));
    fs::remove_all(out());
  }
}

// --- Invalid input: exit code 2, one `error:` line, nothing written -------------
// A library message (validation) and a parser message (with the line): the
// mapping of InputError to exit 2. Every other message: tests/test_config.cpp.

TEST_F(Cli, KnotOutOfReach) {
  expect_invalid_config(
      kLimits + "path: {knots: [[1, 1], [5, 5], [2, 1]]}\n",
      {"knot 2", "(y=5, z=5)", "out of reach", "distance 7.07107 m", "l1+l2 = 3.2 m"});
}

TEST_F(Cli, NonPositiveRateFlag) {
  expect_invalid_config(kValid, {"--rate", "positive", "got 0"}, {"--rate", "0"});
  expect_invalid_config(kValid, {"--rate", "positive", "got -5"}, {"--rate", "-5"});
  expect_invalid_config(kValid, {"--rate", "finite", "got nan"}, {"--rate", "nan"});
  expect_invalid_config(kValid, {"--rate", "abc"}, {"--rate", "abc"});
}

TEST_F(Cli, NegativeIterationsFlag) {
  expect_invalid_config(kValid + kProfile, {"--iterations", "non-negative", "got -1"},
                        {"--iterations", "-1"});
  expect_invalid_config(kValid + kProfile, {"--iterations", "2.5"}, {"--iterations", "2.5"});
}

TEST_F(Cli, UnknownTopLevelKey) {
  expect_invalid_config(kValid + "bogus: 1\n",
                        {"config.yaml:3", "unknown key 'bogus'", "allowed here", "speed_profile"});
}

TEST_F(Cli, MissingConfigFile) {
  expect_invalid({"plan", "missing.yaml", "-o", "out"},
                 {"config file 'missing.yaml'", "cannot be read", "No such file"});
}

TEST_F(Cli, UsageErrors) {
  config(kValid);
  expect_invalid({"plan", "config.yaml"}, {"--output", "required"});
  expect_invalid({"plan", "config.yaml", "-o", "out", "--bogus"}, {"--bogus"});
  expect_invalid({"plan", "-o", "out"}, {"config", "required"});
  expect_invalid({}, {"subcommand"});
  expect_invalid({"paper", "--bogus"}, {"--bogus"});
}

TEST_F(Cli, OutputPathThatCannotBeAFolder) {
  config(kValid);
  file("taken", "a file, not a folder\n");
  expect_invalid({"plan", "config.yaml", "-o", "taken"}, {"'taken'", "not a folder"});
  // Missing parents are created, but not below a file.
  expect_invalid({"plan", "config.yaml", "-o", "taken/out"},
                 {"'taken/out'", "cannot be created", "taken' is not a folder", "Not a directory"});
}

// --- Successful runs -------------------------------------------------------------

// The four plan files, plus the three `twolink plot` reads (figure_data.hpp).
TEST_F(Cli, PlanWritesTheFourFilesWithExactHeaders) {
  const Result r = plan(paper_config());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "twolink plan: 61 knots")) << r.out;
  EXPECT_TRUE(contains(r.out, "final tf 31.9003 s")) << r.out;
  EXPECT_TRUE(contains(r.out, "limits hold")) << r.out;

  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out())) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{
                ".twolink-plan", "initial_trajectory.csv", "iteration_knots.csv", "iterations.csv",
                "knots.csv", "plan.json", "summary.json", "trajectory.csv", "waypoints.csv"}));
  // Nothing left beside the output folder (no temporary or old folders).
  std::vector<std::string> siblings;
  for (const auto& e : fs::directory_iterator(work_)) siblings.push_back(e.path().filename());
  std::sort(siblings.begin(), siblings.end());
  EXPECT_EQ(siblings, (std::vector<std::string>{"out", "paper-61.yaml"}));

  const json s = read_json(out() / "summary.json");
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  const Csv knots = read_csv(out() / "knots.csv");
  const Csv iterations = read_csv(out() / "iterations.csv");
  EXPECT_EQ(trajectory.header, kTrajectoryHeader);
  EXPECT_EQ(knots.header, kKnotsHeader);
  EXPECT_EQ(iterations.header, kIterationsHeader);
  EXPECT_EQ(knots.rows.size(), 61u);
  EXPECT_EQ(iterations.rows.size(), 31u);  // iterations 0..30
  EXPECT_EQ(s["speed_fit"]["history"].size(), 31u);
  const double tf = s["final"]["tf"].get<double>();
  expect_sample_times(trajectory, 100.0, tf);
  EXPECT_EQ(trajectory.rows.size(), 3192u);  // t = 0, 0.01, ..., 31.90, then tf = 31.9003
  EXPECT_EQ(s["output"]["samples"].get<std::size_t>(), trajectory.rows.size());
}

TEST_F(Cli, SummaryAgreesWithTheCsvFiles) {
  ASSERT_EQ(plan(paper_config()).code, 0);
  const json s = read_json(out() / "summary.json");
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  const Csv knots = read_csv(out() / "knots.csv");
  const Csv iterations = read_csv(out() / "iterations.csv");

  // Shape of summary.json.
  for (const char* key : {"initial", "linear_scaling", "speed_fit", "final"})
    ASSERT_TRUE(s.contains(key)) << key;
  for (const auto& peaks : {s["initial"], s["final"]}) {
    EXPECT_TRUE(peaks["tf"].is_number());
    EXPECT_EQ(peaks["max_velocity"].size(), 2u);
    EXPECT_EQ(peaks["max_acceleration"].size(), 2u);
  }
  EXPECT_EQ(s["linear_scaling"]["variant"], "paper");
  for (const char* key : {"lambda1", "lambda2", "lambda", "tf"})
    EXPECT_TRUE(s["linear_scaling"][key].is_number()) << key;
  EXPECT_TRUE(s["final"]["limits_ok"].get<bool>());
  EXPECT_EQ(s["final"]["max_torque"].size(), 2u);

  // final.tf is the last sample time and the last knot time, exactly.
  const double tf = s["final"]["tf"].get<double>();
  EXPECT_EQ(trajectory.number(trajectory.rows.size() - 1, "t"), tf);
  EXPECT_EQ(trajectory.number(0, "t"), 0.0);
  const auto& knot_times = s["final"]["knot_times"];
  ASSERT_EQ(knot_times.size(), knots.rows.size());
  for (std::size_t i = 0; i < knots.rows.size(); ++i) {
    EXPECT_EQ(knots.number(i, "knot"), static_cast<double>(i + 1));
    EXPECT_EQ(knots.number(i, "t"), knot_times[i].get<double>()) << "knot " << i + 1;
  }
  EXPECT_EQ(knots.number(knots.rows.size() - 1, "t"), tf);

  // The selected history entry is the final plan.
  const auto& history = s["speed_fit"]["history"];
  const int best = s["speed_fit"]["best_iteration"].get<int>();
  ASSERT_GE(best, 0);
  ASSERT_LT(static_cast<std::size_t>(best), history.size());
  EXPECT_EQ(history[static_cast<std::size_t>(best)]["iteration"].get<int>(), best);
  EXPECT_EQ(history[static_cast<std::size_t>(best)]["tf"].get<double>(), tf);
  EXPECT_EQ(history[0]["tf"].get<double>(), s["linear_scaling"]["tf"].get<double>());

  // iterations.csv is the history, number for number.
  ASSERT_EQ(iterations.rows.size(), history.size());
  for (std::size_t i = 0; i < history.size(); ++i)
    for (const char* key : {"iteration", "tf", "error_norm", "lambda_norm"})
      EXPECT_EQ(iterations.number(i, key), history[i][key].get<double>()) << key << " " << i;

  // max_torque bounds |tau| over the samples (it is the continuous maximum, with
  // the gravity torque at rest before and after the motion); the sampled joint
  // rates stay within the peaks of the continuous spline.
  double tau1 = 0.0, tau2 = 0.0, v1 = 0.0, v2 = 0.0;
  for (std::size_t k = 0; k < trajectory.rows.size(); ++k) {
    tau1 = std::max(tau1, std::abs(trajectory.number(k, "tau1")));
    tau2 = std::max(tau2, std::abs(trajectory.number(k, "tau2")));
    v1 = std::max(v1, std::abs(trajectory.number(k, "dphi1")));
    v2 = std::max(v2, std::abs(trajectory.number(k, "dphi2")));
    EXPECT_FALSE(trajectory.text(k, "profile_speed").empty()) << "row " << k;
  }
  EXPECT_GE(s["final"]["max_torque"][0].get<double>(), tau1);
  EXPECT_GE(s["final"]["max_torque"][1].get<double>(), tau2);
  EXPECT_LE(s["final"]["max_torque"][0].get<double>(), 1.01 * tau1);
  EXPECT_LE(s["final"]["max_torque"][1].get<double>(), 1.01 * tau2);
  const auto& vmax = s["final"]["max_velocity"];
  EXPECT_LE(v1, vmax[0].get<double>() * (1 + 1e-12));
  EXPECT_LE(v2, vmax[1].get<double>() * (1 + 1e-12));
  EXPECT_GT(v1, 0.99 * vmax[0].get<double>());
  EXPECT_GT(v2, 0.99 * vmax[1].get<double>());

  // The tip starts and ends at rest (to round-off); the profile is 0 there.
  const std::size_t last = trajectory.rows.size() - 1;
  EXPECT_NEAR(trajectory.number(0, "speed"), 0.0, 1e-12);
  EXPECT_NEAR(trajectory.number(last, "speed"), 0.0, 1e-12);
  EXPECT_EQ(trajectory.number(0, "profile_speed"), 0.0);
  EXPECT_EQ(trajectory.number(last, "profile_speed"), 0.0);
}

TEST_F(Cli, Paper61ReferenceValues) {
  ASSERT_EQ(plan(paper_config()).code, 0);
  const json s = read_json(out() / "summary.json");
  expect_rel(s["final"]["tf"].get<double>(), 31.900296817, 1e-8, "final.tf");
  expect_rel(s["linear_scaling"]["lambda"].get<double>(), 4.7233783699, 1e-8, "lambda");
  // The reference error norm has 7 significant digits: 1e-7 relative is its precision.
  expect_rel(s["final"]["error_norm"].get<double>(), 0.005635029, 1e-7, "final.error_norm");
  EXPECT_EQ(s["linear_scaling"]["variant"], "paper");
  EXPECT_EQ(s["knot_count"].get<int>(), 61);
}

TEST_F(Cli, NoProfileMeansNoSpeedFit) {
  ASSERT_EQ(plan(config(kValid)).code, 0);
  const json s = read_json(out() / "summary.json");
  EXPECT_TRUE(s["speed_fit"].is_null());
  EXPECT_TRUE(s["final"]["error_norm"].is_null());
  EXPECT_EQ(s["final"]["tf"].get<double>(), s["linear_scaling"]["tf"].get<double>());
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  EXPECT_EQ(trajectory.header, kTrajectoryHeader);
  ASSERT_GE(trajectory.rows.size(), 2u);
  for (std::size_t k = 0; k < trajectory.rows.size(); ++k)
    EXPECT_EQ(trajectory.text(k, "profile_speed"), "") << "row " << k;
  expect_sample_times(trajectory, 100.0, s["final"]["tf"].get<double>());
  const Csv knots = read_csv(out() / "knots.csv");
  ASSERT_EQ(knots.rows.size(), 3u);
  for (std::size_t i = 0; i < knots.rows.size(); ++i) {
    EXPECT_EQ(knots.text(i, "profile_speed"), "");
    EXPECT_EQ(knots.text(i, "error"), "");
  }
  EXPECT_EQ(read_text(out() / "iterations.csv"), kIterationsHeader + "\n");
  EXPECT_TRUE(contains(read_text(root_ / "capture" / "stdout"), "speed fit: none"));
}

TEST_F(Cli, KnotsFileRelativeToTheConfigFolder) {
  // The configuration lives in work/cfg and names its knots relative to that folder;
  // the binary runs from elsewhere.
  fs::create_directories(work_ / "cfg" / "data");
  fs::copy_file(kTestData / "knots-61.csv", work_ / "cfg" / "data" / "knots-61.csv");
  const auto cfg =
      file("cfg/plan.yaml", "method: paper\npath: {knots_file: data/knots-61.csv}\n" +
                                std::string("limits: {velocity: [0.35, 0.5], "
                                            "acceleration: [0.4, 0.8]}\n") +
                                "tf: 25.132741228718345\nlinear_scaling: paper\n" + kPaperProfile);
  const Result r = run({"plan", cfg.string(), "-o", out().string()}, root_);
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["knot_count"].get<int>(), 61);
  // The same knots as the paper's arcs, so the same plan.
  expect_rel(s["final"]["tf"].get<double>(), 31.900296817, 1e-8, "final.tf");
  const Csv given = read_csv(kTestData / "knots-61.csv");
  const Csv knots = read_csv(out() / "knots.csv");
  ASSERT_EQ(knots.rows.size(), given.rows.size());
  for (std::size_t i = 0; i < knots.rows.size(); ++i) {
    EXPECT_EQ(knots.number(i, "y"), given.number(i, "y")) << "knot " << i + 1;
    EXPECT_EQ(knots.number(i, "z"), given.number(i, "z")) << "knot " << i + 1;
  }
}

TEST_F(Cli, RateFlagOverridesTheConfig) {
  ASSERT_EQ(plan(paper_config(), {"--rate", "7"}).code, 0);
  const json s = read_json(out() / "summary.json");
  const Csv trajectory = read_csv(out() / "trajectory.csv");
  const double tf = s["final"]["tf"].get<double>();
  expect_sample_times(trajectory, 7.0, tf);
  EXPECT_EQ(trajectory.rows.size(), 225u);  // 0, 1/7, ..., 223/7 = 31.857, then tf
  EXPECT_EQ(s["output"]["rate"].get<double>(), 7.0);
}

TEST_F(Cli, RateFromTheConfig) {
  ASSERT_EQ(plan(config(kValid + "output: {rate: 3}\n")).code, 0);
  const json s = read_json(out() / "summary.json");
  expect_sample_times(read_csv(out() / "trajectory.csv"), 3.0, s["final"]["tf"].get<double>());
}

TEST_F(Cli, IterationsFlagOverridesTheConfig) {
  ASSERT_EQ(plan(paper_config(), {"--iterations", "3"}).code, 0);
  const json s = read_json(out() / "summary.json");
  const auto& history = s["speed_fit"]["history"];
  ASSERT_EQ(history.size(), 4u);
  for (std::size_t i = 0; i < history.size(); ++i)
    EXPECT_EQ(history[i]["iteration"].get<std::size_t>(), i);
  EXPECT_LE(s["speed_fit"]["best_iteration"].get<int>(), 3);
  EXPECT_EQ(read_csv(out() / "iterations.csv").rows.size(), 4u);
}

TEST_F(Cli, ZeroIterationsKeepsTheLinearScaling) {
  ASSERT_EQ(plan(paper_config(), {"--iterations", "0"}).code, 0);
  const json s = read_json(out() / "summary.json");
  EXPECT_EQ(s["speed_fit"]["history"].size(), 1u);
  EXPECT_EQ(s["final"]["tf"].get<double>(), s["linear_scaling"]["tf"].get<double>());
}

// An earlier plan's files that this plan does not write (its figures, its ROS
// message) go; files twolink did not write are never replaced (test_cli_robust.cpp).
TEST_F(Cli, PlanReplacesAnExistingFolder) {
  fs::create_directories(out() / "figures");
  write_text(out() / "figures" / "path.png", "from an earlier run\n");
  write_text(out() / "joint_trajectory.yaml", "from an earlier run\n");
  write_text(out() / "summary.json", "{\"twolink_version\": \"0.1.0\"}\n");  // a plan folder
  const Result r = plan(config(kValid), {"--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out() / "joint_trajectory.yaml"));
  EXPECT_FALSE(fs::exists(out() / "figures"));
  EXPECT_TRUE(read_json(out() / "summary.json").contains("final"));
  for (const char* name : {"trajectory.csv", "knots.csv", "iterations.csv"})
    EXPECT_TRUE(fs::exists(out() / name)) << name;
  std::vector<std::string> siblings;
  for (const auto& e : fs::directory_iterator(work_)) siblings.push_back(e.path().filename());
  std::sort(siblings.begin(), siblings.end());
  EXPECT_EQ(siblings, (std::vector<std::string>{"config.yaml", "out"}));
}

// One run of `twolink paper -o` (it draws every figure and the animations, which
// takes most of its time) for both plans, the method comparison and the report.
TEST_F(Cli, PaperCommandWritesBothPlansTheComparisonAndTheFigures) {
  const Result r = run({"paper", "-o", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const char* part : {"Paper example, N = 61 ", "Paper example, N = 121 ", "final tf [s]",
                           "error norm (selected)", "wrote out/paper-61, out/paper-121"})
    EXPECT_TRUE(contains(r.out, part)) << "stdout lacks '" << part << "':\n" << r.out;
  for (const char* sub : {"paper-61", "paper-121"}) {
    for (const char* name : {"summary.json", "trajectory.csv", "knots.csv", "iterations.csv"})
      EXPECT_TRUE(fs::is_regular_file(out() / sub / name)) << sub << "/" << name;
    for (const char* figure : {"joint_angles.png", "error_norm.png", "joint_torques.svg"})
      EXPECT_GT(fs::file_size(out() / sub / "figures" / figure), 1000u) << sub << "/" << figure;
  }
  EXPECT_EQ(read_json(out() / "paper-121" / "summary.json")["knot_count"].get<int>(), 121);
  EXPECT_TRUE(fs::is_regular_file(out() / "report.md"));

  // The comparison of the paper's method with the time-optimal one on path H.
  for (const char* part : {"paper vs optimal", "Path H, N = 61", "lower bound 7.2016 s",
                           "planning time [us]", "out/optimal-61"})
    EXPECT_TRUE(contains(r.out, part)) << "stdout lacks '" << part << "'";
  EXPECT_EQ(read_json(out() / "optimal-61" / "summary.json")["method"], "optimal");
  EXPECT_TRUE(fs::is_regular_file(out() / "optimal-61" / "waypoints.csv"));

  // The built-in example is data/paper-61.yaml.
  const json built_in = read_json(out() / "paper-61" / "summary.json");
  const Result own = run({"plan", paper_config().string(), "-o", "own"});
  ASSERT_EQ(own.code, 0) << own.err;
  const json from_file = read_json(work_ / "own" / "summary.json");
  EXPECT_EQ(built_in["final"], from_file["final"]);
  expect_rel(built_in["final"]["tf"].get<double>(), 31.900296817, 1e-8, "final.tf");
}

TEST_F(Cli, PaperCommandWithoutOutputWritesNothing) {
  const auto before = snapshot(work_);
  const Result r = run({"paper"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "Paper example, N = 61 "));
  EXPECT_TRUE(contains(r.out, "Paper example, N = 121 "));
  EXPECT_FALSE(contains(r.out, "wrote"));
  EXPECT_EQ(snapshot(work_), before);
}

TEST_F(Cli, Version) {
  const Result r = run({"--version"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, std::string("twolink ") + twolink::kVersion + "\n");
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, Help) {
  Result r = run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(contains(r.out, "plan") && contains(r.out, "paper")) << r.out;
  r = run({"plan", "--help"});
  EXPECT_EQ(r.code, 0);
  for (const char* flag : {"--output", "--rate", "--iterations"})
    EXPECT_TRUE(contains(r.out, flag)) << r.out;
}

}  // namespace
