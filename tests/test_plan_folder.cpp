// The plan folder round trip: write_plan_files writes exactly the files each
// built-in method's folder holds (files_of below), each with its header, and
// read_plan_folder reads them back and rejects a folder missing any of them.
#include <twolink/io/config.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_folder_reader.hpp>
#include <twolink/io/plan_writer.hpp>

#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace {

namespace fs = std::filesystem;
namespace pf = twolink::io::plan_folder;

// The files of each built-in method's folder: the common ones, and the paper
// method's report tables (its stages before the final motion).
std::vector<pf::File> files_of(const twolink::Method& method) {
  auto files = pf::common_files();
  if (method == twolink::Method::paper)
    for (const pf::File* f : {&pf::kIterations, &pf::kInitialTrajectory, &pf::kIterationKnots})
      files.push_back(*f);
  return files;
}
using nlohmann::json;
using namespace twolink;

std::string read_file(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string first_line(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::string line;
  std::getline(in, line);
  return line;
}

fs::path fresh_dir(const std::string& tag) {
  static std::mt19937 rng(std::random_device{}());
  fs::path dir = fs::temp_directory_path() /
                 ("twolink-test-plan-folder-" + tag + "-" + std::to_string(rng() % 100000000));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Written {
  Result result;
  std::vector<Sample> samples;
};

Written write_folder(const fs::path& dir, Method method) {
  io::Config config = io::paper_example_config(61);
  config.method.method = method;
  Written w{plan(config.problem, config.method), {}};
  w.samples = sample(w.result, config.output.rate);
  fs::create_directories(dir);
  io::write_plan_files(dir, w.result, w.samples, config.output.rate);
  return w;
}

std::string message_of(const fs::path& dir) {
  try {
    io::read_plan_folder(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

class PlanFolderRoundTrip : public ::testing::TestWithParam<Method> {};

TEST_P(PlanFolderRoundTrip, ExactlyTheMethodsFilesWithTheirHeaders) {
  const Method method = GetParam();
  const fs::path dir = fresh_dir(std::string(to_string(method)));
  const Written w = write_folder(dir, method);

  std::vector<std::string> expected{std::string(pf::kMarker)};
  for (const pf::File& f : files_of(method)) {
    SCOPED_TRACE(std::string(f.name));
    expected.emplace_back(f.name);
    ASSERT_TRUE(fs::is_regular_file(dir / f.name));
    if (f.header.empty()) {
      EXPECT_TRUE(json::accept(read_file(dir / f.name)));
    } else {
      EXPECT_EQ(first_line(dir / f.name), f.header);
      EXPECT_NO_THROW(io::read_csv_columns(dir / f.name, f.header));
    }
  }
  std::vector<std::string> on_disk;
  for (const auto& e : fs::directory_iterator(dir)) on_disk.push_back(e.path().filename().string());
  std::sort(expected.begin(), expected.end());
  std::sort(on_disk.begin(), on_disk.end());
  EXPECT_EQ(on_disk, expected);

  const io::PlanFolder p = io::read_plan_folder(dir);
  EXPECT_EQ(p.method, method.name());
  EXPECT_EQ(p.knot_count, 61u);
  EXPECT_EQ(p.knots.rows(), 61u);
  EXPECT_EQ(p.trajectory.rows(), w.samples.size());
  EXPECT_EQ(p.trajectory.col("t").back(), w.result.duration);
  EXPECT_EQ(p.final_tf, w.result.duration);
  EXPECT_EQ(p.trajectory.col("dddphi2")[7], w.samples[7].dddphi[1]);
  EXPECT_EQ(p.l1, 1.6);
  EXPECT_EQ(p.velocity_limit[1], 0.5);
  EXPECT_FALSE(p.torque_limit);
  EXPECT_FALSE(p.jerk_limit);  // the paper example has none
  EXPECT_TRUE(p.has_profile);
  EXPECT_EQ(p.breakpoints.size(), 8u);
  const bool paper = method == Method::paper;
  EXPECT_EQ(p.initial.has_value(), paper);
  EXPECT_EQ(p.iterations.has_value(), paper);
  EXPECT_EQ(p.iteration_knots.has_value(), paper);
  EXPECT_EQ(p.initial_tf.has_value(), paper);
  EXPECT_EQ(p.has_speed_fit(), paper);
  EXPECT_TRUE(p.waypoints.has_value());  // both methods write the ROS points
  if (paper) {
    EXPECT_EQ(p.best_iteration, w.result.details_as<PaperDetails>()->speed_fit->best_iteration);
    EXPECT_EQ(*p.initial_tf, w.result.details_as<PaperDetails>()->initial.duration());
  } else {
    // waypoints.csv holds the points of the ROS export, chosen for quintic interpolation.
    EXPECT_EQ(p.waypoints->rows(), io::joint_trajectory_points(w.result).size());
  }
  fs::remove_all(dir);
}

TEST_P(PlanFolderRoundTrip, MissingFileIsNamed) {
  const Method method = GetParam();
  const fs::path root = fresh_dir(std::string(to_string(method)) + "-missing");
  write_folder(root / "plan", method);
  for (const pf::File& f : files_of(method)) {
    SCOPED_TRACE(std::string(f.name));
    const fs::path copy = root / "copy";
    fs::remove_all(copy);
    fs::copy(root / "plan", copy, fs::copy_options::recursive);
    fs::remove(copy / f.name);
    const std::string message = message_of(copy);
    EXPECT_NE(message.find(std::string(f.name)), std::string::npos) << message;
    EXPECT_NE(message.find(copy.string()), std::string::npos) << message;
  }
  fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Methods, PlanFolderRoundTrip,
                         ::testing::Values(Method::paper, Method::optimal),
                         [](const ::testing::TestParamInfo<Method>& i) {
                           return std::string(to_string(i.param));
                         });

TEST(PlanFolderReader, MethodComesFromTheSummary) {
  const fs::path root = fresh_dir("method");
  write_folder(root / "plan", Method::optimal);
  // An optimal folder whose summary claims another method disagrees with plan.json.
  const fs::path summary = root / "plan" / pf::kSummary.name;
  json s = json::parse(read_file(summary));
  s["method"] = "paper";
  std::ofstream(summary) << s.dump(2);
  EXPECT_NE(message_of(root / "plan").find("summary.json of method paper"), std::string::npos)
      << message_of(root / "plan");
  s["method"] = "fastest";
  std::ofstream(summary) << s.dump(2);
  EXPECT_NE(message_of(root / "plan").find("summary.json of method fastest"), std::string::npos);
  // A summary that lists a file the folder lacks names it.
  s["method"] = "optimal";
  s["files"].push_back("iterations.csv");
  std::ofstream(summary) << s.dump(2);
  EXPECT_NE(message_of(root / "plan").find("iterations.csv"), std::string::npos);
  s["files"].erase(s["files"].size() - 1);
  s.erase("method");
  std::ofstream(summary) << s.dump(2);
  EXPECT_NE(message_of(root / "plan").find("/method"), std::string::npos);
  fs::remove_all(root);
}

TEST(PlanFolderReader, MissingOrEmptyFolderIsNotAPlanFolder) {
  const fs::path root = fresh_dir("none");
  EXPECT_NE(message_of(root / "missing").find("not a plan folder"), std::string::npos);
  EXPECT_NE(message_of(root).find("not a plan folder"), std::string::npos);
  fs::remove_all(root);
}

TEST(PlanFolderReader, OldTrajectoryHeaderIsRejectedNamingTheColumn) {
  const fs::path root = fresh_dir("header");
  write_folder(root / "plan", Method::optimal);
  const fs::path traj = root / "plan" / pf::kTrajectory.name;
  std::string text = read_file(traj);
  text.replace(0, text.find('\n'),
               "t,phi1,phi2,dphi1,dphi2,ddphi1,ddphi2,y,z,speed,profile_speed,tau1,tau2");
  std::ofstream(traj, std::ios::binary) << text;
  const std::string message = message_of(root / "plan");
  EXPECT_NE(message.find("(column 8 is 'y', expected 'dddphi1')"), std::string::npos) << message;
  fs::remove_all(root);
}

// ---------------------------------------------------------------------------
// The CSV table reader
// ---------------------------------------------------------------------------

std::string csv_error(const std::string& text, std::string_view header) {
  try {
    io::parse_csv_columns(text, "f.csv", header);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CsvColumns, ReadsNamedColumnsEmptyFieldsAsNaN) {
  const auto t = io::parse_csv_columns("a,b\r\n1,2\n\n-3.5e-1,\n", "f.csv", "a,b");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.col("a")[1], -0.35);
  EXPECT_EQ(t.col("b")[0], 2.0);
  EXPECT_TRUE(std::isnan(t.col("b")[1]));
  EXPECT_THROW((void)t.col("c"), InputError);
  EXPECT_EQ(io::parse_csv_columns("a,b\n", "f.csv", "a,b").rows(), 0u);
}

TEST(CsvColumns, StrictMessagesNameFileLineAndColumn) {
  EXPECT_EQ(csv_error("", "a,b"), "f.csv is empty (expected the header 'a,b')");
  EXPECT_EQ(csv_error("a,c\n", "a,b"),
            "f.csv:1: expected the header 'a,b', got 'a,c' (column 2 is 'c', expected 'b')");
  EXPECT_EQ(csv_error("a\n", "a,b"),
            "f.csv:1: expected the header 'a,b', got 'a' (column 2 is missing, expected 'b')");
  EXPECT_EQ(csv_error("a,b,c\n", "a,b"),
            "f.csv:1: expected the header 'a,b', got 'a,b,c' (column 3 is 'c', expected no "
            "column)");
  EXPECT_EQ(csv_error("a,b\n1,2\n3\n", "a,b"), "f.csv:3: expected 2 values 'a,b', got '3'");
  EXPECT_EQ(csv_error("a,b\n1,x\n", "a,b"), "f.csv:2: column 2 (b): 'x' is not a number");
  EXPECT_EQ(csv_error("a,b\n1,inf\n", "a,b"), "f.csv:2: column 2 (b): 'inf' is not finite");
  // Blanks around a field are ignored, as in the knots file.
  EXPECT_EQ(csv_error("a,b\n1 ,2\n", "a,b"), "(no error)");
}

}  // namespace
