// Shared by tests/test_cli.cpp and tests/test_cli_outputs.cpp: the fixture that runs
// the real `twolink` binary in its own folder (class Cli), the small valid
// configurations and the file helpers (read_csv, read_json, snapshot, ...).
// Needs TWOLINK_CLI, TWOLINK_SOURCE_DIR and TWOLINK_TEST_DATA_DIR (tests/CMakeLists.txt).
#pragma once

#include "temp_folder.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace twolink::test::cli {

namespace fs = std::filesystem;
using nlohmann::json;

// --- Helpers ------------------------------------------------------------------

const std::string kCli = TWOLINK_CLI;
const fs::path kSourceDir = TWOLINK_SOURCE_DIR;
const fs::path kTestData = TWOLINK_TEST_DATA_DIR;

const std::string kTrajectoryHeader =
    "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,dddphi1,dddphi2,y,z,speed,profile_speed,tau1,tau2";
const std::string kKnotsHeader = "knot,t,y,z,phi1,phi2,dphi1,dphi2,speed,profile_speed,error";
const std::string kIterationsHeader = "iteration,tf,error_norm,lambda_norm";

// A small valid configuration, in pieces so a case can replace one of them.
// The middle knot turns the chords by 22.6 degrees: below the warning on sharp knots.
const std::string kPath = "path: {knots: [[1.0, 1.0], [1.5, 1.1], [2.0, 1.0]]}\n";
const std::string kLimits = "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n";
const std::string kProfile = "speed_profile: [[1, 0], [2, 0.2], [3, 0]]\n";
const std::string kValid = kPath + kLimits;

// The paper's example with its knots from tests/data/knots-61.csv (the default arm
// and tf are the paper's).
const std::string kPaperProfile =
    "speed_profile: [[1, 0.0], [6, 0.3], [26, 0.3], [29, 0.15], [33, 0.15], [36, 0.3], "
    "[56, 0.3], [61, 0.0]]\n";

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  ASSERT_TRUE(out) << "cannot write " << file;
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Every file and folder under `dir` with its contents: two equal snapshots mean
// nothing was created, removed or changed.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const auto name = fs::relative(entry.path(), dir).string();
    files[name] = entry.is_directory() ? std::string("<folder>") : read_text(entry.path());
  }
  return files;
}

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const auto end = line.find(sep, start);
    fields.push_back(line.substr(start, end - start));
    if (end == std::string::npos) return fields;
    start = end + 1;
  }
}

// A whole number field: the shortest round-trip text must read back as it was.
inline double to_double(const std::string& field) {
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  EXPECT_TRUE(!field.empty() && *end == '\0') << "not a number: '" << field << "'";
  return value;
}

struct Csv {
  std::string header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    const auto names = split(header, ',');
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << "no column " << name;
    return static_cast<std::size_t>(it - names.begin());
  }
  double number(std::size_t row, const std::string& name) const {
    return to_double(rows.at(row).at(column(name)));
  }
  std::string text(std::size_t row, const std::string& name) const {
    return rows.at(row).at(column(name));
  }
};

inline Csv read_csv(const fs::path& file) {
  const std::string text = read_text(file);
  EXPECT_FALSE(text.empty()) << file;
  EXPECT_EQ(text.back(), '\n') << file << " does not end with a newline";
  Csv csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, csv.header);
  const std::size_t width = split(csv.header, ',').size();
  while (std::getline(in, line)) {
    csv.rows.push_back(split(line, ','));
    EXPECT_EQ(csv.rows.back().size(), width) << file << " row " << csv.rows.size();
  }
  return csv;
}

inline json read_json(const fs::path& file) { return json::parse(read_text(file)); }

struct Result {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

class Cli : public test::TempFolderTest {
 protected:
  Cli() : TempFolderTest("cli") {}

  void SetUp() override {
    TempFolderTest::SetUp();
    fs::create_directories(root_ / "capture");
    fs::create_directories(work_ = root_ / "work");
  }

  /// Writes `text` to work/`name` and returns its path.
  fs::path file(const std::string& name, const std::string& text) {
    const fs::path p = work_ / name;
    fs::create_directories(p.parent_path());
    write_text(p, text);
    return p;
  }

  /// work/config.yaml. The cases were written for the paper's method, the default
  /// before `method: optimal` was: a configuration without `method:` gets
  /// `method: paper` as its last line (the lines messages name stay as written).
  fs::path config(const std::string& yaml) {
    const bool has_method = yaml.rfind("method:", 0) == 0 || contains(yaml, "\nmethod:");
    if (has_method || yaml.empty()) return file("config.yaml", yaml);
    return file("config.yaml", yaml + (yaml.back() == '\n' ? "" : "\n") + "method: paper\n");
  }

  /// Copies data/paper-61.yaml into the work folder.
  fs::path paper_config() {
    const fs::path p = work_ / "paper-61.yaml";
    fs::copy_file(kSourceDir / "data" / "paper-61.yaml", p);
    return p;
  }

  fs::path out() const { return work_ / "out"; }

  /// Runs the binary with `args` in `cwd` (the work folder by default), with the
  /// environment assignments `env` (e.g. "PATH=/x") in front of the command.
  Result run(const std::vector<std::string>& args, const fs::path& cwd = {},
             const std::string& env = "") {
    const fs::path out_file = root_ / "capture" / "stdout";
    const fs::path err_file = root_ / "capture" / "stderr";
    std::string command = "cd " + shell_quote((cwd.empty() ? work_ : cwd).string()) + " && " + env +
                          (env.empty() ? "" : " ") + shell_quote(kCli);
    for (const auto& a : args) command += " " + shell_quote(a);
    command += " <" + shell_quote("/dev/null") + " >" + shell_quote(out_file.string()) + " 2>" +
               shell_quote(err_file.string());
    const int status = std::system(command.c_str());
    Result r;
    r.code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out_file);
    r.err = read_text(err_file);
    return r;
  }

  /// `twolink plan CONFIG -o out EXTRA...`
  Result plan(const fs::path& cfg, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"plan", cfg.string(), "-o", out().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
  }

  /// Expects exit code 2, nothing on stdout, exactly one line `error: ...` on stderr
  /// holding every `needle`, and the work folder exactly as it was: checked once
  /// without the output folder and once with an output folder that holds a file.
  void expect_invalid(const std::vector<std::string>& args, const std::vector<std::string>& needles,
                      int code = 2) {
    std::string shown = "twolink";
    for (const auto& a : args) shown += " " + a;
    SCOPED_TRACE(shown);
    for (const bool existing : {false, true}) {
      SCOPED_TRACE(existing ? "output folder exists" : "no output folder");
      if (existing) {  // an earlier plan folder, which a failed run must leave as it was
        fs::create_directories(out());
        write_text(out() / ".twolink-plan", "twolink\n");
        write_text(out() / "knots.csv", "written before the run\n");
      }
      const auto before = snapshot(work_);
      const Result r = run(args);
      EXPECT_EQ(r.code, code);
      EXPECT_EQ(r.out, "");
      EXPECT_TRUE(r.err.rfind("error: ", 0) == 0) << "stderr: " << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "stderr: " << r.err;
      for (const auto& needle : needles)
        EXPECT_TRUE(contains(r.err, needle)) << "stderr lacks '" << needle << "': " << r.err;
      EXPECT_EQ(snapshot(work_), before) << "the work folder changed";
      fs::remove_all(out());
    }
  }

  /// expect_invalid for `twolink plan config.yaml -o out EXTRA...` on `yaml`.
  void expect_invalid_config(const std::string& yaml, const std::vector<std::string>& needles,
                             const std::vector<std::string>& extra = {}) {
    SCOPED_TRACE("config:\n" + yaml);
    config(yaml);
    std::vector<std::string> args{"plan", "config.yaml", "-o", "out"};
    args.insert(args.end(), extra.begin(), extra.end());
    expect_invalid(args, needles);
  }

  fs::path work_;
};

// Sample times of trajectory.csv: t_k = k / rate below tf, then tf itself.
inline void expect_sample_times(const Csv& trajectory, double rate, double tf) {
  const std::size_t n = trajectory.rows.size();
  ASSERT_GE(n, 2u);
  for (std::size_t k = 0; k + 1 < n; ++k)
    ASSERT_EQ(trajectory.number(k, "t"), static_cast<double>(k) / rate) << "row " << k;
  EXPECT_EQ(trajectory.number(n - 1, "t"), tf);
  EXPECT_LT(static_cast<double>(n - 2) / rate, tf);         // no sample missing
  EXPECT_GE(static_cast<double>(n - 1) / rate, tf - 1e-9);  // and none past tf
}

inline void expect_rel(double actual, double expected, double rel, const char* what) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected)) << what;
}

}  // namespace twolink::test::cli
