// The ROS output for a real arm: joint names that read back exactly, the arm's
// joint conventions (offset, direction) applied and undone, bounded points
// (`ros: {max_points}`, `ros: {rate}`) that still hold the plan through the
// controller's quintic, on the examples and on a path with corners, and the
// FollowJointTrajectory goal.
#include <twolink/io/config.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/io/plan_writer.hpp>

#include <twolink/twolink.hpp>

#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace twolink;

constexpr double kPositionTolerance = 5e-5;  // [rad] what the README promises
constexpr double kLimitSlack = 5e-4;         // +0.05 % over max(1, the plan's own ratio)
constexpr int kCheckSamples = 96;            // per interval: denser than the selector's 24

struct Check {
  double deviation = 0.0;                                     // [rad] quintic against the plan
  double velocity_excess = -1.0, acceleration_excess = -1.0;  // over max(1, plan) - 1
};

// The controller's quintic through the points, sampled densely against the plan.
Check check_points(const Result& r, const std::vector<io::TrajectoryPoint>& pts) {
  Check c;
  const auto& lim = r.problem.limits;
  for (std::size_t i = 1; i < pts.size(); ++i)
    for (int k = 0; k <= kCheckSamples; ++k) {
      const double t = pts[i - 1].t + (pts[i].t - pts[i - 1].t) * k / kCheckSamples;
      const auto q = io::quintic_at(pts[i - 1], pts[i], t);
      const JointState s = r.state(std::min(t, r.duration));
      for (int j = 0; j < 2; ++j) {
        c.deviation = std::max(c.deviation, std::abs(q.p[j] - s.phi[j]));
        // The limit, or the plan's own largest ratio where the plan is over it.
        const double vplan = std::max(1.0, r.checks.velocity_ratio[j]);
        const double aplan = std::max(1.0, r.checks.acceleration_ratio[j]);
        c.velocity_excess = std::max(c.velocity_excess, std::abs(q.v[j]) / lim.velocity[j] - vplan);
        c.acceleration_excess =
            std::max(c.acceleration_excess, std::abs(q.a[j]) / lim.acceleration[j] - aplan);
      }
    }
  return c;
}

io::Config example(const std::string& file) {
  return io::load_config_file(std::string(TWOLINK_SOURCE_DIR) + "/" + file);
}

// A rectangle of lines: four corners the joint splines round, the optimal law's
// acceleration jumping at every grid point.
const char* kRectangle = R"(
method: optimal
arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0, I1: 0.0667, I2: 0.0225, g: 0.0}
path:
  start: [0.30, 0.10]
  segments:
    - line: {to: [0.50, 0.10]}
    - line: {to: [0.50, 0.30]}
    - line: {to: [0.30, 0.30]}
    - line: {to: [0.30, 0.12]}
  tolerance: 1.0e-4
limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0]}
)";

std::vector<std::pair<std::string, io::Config>> cases() {
  std::vector<std::pair<std::string, io::Config>> out;
  for (const char* file :
       {"data/paper-61.yaml", "docs/own-arm.yaml", "examples/scara/scara.yaml",
        "examples/scara/scara-optimal.yaml", "examples/vertical-lift/vertical-lift.yaml"})
    for (Method m : {Method::paper, Method::optimal}) {
      io::Config c = example(file);
      c.method.method = m;
      out.emplace_back(std::string(file) + " " + std::string(to_string(m)), c);
    }
  for (Method m : {Method::paper, Method::optimal}) {
    io::Config c = io::parse_config(kRectangle, "rectangle");
    c.method.method = m;
    out.emplace_back(std::string("rectangle with corners ") + std::string(to_string(m)), c);
  }
  return out;
}

TEST(RosOutput, EveryModeHoldsThePlanOnEveryExampleAndOnCorners) {
  const std::vector<std::pair<std::string, io::PointBound>> modes = {
      {"no bound", {}},
      {"max_points 50", {50, std::nullopt}},
      {"max_points 400", {400, std::nullopt}},
      {"rate 10 Hz", {std::nullopt, 10.0}},
      {"rate 100 Hz", {std::nullopt, 100.0}}};
  for (const auto& [name, config] : cases()) {
    const Result r = plan(config.problem, config.method);
    ASSERT_TRUE(r.breaks().size() >= 2) << name << ": " << r.status.message;
    for (const auto& [mode, bound] : modes) {
      SCOPED_TRACE(name + ", " + mode);
      const io::SelectedPoints s = io::select_points(r, bound);
      EXPECT_TRUE(s.holds);
      const Check c = check_points(r, s.points);
      std::printf("  %-50s %-15s %6zu points (%zu added), deviation %.1e rad, velocity +%.1e, "
                  "acceleration +%.1e\n",
                  name.c_str(), mode.c_str(), s.points.size(), s.added, c.deviation,
                  std::max(0.0, c.velocity_excess), std::max(0.0, c.acceleration_excess));
      EXPECT_LE(c.deviation, kPositionTolerance);
      EXPECT_LE(c.velocity_excess, kLimitSlack);
      EXPECT_LE(c.acceleration_excess, kLimitSlack);
      ASSERT_GE(s.points.size(), 2u);
      EXPECT_EQ(s.points.front().nanoseconds, 0);
      EXPECT_EQ(s.points.back().nanoseconds, std::llround(r.duration * 1e9));
      for (std::size_t i = 1; i < s.points.size(); ++i)
        ASSERT_GT(s.points[i].nanoseconds, s.points[i - 1].nanoseconds);
      if (bound.max_points) {
        // Within the bound, or the bound plus what the guarantee added.
        if (s.added > 0)
          EXPECT_EQ(s.points.size(), *bound.max_points + s.added);
        else
          EXPECT_LE(s.points.size(), *bound.max_points);
      }
    }
  }
}

TEST(RosOutput, MaxPointsBoundsTheCountWhereThePlanAllows) {
  // The SCARA task in 200 of the 370 points its breaks would give: within the bound.
  io::Config c = example("examples/scara/scara-optimal.yaml");
  const Result r = plan(c.problem, c.method);
  const auto s = io::select_points(r, {200, std::nullopt});
  EXPECT_LE(s.points.size(), 200u);
  EXPECT_EQ(s.added, 0u);
  EXPECT_TRUE(s.holds);
  // A rate: evenly spaced points, the end included.
  const auto e = io::select_points(r, {std::nullopt, 2.0});
  EXPECT_GE(e.points.size(), static_cast<std::size_t>(std::floor(r.duration * 2.0)) + 1);
}

TEST(RosOutput, JointConventionsApplyToTheRosFileAndWaypointsAndRoundTrip) {
  const std::string text = std::string(io::paper_example_yaml(61)) +
                           "joints: [{name: shoulder, offset: 1.5708, direction: -1}, "
                           "{name: elbow, offset: -0.25}]\n";
  const io::Config c = io::parse_config(text, "t");
  EXPECT_EQ(c.joints[0], "shoulder");
  EXPECT_EQ(c.joint_offset, Vec2(1.5708, -0.25));
  EXPECT_EQ(c.joint_direction, Vec2(-1.0, 1.0));
  const Result r = plan(c.problem, c.method);
  const auto model = io::joint_trajectory_points(r);
  const auto arm = io::to_arm_frame(model, c.ros_output().joints);
  ASSERT_EQ(arm.size(), model.size());
  for (std::size_t i = 0; i < arm.size(); ++i) {
    EXPECT_DOUBLE_EQ(arm[i].positions[0], -model[i].positions[0] + 1.5708);
    EXPECT_DOUBLE_EQ(arm[i].positions[1], model[i].positions[1] - 0.25);
    EXPECT_DOUBLE_EQ(arm[i].velocities[0], -model[i].velocities[0]);
    EXPECT_DOUBLE_EQ(arm[i].accelerations[0], -model[i].accelerations[0]);
    EXPECT_DOUBLE_EQ(arm[i].effort[0], -model[i].effort[0]);
    EXPECT_DOUBLE_EQ(arm[i].effort[1], model[i].effort[1]);
  }
  // The YAML file reads back to the arm's values; undoing the map gives the plan's.
  const YAML::Node y = YAML::Load(io::joint_trajectory_yaml(arm, c.joints));
  ASSERT_EQ(y["points"].size(), arm.size());
  std::vector<io::TrajectoryPoint> read = arm;
  for (std::size_t i = 0; i < arm.size(); ++i)
    for (int j = 0; j < 2; ++j) {
      read[i].positions[j] = y["points"][i]["positions"][j].as<double>();
      read[i].velocities[j] = y["points"][i]["velocities"][j].as<double>();
    }
  const auto back = io::to_model_frame(read, c.ros_output().joints);
  for (std::size_t i = 0; i < arm.size(); ++i) {
    EXPECT_NEAR(back[i].positions[0], model[i].positions[0], 1e-15 * 4.0 + 4e-16);
    EXPECT_NEAR(back[i].positions[1], model[i].positions[1], 1e-15);
    EXPECT_EQ(back[i].velocities[0], model[i].velocities[0]);
  }
}

TEST(RosOutput, JointConventionErrorsNameTheItemAndValue) {
  const std::string base(io::paper_example_yaml(61));
  const auto fails = [&](const std::string& joints, const std::string& message) {
    EXPECT_THAT(test::input_error_message([&] { io::parse_config(base + joints, "t"); }),
                ::testing::HasSubstr(message))
        << joints;
  };
  fails("joints: [{name: a, direction: 2}, b]\n", "joints[0].direction must be 1 or -1, got 2");
  fails("joints: [{name: a, direction: 0}, b]\n", "joints[0].direction must be 1 or -1, got 0");
  fails("joints: [a, {offset: 1}]\n", "joints[1] needs the key 'name'");
  fails("joints: [a, {name: b, offset: .nan}]\n", "joints[1].offset must be finite");
  fails("joints: [a, {name: b, zero: 1}]\n", "unknown key 'joints[1].zero'");
  fails("joints: [a, b\xFF]\n", "joints[1] name is not UTF-8 text (byte 0xFF at offset 1)");
  fails("ros: {max_points: 1}\n", "ros.max_points must be between 2 and");
  fails("ros: {rate: 0}\n", "ros.rate must be in (0, ");
  fails("ros: {rate: 10, max_points: 10}\n", "ros takes max_points or rate, not both");
  // Plain names stay valid, and a direction of 1 or -1 as written.
  EXPECT_NO_THROW(io::parse_config(base + "joints: [a, {name: b, direction: 1}]\n", "t"));
}

TEST(RosOutput, NamesReadBackExactlyWhateverTheyHold) {
  // Issue: a newline read back as a space, a control character made invalid YAML.
  const std::vector<std::string> names = {"a\nb",
                                          "tab\there",
                                          std::string("nul\0byte", 8),
                                          "quote\"and\\back'slash",
                                          "bell\x07",
                                          "ümlaut ∑ 🤖",
                                          "  spaces  ",
                                          "#comment",
                                          "- dash",
                                          "key: value",
                                          "\x7F",
                                          "\xC2\x85nel",
                                          "\xEF\xBB\xBF"
                                          "bom"};
  for (std::size_t i = 0; i + 1 < names.size(); ++i) {
    SCOPED_TRACE(i);
    const std::array<std::string, 2> pair{names[i], names[i + 1]};
    const std::string text = io::joint_trajectory_yaml(std::vector<io::TrajectoryPoint>{}, pair);
    const YAML::Node y = YAML::Load(text);
    EXPECT_EQ(y["joint_names"][0].as<std::string>(), names[i]);
    EXPECT_EQ(y["joint_names"][1].as<std::string>(), names[i + 1]);
    // Every byte of the file is printable (or a newline): no raw control character.
    for (const char ch : text) {
      const auto b = static_cast<unsigned char>(ch);
      EXPECT_TRUE(b == '\n' || b >= 0x20) << static_cast<int>(b);
      EXPECT_NE(b, 0x7F);
    }
  }
  // A name from the configuration arrives the same way (YAML escapes there too).
  const io::Config c = io::parse_config(
      std::string(io::paper_example_yaml(61)) + "joints: [\"a\\nb\", \"c\\td\"]\n", "t");
  EXPECT_EQ(c.joints[0], "a\nb");
  const YAML::Node y =
      YAML::Load(io::joint_trajectory_yaml(std::vector<io::TrajectoryPoint>{}, c.joints));
  EXPECT_EQ(y["joint_names"][0].as<std::string>(), "a\nb");
  EXPECT_EQ(y["joint_names"][1].as<std::string>(), "c\td");
}

TEST(RosOutput, FollowJointTrajectoryGoalHoldsTheSameTrajectory) {
  const io::Config c = io::paper_example_config(61);
  const Result r = plan(c.problem, c.method);
  const auto pts = io::joint_trajectory_points(r);
  const YAML::Node goal = YAML::Load(io::follow_joint_trajectory_goal_yaml(pts, {"s", "e"}));
  const YAML::Node msg = YAML::Load(io::joint_trajectory_yaml(pts, {"s", "e"}));
  ASSERT_TRUE(goal["trajectory"].IsMap());
  EXPECT_EQ(YAML::Dump(goal["trajectory"]), YAML::Dump(msg));
  EXPECT_TRUE(goal["path_tolerance"].IsSequence());
  EXPECT_TRUE(goal["goal_tolerance"].IsSequence());
  EXPECT_EQ(goal["goal_time_tolerance"]["sec"].as<int>(), 0);
  // Nothing else: the goal's fields are exactly these.
  std::vector<std::string> keys;
  for (const auto& kv : goal) keys.push_back(kv.first.as<std::string>());
  EXPECT_EQ(keys, (std::vector<std::string>{"trajectory", "path_tolerance", "goal_tolerance",
                                            "goal_time_tolerance"}));
}

TEST(RosOutput, SummaryCountsThePointsWrittenAndAdded) {
  io::Config c = io::parse_config(kRectangle, "rectangle");
  c.ros.max_points = 20;
  const Result r = plan(c.problem, c.method);
  const auto s = io::select_points(r, c.ros);
  const std::string json = io::summary_json(r, sample(r, 100.0), 100.0, &s, c.ros_output().joints);
  EXPECT_NE(json.find("\"points\": " + std::to_string(s.points.size())), std::string::npos);
  EXPECT_NE(json.find("\"points_added\": " + std::to_string(s.added)), std::string::npos);
  // Corners and a bang-bang law in 20 points: the guarantee needs more.
  EXPECT_GT(s.added, 0u);
  EXPECT_EQ(s.points.size(), 20u + s.added);
}

}  // namespace
