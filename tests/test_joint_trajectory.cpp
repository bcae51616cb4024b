// The ROS 2 JointTrajectory points (io/joint_trajectory.hpp), checked the way a
// joint_trajectory_controller uses them: quintic interpolation through each pair
// of consecutive points, reimplemented here independently (Hermite basis), sampled
// densely against the plan and the limits, on every example plan and both methods.
#include <twolink/io/config.hpp>
#include <twolink/io/joint_trajectory.hpp>
#include <twolink/io/paper_example.hpp>

#include <twolink/twolink.hpp>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace twolink;

// Quintic Hermite interpolation on [0, h] of one joint: position, velocity and
// acceleration at x = u / h.
struct Q {
  double p, v, a;
};
Q hermite5(double p0, double v0, double a0, double p1, double v1, double a1, double h, double u) {
  const double x = u / h, x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x;
  // Basis functions and their first two derivatives in x.
  const double H0 = 1 - 10 * x3 + 15 * x4 - 6 * x5, dH0 = -30 * x2 + 60 * x3 - 30 * x4,
               ddH0 = -60 * x + 180 * x2 - 120 * x3;
  const double H1 = x - 6 * x3 + 8 * x4 - 3 * x5, dH1 = 1 - 18 * x2 + 32 * x3 - 15 * x4,
               ddH1 = -36 * x + 96 * x2 - 60 * x3;
  const double H2 = 0.5 * (x2 - 3 * x3 + 3 * x4 - x5),
               dH2 = 0.5 * (2 * x - 9 * x2 + 12 * x3 - 5 * x4),
               ddH2 = 0.5 * (2 - 18 * x + 36 * x2 - 20 * x3);
  const double H3 = 0.5 * (x3 - 2 * x4 + x5), dH3 = 0.5 * (3 * x2 - 8 * x3 + 5 * x4),
               ddH3 = 0.5 * (6 * x - 24 * x2 + 20 * x3);
  const double H4 = -4 * x3 + 7 * x4 - 3 * x5, dH4 = -12 * x2 + 28 * x3 - 15 * x4,
               ddH4 = -24 * x + 84 * x2 - 60 * x3;
  const double H5 = 10 * x3 - 15 * x4 + 6 * x5, dH5 = 30 * x2 - 60 * x3 + 30 * x4,
               ddH5 = 60 * x - 180 * x2 + 120 * x3;
  const auto comb = [&](double b0, double b1, double b2, double b3, double b4, double b5) {
    return b0 * p0 + b1 * h * v0 + b2 * h * h * a0 + b3 * h * h * a1 + b4 * h * v1 + b5 * p1;
  };
  return {comb(H0, H1, H2, H3, H4, H5), comb(dH0, dH1, dH2, dH3, dH4, dH5) / h,
          comb(ddH0, ddH1, ddH2, ddH3, ddH4, ddH5) / (h * h)};
}

struct Check {
  std::size_t points = 0;
  double max_deviation = 0.0;  // [rad] quintic against the plan
  double max_velocity_ratio = 0.0;
  double max_acceleration_ratio = 0.0;
};

Check check_quintic(const Result& r, const std::vector<io::TrajectoryPoint>& pts, int samples) {
  Check c;
  c.points = pts.size();
  const auto& lim = r.problem.limits;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const auto& a = pts[i - 1];
    const auto& b = pts[i];
    // The controller's times: whole nanoseconds.
    const double t0 = static_cast<double>(a.nanoseconds) * 1e-9;
    const double h = static_cast<double>(b.nanoseconds - a.nanoseconds) * 1e-9;
    for (int k = 0; k <= samples; ++k) {
      const double u = h * k / samples;
      const JointState s = r.state(std::min(t0 + u, r.duration));
      for (int j = 0; j < 2; ++j) {
        const Q q = hermite5(a.positions[j], a.velocities[j], a.accelerations[j], b.positions[j],
                             b.velocities[j], b.accelerations[j], h, u);
        c.max_deviation = std::max(c.max_deviation, std::abs(q.p - s.phi[j]));
        c.max_velocity_ratio = std::max(c.max_velocity_ratio, std::abs(q.v) / lim.velocity[j]);
        c.max_acceleration_ratio =
            std::max(c.max_acceleration_ratio, std::abs(q.a) / lim.acceleration[j]);
      }
    }
  }
  return c;
}

struct Case {
  std::string name;
  io::Config config;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* file : {"data/paper-61.yaml", "data/paper-121.yaml"})
    for (Method m : {Method::paper, Method::optimal}) {
      io::Config c = io::load_config_file(std::string(TWOLINK_SOURCE_DIR) + "/" + file);
      c.method.method = m;
      out.push_back({std::string(file) + " " + std::string(to_string(m)), c});
    }
  // The paper's path without a profile: the optimal law is bang-bang on the
  // joint limits, its acceleration jumping between them; then with torque limits.
  for (bool torque : {false, true})
    for (Method m : {Method::paper, Method::optimal}) {
      io::Config c = io::paper_example_config(61);
      c.problem.profile.reset();
      if (torque) c.problem.limits.torque = Vec2(160.0, 80.0);
      c.method.method = m;
      out.push_back({std::string("paper-61 no profile") + (torque ? ", torque limits " : " ") +
                         std::string(to_string(m)),
                     c});
    }
  // A faster arm with a heavy payload: the torque limit of joint 2 binds.
  for (Method m : {Method::paper, Method::optimal}) {
    io::Config c = io::paper_example_config(61);
    c.problem.profile.reset();
    c.problem.arm.mb = 7.0;
    c.problem.limits.velocity = Vec2(1.0, 1.5);
    c.problem.limits.acceleration = Vec2(2.0, 3.0);
    c.problem.limits.torque = Vec2(250.0, 120.0);
    c.method.method = m;
    out.push_back({"fast arm, 7 kg, torque-bound " + std::string(to_string(m)), c});
  }
  return out;
}

TEST(JointTrajectory, QuinticThroughThePointsHoldsEveryExamplePlan) {
  for (const auto& [name, config] : cases()) {
    SCOPED_TRACE(name);
    const Result r = plan(config.problem, config.method);
    ASSERT_NE(r.status.code, StatusCode::infeasible) << r.status.message;
    const auto pts = io::joint_trajectory_points(r);
    ASSERT_GE(pts.size(), 2u);
    EXPECT_EQ(pts.front().nanoseconds, 0);
    EXPECT_EQ(pts.back().nanoseconds, std::llround(r.duration * 1e9));
    for (std::size_t i = 1; i < pts.size(); ++i)
      ASSERT_GT(pts[i].nanoseconds, pts[i - 1].nanoseconds) << "point " << i;
    // Starts and ends at rest.
    EXPECT_LT(pts.front().velocities.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(pts.back().velocities.cwiseAbs().maxCoeff(), 1e-9);
    // Effort: the joint torques of the point's own state.
    for (const auto& p : pts)
      EXPECT_LT(
          (p.effort - inverse_dynamics(r.problem.arm, p.positions, p.velocities, p.accelerations))
              .cwiseAbs()
              .maxCoeff(),
          1e-9);
    const Check c = check_quintic(r, pts, 64);
    // The plan's own ratios: the quintic may not add more than 0.1 % to them.
    const double plan_v = r.checks.velocity_ratio.maxCoeff();
    const double plan_a = r.checks.acceleration_ratio.maxCoeff();
    std::printf("  %-45s %6zu points, max deviation %.2e rad, velocity ratio %.6f (plan %.6f), "
                "acceleration ratio %.6f (plan %.6f)\n",
                name.c_str(), c.points, c.max_deviation, c.max_velocity_ratio, plan_v,
                c.max_acceleration_ratio, plan_a);
    EXPECT_LT(c.max_deviation, 1e-4);
    EXPECT_LE(c.max_velocity_ratio, 1.001);
    EXPECT_LE(c.max_acceleration_ratio, 1.001);
  }
}

TEST(JointTrajectory, PaperPointsAreTheKnotsAndReproduceTheSplinesExactly) {
  const io::Config c = io::paper_example_config(61);
  const Result r = plan(c.problem, c.method);
  const auto pts = io::joint_trajectory_points(r);
  // Cubic pieces with continuous acceleration: one point per knot suffices.
  EXPECT_EQ(pts.size(), r.knot_times.size());
  EXPECT_LT(check_quintic(r, pts, 64).max_deviation, 1e-9);
}

TEST(JointTrajectory, OptimalPointsStraddleEveryAccelerationJump) {
  io::Config c = io::paper_example_config(61);
  c.method.method = Method::optimal;
  const Result r = plan(c.problem, c.method);
  const auto pts = io::joint_trajectory_points(r);
  const auto breaks = r.breaks();
  // No point on an interior grid time where sddot jumps.
  std::size_t jumps = 0;
  for (std::size_t i = 1; i + 1 < breaks.size(); ++i) {
    const double before = breaks[i] - breaks[i - 1];
    const Vec2 jump = r.state(breaks[i]).ddphi - r.state(breaks[i] - 1e-9 * before).ddphi;
    if (jump.cwiseAbs().maxCoeff() < 1e-6) continue;
    ++jumps;
    const auto g = std::llround(breaks[i] * 1e9);
    for (const auto& p : pts) ASSERT_NE(p.nanoseconds, g) << "a point on the jump at " << breaks[i];
  }
  EXPECT_GT(jumps, 10u);
  EXPECT_GE(pts.size(), 2 * jumps);
}

TEST(JointTrajectory, YamlHasTheLayoutOfTrajectoryMsgsJointTrajectory) {
  for (Method m : {Method::paper, Method::optimal}) {
    io::Config c = io::paper_example_config(61);
    c.method.method = m;
    const Result r = plan(c.problem, c.method);
    const auto pts = io::joint_trajectory_points(r);
    const std::string text = io::joint_trajectory_yaml(pts, {"shoulder", "elbow"});
    const YAML::Node y = YAML::Load(text);
    ASSERT_TRUE(y.IsMap());
    EXPECT_EQ(y["header"]["stamp"]["sec"].as<int>(), 0);
    EXPECT_EQ(y["header"]["stamp"]["nanosec"].as<int>(), 0);
    EXPECT_EQ(y["header"]["frame_id"].as<std::string>(), "");
    ASSERT_EQ(y["joint_names"].size(), 2u);
    EXPECT_EQ(y["joint_names"][0].as<std::string>(), "shoulder");
    EXPECT_EQ(y["joint_names"][1].as<std::string>(), "elbow");
    const YAML::Node points = y["points"];
    ASSERT_EQ(points.size(), pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const YAML::Node p = points[i];
      for (const char* key : {"positions", "velocities", "accelerations", "effort"}) {
        ASSERT_EQ(p[key].size(), 2u) << key;
        for (int j = 0; j < 2; ++j) {
          // A float to YAML 1.1 readers too (PyYAML): a '.' in every number.
          EXPECT_NE(p[key][j].Scalar().find('.'), std::string::npos) << p[key][j].Scalar();
        }
      }
      EXPECT_EQ(p["positions"][0].as<double>(), pts[i].positions[0]);
      EXPECT_EQ(p["accelerations"][1].as<double>(), pts[i].accelerations[1]);
      const auto sec = p["time_from_start"]["sec"].as<std::int64_t>();
      const auto nsec = p["time_from_start"]["nanosec"].as<std::int64_t>();
      EXPECT_GE(nsec, 0);
      EXPECT_LT(nsec, 1000000000);
      EXPECT_EQ(sec * 1000000000 + nsec, pts[i].nanoseconds);
    }
  }
}

TEST(JointTrajectory, JointNamesComeFromTheConfiguration) {
  const std::string base(io::paper_example_yaml(61));
  EXPECT_EQ(io::parse_config(base, "t").joints, (std::array<std::string, 2>{"joint1", "joint2"}));
  EXPECT_EQ(io::parse_config(base + "joints: [shoulder, elbow]\n", "t").joints,
            (std::array<std::string, 2>{"shoulder", "elbow"}));
  for (const char* bad : {"joints: [a]\n", "joints: [a, a]\n", "joints: [a, '']\n", "joints: x\n"})
    EXPECT_THROW(io::parse_config(base + bad, "t"), InputError) << bad;
}

}  // namespace
