// The command line as scripts use it: the configuration on standard input,
// --set overrides, --json summaries, the output-folder rules and the exit codes
// of the statuses. Each case runs the built `twolink` in a fresh folder.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kCli = TWOLINK_CLI;

// A small paper-method task: the paper's arm, three knots, no profile.
// Written for the paper's method (the default before optimal was); last, so that
// the path and limits lines can be taken alone.
const std::string kTask = "path: {knots: [[1.3, 1.8], [1.29, 1.65], [1.0, 0.5]]}\n"
                          "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n"
                          "method: paper\n";

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int code;
  std::string out, err;
};

class CliScripts : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("twolink-cli-scripts-" + std::to_string(::getpid()) + "-" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }

  // Runs `twolink ARGS` in the test folder, with `stdin_file` (in that folder) as
  // standard input when given.
  Outcome run(const std::string& args, const std::string& stdin_file = "") {
    const std::string command = "cd '" + dir_.string() + "' && '" + kCli + "' " + args +
                                (stdin_file.empty() ? " < /dev/null" : " < " + stdin_file) +
                                " > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    Outcome r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(dir_ / "out.txt"),
              read_file(dir_ / "err.txt")};
    fs::remove(dir_ / "out.txt");
    fs::remove(dir_ / "err.txt");
    return r;
  }

  fs::path dir_;
};

TEST_F(CliScripts, ConfigurationFromStandardInput) {
  write("task.yaml", kTask);
  const Outcome from_stdin = run("plan - --json", "task.yaml");
  ASSERT_EQ(from_stdin.code, 0) << from_stdin.err;
  const Outcome from_file = run("plan task.yaml --json");
  ASSERT_EQ(from_file.code, 0) << from_file.err;
  EXPECT_EQ(json::parse(from_stdin.out), json::parse(from_file.out));
}

TEST_F(CliScripts, JsonPrintsTheSummaryAndWritesNoFolder) {
  write("task.yaml", kTask);
  const Outcome r = run("plan task.yaml --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["method"], "paper");
  EXPECT_EQ(summary["status"]["code"], "ok");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 1u);  // task.yaml alone
  // The same summary as the plan folder's.
  ASSERT_EQ(run("plan task.yaml -o out -q").code, 0);
  EXPECT_EQ(summary, json::parse(read_file(dir_ / "out" / "summary.json")));
}

TEST_F(CliScripts, SetOverridesKeysWithTheSameChecks) {
  write("task.yaml", kTask);
  const Outcome r = run("plan task.yaml --json --set arm.mb=2.5 --set 'limits.velocity=[0.3, 0.4]' "
                        "--set method=optimal");
  ASSERT_EQ(r.code, 0) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["method"], "optimal");
  EXPECT_EQ(summary["limits"]["velocity"], json::array({0.3, 0.4}));
  // A bad value is checked like one in the file: exit 2, the key and the value.
  const Outcome bad = run("plan task.yaml --json --set arm.mb=-1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err, "error: arm.mb must be non-negative, got -1\n");
  const Outcome unknown = run("plan task.yaml --json --set arm.mass=1");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown key 'arm.mass'"), std::string::npos) << unknown.err;
  const Outcome malformed = run("plan task.yaml --json --set arm.mb");
  EXPECT_EQ(malformed.code, 2);
  EXPECT_NE(malformed.err.find("must be KEY=VALUE"), std::string::npos) << malformed.err;
}

TEST_F(CliScripts, OutputFolderParentsAreCreated) {
  write("task.yaml", kTask);
  const Outcome r = run("plan task.yaml -o runs/a/b -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "runs" / "a" / "b" / "summary.json"));
}

TEST_F(CliScripts, AFolderThatIsNotAPlanIsNeverReplaced) {
  write("task.yaml", kTask);
  fs::create_directories(dir_ / "mine");
  write("mine/notes.txt", "my notes\n");
  const Outcome r = run("plan task.yaml -o mine");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("mine"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(dir_ / "mine" / "notes.txt"), "my notes\n");
  // The current folder is never an output folder.
  const Outcome dot = run("plan task.yaml -o .");
  EXPECT_EQ(dot.code, 2);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "task.yaml"));
  // A twolink plan folder is replaced.
  ASSERT_EQ(run("plan task.yaml -o plan -q").code, 0);
  ASSERT_EQ(run("plan task.yaml -o plan -q --set method=optimal").code, 0);
  EXPECT_EQ(json::parse(read_file(dir_ / "plan" / "summary.json"))["method"], "optimal");
}

TEST_F(CliScripts, LimitsExceededIsExitThreeWithTheFolderWritten) {
  // The paper-exact fit on a fast circle breaks the acceleration limit it had met.
  std::string circle = "arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5, m2: 3, ma: 2, "
                       "mb: 1, I1: 0.0667, I2: 0.0225, g: 0}\n"
                       "path: {knots: [";
  for (int k = 0; k <= 72; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / 72.0;
    circle += (k ? ", [" : "[") + std::to_string(0.40 + 0.15 * std::cos(a)) + ", " +
              std::to_string(0.15 * std::sin(a)) + "]";
  }
  circle += "]}\nlimits: {velocity: [3, 5], acceleration: [10, 20]}\n"
            "speed_profile: [[1, 0.0], [7, 0.6], [30, 0.6], [37, 0.2], [44, 0.6], [67, 0.6], "
            "[73, 0.0]]\n"
            "speed_fit: {enforce_limits: false}\nmethod: paper\n";
  write("circle.yaml", circle);
  const Outcome exact = run("plan circle.yaml -o out -q");
  ASSERT_EQ(exact.code, 3) << exact.err;
  EXPECT_NE(exact.err.find("limits_exceeded"), std::string::npos) << exact.err;
  const json summary = json::parse(read_file(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["status"]["code"], "limits_exceeded");
  EXPECT_FALSE(summary["final"]["limits_ok"].get<bool>());
  // By default the final rescale restores the limits.
  const Outcome enforced = run("plan circle.yaml -o out2 -q --set speed_fit.enforce_limits=true");
  ASSERT_EQ(enforced.code, 0) << enforced.err;
  const json s2 = json::parse(read_file(dir_ / "out2" / "summary.json"));
  EXPECT_TRUE(s2["final"]["limits_ok"].get<bool>());
  EXPECT_GT(s2["final"]["limit_rescale"].get<double>(), 1.0);
}

TEST_F(CliScripts, InfeasibleIsExitFourAndWritesNothing) {
  // Gravity alone needs about 97 N m at the shoulder at the first knot.
  write("heavy.yaml", "method: optimal\n" + kTask.substr(0, kTask.find("limits")) +
                          "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], "
                          "torque: [1, 1]}\n");
  const Outcome r = run("plan heavy.yaml -o out");
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(r.err.rfind("error: infeasible: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
