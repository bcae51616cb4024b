// A corpus of jerk-limited tasks that must each end within optimal.jerk.time_limit
// with an honest status: path H with jerk limits from 0.1 to 10 rad/s^3, the
// pick-and-place of four segments (line, line, quarter arc, line) with jerk
// limits from 100 to 5000 rad/s^3, and seeded random valid tasks. Realistic
// tasks (path H, the pick-and-place) must converge; every plan with a motion
// must keep its limits within 0.1 % on a dense sampling and its geometry within
// path.tolerance. The time limit itself: a limit the plan cannot meet ends it
// not_converged, saying what it reached. Times are the benchmarks' business
// (bench/): nothing here asserts one.
//
// Random tasks: TWOLINK_SEED (default 20261221) and TWOLINK_CASES (default 12).
#include "invariants.hpp"
#include "support/dense.hpp"
#include "support/input_error.hpp"

#include <twolink/io/config.hpp>
#include <twolink/optimal.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using std::numbers::pi;

constexpr double kRate = 1e4;         // [Hz] dense sampling
constexpr double kLimitSlack = 1e-3;  // relative: the optimal method's limit tolerance
// The jerk-limited durations of path H measured before the planner was made
// faster (tf [s] with jerk limits (0.1, 0.2), (0.5, 1) and (2, 4)): a change of
// the solver may move them by this much at most.
constexpr double kJerkDurationSlack = 5e-3;  // relative
constexpr double kPathHLow = 10.7146, kPathHMid = 8.06453, kPathHHigh = 7.40625;

// The pick-and-place of four segments (line, line, quarter arc, line), shared
// with the benchmarks.
const char* const kPickPlace = TWOLINK_SOURCE_DIR "/examples/pick-place/pick-place.yaml";

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::strtoull(value, nullptr, 10) : fallback;
}

Problem path_h(const Vec2& jerk) {
  std::vector<Vec2> tips;
  for (int k = 0; k <= 60; ++k) {
    const double theta = pi * k / 60.0;
    tips.emplace_back(2.0 * std::cos(theta), 1.0 + std::sin(theta));
  }
  Problem p = paper_problem(std::move(tips));
  p.limits.jerk = jerk;
  return p;
}

// The time limit is wall time: a build several times slower than a release one
// (the sanitizers) scales it by TWOLINK_TIME_LIMIT_SCALE, so that "converges
// within the limit" keeps its meaning there.
double time_limit_scale() {
  const char* value = std::getenv("TWOLINK_TIME_LIMIT_SCALE");
  return value != nullptr ? std::strtod(value, nullptr) : 1.0;
}

MethodOptions optimal() {
  MethodOptions o;
  o.method = Method::optimal;
  o.optimal.jerk.time_limit *= time_limit_scale();
  return o;
}

const OptimalDetails& details(const Result& r) { return *r.details_as<OptimalDetails>(); }

// Every limit within kLimitSlack on a kRate sampling of the motion.
void expect_within_limits(const Result& r) {
  const auto d = test::dense_maxima(r, test::times_at_rate(r.duration, kRate));
  const JointLimits& lim = r.problem.limits;
  for (int j = 0; j < 2; ++j) {
    SCOPED_TRACE("joint " + std::to_string(j + 1));
    EXPECT_LE(d.velocity[j], lim.velocity[j] * (1.0 + kLimitSlack));
    EXPECT_LE(d.acceleration[j], lim.acceleration[j] * (1.0 + kLimitSlack));
    EXPECT_LE(d.jerk[j], (*lim.jerk)[j] * (1.0 + kLimitSlack));
    if (lim.torque) {
      EXPECT_LE(d.torque[j], (*lim.torque)[j] * (1.0 + kLimitSlack));
    }
  }
  EXPECT_EQ(test::check_plan(r), "");
}

// A realistic task: planned, converged, within its limits.
void expect_converged(const Result& r) {
  ASSERT_TRUE(r.status.ok()) << r.status.name() << ": " << r.status.message;
  ASSERT_TRUE(details(r).jerk);
  EXPECT_TRUE(details(r).jerk->converged) << details(r).jerk->solver_message;
  expect_within_limits(r);
}

class PathHJerk : public ::testing::TestWithParam<double> {};

TEST_P(PathHJerk, Converges) {
  const double jerk = GetParam();
  const Result r = plan(path_h(Vec2(jerk, 2.0 * jerk)), optimal());
  expect_converged(r);
}

INSTANTIATE_TEST_SUITE_P(JerkCorpus, PathHJerk,
                         ::testing::Values(0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0));

// Speed must not cost accuracy: the durations measured before, within 0.5 %.
TEST(JerkCorpus, PathHDurationsAsBefore) {
  const std::vector<std::pair<Vec2, double>> cases = {
      {Vec2(0.1, 0.2), kPathHLow}, {Vec2(0.5, 1.0), kPathHMid}, {Vec2(2.0, 4.0), kPathHHigh}};
  for (const auto& [jerk, tf] : cases) {
    const Result r = plan(path_h(jerk), optimal());
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_NEAR(r.duration, tf, kJerkDurationSlack * tf) << "jerk " << jerk.transpose();
  }
}

class PickPlaceJerk : public ::testing::TestWithParam<double> {};

TEST_P(PickPlaceJerk, ConvergesOnItsGeometry) {
  const double jerk = GetParam();
  io::Config c = io::load_config_file(kPickPlace, {"limits.jerk=[" + std::to_string(jerk) + ", " +
                                                   std::to_string(1.6 * jerk) + "]"});
  c.method.optimal.jerk.time_limit *= time_limit_scale();
  const Result r = plan(c.problem, c.method);
  expect_converged(r);
  ASSERT_TRUE(r.max_path_deviation);
  EXPECT_LE(*r.max_path_deviation, *c.problem.tolerance);
}

INSTANTIATE_TEST_SUITE_P(JerkCorpus, PickPlaceJerk,
                         ::testing::Values(100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0));

// A random arm, a random walk of 2 to 7 tip knots inside its annulus, random
// velocity and acceleration limits, sometimes torque limits above gravity, and
// jerk limits on each joint's natural scale a^2 / v, from 0.2 to 50 times it.
Problem random_task(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Problem in;
  in.arm = paper_arm();
  in.arm.l1 = uniform(0.2, 2.0);
  in.arm.l2 = uniform(0.2, 2.0);
  in.arm.lc1 = in.arm.l1 * uniform(0.1, 0.9);
  in.arm.lc2 = in.arm.l2 * uniform(0.1, 0.9);
  in.arm.m1 = log_uniform(0.1, 20.0);
  in.arm.m2 = log_uniform(0.1, 20.0);
  in.arm.mb = uniform(0.0, 5.0);
  in.arm.g = unit(rng) < 0.3 ? 0.0 : 9.81;
  in.elbow = unit(rng) < 0.5 ? Elbow::positive : Elbow::negative;
  const double inner = std::abs(in.arm.l1 - in.arm.l2), outer = in.arm.l1 + in.arm.l2;
  const int knots = 2 + static_cast<int>(unit(rng) * 6.0);
  double w = uniform(0.2, 0.8), angle = uniform(-pi, pi);
  for (int k = 0; k < knots; ++k) {
    const double r = inner + (0.05 + 0.9 * w) * (outer - inner);
    in.knots.emplace_back(r * std::cos(angle), r * std::sin(angle));
    w = std::clamp(w + uniform(-0.1, 0.1), 0.0, 1.0);
    angle += uniform(0.05, 0.4);
  }
  in.limits.velocity = Vec2(log_uniform(0.1, 5.0), log_uniform(0.1, 5.0));
  in.limits.acceleration = Vec2(log_uniform(0.1, 20.0), log_uniform(0.1, 20.0));
  if (unit(rng) < 0.3) {
    Vec2 g = Vec2::Zero();
    for (const Vec2& phi : inverse_kinematics(in.arm, in.knots, in.elbow)) {
      const auto d = dynamics_coefficients(in.arm, phi);
      g = g.cwiseMax(Vec2(std::abs(d.a14), std::abs(d.a24)) * in.arm.g);
    }
    in.limits.torque =
        Vec2(g[0] * uniform(1.2, 3.0) + uniform(1.0, 20.0), g[1] * uniform(1.2, 3.0) + 1.0);
  }
  const Vec2& v = in.limits.velocity;
  const Vec2& a = in.limits.acceleration;
  in.limits.jerk = Vec2(a[0] * a[0] / v[0] * log_uniform(0.2, 50.0),
                        a[1] * a[1] / v[1] * log_uniform(0.2, 50.0));
  return in;
}

// Whatever the task: a known status; a motion within its limits where there is
// one; not_converged says why; never invalid input for a valid task (except a
// jerk limit so small that the motion would exceed the duration bound, which
// says so).
TEST(JerkCorpus, RandomTasksEndWithAnHonestStatus) {
  const std::uint64_t seed = env_or("TWOLINK_SEED", 20261221);
  const std::uint64_t cases = env_or("TWOLINK_CASES", 12);
  Planner planner;
  Result r;
  int converged = 0;
  for (std::uint64_t k = 0; k < cases; ++k) {
    std::mt19937_64 rng(seed + k);
    const Problem problem = random_task(rng);
    SCOPED_TRACE("reproduce with TWOLINK_SEED=" + std::to_string(seed + k) + " TWOLINK_CASES=1");
    planner.plan(problem, optimal(), r);
    const StatusCode code = r.status.code;
    ASSERT_TRUE(test::known_status(code));
    if (code == StatusCode::invalid_input) {
      EXPECT_NE(r.status.message.find("limits.jerk"), std::string::npos) << r.status.message;
      continue;
    }
    if (code == StatusCode::infeasible) {
      EXPECT_TRUE(problem.limits.torque.has_value()) << r.status.message;
      continue;
    }
    if (code == StatusCode::not_converged) {
      EXPECT_FALSE(r.status.message.empty());
    }
    if (!test::has_motion(r)) {
      EXPECT_EQ(code, StatusCode::not_converged);
      continue;
    }
    if (code == StatusCode::ok) ++converged;
    EXPECT_EQ(test::check_plan(r), "") << r.status.name() << ": " << r.status.message;
    if (code == StatusCode::ok) expect_within_limits(r);
  }
  // A corpus in which nothing converges proves nothing.
  EXPECT_GE(converged, static_cast<int>(cases) / 2);
}

// A time limit shorter than the jerk-free pass alone: the first solve stops at
// once, and the plan ends not_converged, naming the option, with no motion.
TEST(JerkCorpus, TimeLimitEndsThePlanSayingWhatWasReached) {
  io::Config c = io::load_config_file(kPickPlace,
                                      {"limits.jerk=[500, 800]", "optimal.jerk.time_limit=1.0e-6"});
  EXPECT_DOUBLE_EQ(c.method.optimal.jerk.time_limit, 1e-6);
  const Result r = plan(c.problem, c.method);
  EXPECT_EQ(r.status.code, StatusCode::not_converged);
  EXPECT_NE(r.status.message.find("optimal.jerk.time_limit (1e-06 s) reached"), std::string::npos)
      << r.status.message;
  EXPECT_NE(r.status.message.find("first solve"), std::string::npos) << r.status.message;
  EXPECT_FALSE(r.has_motion());
  // The default bounds nothing a realistic task needs.
  c.method.optimal.jerk = {};
  EXPECT_DOUBLE_EQ(c.method.optimal.jerk.time_limit, 2.0);
  c.method.optimal.jerk.time_limit *= time_limit_scale();
  EXPECT_TRUE(plan(c.problem, c.method).status.ok());
}

// Read from the configuration and checked there, naming the key and the value.
TEST(JerkCorpus, TimeLimitMustBePositive) {
  for (const char* bad : {"0", "-1", ".nan", ".inf"}) {
    const std::string message = test::input_error_message(
        [&] { io::load_config_file(kPickPlace, {std::string("optimal.jerk.time_limit=") + bad}); });
    EXPECT_NE(message.find("optimal.jerk.time_limit must be a positive, finite time"),
              std::string::npos)
        << bad << ": " << message;
  }
  MethodOptions o = optimal();
  o.optimal.jerk.time_limit = -2.0;
  Planner planner;
  Result r;
  EXPECT_EQ(planner.plan(path_h(Vec2(0.5, 1.0)), o, r).code, StatusCode::invalid_input);
  EXPECT_NE(r.status.message.find("got -2 s"), std::string::npos) << r.status.message;
  EXPECT_NE(test::input_error_message([] {
              io::load_config_file(kPickPlace, {"optimal.jerk.limit=1"});
            }).find("limit"),
            std::string::npos);
}

}  // namespace
