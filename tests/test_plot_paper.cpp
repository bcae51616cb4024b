// Figures of the paper example: `plot` on its plan folder, and the paper's
// comparison (Fig. 10 and report.md).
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
// The paper example (N = 61), planned and plotted once for the suite.
// ---------------------------------------------------------------------------

// One plot for every check (ctest runs each test case in its own process, and
// drawing takes seconds): the checks are registered and run by one test case.
class PaperPlot : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    root_ = new fs::path(fresh_dir("paper61"));
    dir_ = new fs::path(*root_ / "plan");
    write_plan_folder(*dir_, io::paper_example_config(61));
    result_ = new io::PlotResult(io::plot_plan_folder(*dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete dir_;
    delete result_;
  }
  static fs::path figures() { return *dir_ / "figures"; }
  static json summary() { return json::parse(read_file(*dir_ / "summary.json")); }

  static fs::path* root_;
  static fs::path* dir_;
  static io::PlotResult* result_;
};
std::vector<std::pair<std::string, void (*)()>>& paper_checks() {
  static std::vector<std::pair<std::string, void (*)()>> checks;
  return checks;
}
#define PAPER_CHECK(name)                                                           \
  void name();                                                                      \
  const bool name##_registered = (paper_checks().emplace_back(#name, &name), true); \
  void name()

fs::path* PaperPlot::root_ = nullptr;
fs::path* PaperPlot::dir_ = nullptr;
io::PlotResult* PaperPlot::result_ = nullptr;

PAPER_CHECK(EveryFigureIsValidPngAndSvgWithItsScriptAndData) {
  for (auto name : io::kPlanFigures) {
    SCOPED_TRACE(std::string(name));
    ASSERT_TRUE(has_figure_files(PaperPlot::figures(), name));
    expect_png(PaperPlot::figures() / (std::string(name) + ".png"));
    expect_svg(PaperPlot::figures() / (std::string(name) + ".svg"));
    const std::string script = read_file(PaperPlot::figures() / (std::string(name) + ".gp"));
    EXPECT_NE(script.find("load 'style.gp'"), std::string::npos);
    EXPECT_NE(script.find(std::string(name) + ".dat"), std::string::npos);
  }
  EXPECT_TRUE(fs::exists(PaperPlot::figures() / "style.gp"));
  expect_gif(PaperPlot::figures() / "motion.gif");
  EXPECT_TRUE(fs::exists(PaperPlot::figures() / "motion.gp"));
  EXPECT_TRUE(fs::exists(PaperPlot::figures() / "motion.dat"));
  EXPECT_TRUE(PaperPlot::result_->skipped.empty());
}

PAPER_CHECK(ResultListsExactlyTheFilesWritten) {
  std::vector<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(PaperPlot::figures()))
    if (e.path().filename() != ".twolink-plan")  // the marker of a folder twolink wrote
      on_disk.push_back("figures/" + e.path().filename().string());
  std::vector<std::string> listed = PaperPlot::result_->files;
  std::sort(on_disk.begin(), on_disk.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, on_disk);
  // Nothing temporary is left beside the plan folder's figures.
  for (const auto& e : fs::directory_iterator(*PaperPlot::dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

PAPER_CHECK(GnuplotPrintsNoWarnings) {
  for (const auto& w : PaperPlot::result_->warnings) ADD_FAILURE() << w;
}

PAPER_CHECK(TipSpeedFigureEndsAtTheFinalDuration) {
  const auto blocks = read_blocks(PaperPlot::figures() / "tip_speed.dat");
  const double tf = PaperPlot::summary()["final"]["tf"].get<double>();
  ASSERT_FALSE(blocks.at("final").empty());
  EXPECT_EQ(blocks.at("final").back()[0], tf);
  EXPECT_EQ(blocks.at("final").front()[0], 0.0);
  EXPECT_EQ(blocks.at("profile").back()[0], tf);
  // The initial curve ends at the configured tf (8 pi).
  EXPECT_NEAR(blocks.at("initial").back()[0], *io::paper_example_config(61).method.paper.tf, 1e-12);
  // The profile's breakpoints are the configured ones.
  const io::Config config = io::paper_example_config(61);
  const auto& profile = *config.problem.profile;
  ASSERT_EQ(blocks.at("profile").size(), profile.breakpoints.size());
  for (std::size_t i = 0; i < profile.breakpoints.size(); ++i)
    EXPECT_EQ(blocks.at("profile")[i][1], profile.breakpoints[i].speed);
}

PAPER_CHECK(TipSpeedDataIsTrajectoryCsv) {
  const auto rows = read_csv_rows(*PaperPlot::dir_ / "trajectory.csv");
  const auto blocks = read_blocks(PaperPlot::figures() / "tip_speed.dat");
  ASSERT_EQ(blocks.at("final").size(), rows.size());  // 100 Hz over 32 s: not thinned
  for (std::size_t i = 0; i < rows.size(); i += 97) {
    EXPECT_EQ(blocks.at("final")[i][0], rows[i][0]);
    EXPECT_EQ(blocks.at("final")[i][1], rows[i][11]);
  }
}

PAPER_CHECK(LimitLinesAreTheConfiguredLimits) {
  const auto limits = io::paper_example_config(61).problem.limits;
  const auto v = read_blocks(PaperPlot::figures() / "joint_velocities.dat");
  const auto a = read_blocks(PaperPlot::figures() / "joint_accelerations.dat");
  for (int j = 0; j < 2; ++j) {
    const std::string block = "limit" + std::to_string(j + 1);
    ASSERT_EQ(v.at(block).size(), 4u);
    EXPECT_EQ(v.at(block)[0][1], limits.velocity[j]);
    EXPECT_EQ(v.at(block)[3][1], -limits.velocity[j]);
    EXPECT_EQ(a.at(block)[0][1], limits.acceleration[j]);
    EXPECT_EQ(a.at(block)[3][1], -limits.acceleration[j]);
  }
  // The velocity figure's limit labels name the values.
  const std::string script = read_file(PaperPlot::figures() / "joint_velocities.gp");
  EXPECT_NE(script.find("limit ±0.35 rad/s"), std::string::npos);
  EXPECT_NE(script.find("limit ±0.5 rad/s"), std::string::npos);
  // No torque or jerk limits configured: none drawn.
  EXPECT_EQ(read_blocks(PaperPlot::figures() / "joint_torques.dat").count("limit1"), 0u);
  EXPECT_EQ(read_blocks(PaperPlot::figures() / "joint_jerks.dat").count("limit1"), 0u);
}

// The jerk figure is trajectory.csv's jerk columns, of the final motion only
// (the initial trajectory's file has no jerk).
PAPER_CHECK(JerkFigureIsTrajectoryCsv) {
  const auto rows = read_csv_rows(*PaperPlot::dir_ / "trajectory.csv");
  const auto blocks = read_blocks(PaperPlot::figures() / "joint_jerks.dat");
  EXPECT_EQ(blocks.count("initial"), 0u);
  ASSERT_EQ(blocks.at("final").size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); i += 89) {
    EXPECT_EQ(blocks.at("final")[i][1], rows[i][7]);
    EXPECT_EQ(blocks.at("final")[i][2], rows[i][8]);
  }
}

// The initial trajectory's accelerations (before scaling) peak far beyond the
// limits: the range follows the final motion and the limits, and the key says
// the initial curve is clipped and how far it goes. The velocities stay whole.
PAPER_CHECK(AccelerationRangeShowsTheFinalMotionNotTheInitialPeaks) {
  const auto limits = io::paper_example_config(61).problem.limits;
  const auto blocks = read_blocks(PaperPlot::figures() / "joint_accelerations.dat");
  const std::string script = read_file(PaperPlot::figures() / "joint_accelerations.gp");
  std::size_t at = 0;
  for (int j = 0; j < 2; ++j) {
    double initial_peak = 0.0, final_peak = 0.0;
    const auto col = static_cast<std::size_t>(1 + j);
    for (const auto& r : blocks.at("initial"))
      initial_peak = std::max(initial_peak, std::abs(r[col]));
    for (const auto& r : blocks.at("final")) final_peak = std::max(final_peak, std::abs(r[col]));
    const double shown = std::max(final_peak, limits.acceleration[j]);
    ASSERT_GT(initial_peak, 1.5 * shown) << "joint " << j + 1 << ": the case no longer clips";
    at = script.find("set yrange [", at);
    ASSERT_NE(at, std::string::npos);
    const double top = std::stod(script.substr(script.find(':', at) + 1));
    EXPECT_NEAR(top, 1.12 * shown, 1e-9 * shown) << "joint " << j + 1;
    char key[64];
    std::snprintf(key, sizeof key, "initial (clipped, peak %.2f)", initial_peak);
    EXPECT_NE(script.find(key), std::string::npos) << "joint " << j + 1 << ": " << key;
    ++at;
  }
  EXPECT_EQ(read_file(PaperPlot::figures() / "joint_velocities.gp").find("clipped"),
            std::string::npos);
}

PAPER_CHECK(PosesEndAtTheirKnots) {
  const auto blocks = read_blocks(PaperPlot::figures() / "path.dat");
  const auto knots = read_csv_rows(*PaperPlot::dir_ / "knots.csv");
  const auto& arms = blocks.at("arms");
  // First, last and the 8 breakpoints (which include the first and last knot).
  const std::vector<int> marked{1, 6, 26, 29, 33, 36, 56, 61};
  ASSERT_EQ(arms.size(), marked.size());
  for (std::size_t p = 0; p < marked.size(); ++p) {
    const auto& knot = knots[static_cast<std::size_t>(marked[p] - 1)];
    EXPECT_EQ(arms[p][4], marked[p]);
    EXPECT_NEAR(std::hypot(arms[p][0], arms[p][1]), 1.6, 1e-12);
    EXPECT_NEAR(std::hypot(arms[p][2] - arms[p][0], arms[p][3] - arms[p][1]), 1.6, 1e-12);
    EXPECT_NEAR(arms[p][2], knot[2], 1e-9) << "knot " << marked[p];
    EXPECT_NEAR(arms[p][3], knot[3], 1e-9) << "knot " << marked[p];
  }
  const auto& reach = blocks.at("reach");
  EXPECT_NEAR(std::hypot(reach[10][0], reach[10][1]), 3.2, 1e-12);
}

PAPER_CHECK(NormFiguresAreIterationsCsv) {
  const auto rows = read_csv_rows(*PaperPlot::dir_ / "iterations.csv");
  const auto e = read_blocks(PaperPlot::figures() / "error_norm.dat");
  const auto l = read_blocks(PaperPlot::figures() / "lambda_norm.dat");
  ASSERT_EQ(e.at("iterations").size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(e.at("iterations")[i][1], rows[i][2]);
    EXPECT_EQ(l.at("iterations")[i][1], rows[i][3]);
  }
  const int best = PaperPlot::summary()["speed_fit"]["best_iteration"].get<int>();
  EXPECT_EQ(e.at("selected")[0][0], best);
  EXPECT_EQ(e.at("selected")[0][1], PaperPlot::summary()["final"]["error_norm"].get<double>());
  const std::string script = read_file(PaperPlot::figures() / "error_norm.gp");
  EXPECT_NE(script.find("set logscale y"), std::string::npos);
}

PAPER_CHECK(IterationFigureShowsTheFirstIterationsAndTheSelectedOne) {
  const auto blocks = read_blocks(PaperPlot::figures() / "speed_fit_iterations.dat");
  for (int k = 0; k <= 4; ++k) EXPECT_EQ(blocks.count("iteration " + std::to_string(k)), 1u) << k;
  const int best = PaperPlot::summary()["speed_fit"]["best_iteration"].get<int>();
  const auto& sel = blocks.at("iteration " + std::to_string(best));
  const auto knot_times = PaperPlot::summary()["final"]["knot_times"].get<std::vector<double>>();
  ASSERT_EQ(sel.size(), knot_times.size());
  for (std::size_t i = 0; i < sel.size(); ++i) EXPECT_EQ(sel[i][0], knot_times[i]);
  // The selected iteration's knot speeds are knots.csv's.
  const auto knots = read_csv_rows(*PaperPlot::dir_ / "knots.csv");
  for (std::size_t i = 0; i < sel.size(); ++i) EXPECT_NEAR(sel[i][1], knots[i][8], 1e-12);
}

PAPER_CHECK(AnimationRunsInRealTime) {
  const auto blocks = read_blocks(PaperPlot::figures() / "motion.dat");
  const auto& frames = blocks.at("frames");
  const double tf = PaperPlot::summary()["final"]["tf"].get<double>();
  EXPECT_EQ(frames.front()[0], 0.0);
  EXPECT_EQ(frames.back()[0], tf);
  EXPECT_NEAR(frames[1][0] - frames[0][0], 0.1, 1e-12);  // 10 fps, GIF delay 10/100 s
  EXPECT_NE(read_file(PaperPlot::figures() / "motion.gp").find("delay 10 "), std::string::npos);
  // Links keep their lengths.
  for (const auto& f : frames) {
    EXPECT_NEAR(std::hypot(f[1], f[2]), 1.6, 1e-9);
    EXPECT_NEAR(std::hypot(f[3] - f[1], f[4] - f[2]), 1.6, 1e-9);
  }
}

PAPER_CHECK(ReplottingReplacesTheFiguresFolder) {
  const fs::path copy = *PaperPlot::root_ / "again";
  fs::copy(*PaperPlot::dir_, copy, fs::copy_options::recursive);
  // A figure twolink drew that this plot does not draw goes.
  std::ofstream(copy / "figures" / "error_norm_61_121.dat") << "old";
  io::plot_plan_folder(copy);
  EXPECT_FALSE(fs::exists(copy / "figures" / "error_norm_61_121.dat"));
  EXPECT_TRUE(fs::exists(copy / "figures" / "path.png"));
  // A file of the user's is kept and named, unless overwrite.
  std::ofstream(copy / "figures" / "stale.txt") << "mine";
  EXPECT_THROW(io::plot_plan_folder(copy), InputError);
  EXPECT_TRUE(fs::exists(copy / "figures" / "stale.txt"));
  io::plot_plan_folder(copy, true);
  EXPECT_FALSE(fs::exists(copy / "figures" / "stale.txt"));
}

TEST_F(PaperPlot, FiguresAndTheirData) {
  for (const auto& [name, check] : paper_checks()) {
    SCOPED_TRACE(name);
    check();
  }
}

// ---------------------------------------------------------------------------
// The paper's comparison: Fig. 10 and report.md
// ---------------------------------------------------------------------------

void write_paper_folder(const fs::path& dir) {
  for (int n : {61, 121})
    write_plan_folder(dir / ("paper-" + std::to_string(n)), io::paper_example_config(n));
}

TEST(PaperComparison, Fig10AndAReportWhoseImagesExist) {
  const fs::path root = fresh_dir("paper");
  write_paper_folder(root);
  const auto result = io::plot_paper_comparison(root);
  for (const auto& w : result.warnings) ADD_FAILURE() << w;
  const fs::path fig = root / "figures";
  ASSERT_TRUE(has_figure_files(fig, io::kPaperComparisonFigure));
  expect_png(fig / (std::string(io::kPaperComparisonFigure) + ".png"));
  expect_svg(fig / (std::string(io::kPaperComparisonFigure) + ".svg"));
  for (const char* sub : {"paper-61", "paper-121"}) {
    expect_png(root / sub / "figures" / "error_norm.png");
    expect_gif(root / sub / "figures" / "motion.gif");
  }
  // Fig. 10's data: both histories and the paper's plateaus.
  const auto blocks = read_blocks(fig / (std::string(io::kPaperComparisonFigure) + ".dat"));
  EXPECT_EQ(blocks.at("N=61").size(), read_csv_rows(root / "paper-61" / "iterations.csv").size());
  EXPECT_EQ(blocks.at("N=121").size(), read_csv_rows(root / "paper-121" / "iterations.csv").size());
  EXPECT_EQ(blocks.at("paper N=61")[0][1], io::paper_reported(61).error_norm_plateau);
  EXPECT_EQ(blocks.at("paper N=121")[0][1], io::paper_reported(121).error_norm_plateau);

  const std::string report = read_file(root / "report.md");
  const json s61 = json::parse(read_file(root / "paper-61" / "summary.json"));
  char tf[32];
  std::snprintf(tf, sizeof tf, "%.4f", s61["final"]["tf"].get<double>());
  EXPECT_NE(report.find(tf), std::string::npos) << report;
  EXPECT_NE(report.find("31.9"), std::string::npos);
  EXPECT_NE(report.find("0.0135"), std::string::npos);
  EXPECT_NE(report.find("0.0015"), std::string::npos);
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
  int images = 0;
  for (auto it = std::sregex_iterator(report.begin(), report.end(), image);
       it != std::sregex_iterator(); ++it, ++images) {
    const std::string link = (*it)[1];
    EXPECT_FALSE(fs::path(link).is_absolute()) << link;
    EXPECT_TRUE(fs::exists(root / link)) << link;
  }
  // Fig. 10, the animation, every plan figure for each N.
  EXPECT_EQ(images, 2 + 2 * static_cast<int>(io::kPlanFigures.size()));
  fs::remove_all(root);
}

// Not a test: writes the paper's plan folders with figures into
// $TWOLINK_PAPER_OUTPUT (docs/generate.sh uses it while `twolink paper` does not
// draw yet).
TEST(PaperOutput, WriteWhenAsked) {
  const char* out = std::getenv("TWOLINK_PAPER_OUTPUT");
  if (!out) GTEST_SKIP() << "TWOLINK_PAPER_OUTPUT not set";
  fs::remove_all(out);
  write_paper_folder(out);
  io::plot_paper_comparison(out);
}

}  // namespace
