// The I/O layer loses nothing and is silent about nothing: all-or-nothing plan
// folders (a kill at any point leaves the old or the new folder), output folders
// that are not twolink's are never replaced, reads that cannot block or exhaust
// memory, one strict CSV reader, and a strict YAML configuration.
#include <twolink/io/atomic_dir.hpp>
#include <twolink/io/config.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/limits.hpp>

#include "support/input_error.hpp"
#include "support/temp_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace twolink;
using test::input_error_message;
using ::testing::AllOf;
using ::testing::HasSubstr;

class IoTest : public test::TempFolderTest {
 protected:
  IoTest() : TempFolderTest("io") {}

  fs::path put(const fs::path& relative, const std::string& text) {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::vector<std::string> names(const fs::path& dir) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  static std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // A plan folder of twolink's holding `file`.
  void write_plan(const fs::path& dir, const std::string& file) {
    io::write_directory_atomically(
        dir, [&](const fs::path& tmp) { io::write_text(tmp / file, file + "\n"); });
  }
  // The PID of a process that has exited and been reaped.
  static pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
  }
};

class AtomicDir : public IoTest {};
class OutputFolder : public IoTest {};
class BoundedRead : public IoTest {};
class Csv : public IoTest {};

// --- Atomic swap -----------------------------------------------------------------

TEST_F(AtomicDir, KillBetweenRenamesLeavesOldOrNew) {
  const fs::path dir = root_ / "plan";
  write_plan(dir, "knots.csv");
  // A run killed while it writes: the old folder stays, its temporary is left behind.
  const pid_t child = ::fork();
  if (child == 0) {
    io::write_directory_atomically(dir, [](const fs::path& tmp) {
      io::write_text(tmp / "trajectory.csv", "half\n");
      ::kill(::getpid(), SIGKILL);
    });
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const fs::path stale = root_ / ("plan.tmp-" + std::to_string(child));
  ASSERT_TRUE(fs::exists(stale / io::kTempMarker));
  EXPECT_EQ(names(dir), (std::vector<std::string>{".twolink-plan", "knots.csv"}));
  // The next run replaces the folder and removes the dead run's temporary.
  write_plan(dir, "trajectory.csv");
  EXPECT_EQ(names(dir), (std::vector<std::string>{".twolink-plan", "trajectory.csv"}));
  EXPECT_EQ(names(root_), (std::vector<std::string>{"plan"}));
}

TEST_F(AtomicDir, ExchangeLeavesTheNewContentAndNoLeftovers) {
  const fs::path dir = root_ / "plan";
  write_plan(dir, "waypoints.csv");
  write_plan(dir, "plan.json");
  EXPECT_EQ(names(dir), (std::vector<std::string>{".twolink-plan", "plan.json"}));
  EXPECT_EQ(slurp(dir / "plan.json"), "plan.json\n");
  EXPECT_EQ(names(root_), (std::vector<std::string>{"plan"}));
}

TEST_F(AtomicDir, FallbackWithoutExchangeReplacesTheFolder) {
  put("plan/knots.csv", "old");
  put("fresh/trajectory.csv", "new");
  io::detail::replace_folder(root_ / "fresh", root_ / "plan", false);
  EXPECT_EQ(names(root_ / "plan"), (std::vector<std::string>{"trajectory.csv"}));
  EXPECT_EQ(names(root_), (std::vector<std::string>{"plan"}));
}

TEST_F(AtomicDir, StaleTemporaryOfADeadRunIsRemoved) {
  const std::string pid = std::to_string(dead_pid());
  put("plan.tmp-" + pid + "/" + io::kTempMarker, "");
  put("plan.old-" + pid + "/" + io::kPlanMarker, "");
  EXPECT_EQ(io::remove_stale_temporaries(root_ / "plan"), 2);
  EXPECT_TRUE(names(root_).empty());
}

TEST_F(AtomicDir, TemporaryOfALiveRunIsLeftAlone) {
  const std::string live = std::to_string(::getppid());
  put("plan.tmp-" + live + "/" + io::kTempMarker, "");
  write_plan(root_ / "plan", "trajectory.csv");
  EXPECT_TRUE(fs::exists(root_ / ("plan.tmp-" + live)));
}

TEST_F(AtomicDir, FoldersThatAreNotTwolinksTemporariesAreLeftAlone) {
  const std::string dead = std::to_string(dead_pid());
  put("plan.tmp-" + dead + "/mine.txt", "no marker");     // not twolink's
  put("plan.tmp-0/" + std::string(io::kTempMarker), "");  // pid 0: a process group
  put("plan.tmp-x" + dead + "/" + io::kTempMarker, "");   // not twolink's pattern
  put("other.tmp-" + dead + "/" + io::kTempMarker, "");   // another target's
  EXPECT_EQ(io::remove_stale_temporaries(root_ / "plan"), 0);
  EXPECT_EQ(names(root_).size(), 4u);
}

TEST_F(AtomicDir, WriteThatThrowsLeavesTheTargetUntouched) {
  write_plan(root_ / "plan", "knots.csv");
  EXPECT_THROW(io::write_directory_atomically(root_ / "plan",
                                              [](const fs::path&) { throw InputError("bad"); }),
               InputError);
  EXPECT_EQ(names(root_ / "plan"), (std::vector<std::string>{".twolink-plan", "knots.csv"}));
  EXPECT_EQ(names(root_), (std::vector<std::string>{"plan"}));
}

// --- Output folder rules -----------------------------------------------------------

TEST_F(OutputFolder, NotEmptyAndNotTwolinksIsRefusedAndUntouched) {
  put("thesis/chapter1.tex", "precious");
  put("thesis/summary.json", "{}");  // a summary.json, but not twolink's
  const fs::path dir = root_ / "thesis";
  bool called = false;
  const auto message = input_error_message(
      [&] { io::write_directory_atomically(dir, [&](const fs::path&) { called = true; }); });
  EXPECT_EQ(message, "output folder '" + dir.string() +
                         "' is not empty and not a twolink plan folder: refusing to replace it "
                         "(--overwrite replaces it anyway)");
  EXPECT_FALSE(called);
  EXPECT_EQ(slurp(dir / "chapter1.tex"), "precious");
  EXPECT_EQ(names(root_), (std::vector<std::string>{"thesis"}));
}

// A re-plan deleted notes.txt and the edited figures/style.gp of a plan folder; a
// stray summary.json holding twolink_version got a thesis.tex beside it deleted.
TEST_F(OutputFolder, UserFilesInAPlanFolderAreNamedAndKept) {
  write_plan(root_ / "pf", "summary.json");
  put("pf/notes.txt", "mine");
  put("pf/figures/style.gp", "set grid\n");  // twolink's own name
  put("pf/figures/my_plot.gp", "plot x\n");
  bool called = false;
  const auto message = input_error_message([&] {
    io::write_directory_atomically(root_ / "pf", [&](const fs::path&) { called = true; });
  });
  EXPECT_EQ(message,
            "output folder '" + (root_ / "pf").string() +
                "' holds files twolink did not write (figures/my_plot.gp, notes.txt): "
                "refusing to replace it; move them out, or pass --overwrite to replace the "
                "folder and lose them");
  EXPECT_FALSE(called);
  EXPECT_EQ(slurp(root_ / "pf" / "notes.txt"), "mine");

  put("thesis/summary.json", R"({"twolink_version": "0.2.0"})");
  put("thesis/thesis.tex", "precious");
  EXPECT_THAT(input_error_message([&] { io::check_output_folder(root_ / "thesis"); }),
              HasSubstr("holds files twolink did not write (thesis.tex)"));
  EXPECT_EQ(slurp(root_ / "thesis" / "thesis.tex"), "precious");

  // --overwrite replaces it anyway.
  io::write_directory_atomically(
      root_ / "thesis", [](const fs::path& tmp) { io::write_text(tmp / "knots.csv", ""); }, true);
  EXPECT_EQ(names(root_ / "thesis"), (std::vector<std::string>{".twolink-plan", "knots.csv"}));
}

TEST_F(OutputFolder, EveryFileOfTwolinksCommandsIsItsOwn) {
  for (const char* f : {"summary.json",
                        "plan.json",
                        "trajectory.csv",
                        "knots.csv",
                        "iterations.csv",
                        "initial_trajectory.csv",
                        "iteration_knots.csv",
                        "waypoints.csv",
                        "joint_trajectory.yaml",
                        "viewer.html",
                        "simulation.csv",
                        "simulation.json",
                        "simulation/anything.csv",
                        ".twolink-plan",
                        "figures/style.gp",
                        "figures/path.png",
                        "figures/joint_jerks.svg",
                        "figures/tip_speed.gp",
                        "figures/tip_speed.dat",
                        "figures/motion.gif"})
    put(std::string("pf/") + f, "");
  EXPECT_TRUE(io::foreign_entries(root_ / "pf").empty());
  EXPECT_NO_THROW(io::check_output_folder(root_ / "pf"));
  EXPECT_NO_THROW(io::check_output_folder(root_ / "pf" / "figures"));
  put("pf/figures/path.pdf", "");  // no figure twolink draws
  EXPECT_EQ(io::foreign_entries(root_ / "pf"), (std::vector<std::string>{"figures/path.pdf"}));
  EXPECT_EQ(io::foreign_entries(root_ / "pf" / "figures"), (std::vector<std::string>{"path.pdf"}));
  // `twolink paper -o`: three plan folders, their figures, report.md.
  for (const char* f : {"paper-61/summary.json", "paper-121/figures/path.png",
                        "optimal-61/knots.csv", "figures/error_norm_61_121.png", "report.md"})
    put(std::string("paper/") + f, "");
  EXPECT_TRUE(io::foreign_entries(root_ / "paper").empty());
  put("paper/paper-61/report.md", "");
  EXPECT_EQ(io::foreign_entries(root_ / "paper"), (std::vector<std::string>{"paper-61/report.md"}));
}

TEST_F(OutputFolder, EmptyOrAnOldPlanFolderIsReplaced) {
  fs::create_directories(root_ / "empty");
  EXPECT_NO_THROW(io::check_output_folder(root_ / "empty"));
  put("old/summary.json", R"({"twolink_version": "0.0.9", "final": {}})");
  put("old/figures/style.gp", "set grid\n");
  EXPECT_NO_THROW(io::check_output_folder(root_ / "old"));
  EXPECT_NO_THROW(io::check_output_folder(root_ / "old" / "figures"));    // an old plan's figures
  put("paper/paper-61/summary.json", R"({"twolink_version": "0.0.9"})");  // `twolink paper -o`
  EXPECT_NO_THROW(io::check_output_folder(root_ / "paper"));
  write_plan(root_ / "old", "trajectory.csv");
  EXPECT_EQ(names(root_ / "old"), (std::vector<std::string>{".twolink-plan", "trajectory.csv"}));
}

TEST_F(OutputFolder, DotDotDotEmptyAndRootAreRefused) {
  for (const std::string bad : {"", ".", "..", "/", "//", "out/.", "out/..", "out/../"}) {
    const auto message = input_error_message([&] { io::check_output_folder(bad); });
    EXPECT_THAT(message, HasSubstr("output folder '" + bad + "'")) << bad;
    EXPECT_THAT(message, HasSubstr(bad.empty() ? "is empty" : "names no folder of its own"));
  }
}

TEST_F(OutputFolder, DanglingSymlinkIsRefused) {
  fs::create_symlink(root_ / "nowhere", root_ / "link");
  EXPECT_THAT(input_error_message([&] { io::check_output_folder(root_ / "link"); }),
              AllOf(HasSubstr("'" + (root_ / "link").string() + "'"),
                    HasSubstr("dangling symbolic link"), HasSubstr("nowhere")));
  EXPECT_TRUE(fs::is_symlink(root_ / "link"));
}

TEST_F(OutputFolder, MissingParentsAreCreated) {
  write_plan(root_ / "a" / "b" / "plan", "knots.csv");
  EXPECT_TRUE(fs::exists(root_ / "a" / "b" / "plan" / "knots.csv"));
}

TEST_F(OutputFolder, BelowARegularFileIsRefusedWithTheReason) {
  put("file", "not a folder");
  const fs::path dir = root_ / "file" / "plan";
  EXPECT_THAT(input_error_message([&] { io::check_output_folder(dir); }),
              AllOf(HasSubstr("'" + dir.string() + "'"), HasSubstr("cannot be created"),
                    HasSubstr("Not a directory")));
}

TEST_F(OutputFolder, InAFolderWithoutWritePermissionIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes whatever the permissions";
  fs::create_directories(root_ / "locked");
  fs::permissions(root_ / "locked", fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THAT(input_error_message([&] { io::check_output_folder(root_ / "locked" / "plan"); }),
              AllOf(HasSubstr("locked"), HasSubstr("Permission denied")));
  fs::permissions(root_ / "locked", fs::perms::owner_all);
}

TEST_F(OutputFolder, WriteTextReportsNoSpaceWithThePathAndReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    io::write_text("/dev/full", "x");
    ADD_FAILURE() << "no error";
  } catch (const io::OutputError& e) {
    EXPECT_STREQ(e.what(), "cannot write '/dev/full': No space left on device");
  }
}

// `ulimit -f` killed twolink by SIGXFSZ without a word; ignored, the write fails
// with EFBIG and says so.
TEST_F(OutputFolder, FileSizeLimitIsAnOutputErrorNamingTheFile) {
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      io::write_text(root_ / "big.csv", std::string(4096, 'x'));
    } catch (const io::OutputError& e) {
      ::_exit(std::string(e.what()).find("big.csv': File too large") != std::string::npos ? 0 : 3);
    }
    ::_exit(4);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// --- Bounded reads ------------------------------------------------------------------

TEST_F(BoundedRead, ReadTextRefusesAFifoWithoutBlocking) {
  const fs::path fifo = root_ / "config.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(input_error_message([&] { io::load_config_file(fifo.string()); }),
            "config file '" + fifo.string() + "' is not a regular file (a FIFO)");
}

TEST_F(BoundedRead, ReadTextRefusesADeviceAndAFolder) {
  EXPECT_EQ(input_error_message([] { io::read_knots_csv("/dev/zero"); }),
            "knots file '/dev/zero' is not a regular file (a character device)");
  EXPECT_EQ(input_error_message([&] { io::read_text(root_); }),
            "file '" + root_.string() + "' is a folder, not a file");
}

TEST_F(BoundedRead, ReadTextRefusesAFileLargerThanTheBound) {
  const fs::path small = put("small.txt", "12345678901");
  EXPECT_EQ(input_error_message([&] { io::read_text(small, 10); }),
            "file '" + small.string() +
                "' is 11 bytes, more than the 10 bytes twolink reads from a file");
  EXPECT_EQ(io::read_text(small, 11), "12345678901");
  // Sparse files: the size is checked before anything is read.
  const fs::path config = put("big.yaml", "");
  fs::resize_file(config, io::kMaxConfigBytes + 1);
  EXPECT_EQ(input_error_message([&] { io::load_config_file(config.string()); }),
            "config file '" + config.string() +
                "' is 16777217 bytes, more than the 16777216 bytes (16 MiB) twolink reads from a "
                "config file");
  const fs::path knots = put("big.csv", "");
  fs::resize_file(knots, io::kMaxKnotsFileBytes + 1);
  EXPECT_THAT(input_error_message([&] { io::read_knots_csv(knots.string()); }),
              AllOf(HasSubstr("knots file '" + knots.string() + "'"), HasSubstr("268435457 bytes"),
                    HasSubstr("(256 MiB)")));
}

// --- One CSV reader -------------------------------------------------------------------

TEST_F(Csv, ByteOrderMarkAndCrlfAreAccepted) {
  const fs::path file = put("k.csv", "\xEF\xBB\xBFy,z\r\n1,1\r\n2, 1.5\r\n");
  const auto knots = io::read_knots_csv(file.string());
  ASSERT_EQ(knots.size(), 2u);
  EXPECT_EQ(knots[1], Vec2(2.0, 1.5));
  // A wrong header is shown without the mark.
  put("k.csv", "\xEF\xBB\xBFx,z\n1,1\n");
  EXPECT_EQ(input_error_message([&] { io::read_knots_csv(file.string()); }),
            file.string() +
                ":1: expected the columns 'y,z' in the header, got 'x,z' (no column 'y'; "
                "path.columns: [Y, Z] names the columns to read)");
}

TEST_F(Csv, MalformedValueNamesFileLineAndColumn) {
  EXPECT_EQ(input_error_message([] { io::read_csv("a,b\n1,2\n3,x4\n", "t.csv"); }),
            "t.csv:3: column 2 (b): 'x4' is not a number");
  EXPECT_EQ(input_error_message([] { io::read_csv("a,b\n1,2,3\n", "t.csv"); }),
            "t.csv:2: expected 2 values 'a,b', got '1,2,3'");
  EXPECT_EQ(input_error_message([] { io::read_csv("a,,b\n", "t.csv"); }),
            "t.csv:1: column 2 of the header 'a,,b' has no name");
  EXPECT_EQ(input_error_message([] { io::read_csv("a\n1e400\n", "t.csv"); }),
            "t.csv:2: column 1 (a): '1e400' is too large for a double");
  EXPECT_EQ(io::read_csv("a\n1e-310\n", "t.csv").at(0, 0), 1e-310);  // subnormal, as written
}

TEST_F(Csv, MoreThanMaxKnotsIsRefused) {
  std::string text = "y,z\n";
  text.reserve(io::kMaxKnots * 4 + 16);
  for (std::size_t i = 0; i <= io::kMaxKnots; ++i) text += "1,1\n";
  const fs::path file = put("many.csv", text);
  EXPECT_EQ(input_error_message([&] { io::read_knots_csv(file.string()); }),
            file.string() + ":" + std::to_string(io::kMaxKnots + 2) +
                ": more than 1000000 knots (the most twolink reads)");
}

// --- Strict YAML ----------------------------------------------------------------------

const std::string kBase = "path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n"
                          "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n";

TEST(Config, QuotedNumberIsRejected) {
  EXPECT_EQ(input_error_message([] { io::parse_config(kBase + "arm: {l1: \"1.6\"}\n", "c.yaml"); }),
            "c.yaml:3: arm.l1 must be a number, got the string \"1.6\"");
  EXPECT_EQ(input_error_message([] { io::parse_config(kBase + "tf: '3'\n", "c.yaml"); }),
            "c.yaml:3: tf must be a number, got the string \"3\"");
  EXPECT_THAT(input_error_message([] {
                io::parse_config(kBase + "speed_profile: [[1, 0], [\"2\", 0.2], [3, 0]]\n",
                                 "c.yaml");
              }),
              HasSubstr("speed_profile[1] knot must be an integer, got the string \"2\""));
  EXPECT_EQ(io::parse_config(kBase + "arm: {l1: 1.6}\n", "c.yaml").problem.arm.l1, 1.6);
}

TEST(Config, SecondYamlDocumentIsRejected) {
  EXPECT_EQ(input_error_message([] { io::parse_config(kBase + "---\ntf: 3\n", "c.yaml"); }),
            "c.yaml:4: the configuration must be one YAML document, but a second one starts "
            "here (after '---')");
  EXPECT_NO_THROW(io::parse_config("---\n" + kBase + "...\n", "c.yaml"));
}

TEST(Config, ByteOrderMarkIsAccepted) {
  EXPECT_EQ(io::parse_config("\xEF\xBB\xBF" + kBase + "tf: 3\n", "c.yaml").method.paper.tf, 3.0);
}

TEST(Config, ArcsWithMoreThanMaxKnotsAreRejected) {
  const std::string yaml = "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n"
                           "path: {arcs: [{center: [0, 0], axes: [1, 1], from_deg: 0, "
                           "to_deg: 90, intervals: 2000000}]}\n";
  EXPECT_EQ(input_error_message([&] { io::parse_config(yaml, "c.yaml"); }),
            "c.yaml:2: path.arcs[0].intervals = 2000000 makes the path more than the 1000000 "
            "knots twolink plans");
}

}  // namespace
