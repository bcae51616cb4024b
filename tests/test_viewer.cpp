// viewer.html: one self-contained page per plan folder. The page is checked here as
// text (nothing fetched, the embedded samples decode to trajectory.csv's values
// exactly, the size bound of a long plan, the binding limit) and through the CLI
// (`view`, `plan --view`, bad folders refused with one error line and nothing
// written); tests/browser/ checks it in a real browser.
#include "support/cli_fixture.hpp"
#include "support/viewer_page.hpp"

#include <twolink/io/config.hpp>
#include <twolink/io/csv.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/plan_folder.hpp>
#include <twolink/io/plan_writer.hpp>
#include <twolink/io/simulation_io.hpp>
#include <twolink/io/viewer.hpp>

#include <twolink/simulation.hpp>
#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace {

namespace fs = std::filesystem;
namespace pf = twolink::io::plan_folder;
using nlohmann::json;
using namespace twolink;
using test::cli::contains;

// The bound for a 60 s plan at the default output rate (100 Hz).
constexpr std::size_t kMaxPageBytes = 3'000'000;

using test::viewer::decode;
using test::viewer::embedded_data;
using test::viewer::from_base64;
using test::viewer::kDataOpen;

fs::path fresh_dir(const std::string& tag) {
  fs::path dir =
      fs::temp_directory_path() / ("twolink-test-viewer-" + std::to_string(::getpid()) + "-" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A plan folder of `config`.
fs::path write_plan(const io::Config& config, const std::string& tag) {
  const fs::path dir = fresh_dir(tag);
  const Result r = plan(config.problem, config.method);
  io::write_plan_files(dir, r, sample(r, config.output.rate), config.output.rate);
  return dir;
}

fs::path paper_folder(Method method) {
  io::Config config = io::paper_example_config(61);
  config.method.method = method;
  return write_plan(config, std::string(to_string(method)));
}

std::string message_of(const fs::path& dir) {
  try {
    io::viewer_html(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Viewer, Base64MatchesRfc4648) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : vectors) EXPECT_EQ(io::detail::base64(in), out) << in;
  const std::string all = [] {
    std::string s;
    for (int c = 0; c < 256; ++c) s.push_back(static_cast<char>(c));
    return s;
  }();
  EXPECT_EQ(from_base64(io::detail::base64(all)), all);
}

class ViewerPage : public ::testing::TestWithParam<Method> {};

TEST_P(ViewerPage, IsSelfContainedAndHoldsTrajectoryCsvExactly) {
  const fs::path dir = paper_folder(GetParam());
  const std::string html = io::viewer_html(dir);
  // Nothing fetched: no address, no external script or style sheet.
  EXPECT_FALSE(contains(html, "http://"));
  EXPECT_FALSE(contains(html, "https://"));
  EXPECT_FALSE(contains(html, "<script src"));
  EXPECT_FALSE(contains(html, "rel=\"stylesheet\""));
  EXPECT_TRUE(contains(html, "uPlot"));  // the plotting library is inside
  EXPECT_EQ(html.find(kDataOpen), html.rfind(kDataOpen));

  const json data = embedded_data(html);
  const io::CsvColumns csv = io::read_csv_columns(dir / "trajectory.csv", pf::kTrajectory.header);
  const json summary = json::parse(test::cli::read_text(dir / "summary.json"));
  EXPECT_EQ(data["duration"].get<double>(), summary["final"]["tf"].get<double>());
  EXPECT_EQ(data["method"], summary["method"]);
  EXPECT_EQ(data["status"]["code"], summary["status"]["code"]);
  EXPECT_EQ(data["samples"]["count"].get<std::size_t>(), csv.rows());
  const json& columns = data["samples"]["columns"];
  for (const char* name : {"t", "phi1", "phi2", "dphi1", "dphi2", "ddphi1", "ddphi2", "y", "z"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(columns.at(name).at("dtype"), "float64");
    EXPECT_EQ(decode(columns.at(name)), csv.col(name));  // bit for bit
  }
  for (const char* name : {"dddphi1", "dddphi2", "speed", "profile_speed", "tau1", "tau2"}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(columns.at(name).at("dtype"), "float32");
    const auto values = decode(columns.at(name));
    ASSERT_EQ(values.size(), csv.rows());
    for (std::size_t r = 0; r < values.size(); ++r)
      ASSERT_EQ(values[r], static_cast<double>(static_cast<float>(csv.col(name)[r])))
          << "row " << r;
  }
  // The knots as knots.csv has them, the arm as plan.json.
  const io::CsvColumns knots = io::read_csv_columns(dir / "knots.csv", pf::kKnots.header);
  EXPECT_EQ(data["knots"]["y"].get<std::vector<double>>(), knots.col("y"));
  EXPECT_EQ(data["knots"]["z"].get<std::vector<double>>(), knots.col("z"));
  const json plan = json::parse(test::cli::read_text(dir / "plan.json"));
  EXPECT_EQ(data["arm"]["l1"], plan["arm"]["l1"]);
  fs::remove_all(dir);
}

// The binding limit is the largest ratio summary.json reports, and its pose is at
// the sample where that quantity peaks.
TEST_P(ViewerPage, BindingLimitIsTheLargestRatioAtItsPeakSample) {
  const fs::path dir = paper_folder(GetParam());
  const json data = embedded_data(io::viewer_html(dir));
  const json summary = json::parse(test::cli::read_text(dir / "summary.json"));
  const io::CsvColumns csv = io::read_csv_columns(dir / "trajectory.csv", pf::kTrajectory.header);
  double best = -1.0;
  std::string quantity, column;
  int joint = 0;
  for (const auto& [q, prefix] : {std::pair{"velocity", "dphi"}, {"acceleration", "ddphi"}})
    for (int j = 0; j < 2; ++j)
      if (const double r = summary["final"][std::string(q) + "_ratio"][j].get<double>(); r > best) {
        best = r;
        quantity = q;
        joint = j + 1;
        column = prefix + std::to_string(j + 1);
      }
  const json& b = data["binding"];
  EXPECT_EQ(b["quantity"], quantity);
  EXPECT_EQ(b["joint"], joint);
  EXPECT_EQ(b["ratio"].get<double>(), best);
  const auto& values = csv.col(column);
  std::size_t peak = 0;
  for (std::size_t r = 0; r < values.size(); ++r)
    if (std::abs(values[r]) > std::abs(values[peak])) peak = r;
  EXPECT_EQ(b["t"].get<double>(), csv.col("t")[peak]);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, ViewerPage, ::testing::Values(Method::paper, Method::optimal),
                         [](const auto& param) { return std::string(to_string(param.param)); });

// A 60 s plan at the default 100 Hz: the paper's path without its profile, the
// limits lowered until the scaled duration passes 60 s (with tight scaling, velocity
// by a and acceleration by a^2 stretch time by 1/a).
TEST(Viewer, SixtySecondPlanStaysBelowThreeMegabytes) {
  io::Config config = io::paper_example_config(61);
  config.problem.profile.reset();
  config.method.paper.linear_scaling = LinearScalingVariant::tight;
  constexpr double a = 0.85;  // the unchanged limits give about 55 s
  for (int j = 0; j < 2; ++j) {
    config.problem.limits.velocity[j] *= a;
    config.problem.limits.acceleration[j] *= a * a;
  }
  const fs::path dir = write_plan(config, "sixty");
  const json summary = json::parse(test::cli::read_text(dir / "summary.json"));
  ASSERT_GE(summary["final"]["tf"].get<double>(), 60.0);
  ASSERT_LE(summary["final"]["tf"].get<double>(), 90.0);  // near 60 s, not far beyond
  EXPECT_EQ(config.output.rate, 100.0);
  const std::string html = io::viewer_html(dir);
  EXPECT_LT(html.size(), kMaxPageBytes);
  // Without a profile there is no profile column to carry.
  EXPECT_FALSE(embedded_data(html)["samples"]["columns"].contains("profile_speed"));
  fs::remove_all(dir);
}

TEST(Viewer, WriteReplacesThePageAtomicallyAndLeavesNoTemporary) {
  const fs::path dir = paper_folder(Method::optimal);
  test::cli::write_text(dir / "viewer.html", "an older page");
  EXPECT_EQ(io::write_viewer(dir), dir / "viewer.html");
  // One of twolink's own files of a plan folder, so that a later run may replace it.
  const auto own = pf::optional_files();
  EXPECT_TRUE(std::any_of(own.begin(), own.end(),
                          [](const pf::File& f) { return f.name == "viewer.html"; }));
  EXPECT_EQ(test::cli::read_text(dir / "viewer.html"), io::viewer_html(dir));
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_FALSE(contains(entry.path().filename().string(), ".tmp-")) << entry.path();
  // Elsewhere, with a title of its own that must not end or change the script.
  const fs::path other = dir / "elsewhere.html";
  const std::string title = "my plan </script><!-- <script> https://example.org";
  io::write_viewer(dir, other, title);
  const std::string page = test::cli::read_text(other);
  EXPECT_EQ(embedded_data(page)["title"], title);
  EXPECT_FALSE(contains(page, "https://"));
  EXPECT_EQ(embedded_data(test::cli::read_text(dir / "viewer.html"))["title"],
            dir.filename().string());
  fs::remove_all(dir);
}

// Bad folders and files: an InputError naming the file and the problem, nothing written.
TEST(Viewer, BadFoldersAreRefusedWithTheirProblem) {
  const fs::path missing = fs::temp_directory_path() / "twolink-test-viewer-no-such-folder";
  fs::remove_all(missing);
  EXPECT_TRUE(contains(message_of(missing), "no such folder")) << message_of(missing);

  const fs::path empty = fresh_dir("empty");
  EXPECT_TRUE(contains(message_of(empty), "has no summary.json")) << message_of(empty);

  const auto broken = [](const std::string& file,
                         const std::function<std::string(std::string)>& edit,
                         const std::vector<std::string>& needles) {
    SCOPED_TRACE(file);
    const fs::path dir = paper_folder(Method::optimal);
    test::cli::write_text(dir / file, edit(test::cli::read_text(dir / file)));
    const std::string message = message_of(dir);
    for (const auto& needle : needles) EXPECT_TRUE(contains(message, needle)) << message;
    EXPECT_THROW(io::write_viewer(dir), InputError);
    EXPECT_FALSE(fs::exists(dir / "viewer.html"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()),
              static_cast<std::ptrdiff_t>(pf::common_files().size() + 1));
    fs::remove_all(dir);
  };
  const auto replace_line = [](int line, const std::string& with) {
    return [=](std::string text) {
      std::size_t at = 0;
      for (int k = 1; k < line; ++k) at = text.find('\n', at) + 1;
      return text.replace(at, text.find('\n', at) - at, with);
    };
  };
  broken("summary.json", [](const std::string&) { return std::string("{\"method\": "); },
         {"summary.json"});
  // A sample whose time goes back, and one with an empty angle.
  broken("trajectory.csv", replace_line(4, "0.005,0,0,0,0,0,0,0,0,1,1,0,,0,0"),
         {"trajectory.csv line 4", "does not follow"});
  broken("trajectory.csv", replace_line(3, "0.01,,0,0,0,0,0,0,0,1,1,0,,0,0"),
         {"trajectory.csv line 3", "phi1 is empty"});
  // A trajectory that stops before the plan's end.
  broken("trajectory.csv",
         [](std::string text) {
           text.pop_back();
           return text.substr(0, text.rfind('\n') + 1);
         },
         {"trajectory.csv ends at", "final.tf"});
  fs::remove_all(empty);
}

TEST(Viewer, OutputThatIsAFolderIsRefused) {
  const fs::path dir = paper_folder(Method::optimal);
  fs::create_directories(dir / "a-folder");
  try {
    io::write_viewer(dir, dir / "a-folder");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "is a folder")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "viewer.html"));
  fs::remove_all(dir);
}

// ---- the cell ------------------------------------------------------------------

const fs::path kCellExamples = test::cli::kSourceDir / "examples" / "cell";

fs::path cell_folder(const std::string& example) {
  return write_plan(io::load_config_file((kCellExamples / (example + ".yaml")).string()), example);
}

// The conveyor's cell as the page gets it: its radii, clearance, shapes and motion
// laws, the closest approach and the waits of summary.json, and trajectory.csv's
// clearance column exactly (float64).
TEST(Viewer, CellPlanCarriesTheCellItsWaitsAndTheClearanceColumn) {
  const fs::path dir = cell_folder("conveyor");
  const json data = embedded_data(io::viewer_html(dir));
  const json summary = json::parse(test::cli::read_text(dir / "summary.json"));
  ASSERT_TRUE(data.contains("cell"));
  const json& cell = data["cell"];
  EXPECT_EQ(cell["link_radius"], json::array({0.03, 0.025}));
  EXPECT_EQ(cell["tool_radius"], 0.04);
  EXPECT_EQ(cell["clearance"], 0.01);
  ASSERT_EQ(cell["obstacles"].size(), 2u);
  EXPECT_EQ(cell["obstacles"][0], json::parse(R"({"name": "fixture",
      "circle": {"center": [0.45, -0.3], "radius": 0.04}})"));
  EXPECT_EQ(cell["obstacles"][1], json::parse(R"({"name": "part",
      "circle": {"center": [0.15, -0.05], "radius": 0.03},
      "motion": {"waypoints": [[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]}})"));
  EXPECT_EQ(cell["min_clearance"], summary["final"]["min_clearance"]);
  ASSERT_EQ(cell["waits"].size(), 1u);  // the arm rests once for the part
  EXPECT_EQ(cell["waits"], summary["cell"]["waits"]);
  EXPECT_EQ(cell["delay_s"], summary["cell"]["delay_s"]);
  const io::CsvColumns csv =
      io::read_csv_columns(dir / "trajectory.csv", pf::kCellTrajectory.header);
  EXPECT_EQ(data["samples"]["columns"]["clearance"]["dtype"], "float64");
  EXPECT_EQ(decode(data["samples"]["columns"]["clearance"]), csv.col("clearance"));
  fs::remove_all(dir);
}

// A static cell with a polygon: no waits, no delay; a plan without a cell has no
// cell entry and no clearance column.
TEST(Viewer, StaticCellHasNoWaitsAndAPlainPlanNoCell) {
  const fs::path dir = cell_folder("scara_fixture");
  const json cell = embedded_data(io::viewer_html(dir))["cell"];
  EXPECT_EQ(cell["obstacles"][1]["name"], "wall");
  EXPECT_EQ(cell["obstacles"][1]["polygon"],
            json::parse("[[0.56, -0.2], [0.6, -0.2], [0.6, 0.2], [0.56, 0.2]]"));
  EXPECT_FALSE(cell["obstacles"][1].contains("motion"));
  EXPECT_FALSE(cell.contains("waits"));
  EXPECT_FALSE(cell.contains("delay_s"));
  fs::remove_all(dir);
  const fs::path plain = paper_folder(Method::optimal);
  const json data = embedded_data(io::viewer_html(plain));
  EXPECT_FALSE(data.contains("cell"));
  EXPECT_FALSE(data["samples"]["columns"].contains("clearance"));
  fs::remove_all(plain);
}

// A cell in summary.json that does not parse: the file and the key named, no page.
TEST(Viewer, MalformedCellIsRefusedNamingTheFileAndTheKey) {
  const auto refused = [](const std::function<void(json&)>& edit,
                          const std::vector<std::string>& needles) {
    const fs::path dir = cell_folder("conveyor");
    json summary = json::parse(test::cli::read_text(dir / "summary.json"));
    edit(summary);
    test::cli::write_text(dir / "summary.json", summary.dump());
    const std::string message = message_of(dir);
    for (const auto& needle : needles) EXPECT_TRUE(contains(message, needle)) << message;
    EXPECT_THROW(io::write_viewer(dir), InputError);
    EXPECT_FALSE(fs::exists(dir / "viewer.html"));
    fs::remove_all(dir);
  };
  refused([](json& s) { s["cell"]["obstacles"][1]["circle"]["radius"] = -0.03; },
          {"summary.json /cell", "obstacle 'part' circle.radius", "-0.03"});
  refused([](json& s) { s["cell"]["link_radius"] = "wide"; },
          {"summary.json /cell", "cell.link_radius"});
  refused([](json& s) { s["cell"]["obstacles"][1]["motion"]["waypoints"][1][0] = -1.0; },
          {"summary.json /cell", "obstacle 'part' motion.waypoints[1]", "must increase"});
  refused([](json& s) { s["cell"]["waits"][0]["t_end"] = "later"; },
          {"summary.json", "/cell/waits/0/t_end", "not a finite number"});
  refused(
      [](json& s) {
        s["cell"]["waits"][0]["t_end"] = s["cell"]["waits"][0]["t_start"].get<double>() - 0.1;
      },
      {"summary.json", "/cell/waits/0/t_end = ", "s is before t_start"});
}

// ---- the command line ----------------------------------------------------------

using test::cli::Cli;

TEST_F(Cli, PlanWithViewWritesThePageNamedAfterTheFolder) {
  const test::cli::Result r = plan(paper_config(), {"--view"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "viewer.html")) << r.out;
  const json data = embedded_data(test::cli::read_text(out() / "viewer.html"));
  EXPECT_EQ(data["title"], "out");  // not the temporary folder it was written in
  EXPECT_EQ(data["method"], "paper");
}

TEST_F(Cli, ViewWritesThePageOfAnExistingPlanFolder) {
  ASSERT_EQ(plan(paper_config(), {"--set", "method=optimal"}).code, 0);
  ASSERT_FALSE(fs::exists(out() / "viewer.html"));
  const test::cli::Result r = run({"view", "out"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote out/viewer.html\n");
  EXPECT_EQ(embedded_data(test::cli::read_text(out() / "viewer.html"))["method"], "optimal");
  const test::cli::Result elsewhere = run({"view", "out", "-o", "page.html"});
  ASSERT_EQ(elsewhere.code, 0) << elsewhere.err;
  EXPECT_TRUE(fs::is_regular_file(work_ / "page.html"));
}

// summary.json's cell.waits and cell.delay_s (moving obstacles) are results beside the
// cell's keys: `plan --view` and `check` read the folder back (both once refused them).
TEST_F(Cli, PlanWithMovingObstaclesIsViewedAndChecked) {
  const std::string conveyor = (kCellExamples / "conveyor.yaml").string();
  const test::cli::Result r = run({"plan", conveyor, "-o", "out", "--view", "-q"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(embedded_data(test::cli::read_text(out() / "viewer.html"))["cell"]["waits"].size(), 1u);
  const test::cli::Result check = run({"check", "out"});
  EXPECT_EQ(check.code, 0) << check.err;
  EXPECT_TRUE(contains(check.out, "obstacle 'part'")) << check.out;
}

TEST_F(Cli, ViewRefusesBadFoldersWithOneErrorLine) {
  expect_invalid({"view", "missing"}, {"'missing'", "no such folder"});
  fs::create_directories(work_ / "notaplan");
  test::cli::write_text(work_ / "notaplan" / "notes.txt", "not a plan\n");
  expect_invalid({"view", "notaplan"}, {"'notaplan'", "summary.json"});
  test::cli::write_text(work_ / "notaplan" / "summary.json", "{\"method\": 3}\n");
  expect_invalid({"view", "notaplan"}, {"summary.json", "/method"});
  expect_invalid({"view"}, {"dir"});
  expect_invalid({"plan", "x.yaml", "--json", "--view"}, {"--view", "--json"});
}

}  // namespace

namespace {

// A folder that `twolink simulate` has run in carries the executed motion: the
// page gets it as the ghost arm's columns, exactly simulation.csv's.
TEST(Viewer, SimulationBesideThePlanIsTheGhostArm) {
  const fs::path dir = paper_folder(Method::optimal);
  EXPECT_FALSE(embedded_data(io::viewer_html(dir)).contains("simulation"));
  const io::Config config = io::paper_example_config(61);
  MethodOptions options = config.method;
  options.method = Method::optimal;
  const Result r = plan(config.problem, options);
  SimulationOptions o;
  o.real_arm = o.planned_arm = r.problem.arm;
  o.duration = r.duration;
  o.rate = 100.0;
  o.gains = critically_damped_gains(r.problem.arm, r.knot_angles.front(), 10.0);
  const SimulationResult sim = simulate(reference_of(r), o);
  test::cli::write_text(dir / "simulation.csv", io::simulation_csv(sim));
  const json data = embedded_data(io::viewer_html(dir));
  ASSERT_TRUE(data.contains("simulation"));
  const auto t = decode(data["simulation"]["columns"]["t"]);
  const auto phi1 = decode(data["simulation"]["columns"]["phi1"]);
  ASSERT_EQ(t.size(), sim.samples.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i], sim.samples[i].t);
    EXPECT_EQ(phi1[i], sim.samples[i].phi[0]);
  }
  fs::remove_all(dir);
}

}  // namespace
