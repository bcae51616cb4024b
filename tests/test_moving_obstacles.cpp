// Speed control around moving obstacles in the optimal method, against
// obstacles made by hand (a disc whose distance to the tool disc is computed
// here): the free plan unchanged when nothing meets it, a wait no longer than
// "wait at the start until the free plan is clear", the clearance kept at every
// instant of a 10 kHz sampling, an obstacle parked on the path for ever, and a
// brute-force search over a fine (s, sdot, t) grid that is never faster.
#include <twolink/arm.hpp>
#include <twolink/planner.hpp>

#include "optimal/st_moving.hpp"
#include "outcomes.hpp"
#include "support/brute_force_st.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using detail::MovingClearance;
using detail::StageConstraints;

constexpr double kRequired = 0.01;      // [m] the clearance kept
constexpr double kToolRadius = 0.02;    // [m] the disc at the tip
constexpr double kDiscRadius = 0.03;    // [m] the moving obstacle
constexpr double kSampleRate = 1e4;     // [Hz] the sampling of the clearance
constexpr double kSameDuration = 1e-3;  // relative: "no change" of the duration
// The brute force is slower than the optimum by its grid (x levels, s stages,
// departures on a 5 ms grid): the planner may be this much above it.
constexpr double kBruteForceSlack = 0.01;  // [s]

// A disc moving on a polyline in time: center(t), held before and after.
struct Disc {
  std::vector<std::array<double, 3>> waypoints;  // [t s, y m, z m]
  Vec2 center(double t) const {
    if (t <= waypoints.front()[0]) return {waypoints.front()[1], waypoints.front()[2]};
    for (std::size_t k = 1; k < waypoints.size(); ++k)
      if (t <= waypoints[k][0]) {
        const auto& a = waypoints[k - 1];
        const auto& b = waypoints[k];
        const double w = (t - a[0]) / (b[0] - a[0]);
        return {a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])};
      }
    return {waypoints.back()[1], waypoints.back()[2]};
  }
  double speed() const {
    double v = 0.0;
    for (std::size_t k = 1; k < waypoints.size(); ++k)
      v = std::max(v, std::hypot(waypoints[k][1] - waypoints[k - 1][1],
                                 waypoints[k][2] - waypoints[k - 1][2]) /
                          (waypoints[k][0] - waypoints[k - 1][0]));
    return v;
  }
  double settle() const { return waypoints.back()[0]; }
};

// The distance from the tool disc at tip position `tip` to the discs at t.
double distance(const std::vector<Disc>& discs, const Vec2& tip, double t, std::size_t* which) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < discs.size(); ++k) {
    const double d = (tip - discs[k].center(t)).norm() - kDiscRadius - kToolRadius;
    if (d < best) {
      best = d;
      if (which) *which = k;
    }
  }
  return best;
}

// A SCARA (0.325 m + 0.275 m, g = 0) moving its tip 0.3 m along a line.
Problem line_problem() {
  Problem p;
  p.arm = {0.325, 0.275, 0.16, 0.12, 4.0, 2.0, 1.5, 0.5, 0.035, 0.0126, 0.0};
  for (int k = 0; k <= 6; ++k) p.knots.push_back({0.45, -0.15 + 0.05 * k});
  p.limits.velocity = {3.0, 5.0};
  p.limits.acceleration = {10.0, 20.0};
  p.speed_limit = 0.6;
  return p;
}

detail::MovingObstacles obstacles(const std::vector<Disc>& discs) {
  return [discs](const StageConstraints& stages) {
    MovingClearance c;
    const ArmParams arm = stages.problem().arm;
    const detail::JointPath path = stages.path();
    c.at = [discs, arm, path](double s, double t) {
      const Vec2 tip = forward_kinematics(arm, {path[0](s), path[1](s)});
      detail::StDistance d;
      d.distance = distance(discs, tip, t, &d.obstacle);
      return d;
    };
    c.required = kRequired;
    for (const Disc& d : discs) {
      c.rate_t = std::max(c.rate_t, d.speed());
      c.settle = std::max(c.settle, d.settle());
      c.names.push_back("disc" + std::to_string(c.names.size()));
    }
    c.rate_s = detail::arm_rate_s(stages);
    return c;
  };
}

Result plan_with(const Problem& p, const detail::MovingObstacles& moving) {
  validate(p);
  MethodOptions options;
  options.method = Method::optimal;
  detail::OptimalMethodWorkspace ws;
  Result r;
  detail::plan_optimal_with(p, options.optimal, ws, r, moving);
  return r;
}

// The least distance over a sampling of the whole motion at kSampleRate.
double least_distance(const Result& r, const std::vector<Disc>& discs) {
  double least = std::numeric_limits<double>::infinity();
  const auto n = static_cast<long>(std::ceil(r.duration * kSampleRate));
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(r.duration, static_cast<double>(k) / kSampleRate);
    least = std::min(least, distance(discs, r.tip(t), t, nullptr));
  }
  return least;
}

// "Wait at the start until the free plan, started then, is clear", searched here
// on a 1 ms grid of starts with the sampled clearance.
double wait_at_start_bound(const Result& free, const std::vector<Disc>& discs) {
  for (double start = 0.0; start < 10.0; start += 1e-3) {
    bool clear = true;
    for (double t = 0.0; t <= start + free.duration && clear; t += 1.0 / kSampleRate)
      clear = distance(discs, free.tip(std::max(0.0, t - start)), t, nullptr) >= kRequired;
    if (clear) return start + free.duration;
  }
  return std::numeric_limits<double>::infinity();
}

// A disc crossing the line at its middle, from the side, at 0.5 m/s.
const Disc kCrossing{{{0.0, 0.25, 0.0}, {1.0, 0.75, 0.0}}};

TEST(MovingObstacles, CrossingDiscDelaysNoMoreThanWaitingAtTheStartAndIsNeverTooClose) {
  const Problem p = line_problem();
  const Result free = plan_with(p, {});
  ASSERT_TRUE(free.status.ok()) << free.status.message;
  // The free plan meets the disc.
  ASSERT_LT(least_distance(free, {kCrossing}), kRequired);
  const Result r = plan_with(p, obstacles({kCrossing}));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(least_distance(r, {kCrossing}), kRequired);
  EXPECT_GT(r.duration, free.duration);
  EXPECT_LE(r.duration, wait_at_start_bound(free, {kCrossing}) + 1e-3);
  EXPECT_NEAR(r.cell_delay, r.duration - free.duration, 1e-9);
  ASSERT_FALSE(r.cell_waits.empty());
  double rest = 0.0;
  for (const CellWait& w : r.cell_waits) {
    EXPECT_LT(w.t_start, w.t_end);
    rest += w.t_end - w.t_start;
    // The tip rests at the wait.
    EXPECT_LT(r.tip_speed(0.5 * (w.t_start + w.t_end)), 1e-9);
  }
  EXPECT_GT(rest, 0.0);
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

TEST(MovingObstacles, DiscThatNeverMeetsThePlanChangesNothing) {
  const Problem p = line_problem();
  const Result free = plan_with(p, {});
  // The same crossing 0.2 m beyond the path's end.
  const Disc far{{{0.0, 0.25, 0.4}, {1.0, 0.75, 0.4}}};
  const Result r = plan_with(p, obstacles({far}));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.duration, free.duration, kSameDuration * free.duration);
  EXPECT_TRUE(r.cell_waits.empty());
  EXPECT_EQ(r.cell_delay, 0.0);
}

TEST(MovingObstacles, DiscParkedOnThePathForEverIsInfeasibleNamingIt) {
  const Problem p = line_problem();
  const Disc parked{{{0.0, 0.40, 0.0}, {0.1, 0.45, 0.0}}};
  const Result r = plan_with(p, obstacles({parked}));
  EXPECT_EQ(r.status.code, StatusCode::infeasible);
  EXPECT_NE(r.status.message.find("disc0"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("for ever"), std::string::npos) << r.status.message;
  EXPECT_NE(r.status.message.find("t = "), std::string::npos) << r.status.message;
  // Nor does the brute force find a law.
  const Result free = plan_with(p, {});
  EXPECT_FALSE(test::brute_force_st(free, [&](const Vec2& tip, double t) {
                 return distance({parked}, tip, t, nullptr) >= kRequired;
               }).has_value());
}

TEST(MovingObstacles, DiscReachingTheArmAtRestAtTheStartMakesItLeaveAndWaitOnTheWay) {
  // The first disc sweeps over the start at t = 0.25 s; the second crosses the
  // middle late: the arm leaves at once and waits between the two.
  const Disc sweep{{{0.0, 0.325, -0.15}, {0.25, 0.45, -0.15}, {0.5, 0.575, -0.15}}};
  const Disc late{{{0.0, 0.25, 0.05}, {1.0, 0.75, 0.05}}};
  const Problem p = line_problem();
  const Result r = plan_with(p, obstacles({sweep, late}));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(least_distance(r, {sweep, late}), kRequired);
  ASSERT_FALSE(r.cell_waits.empty());
  EXPECT_GT(r.cell_waits.front().s, 0.0);  // not at the start
}

// The first disc sweeps over the start at t = 0.25 s (the arm must leave at
// once); the second crosses the line's middle at t = 0.2 s, just ahead of the
// free plan. The best law of stops and waits takes 0.735 s; slowing down from
// the start and passing just behind it, 0.688 s.
const Disc kSweep{{{0.0, 0.325, -0.15}, {0.25, 0.45, -0.15}, {0.5, 0.575, -0.15}}};
const Disc kJustAhead{{{0.0, 0.35, 0.0}, {2.0, 1.35, 0.0}}};

TEST(MovingObstacles, ArmThatMustLeaveSlowsDownToPassBehindWithoutStopping) {
  const Problem p = line_problem();
  const Result free = plan_with(p, {});
  ASSERT_LT(least_distance(free, {kSweep, kJustAhead}), kRequired);
  const Result r = plan_with(p, obstacles({kSweep, kJustAhead}));
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_GE(least_distance(r, {kSweep, kJustAhead}), kRequired);
  EXPECT_TRUE(r.cell_waits.empty());
  // It never stops between the ends, and is slower than the free plan.
  for (double t = 0.05; t < r.duration - 0.05; t += 1e-3) EXPECT_GT(r.tip_speed(t), 1e-3) << t;
  EXPECT_GT(r.duration, free.duration);
  EXPECT_LT(r.duration, 0.70);  // stops and waits: 0.735 s
  EXPECT_TRUE(r.checks.all_hold()) << r.status.message;
}

// The planner against the brute force on the two-obstacle cases above and on the
// crossing: never slower beyond the brute force's grid, and clear.
TEST(MovingObstacles, NeverSlowerThanABruteForceOnAFineGrid) {
  const Problem p = line_problem();
  const Result free = plan_with(p, {});
  const std::vector<std::vector<Disc>> cases = {
      {kCrossing},
      {Disc{{{0.0, 0.325, -0.15}, {0.25, 0.45, -0.15}, {0.5, 0.575, -0.15}}},
       Disc{{{0.0, 0.25, 0.05}, {1.0, 0.75, 0.05}}}},
      {Disc{{{0.0, 0.45, 0.30}, {1.2, 0.45, -0.30}}}},  // along the path, towards the arm
      {kSweep, kJustAhead},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& discs = cases[k];
    const Result r = plan_with(p, obstacles(discs));
    const auto brute = test::brute_force_st(free, [&](const Vec2& tip, double t) {
      return distance(discs, tip, t, nullptr) >= kRequired;
    });
    if (!r.status.ok()) {
      EXPECT_FALSE(brute.has_value()) << "case " << k << ": " << r.status.message;
      continue;
    }
    ASSERT_TRUE(brute.has_value()) << "case " << k;
    ::testing::Test::RecordProperty("case" + std::to_string(k) + "_planner_s",
                                    std::to_string(r.duration));
    ::testing::Test::RecordProperty("case" + std::to_string(k) + "_brute_force_s",
                                    std::to_string(*brute));
    EXPECT_LE(r.duration, *brute + kBruteForceSlack) << "case " << k;
    EXPECT_GE(least_distance(r, discs), kRequired) << "case " << k;
  }
}

}  // namespace
