// End-to-end tests of the `twolink` binary against what a user does to a plan
// folder between runs (notes beside the plan, an edited figure style, plan, plot
// and plan again), and of the exit codes of output that cannot be written.
#include "support/cli_fixture.hpp"

#include <gtest/gtest.h>

using namespace twolink::test::cli;

namespace {

// Re-planning deleted the user's notes.txt and edited figures/style.gp (exit 0).
TEST_F(Cli, ReplanRefusesAFolderHoldingTheUsersFilesAndNamesThem) {
  ASSERT_EQ(plan(config(kValid)).code, 0);
  write_text(out() / "notes.txt", "my notes\n");
  const auto before = snapshot(work_);
  const Result r = plan(config(kValid));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: output folder '" + out().string() +
                       "' holds files twolink did not write (notes.txt): refusing to replace it; "
                       "move them out, or pass --overwrite to replace the folder and lose them\n");
  EXPECT_EQ(snapshot(work_), before);
  // --overwrite replaces it anyway.
  const Result forced = plan(config(kValid), {"--overwrite", "-q"});
  ASSERT_EQ(forced.code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out() / "notes.txt"));
  EXPECT_TRUE(fs::exists(out() / "summary.json"));
}

// plan, plot, plan --ros --plot and plan again: every file is twolink's own.
TEST_F(Cli, PlanPlotAndPlanAgainIsNeverRefused) {
  ASSERT_EQ(plan(config(kValid + kProfile), {"-q"}).code, 0);
  ASSERT_EQ(run({"plot", "out"}).code, 0);
  const Result ros = plan(config(kValid + kProfile), {"-q", "--ros", "--plot"});
  ASSERT_EQ(ros.code, 0) << ros.err;
  const Result again = plan(config(kValid + kProfile), {"-q"});
  ASSERT_EQ(again.code, 0) << again.err;
  ASSERT_EQ(run({"plot", "out"}).code, 0);
  ASSERT_EQ(run({"plot", "out"}).code, 0);
  EXPECT_EQ(plan(config(kValid), {"-q"}).code, 0);
}

// The README's restyling workflow: edit figures/style.gp, plan again with --plot;
// the edit was lost. Now it is kept, and the new figures are drawn with it.
TEST_F(Cli, EditedFigureStyleSurvivesAReplanAndIsUsed) {
  ASSERT_EQ(plan(config(kValid), {"-q", "--plot"}).code, 0);
  const fs::path style = out() / "figures" / "style.gp";
  std::string edited = read_text(style);
  const std::string from = "#1f5fa8", to = "#00ff00";  // the shoulder's colour
  ASSERT_NE(edited.find(from), std::string::npos);
  edited.replace(edited.find(from), from.size(), to);
  write_text(style, edited);
  const Result r = plan(config(kValid + kProfile), {"-q", "--plot"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_text(style), edited);
  // gnuplot drew with it: the SVG carries the edited colour.
  EXPECT_TRUE(contains(read_text(out() / "figures" / "joint_angles.svg"), "rgb(  0, 255,   0)") ||
              contains(read_text(out() / "figures" / "joint_angles.svg"), "#00FF00") ||
              contains(read_text(out() / "figures" / "joint_angles.svg"), "#00ff00"));
  // Without --plot the edit is kept for the next `plot`, and plot keeps it too.
  ASSERT_EQ(plan(config(kValid), {"-q"}).code, 0);
  EXPECT_EQ(read_text(style), edited);
  ASSERT_EQ(run({"plot", "out"}).code, 0);
  EXPECT_EQ(read_text(style), edited);
}

TEST_F(Cli, PlotRefusesFiguresHoldingTheUsersFiles) {
  ASSERT_EQ(plan(config(kValid), {"-q", "--plot"}).code, 0);
  write_text(out() / "figures" / "mine.gp", "plot x\n");
  const Result r = run({"plot", "out"});
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "holds files twolink did not write (mine.gp)")) << r.err;
  EXPECT_TRUE(fs::exists(out() / "figures" / "mine.gp"));
  EXPECT_EQ(run({"plot", "out", "--overwrite"}).code, 0);
  EXPECT_FALSE(fs::exists(out() / "figures" / "mine.gp"));
}

// A stray summary.json holding twolink_version made a folder twolink's: the
// thesis.tex beside it was deleted.
TEST_F(Cli, StraySummaryBesideTheUsersFilesDoesNotMakeTheFolderTwolinks) {
  file("out/summary.json", R"({"twolink_version": "0.2.0"})");
  file("out/thesis.tex", "precious\n");
  const Result r = plan(config(kValid));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "(thesis.tex)")) << r.err;
  EXPECT_EQ(read_text(out() / "thesis.tex"), "precious\n");
}

// A reader opening summary.json and then trajectory.csv during a re-plan saw
// two plans' files; plan.json alone holds the whole plan.
TEST_F(Cli, PlanJsonHoldsTheWholePlan) {
  for (const std::string& yaml : {kValid + kProfile, kValid}) {  // profile_speed empty: null
    SCOPED_TRACE(yaml);
    ASSERT_EQ(plan(config(yaml), {"-q"}).code, 0);
    const json whole = read_json(out() / "plan.json");
    EXPECT_EQ(whole["summary"], read_json(out() / "summary.json"));
    const Csv trajectory = read_csv(out() / "trajectory.csv");
    const auto& columns = whole["trajectory"]["columns"];
    const auto& rows = whole["trajectory"]["rows"];
    std::string header;
    for (const auto& c : columns) header += (header.empty() ? "" : ",") + c.get<std::string>();
    EXPECT_EQ(header, trajectory.header);
    ASSERT_EQ(rows.size(), trajectory.rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < columns.size(); ++j) {
        const std::string& field = trajectory.rows[i][j];
        if (field.empty())
          EXPECT_TRUE(rows[i][j].is_null()) << i << " " << j;
        else
          EXPECT_EQ(rows[i][j].get<double>(), to_double(field)) << i << " " << j;
      }
    ASSERT_EQ(run({"plot", "out"}).code, 0);  // `plot` reads it as before
  }
}

// ---- output that cannot be written: exit code 1, one line naming the file ------

// A full disk exited 2, as for invalid input; `ulimit -f` killed twolink by
// SIGXFSZ without a message.
TEST_F(Cli, FileSizeLimitIsAnOutputErrorWithExitCode1) {
  config(kValid);
  const Result r = run({"plan", "config.yaml", "-o", "out", "--rate", "20000"}, {},
                       "ulimit -f 16 &&");  // 16 blocks: summary.json fits, trajectory.csv not
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(r.err.rfind("error: cannot write '", 0) == 0) << r.err;
  EXPECT_TRUE(contains(r.err, "': File too large\n")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

// Out of memory was `error: std::bad_alloc`.
TEST_F(Cli, OutOfMemorySaysSo) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v stops it";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v stops it";
#endif
#endif
  config(kValid);
  // 300 MB of address space; 500 kHz over the plan's seconds needs gigabytes of samples.
  const Result r =
      run({"plan", "config.yaml", "-o", "out", "--rate", "500000"}, {}, "ulimit -v 300000 &&");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(r.err.rfind("error: out of memory: ", 0) == 0) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

// A --set key with a newline printed a two-line error.
TEST_F(Cli, SetKeyWithANewlineIsOneLine) {
  config(kValid);
  expect_invalid({"plan", "config.yaml", "-o", "out", "--set", "arm.l\n1=2"},
                 {"--set 'arm.l\\n1=2': the key 'arm.l\\n1' holds a control character"});
}

}  // namespace
