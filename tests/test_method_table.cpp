// The method table: a method registered from outside the library (here, in the
// test) plans through the planner, reads its options from a configuration, and
// goes through the unchanged writers: plan folder, ROS file, figures. The method
// is "constant_speed": the path parameter (tip chord length) at a constant speed
// with acceleration ramps at both ends, a trapezoid in s, on the knots' path.
#include <twolink/io/config.hpp>
#include <twolink/io/figures.hpp>
#include <twolink/io/gnuplot.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/plan_folder_reader.hpp>
#include <twolink/io/plan_writer.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <any>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using namespace twolink;
namespace fs = std::filesystem;

struct ConstantSpeedOptions {
  double speed = 0.1;         // [m/s] of chord length
  double acceleration = 0.5;  // [m/s^2] of the ramps
};

// What the method reports beside the motion.
struct ConstantSpeedDetails {
  double cruise_speed = 0.0;   // [m/s], lower than asked where the path is short
  double ramp_distance = 0.0;  // [m]
};

const Method kConstantSpeed{"constant_speed"};

ConstantSpeedOptions options_of(const MethodOptions& o) {
  const auto it = o.more.find(kConstantSpeed.name());
  return it == o.more.end() ? ConstantSpeedOptions{}
                            : std::any_cast<ConstantSpeedOptions>(it->second);
}

// Time and speed of the trapezoid at path parameter s.
struct LawPoint {
  double t, sdot;
};
LawPoint trapezoid(double s, double length, double v, double a, double ramp) {
  if (s <= ramp) return {std::sqrt(2.0 * s / a), std::sqrt(2.0 * a * s)};
  const double cruise_end = length - ramp;
  if (s <= cruise_end) return {v / a + (s - ramp) / v, v};
  const double left = std::max(0.0, length - s);  // distance to go, decelerating
  return {v / a + (cruise_end - ramp) / v + (v - std::sqrt(2.0 * a * left)) / a,
          std::sqrt(2.0 * a * left)};
}

void plan_constant_speed(const Problem& p, const MethodOptions& options, MethodWorkspace*,
                         Result& r) {
  const ConstantSpeedOptions o = options_of(options);
  r = Result{};
  r.method = kConstantSpeed;
  r.problem = p;
  r.knot_angles = inverse_kinematics(p.arm, p.knots, p.elbow);
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < p.knots.size(); ++i)
    s.push_back(s.back() + (p.knots[i] - p.knots[i - 1]).norm());
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<double> angle;
    for (const Vec2& q : r.knot_angles) angle.push_back(q[static_cast<int>(j)]);
    r.motion.path[j] =
        CubicSpline(s, angle, BoundaryCondition::not_a_knot(), BoundaryCondition::not_a_knot());
  }
  const double length = s.back();
  const double v = std::min(o.speed, std::sqrt(o.acceleration * length));
  const double ramp = v * v / (2.0 * o.acceleration);
  // The grid: every knot (a stage never crosses one) and both ramp ends.
  std::vector<double> grid = s;
  grid.push_back(ramp);
  grid.push_back(length - ramp);
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end(),
                         [](double a, double b) { return std::abs(a - b) < 1e-12; }),
             grid.end());
  TimeLaw& law = r.motion.law;
  for (double g : grid) {
    const LawPoint q = trapezoid(g, length, v, o.acceleration, ramp);
    law.s.push_back(g);
    law.t.push_back(q.t);
    law.sdot.push_back(q.sdot);
  }
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    const double mid = 0.5 * (grid[i] + grid[i + 1]);
    law.sddot.push_back(mid < ramp ? o.acceleration : mid > length - ramp ? -o.acceleration : 0.0);
    law.sdddot.push_back(0.0);
  }
  r.duration = law.t.back();
  for (double k : s) r.knot_times.push_back(trapezoid(k, length, v, o.acceleration, ramp).t);
  r.details = ConstantSpeedDetails{v, ramp};
  finish_plan(r, kLimitCheckTolerance);
}

MethodEntry constant_speed_entry() {
  MethodEntry e;
  e.method = kConstantSpeed;
  e.summary = "the path parameter at a constant speed, with acceleration ramps";
  using L = LimitHandling;
  // velocity, acceleration, jerk, torque, position, speed_limit, speed_profile
  e.limits = {L::reports, L::reports, L::reports, L::reports, L::imposes, L::reports, L::refuses};
  e.plan = plan_constant_speed;
  e.validate_options = [](const MethodOptions& o) {
    const auto c = options_of(o);
    if (!(c.speed > 0.0) || !(c.acceleration > 0.0))
      throw InputError("constant_speed.speed and .acceleration must be positive");
  };
  e.option_keys = {"constant_speed"};
  e.read_options = [](const OptionReader& in, MethodOptions& o) {
    if (!in.has("constant_speed")) return;
    in.only_keys("constant_speed", {"speed", "acceleration"});
    ConstantSpeedOptions c;
    if (in.has("constant_speed.speed")) c.speed = in.number("constant_speed.speed");
    if (in.has("constant_speed.acceleration"))
      c.acceleration = in.number("constant_speed.acceleration");
    o.more[kConstantSpeed.name()] = c;
  };
  e.report_options = [](const MethodOptions& o) {
    const auto c = options_of(o);
    return ReportValue(ReportValue::Object{{"speed", c.speed}, {"acceleration", c.acceleration}});
  };
  e.report = [](const Result& r, double) {
    MethodReport out;
    const auto* d = r.details_as<ConstantSpeedDetails>();
    if (d == nullptr) return out;
    out.summary = {{"constant_speed", ReportValue::Object{{"cruise_speed", d->cruise_speed},
                                                          {"ramp_distance", d->ramp_distance}}}};
    out.lines = {"twolink plan (constant_speed): cruise " + std::to_string(d->cruise_speed) +
                 " m/s"};
    return out;
  };
  e.profile_speed = [](const Result&, double) { return 0.0; };  // refuses profiles
  return e;
}

// Registered once per process, before any test plans with it.
const bool kRegistered = [] {
  register_method(constant_speed_entry());
  return true;
}();

const std::string kConfig =
    "method: constant_speed\n"
    "constant_speed: {speed: 0.2, acceleration: 1.0}\n"
    "arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0,\n"
    "      I1: 0.0667, I2: 0.0225, g: 0.0}\n"
    "path:\n"
    "  knots: [[0.45, 0.10], [0.45, 0.20], [0.40, 0.28], [0.30, 0.32], [0.22, 0.30]]\n"
    "limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}\n"
    "output: {rate: 200}\n";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("twolink-method-table-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(MethodTable, RegisteredMethodIsListedAndItsNameTaken) {
  ASSERT_TRUE(kRegistered);
  const auto methods = registered_methods();
  EXPECT_EQ(methods.front(), Method::paper);
  EXPECT_NE(std::find(methods.begin(), methods.end(), kConstantSpeed), methods.end());
  EXPECT_THROW(register_method(constant_speed_entry()), InputError);
  MethodEntry incomplete;
  incomplete.method = Method("half_done");
  EXPECT_THROW(register_method(incomplete), InputError);
}

TEST(MethodTable, ExtraMethodPlansFromItsOptions) {
  const io::Config c = io::parse_config(kConfig, "config.yaml");
  ASSERT_EQ(c.method.method, kConstantSpeed);
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  // The trapezoid: L / v + v / a, its knots passed in order at rest at both ends.
  double length = 0.0;
  for (std::size_t i = 1; i < c.problem.knots.size(); ++i)
    length += (c.problem.knots[i] - c.problem.knots[i - 1]).norm();
  EXPECT_NEAR(r.duration, length / 0.2 + 0.2 / 1.0, 1e-12);
  for (std::size_t i = 0; i < r.knot_times.size(); ++i)
    EXPECT_LT((r.tip(r.knot_times[i]) - c.problem.knots[i]).norm(), 1e-12) << "knot " << i + 1;
  EXPECT_LT(r.state(0.0).dphi.norm(), 1e-12);
  EXPECT_LT(r.state(r.duration).dphi.norm(), 1e-12);
  // In the cruise the path parameter moves at 0.2 m/s.
  EXPECT_NEAR(r.motion.law.at(0.5 * r.duration).sdot, 0.2, 1e-12);
  // The reported maxima bound a dense sampling.
  for (int k = 0; k <= 20000; ++k) {
    const JointState s = r.state(r.duration * k / 20000.0);
    EXPECT_LE(s.dphi.cwiseAbs().maxCoeff(), r.maxima.velocity.maxCoeff());
    EXPECT_LE(s.ddphi.cwiseAbs().maxCoeff(), r.maxima.acceleration.maxCoeff());
  }
}

TEST(MethodTable, ExtraMethodRefusesWhatItDeclares) {
  const std::string profile = kConfig + "speed_profile: [[1, 0.0], [3, 0.1], [5, 0.0]]\n";
  const io::Config c = io::parse_config(profile, "config.yaml");
  Planner planner;
  Result r;
  const Status s = planner.plan(c.problem, c.method, r);
  EXPECT_EQ(s.code, StatusCode::invalid_input);
  EXPECT_EQ(s.message,
            "method 'constant_speed' cannot honour speed_profile: remove speed_profile or choose "
            "another method");
  // And its option keys are known to the configuration reader, its values checked.
  EXPECT_THROW(io::parse_config(kConfig + "constant_speed_typo: 1\n", "config.yaml"), InputError);
  try {
    io::parse_config("method: constant_speed\nconstant_speed: {speed: 0.2, ramp: 1}\n" +
                         kConfig.substr(kConfig.find("arm:")),
                     "config.yaml");
    ADD_FAILURE() << "an unknown option key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("constant_speed.ramp"), std::string::npos) << e.what();
  }
}

TEST(MethodTable, ExtraMethodGoesThroughTheUnchangedWriters) {
  const io::Config c = io::parse_config(kConfig, "config.yaml");
  const Result r = plan(c.problem, c.method);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const fs::path dir = fresh_dir("folder");
  const auto samples = sample(r, c.output.rate);
  io::write_plan_files(dir, r, samples, c.output.rate);
  std::ofstream(dir / "joint_trajectory.yaml") << io::joint_trajectory_yaml(r, c.joints);

  std::ifstream in(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["method"], "constant_speed");
  EXPECT_DOUBLE_EQ(summary["final"]["tf"].get<double>(), r.duration);
  EXPECT_DOUBLE_EQ(summary["constant_speed"]["cruise_speed"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(summary["options"]["speed"].get<double>(), 0.2);
  EXPECT_EQ(summary["final"]["limits_ok"], true);
  // The folder reads back, trajectory and knots included.
  const io::PlanFolder p = io::read_plan_folder(dir);
  EXPECT_EQ(p.method, "constant_speed");
  EXPECT_EQ(p.trajectory.rows(), samples.size());
  EXPECT_EQ(p.knot_count, c.problem.knots.size());
  // The ROS points hold the plan (the quintic between them, the shared guarantee).
  const auto points = io::joint_trajectory_points(r);
  ASSERT_GE(points.size(), 2u);
  EXPECT_EQ(points.back().nanoseconds, std::llround(r.duration * 1e9));
  for (const auto& q : points)
    EXPECT_LT((q.positions - r.state(std::min(q.t, r.duration)).phi).norm(), 1e-4);
  // The figures, where gnuplot is installed.
  if (io::find_gnuplot()) {
    const auto figures = io::plot_plan_folder(dir);
    EXPECT_FALSE(figures.files.empty());
    EXPECT_TRUE(fs::exists(dir / "figures" / "joint_angles.png"));
  }
  fs::remove_all(dir);
}

}  // namespace
