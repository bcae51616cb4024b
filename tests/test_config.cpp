// The messages of invalid input, straight from the configuration parser and the
// validation behind it: io::parse_config and io::load_config_file, the validate
// functions and twolink::plan. Each case names the item, its value and, where the
// parser knows it, the line; every message is one line (the CLI prints it as its
// one `error:` line, which tests/test_cli.cpp checks on a few representative cases).
#include <twolink/io/config.hpp>

#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include "support/input_error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using twolink::test::input_error_message;

// A small valid configuration, in pieces so a case can replace one of them.
const std::string kPath = "path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n";
const std::string kLimits = "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n";
const std::string kProfile = "speed_profile: [[1, 0], [2, 0.2], [3, 0]]\n";
const std::string kValid = kPath + kLimits;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh folder per case for the knot files a configuration names.
class ConfigErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("twolink-test-config-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  /// Writes `text` to dir_/`name` and returns its path.
  fs::path file(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream out(p, std::ios::binary);
    out << text;
    out.close();
    EXPECT_TRUE(out) << "cannot write " << p;
    return p;
  }

  /// The message of the InputError that `yaml`, read as config.yaml in dir_, gives:
  /// from parse_config (which validates every number), else from twolink::plan
  /// (which checks what needs the kinematics, e.g. the reach of each knot), as
  /// `twolink plan` would.
  std::string message(const std::string& yaml) const {
    return input_error_message([&] {
      const auto config = twolink::io::parse_config(yaml, "config.yaml", dir_.string());
      (void)twolink::plan(config.problem, config.method);
    });
  }

  /// Expects an InputError whose one-line message holds every `needle`.
  static void expect_message(const std::string& message, const std::vector<std::string>& needles) {
    EXPECT_NE(message, "no error");
    EXPECT_FALSE(contains(message, "\n")) << "more than one line: " << message;
    for (const auto& needle : needles)
      EXPECT_TRUE(contains(message, needle)) << "message lacks '" << needle << "': " << message;
  }

  /// expect_message for the configuration `yaml`.
  void expect_invalid_config(const std::string& yaml, const std::vector<std::string>& needles) {
    SCOPED_TRACE("config:\n" + yaml);
    expect_message(message(yaml), needles);
  }

  fs::path dir_;
};

// --- Sanity: the base configurations the invalid cases vary are valid ----------

TEST_F(ConfigErrors, BaseConfigurationsAreValid) {
  for (const std::string& yaml : {kValid, kValid + kProfile}) {
    EXPECT_EQ(message(yaml), "no error") << yaml;
    const auto config = twolink::io::parse_config(yaml, "config.yaml", dir_.string());
    EXPECT_EQ(twolink::plan(config.problem, config.method).status.code, twolink::StatusCode::ok);
  }
}

// --- The parser and the validation it runs -------------------------------------

TEST_F(ConfigErrors, KnotOutOfReach) {
  expect_invalid_config(
      kLimits + "path: {knots: [[1, 1], [5, 5], [2, 1]]}\n",
      {"knot 2", "(y=5, z=5)", "out of reach", "distance 7.07107 m", "l1+l2 = 3.2 m"});
}

TEST_F(ConfigErrors, KnotInsideInnerReach) {
  expect_invalid_config(
      kLimits + "arm: {l1: 2.0, l2: 1.0}\n" + "path: {knots: [[2, 0], [0.5, 0], [1.5, 0]]}\n",
      {"knot 2", "(y=0.5, z=0)", "out of reach", "distance 0.5 m", "|l1-l2| = 1 m"});
}

TEST_F(ConfigErrors, ConsecutiveKnotsCoincide) {
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [1.5, 1.5], [1.5, 1.5], [2, 1]]}\n",
                        {"knot 3", "(y=1.5, z=1.5)", "coincides with knot 2"});
}

TEST_F(ConfigErrors, FewerThanTwoKnots) {
  expect_invalid_config(kLimits + "path: {knots: [[1, 1]]}\n", {"at least 2 knots", "got 1"});
  expect_invalid_config(kLimits + "path: {knots: []}\n", {"at least 2 knots", "got 0"});
}

TEST_F(ConfigErrors, NanOrInfinityInConfig) {
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [1.5, .nan], [2, 1]]}\n",
                        {"knot 2", "z=nan", "not finite"});
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [-.inf, 1.5], [2, 1]]}\n",
                        {"knot 2", "y=-inf", "not finite"});
  expect_invalid_config(kValid + "tf: .inf\n", {"tf", "finite", "got inf"});
  expect_invalid_config(kValid + "arm: {g: .nan}\n", {"arm.g", "finite", "got nan"});
  expect_invalid_config(kPath + "limits: {velocity: [.nan, 0.5], acceleration: [0.4, 0.8]}\n",
                        {"limits.velocity[0]", "got nan"});
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2, .inf], [3, 0]]\n",
                        {"speed_profile[1]", "knot 2", "got inf"});
  expect_invalid_config(kValid + "output: {rate: .inf}\n", {"output.rate", "inf"});
  expect_invalid_config(kValid + kProfile + "speed_fit: {plateau: .nan}\n",
                        {"speed_fit.plateau", "got nan"});
  expect_invalid_config(kLimits + "path: {arcs: [{center: [.nan, 0], axes: [1, 1], "
                                  "from_deg: 0, to_deg: 90, intervals: 3}]}\n",
                        {"path.arcs[0].center[0]", "got nan"});
}

TEST_F(ConfigErrors, NanOrInfinityInKnotsCsv) {
  file("knots.csv", "y,z\n1,1\nnan,1.5\n2,1\n");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots.csv:3", "(y)", "'nan'", "not finite"});
  file("knots.csv", "y,z\n1,1\n1.5,inf\n2,1\n");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots.csv:3", "(z)", "'inf'", "not finite"});
}

TEST_F(ConfigErrors, NonPositiveLinkLengths) {
  expect_invalid_config(kValid + "arm: {l1: 0}\n", {"arm.l1", "positive", "got 0"});
  expect_invalid_config(kValid + "arm: {l2: -1.6}\n", {"arm.l2", "positive", "got -1.6"});
}

TEST_F(ConfigErrors, NonPositiveLimits) {
  expect_invalid_config(kPath + "limits: {velocity: [0.35, 0], acceleration: [0.4, 0.8]}\n",
                        {"limits.velocity[1]", "joint 2", "positive", "got 0"});
  expect_invalid_config(kPath + "limits: {velocity: [0.35, 0.5], acceleration: [-0.4, 0.8]}\n",
                        {"limits.acceleration[0]", "joint 1", "positive", "got -0.4"});
}

TEST_F(ConfigErrors, NonPositiveTf) {
  expect_invalid_config(kValid + "tf: 0\n", {"tf", "positive", "got 0"});
  expect_invalid_config(kValid + "tf: -25\n", {"tf", "positive", "got -25"});
}

TEST_F(ConfigErrors, NonPositiveRateInConfig) {
  expect_invalid_config(kValid + "output: {rate: 0}\n", {"output.rate", "positive", "got 0"});
  expect_invalid_config(kValid + "output: {rate: -100}\n", {"output.rate", "got -100"});
}

TEST_F(ConfigErrors, NegativeMassesOrInertias) {
  for (const char* key : {"m1", "m2", "ma", "mb", "I1", "I2", "lc1", "lc2"})
    expect_invalid_config(kValid + "arm: {" + key + ": -1}\n",
                          {std::string("arm.") + key, "non-negative", "got -1"});
}

TEST_F(ConfigErrors, VectorWithWrongNumberOfEntries) {
  expect_invalid_config(kPath + "limits: {velocity: [0.35], acceleration: [0.4, 0.8]}\n",
                        {"limits.velocity", "2 entries", "got 1"});
  expect_invalid_config(kPath + "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8, 1]}\n",
                        {"limits.acceleration", "2 entries", "got 3"});
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [1.5, 1.5, 0], [2, 1]]}\n",
                        {"path.knots[1]", "knot 2", "2 entries", "got 3"});
  expect_invalid_config(kValid + kProfile + "speed_fit: {clamp: [0.25, 1, 4]}\n",
                        {"speed_fit.clamp", "2 entries", "got 3"});
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2], [3, 0]]\n",
                        {"speed_profile[1]", "[knot, speed]"});
}

TEST_F(ConfigErrors, ProfileMustStartAtKnotOne) {
  expect_invalid_config(kValid + "speed_profile: [[2, 0], [3, 0]]\n",
                        {"speed_profile", "start at knot 1", "starts at knot 2"});
}

TEST_F(ConfigErrors, ProfileMustEndAtLastKnot) {
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2, 0]]\n",
                        {"speed_profile", "last knot 3", "ends at knot 2"});
}

TEST_F(ConfigErrors, ProfileKnotNumbersMustIncrease) {
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2, 0.2], [2, 0.3], [3, 0]]\n",
                        {"speed_profile[2]", "strictly increase", "2 follows 2"});
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [3, 0.2], [2, 0.3], [3, 0]]\n",
                        {"speed_profile[2]", "strictly increase", "2 follows 3"});
}

TEST_F(ConfigErrors, ProfileSpeedMustNotBeNegative) {
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2, -0.2], [3, 0]]\n",
                        {"speed_profile[1]", "knot 2", "non-negative", "got -0.2"});
}

TEST_F(ConfigErrors, ProfileSpeedMustBeZeroAtTheEnds) {
  expect_invalid_config(kValid + "speed_profile: [[1, 0.1], [2, 0.2], [3, 0]]\n",
                        {"speed_profile[0]", "knot 1", "must be 0", "got 0.1"});
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [2, 0.2], [3, 0.3]]\n",
                        {"speed_profile[2]", "knot 3", "must be 0", "got 0.3"});
}

TEST_F(ConfigErrors, ProfileSpeedMustNotBeZeroInside) {
  expect_invalid_config(
      kValid + "speed_profile: [[1, 0], [2, 0], [3, 0]]\n",
      {"speed_profile[1]", "knot 2", "interior breakpoint 1 is 0 m/s", "stop inside the path"});
}

TEST_F(ConfigErrors, ClampMustContainOne) {
  expect_invalid_config(kValid + kProfile + "speed_fit: {clamp: [1.5, 4]}\n",
                        {"speed_fit.clamp", "[1.5, 4]", "contain 1"});
  expect_invalid_config(kValid + kProfile + "speed_fit: {first_clamp: [0.5, 0.9]}\n",
                        {"speed_fit.first_clamp", "[0.5, 0.9]", "contain 1"});
}

TEST_F(ConfigErrors, ClampMustBePositive) {
  expect_invalid_config(kValid + kProfile + "speed_fit: {clamp: [0, 4]}\n",
                        {"speed_fit.clamp[0]", "positive", "got 0"});
  expect_invalid_config(kValid + kProfile + "speed_fit: {first_clamp: [-0.5, 1.5]}\n",
                        {"speed_fit.first_clamp[0]", "positive", "got -0.5"});
}

TEST_F(ConfigErrors, NegativeIterationsInConfig) {
  expect_invalid_config(kValid + kProfile + "speed_fit: {iterations: -1}\n",
                        {"speed_fit.iterations", "non-negative", "got -1"});
  // Also without a profile: the value is wrong even where it goes unused.
  expect_invalid_config(kValid + "speed_fit: {iterations: -3}\n",
                        {"speed_fit.iterations", "non-negative", "got -3"});
  expect_invalid_config(kValid + kProfile + "speed_fit: {iterations: 2.5}\n",
                        {"speed_fit.iterations", "integer", "'2.5'"});
}

TEST_F(ConfigErrors, UnknownTopLevelKey) {
  expect_invalid_config(kValid + "bogus: 1\n",
                        {"config.yaml:3", "unknown key 'bogus'", "allowed here", "speed_profile"});
}

TEST_F(ConfigErrors, UnknownNestedKey) {
  expect_invalid_config(kValid + "arm: {l3: 1}\n", {"config.yaml:3", "unknown key 'arm.l3'"});
  expect_invalid_config(kValid + kProfile + "speed_fit:\n  itrations: 3\n",
                        {"config.yaml:5", "unknown key 'speed_fit.itrations'", "iterations"});
  expect_invalid_config(kValid + "output: {rate: 10, format: csv}\n",
                        {"unknown key 'output.format'", "allowed here: rate"});
  expect_invalid_config(kPath + "limits: {velocity: [1, 1], acceleration: [1, 1], snap: [1, 1]}\n",
                        {"unknown key 'limits.snap'"});
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [2, 1]], points: []}\n",
                        {"unknown key 'path.points'"});
  expect_invalid_config(kLimits + "path: {arcs: [{center: [0, 0], axes: [1, 1], from_deg: 0, "
                                  "to_deg: 90, intervals: 3, radius: 1}]}\n",
                        {"unknown key 'path.arcs[0].radius'"});
}

TEST_F(ConfigErrors, RepeatedKey) {
  expect_invalid_config(kValid + "tf: 3\ntf: 4\n", {"config.yaml:4", "'tf'", "twice"});
  expect_invalid_config(kValid + "arm: {l1: 1.6, l1: 2}\n", {"'arm.l1'", "twice"});
}

TEST_F(ConfigErrors, TextWhereNumberBelongs) {
  expect_invalid_config(kValid + "tf: abc\n", {"config.yaml:3", "tf", "a number", "'abc'"});
  expect_invalid_config(kPath + "limits: {velocity: [0.35, fast], acceleration: [0.4, 0.8]}\n",
                        {"limits.velocity[1]", "a number", "'fast'"});
  expect_invalid_config(kValid + "arm: {m1: heavy}\n", {"arm.m1", "a number", "'heavy'"});
  expect_invalid_config(kValid + "speed_profile: [[1, 0], [two, 0.2], [3, 0]]\n",
                        {"speed_profile[1] knot", "integer", "'two'"});
  expect_invalid_config(kValid + "tf: [1, 2]\n", {"tf", "a number", "a list"});
  file("knots.csv", "y,z\n1,1\n1.5,high\n2,1\n");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots.csv:3", "(z)", "'high'", "not a number"});
}

TEST_F(ConfigErrors, WrongWordForAChoice) {
  expect_invalid_config(kValid + "elbow: up\n", {"elbow", "'positive' or 'negative'", "'up'"});
  expect_invalid_config(kValid + "linear_scaling: loose\n",
                        {"linear_scaling", "'tight' or 'paper'", "'loose'"});
}

TEST_F(ConfigErrors, MissingOrAmbiguousRequiredKeys) {
  expect_invalid_config(kLimits, {"needs the key 'path'"});
  expect_invalid_config(kPath, {"needs the key 'limits'"});
  expect_invalid_config(kPath + "limits: {velocity: [0.35, 0.5]}\n",
                        {"limits", "needs the key 'acceleration'"});
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [2, 1]], knots_file: k.csv}\n",
                        {"path", "exactly one of knots, knots_file, arcs", "got 2"});
}

TEST_F(ConfigErrors, BadArcs) {
  const std::string arc = "path: {arcs: [{center: [0, 0], axes: [1, 1], from_deg: 0, to_deg: 90";
  expect_invalid_config(kLimits + arc + ", intervals: 0}]}\n",
                        {"path.arcs[0].intervals", "at least 1", "got 0"});
  expect_invalid_config(kLimits + arc + "}]}\n", {"path.arcs[0]", "needs the key 'intervals'"});
  expect_invalid_config(kLimits + "path: {arcs: [{center: [0, 0], axes: [-1, 1], from_deg: 0, "
                                  "to_deg: 90, intervals: 3}]}\n",
                        {"path.arcs[0].axes[0]", "positive", "got -1"});
}

TEST_F(ConfigErrors, MalformedYamlGivesTheLine) {
  expect_invalid_config(kLimits + "path:\n  knots: [[1, 1], [2, 1]]\n tf: 3\n",
                        {"config.yaml:4:", "malformed YAML"});
  expect_invalid_config(kLimits + "path: {knots: [[1, 1], [2, 1]]\n",
                        {"config.yaml:", "malformed YAML"});
  expect_invalid_config("- just\n- a list\n", {"the configuration", "mapping"});
}

TEST_F(ConfigErrors, MissingKnotsFile) {
  expect_invalid_config(kLimits + "path: {knots_file: nowhere.csv}\n",
                        {"knots file", "nowhere.csv", "cannot be read", "No such file"});
}

TEST_F(ConfigErrors, KnotsFileIsAFolderOrUnreadable) {
  fs::create_directory(dir_ / "knots.csv");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots file", "knots.csv", "is a folder"});
  if (::geteuid() == 0) return;  // root reads files whatever their permissions
  fs::remove(dir_ / "knots.csv");
  file("knots.csv", "y,z\n1,1\n2,1\n");
  fs::permissions(dir_ / "knots.csv", fs::perms::none);
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots file", "knots.csv", "cannot be read"});
}

TEST_F(ConfigErrors, MalformedKnotsCsv) {
  file("knots.csv", "x,z\n1,1\n2,1\n");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots.csv:1", "columns 'y,z'", "'x,z'", "no column 'y'"});
  file("knots.csv", "y,z\n1,1\n2\n");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n",
                        {"knots.csv:3", "2 values", "'2'"});
  file("knots.csv", "");
  expect_invalid_config(kLimits + "path: {knots_file: knots.csv}\n", {"knots.csv", "empty"});
}

// --- The configuration file itself (io::load_config_file) ----------------------

TEST_F(ConfigErrors, MissingConfigFile) {
  const std::string path = (dir_ / "missing.yaml").string();
  expect_message(input_error_message([&] { (void)twolink::io::load_config_file(path); }),
                 {"config file '" + path + "'", "cannot be read", "No such file"});
}

TEST_F(ConfigErrors, ConfigFileIsAFolder) {
  fs::create_directory(dir_ / "folder.yaml");
  const std::string path = (dir_ / "folder.yaml").string();
  expect_message(input_error_message([&] { (void)twolink::io::load_config_file(path); }),
                 {"'" + path + "'", "is a folder"});
}

TEST_F(ConfigErrors, UnreadableConfigFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  const std::string path = file("config.yaml", kValid).string();
  fs::permissions(path, fs::perms::none);
  expect_message(input_error_message([&] { (void)twolink::io::load_config_file(path); }),
                 {"'" + path + "'", "cannot be read"});
}

// --- method: optimal -------------------------------------------------------------

TEST_F(ConfigErrors, UnknownMethodAndZeroTorqueLimitAreNamed) {
  expect_invalid_config(
      "method: fastest\n" + kValid,
      {"method", "must be one of 'paper', 'optimal', got 'fastest'", "'fastest'"});
  expect_invalid_config(
      kPath + "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], torque: [0, 10]}\n",
      {"limits.torque[0]", "must be positive", "got 0"});
}

// Gravity alone needs more than 1 N m at the first knot: valid input, but no
// motion is possible. The status says so; the CLI adds "infeasible: " and exit 4.
TEST(PlanStatus, GravityAboveTheTorqueLimitIsInfeasible) {
  const auto config = twolink::io::parse_config(
      "method: optimal\n" + kPath +
          "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], torque: [1, 1]}\n",
      "config.yaml");
  const twolink::Result result = twolink::plan(config.problem, config.method);
  EXPECT_EQ(result.status.code, twolink::StatusCode::infeasible);
  EXPECT_FALSE(contains(result.status.message, "\n")) << result.status.message;
  for (const char* needle : {"torque", "gravity"})
    EXPECT_TRUE(contains(result.status.message, needle)) << result.status.message;
}

// --- The same messages from the library, without the parser --------------------

TEST(PlanErrors, KnotOutOfReachIsNamedByPlanAndPlanner) {
  const twolink::Problem problem = twolink::paper_problem({{1.0, 1.0}, {5.0, 5.0}, {2.0, 1.0}});
  const std::string m = input_error_message([&] { (void)twolink::plan(problem); });
  for (const char* needle :
       {"knot 2", "(y=5, z=5)", "out of reach", "distance 7.07107 m", "l1+l2 = 3.2 m"})
    EXPECT_TRUE(contains(m, needle)) << m;
  // Planner::plan reports the same message as a status, without throwing.
  twolink::Planner planner;
  twolink::Result result;
  const twolink::Status status = planner.plan(problem, {}, result);
  EXPECT_EQ(status.code, twolink::StatusCode::invalid_input);
  EXPECT_EQ(status.message, m);
}

TEST(Validate, LimitsAndArmNameTheItem) {
  twolink::JointLimits limits = twolink::paper_limits();
  limits.velocity[1] = 0.0;
  const std::string v = input_error_message([&] { twolink::validate(limits); });
  for (const char* needle : {"limits.velocity[1]", "joint 2", "positive", "got 0"})
    EXPECT_TRUE(contains(v, needle)) << v;
  twolink::ArmParams arm = twolink::paper_arm();
  arm.l2 = -1.6;
  const std::string a = input_error_message([&] { twolink::validate(arm); });
  for (const char* needle : {"arm.l2", "positive", "got -1.6"})
    EXPECT_TRUE(contains(a, needle)) << a;
  twolink::SpeedFitOptions fit;
  fit.iterations = -1;
  const std::string f = input_error_message([&] { twolink::validate(fit); });
  for (const char* needle : {"speed_fit.iterations", "non-negative", "got -1"})
    EXPECT_TRUE(contains(f, needle)) << f;
}

}  // namespace
