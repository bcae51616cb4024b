// Golden outputs: each method's plan folder on the repository's example
// configurations, pinned from 0.2.0, before the method seam was restructured
// (tests/golden/*.json), so that a restructuring is shown to change nothing. Each
// file holds summary.json and plan.json whole, and of every CSV file (trajectory,
// knots, waypoints, the paper method's stages) its line count and 41 rows spread
// evenly over it, and the line count of the ROS file.
//
// A deliberate change of results regenerates them: TWOLINK_GOLDEN_UPDATE=1 rewrites
// the files, and the commit says why the numbers moved.
#include <twolink/io/config.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/plan_writer.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using nlohmann::json;
using namespace twolink;

// Round-off of a reordered computation: far below any change of method.
constexpr double kRelative = 1e-9;
constexpr double kAbsolute = 1e-11;
// Keys whose values are not results: the version changes with every release, the
// jerk-limited solve's wall time with every run.
const char* const kIgnored[] = {"twolink_version", "solve_time_s"};

struct Case {
  const char* name;
  const char* config;  // relative to the source folder; empty: the paper's example
  const char* overrides;
};

const Case kCases[] = {
    {"paper-61", "", ""},
    {"paper-121", "", ""},
    {"paper-61-optimal", "", "method=optimal"},
    {"own-arm-paper", "docs/own-arm.yaml", ""},
    {"own-arm-optimal", "docs/own-arm.yaml", "method=optimal"},
    {"scara-paper", "examples/scara/scara.yaml", ""},
    {"scara-optimal", "examples/scara/scara-optimal.yaml", ""},
    {"path-h-optimal", "docs/jerk-h61/path-h.yaml", ""},
    {"path-h-torque", "docs/jerk-h61/path-h.yaml", "limits.torque=[130, 75]"},
    {"path-h-paper-torque", "docs/jerk-h61/path-h.yaml", "method=paper;limits.torque=[130, 75]"},
    {"path-h-jerk", "docs/jerk-h61/path-h-jerk.yaml", ""},
};

std::string source(const std::string& relative) {
  return std::string(TWOLINK_SOURCE_DIR) + "/" + relative;
}

io::Config load(const Case& c) {
  io::Overrides overrides;
  std::stringstream list(c.overrides);
  for (std::string item; std::getline(list, item, ';');)
    if (!item.empty()) overrides.push_back(item);
  const std::string name = c.name;
  if (std::string(c.config).empty()) {
    const int knots = name.find("121") != std::string::npos ? 121 : 61;
    return io::parse_config(std::string(io::paper_example_yaml(knots)), "paper example", ".",
                            overrides);
  }
  return io::load_config_file(source(c.config), overrides);
}

// A CSV file's rows as arrays of numbers (an empty field is null), `count` rows
// spread evenly over the file (all of them when it has fewer).
json csv_rows(const std::filesystem::path& file, int count) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // the header: the writer's, pinned by the plan-folder tests
  std::vector<json> rows;
  while (std::getline(in, line)) {
    json row = json::array();
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      row.push_back(f.empty() ? json(nullptr) : json(std::stod(f)));
    if (!line.empty() && line.back() == ',') row.push_back(nullptr);
    rows.push_back(row);
  }
  json out = json::array();
  const auto n = rows.size();
  if (n <= static_cast<std::size_t>(count)) {
    for (auto& r : rows) out.push_back(r);
    return out;
  }
  for (int k = 0; k < count; ++k)
    out.push_back(rows[static_cast<std::size_t>(
        std::llround(static_cast<double>(k) * static_cast<double>(n - 1) / (count - 1)))]);
  return out;
}

std::size_t line_count(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Every file of the plan folder: the JSON files whole, the CSV files' row counts and
// up to 41 rows each.
json outputs(const Case& c) {
  const io::Config config = load(c);
  const Result result = plan(config.problem, config.method);
  const auto samples = sample(result, config.output.rate);
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("twolink-golden-") + c.name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  io::write_plan_files(dir, result, samples, config.output.rate);
  std::ofstream(dir / "joint_trajectory.yaml") << io::joint_trajectory_yaml(result, config.joints);
  json out;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const auto& name : names) {
    const auto file = dir / name;
    if (name.size() > 5 && name.substr(name.size() - 5) == ".json") {
      std::ifstream in(file);
      out[name] = json::parse(in);
      // plan.json repeats summary.json and every sample (one file, one plan):
      // those are pinned as summary.json and trajectory.csv.
      if (name == "plan.json") out[name].erase("summary"), out[name].erase("trajectory");
    } else if (name.size() > 4 && name.substr(name.size() - 4) == ".csv") {
      out[name] = {{"lines", line_count(file)}, {"rows", csv_rows(file, 41)}};
    } else if (name == "joint_trajectory.yaml") {
      out[name] = {{"lines", line_count(file)}};
    }
  }
  std::filesystem::remove_all(dir);
  return out;
}

bool ignored(const std::string& key) {
  for (const char* k : kIgnored)
    if (key == k) return true;
  return false;
}

// Every value of `golden` must be in `actual` (keys added since are allowed).
void compare(const json& golden, const json& actual, const std::string& where) {
  if (golden.is_number() && actual.is_number()) {
    const double g = golden.get<double>(), a = actual.get<double>();
    EXPECT_LE(std::abs(a - g), kAbsolute + kRelative * std::abs(g))
        << where << ": golden " << g << ", now " << a;
    return;
  }
  ASSERT_EQ(golden.type_name(), std::string(actual.type_name())) << where;
  if (golden.is_object()) {
    for (const auto& [key, value] : golden.items()) {
      if (ignored(key)) continue;
      ASSERT_TRUE(actual.contains(key)) << where << "." << key << " is gone";
      compare(value, actual.at(key), where + "." + key);
    }
  } else if (golden.is_array()) {
    ASSERT_EQ(golden.size(), actual.size()) << where << ": array size";
    for (std::size_t i = 0; i < golden.size(); ++i)
      compare(golden[i], actual[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(golden, actual) << where;
  }
}

class Golden : public ::testing::TestWithParam<Case> {};

TEST_P(Golden, OutputsMatchThePinnedRelease) {
  const Case& c = GetParam();
  const std::string file = source(std::string("tests/golden/") + c.name + ".json");
  const json actual = outputs(c);
  if (const char* update = std::getenv("TWOLINK_GOLDEN_UPDATE"); update && update[0] == '1') {
    std::ofstream(file) << actual.dump(1) << "\n";
    GTEST_SKIP() << "rewrote " << file;
  }
  std::ifstream in(file);
  ASSERT_TRUE(in) << "missing " << file << " (TWOLINK_GOLDEN_UPDATE=1 writes it)";
  const json golden = json::parse(in);
  compare(golden, actual, c.name);
}

INSTANTIATE_TEST_SUITE_P(Examples, Golden, ::testing::ValuesIn(kCases), [](const auto& case_info) {
  std::string n = case_info.param.name;
  for (char& ch : n)
    if (ch == '-') ch = '_';
  return n;
});

}  // namespace
