// Figures: the figure data of a plan folder, `plot` on it without a profile and
// for the optimal method, and the failures (not a plan folder, no gnuplot) that
// must leave nothing behind. The paper example: test_plot_paper.cpp.
#include <twolink/io/config.hpp>
#include <twolink/io/figure_data.hpp>
#include <twolink/io/figures.hpp>
#include <twolink/io/gnuplot.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/paper_report.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_writer.hpp>

#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "support/plot_helpers.hpp"

namespace {

// ---------------------------------------------------------------------------
// Figure data written beside the plan files
// ---------------------------------------------------------------------------

TEST(FigureData, FilesDescribeThePlan) {
  const fs::path dir = fresh_dir("data");
  const auto config = io::paper_example_config(61);
  const Result result = plan(config.problem, config.method);
  const PaperDetails& paper = *result.details_as<PaperDetails>();
  io::write_plan_files(dir, result, sample(result, 100.0), 100.0);

  const auto initial = read_csv_rows(dir / "initial_trajectory.csv");
  EXPECT_EQ(read_file(dir / "initial_trajectory.csv").substr(0, 9), "t,phi1,ph");
  EXPECT_EQ(initial.size(), sample_times(paper.initial.duration(), 100.0).size());
  EXPECT_EQ(initial.back()[0], paper.initial.duration());
  EXPECT_NEAR(initial.back()[7], config.problem.knots.back()[0], 1e-9);  // ends at the last knot
  EXPECT_EQ(initial.front()[9], 0.0);                                    // at rest

  const auto iters = read_csv_rows(dir / "iteration_knots.csv");
  const auto& fit = *paper.speed_fit;
  ASSERT_EQ(iters.size(), fit.history.size() * config.problem.knots.size());
  for (const auto& r : iters) {
    const auto times = fit.knot_times(static_cast<int>(r[0]));
    const auto knot = static_cast<std::size_t>(r[1]) - 1;
    EXPECT_EQ(r[2], times[knot] - times.front());
    EXPECT_EQ(r[3], fit.knot_speeds(static_cast<int>(r[0]))[knot]);
  }

  const json j = json::parse(read_file(dir / "plan.json"));
  EXPECT_EQ(j["figure_data_version"], io::plan_folder::kFigureDataVersion);
  EXPECT_EQ(j["arm"]["l1"], 1.6);
  EXPECT_EQ(j["knot_count"], 61);
  EXPECT_EQ(j["method"], "paper");
  EXPECT_EQ(j["final"]["tf"], result.duration);
  EXPECT_EQ(j["initial"]["knot_times"].size(), 61u);
  EXPECT_EQ(j["profile"]["breakpoints"].size(), 8u);
  EXPECT_EQ(j["profile"]["breakpoints"][1]["knot"], 6);
  EXPECT_EQ(j["profile"]["breakpoints"][1]["t_final"], result.knot_times[5]);
  EXPECT_TRUE(j["limits"]["torque"].is_null());
  fs::remove_all(dir);
}

// The optimal method has no initial trajectory and no speed fit: plan.json says
// so, and no file of those stages is written.
TEST(FigureData, OptimalHasNoPaperStages) {
  const fs::path dir = fresh_dir("data-optimal");
  const auto config = optimal_example(61);
  const Result result = plan(config.problem, config.method);
  io::write_plan_files(dir, result, sample(result, 100.0), 100.0);
  const json j = json::parse(read_file(dir / "plan.json"));
  EXPECT_EQ(j["method"], "optimal");
  EXPECT_TRUE(j["initial"].is_null());
  EXPECT_TRUE(j["scaled"].is_null());
  EXPECT_TRUE(j["speed_fit"].is_null());
  EXPECT_EQ(j["final"]["tf"], result.duration);
  EXPECT_EQ(j["profile"]["breakpoints"][1]["t_final"], result.knot_times[5]);
  EXPECT_FALSE(j["profile"]["breakpoints"][1].contains("t_initial"));
  EXPECT_FALSE(fs::exists(dir / "initial_trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir / "iteration_knots.csv"));
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------
// A plan without a profile (and with torque limits)
// ---------------------------------------------------------------------------

TEST(PlotNoProfile, DrawsEverythingButTheSpeedFitFigures) {
  const fs::path root = fresh_dir("noprofile");
  io::Config config = io::paper_example_config(61);
  config.problem.profile.reset();
  config.problem.limits.torque = Vec2{150.0, 90.0};
  config.output.rate = 20.0;
  write_plan_folder(root / "plan", config);
  const auto result = io::plot_plan_folder(root / "plan");
  const fs::path figures = root / "plan" / "figures";
  for (auto name : io::kPlanFigures) {
    SCOPED_TRACE(std::string(name));
    if (profile_only(name)) {
      EXPECT_FALSE(fs::exists(figures / (std::string(name) + ".png")));
    } else {
      ASSERT_TRUE(has_figure_files(figures, name));
      expect_png(figures / (std::string(name) + ".png"));
      expect_svg(figures / (std::string(name) + ".svg"));
    }
  }
  expect_gif(figures / "motion.gif");
  EXPECT_EQ(result.skipped.size(), io::kProfileOnlyFigures.size());
  for (const auto& w : result.warnings) ADD_FAILURE() << w;

  const auto tip = read_blocks(figures / "tip_speed.dat");
  EXPECT_EQ(tip.count("profile"), 0u);
  const json summary = json::parse(read_file(root / "plan" / "summary.json"));
  EXPECT_EQ(tip.at("final").back()[0], summary["final"]["tf"].get<double>());
  // Torque limits drawn when configured.
  const auto tau = read_blocks(figures / "joint_torques.dat");
  EXPECT_EQ(tau.at("limit1")[0][1], 150.0);
  EXPECT_EQ(tau.at("limit2")[0][1], 90.0);
  // Poses only at the first and last knot.
  EXPECT_EQ(read_blocks(figures / "path.dat").at("arms").size(), 2u);
  if (std::getenv("TWOLINK_TEST_KEEP")) return;  // to look at the figures
  fs::remove_all(root);
}

// ---------------------------------------------------------------------------
// A plan of the optimal method: only what that method computed
// ---------------------------------------------------------------------------

/// The upper end of the first `set xrange [0:...]` of a script.
double xrange_end(const std::string& script) {
  const auto at = script.find("set xrange [0:");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(script.substr(at + 14));
}

TEST(PlotOptimal, NoInitialCurvesNoSpeedFitTimeAxesToItsDuration) {
  const fs::path root = fresh_dir("optimal");
  write_plan_folder(root / "plan", optimal_example(61));
  // The folder holds the optimal method's files only.
  for (const char* f : {"initial_trajectory.csv", "iterations.csv", "iteration_knots.csv"})
    EXPECT_FALSE(fs::exists(root / "plan" / f)) << f;
  const auto result = io::plot_plan_folder(root / "plan");
  for (const auto& w : result.warnings) ADD_FAILURE() << w;
  const fs::path figures = root / "plan" / "figures";
  const json summary = json::parse(read_file(root / "plan" / "summary.json"));
  const double tf = summary["final"]["tf"].get<double>();
  for (auto name : io::kPlanFigures) {
    const std::string n(name);
    SCOPED_TRACE(n);
    if (profile_only(name)) {
      EXPECT_FALSE(fs::exists(figures / (n + ".png")));
      continue;
    }
    ASSERT_TRUE(has_figure_files(figures, name));
    expect_png(figures / (n + ".png"));
    expect_svg(figures / (n + ".svg"));
    const auto blocks = read_blocks(figures / (n + ".dat"));
    EXPECT_EQ(blocks.count("initial"), 0u);
    const std::string script = read_file(figures / (n + ".gp"));
    EXPECT_EQ(script.find("initial"), std::string::npos);
    if (n != "path") {
      EXPECT_EQ(xrange_end(script), tf);
      EXPECT_EQ(blocks.at("final").back()[0], tf);
    }
  }
  expect_gif(figures / "motion.gif");
  ASSERT_EQ(result.skipped.size(), io::kProfileOnlyFigures.size());
  for (const auto& s : result.skipped) EXPECT_NE(s.find("method optimal"), std::string::npos) << s;
  // The path: the planned tip path, knots, poses and the reach circle.
  const auto path = read_blocks(figures / "path.dat");
  for (const char* b : {"reach", "final", "knots", "arms", "labels", "shoulder"})
    EXPECT_EQ(path.count(b), 1u) << b;
  EXPECT_EQ(path.at("arms").size(), 8u);
  // The profile is drawn against the plan's own knot times.
  const auto tip = read_blocks(figures / "tip_speed.dat");
  EXPECT_EQ(tip.at("profile").back()[0], tf);
  // No jerk limits in the summary: none drawn (nor torque limits).
  EXPECT_FALSE(summary["limits"].contains("jerk") && !summary["limits"]["jerk"].is_null());
  EXPECT_EQ(read_blocks(figures / "joint_jerks.dat").count("limit1"), 0u);
  EXPECT_EQ(read_blocks(figures / "joint_torques.dat").count("limit1"), 0u);
  if (std::getenv("TWOLINK_TEST_KEEP")) return;  // to look at the figures
  fs::remove_all(root);
}

// Jerk limits in summary.json (limits.jerk) are drawn as dashed lines.
TEST(PlotOptimal, JerkLimitsFromTheSummary) {
  const fs::path root = fresh_dir("jerk");
  io::Config config = optimal_example(61);
  config.output.rate = 20.0;
  write_plan_folder(root / "plan", config);
  const fs::path summary_file = root / "plan" / "summary.json";
  json summary = json::parse(read_file(summary_file));
  summary["limits"]["jerk"] = json::array({0.7, 1.25});
  std::ofstream(summary_file) << summary.dump(2);
  io::plot_plan_folder(root / "plan");
  const auto blocks = read_blocks(root / "plan" / "figures" / "joint_jerks.dat");
  ASSERT_EQ(blocks.at("limit1").size(), 4u);
  EXPECT_EQ(blocks.at("limit1")[0][1], 0.7);
  EXPECT_EQ(blocks.at("limit2")[3][1], -1.25);
  EXPECT_EQ(blocks.at("limit2")[3][0], summary["final"]["tf"].get<double>());
  const std::string script = read_file(root / "plan" / "figures" / "joint_jerks.gp");
  EXPECT_NE(script.find("limit ±1.25 rad/s^3"), std::string::npos);
  // A null limits.jerk is no limit.
  summary["limits"]["jerk"] = nullptr;
  std::ofstream(summary_file) << summary.dump(2);
  io::plot_plan_folder(root / "plan");
  EXPECT_EQ(read_blocks(root / "plan" / "figures" / "joint_jerks.dat").count("limit1"), 0u);
  fs::remove_all(root);
}

// ---------------------------------------------------------------------------
// Failures: exit 2 in the CLI, nothing written
// ---------------------------------------------------------------------------

TEST(PlotErrors, NotAPlanFolder) {
  const fs::path dir = fresh_dir("notaplan");
  std::ofstream(dir / "notes.txt") << "hello";
  try {
    io::plot_plan_folder(dir);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a plan folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "figures"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  EXPECT_THROW(io::plot_plan_folder(dir / "missing"), InputError);
  EXPECT_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

TEST(PlotErrors, BrokenPlanFolder) {
  const fs::path root = fresh_dir("broken");
  write_plan_folder(root / "plan", io::paper_example_config(61));
  std::ofstream(root / "plan" / "knots.csv", std::ios::app) << "62,1,2\n";
  EXPECT_THROW(io::plot_plan_folder(root / "plan"), InputError);
  EXPECT_FALSE(fs::exists(root / "plan" / "figures"));
  fs::remove_all(root);
}

TEST(PlotErrors, PlanFolderWithoutFigureData) {
  const fs::path root = fresh_dir("nodata");
  write_plan_folder(root / "plan", io::paper_example_config(61));
  fs::remove(root / "plan" / "plan.json");
  try {
    io::plot_plan_folder(root / "plan");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plan.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(root / "plan" / "figures"));
  fs::remove_all(root);
}

TEST(PlotErrors, GnuplotMissing) {
  const fs::path root = fresh_dir("nognuplot");
  write_plan_folder(root / "plan", io::paper_example_config(61));
  fs::create_directories(root / "emptybin");
  const auto before =
      std::distance(fs::directory_iterator(root / "plan"), fs::directory_iterator{});
  {
    ScopedPath path((root / "emptybin").string());
    EXPECT_FALSE(io::find_gnuplot());
    try {
      io::plot_plan_folder(root / "plan");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
    }
    EXPECT_THROW(io::plot_paper_comparison(root), InputError);  // not a paper folder either
  }
  EXPECT_TRUE(io::find_gnuplot());
  EXPECT_FALSE(fs::exists(root / "plan" / "figures"));
  EXPECT_EQ(std::distance(fs::directory_iterator(root / "plan"), fs::directory_iterator{}), before);
  fs::remove_all(root);
}

// A plan folder the CLI writes is drawable.
TEST(PlotCli, PlanFolderFromTheCli) {
  const fs::path root = fresh_dir("cli");
  { std::ofstream(root / "cfg.yaml") << io::paper_example_yaml(61); }
  const std::string cmd = std::string("\"") + TWOLINK_CLI + "\" plan \"" +
                          (root / "cfg.yaml").string() + "\" -q -o \"" + (root / "plan").string() +
                          "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  io::plot_plan_folder(root / "plan");
  expect_png(root / "plan" / "figures" / "tip_speed.png");
  fs::remove_all(root);
}

}  // namespace
