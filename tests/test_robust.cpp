// Regression tests for inputs that ran without bound, values that were quietly
// wrong, statuses that depended on the method and messages that named the wrong
// cause. Each test is named after what it keeps fixed and built from its input.
#include "support/dense.hpp"
#include "support/input_error.hpp"

#include <twolink/io/config.hpp>
#include <twolink/io/paper_example.hpp>
#include <twolink/optimal.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using test::input_error_message;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kLimits = "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n";
// A line, a corner, a line: the joint splines round the corner off.
const std::string kCorner =
    "path:\n  start: [1.0, 1.0]\n  segments:\n    - line: {to: [1.6, 1.0]}\n"
    "    - line: {to: [1.6, 1.6]}\n";

io::Config parse(const std::string& yaml, const io::Overrides& overrides = {}) {
  return io::parse_config(yaml, "c.yaml", ".", overrides);
}

std::string plan_error(const std::string& yaml, Method method = Method::paper) {
  return input_error_message([&] {
    io::Config c = parse(yaml);
    c.method.method = method;
    plan(c.problem, c.method);
  });
}

// ---- budgets ---------------------------------------------------------------------

// A tolerance of 1e-20 m ran for minutes (each refinement round copied both splines
// per distance evaluation); now it is floored relative to the arm's reach.
TEST(Budget, ToleranceFarBelowRoundOffIsRefusedStatingTheFloor) {
  for (const Method& method : {Method::paper, Method::optimal}) {
    EXPECT_EQ(plan_error(kCorner + "  tolerance: 1.0e-20\n" + kLimits, method),
              "path.tolerance 1e-20 m is below 3.2e-09 m, 1e-09 of the arm's reach l1 + l2 = 3.2 "
              "m: deviations that small are round-off; raise path.tolerance");
  }
  // At the floor the knot budget ends the run with its own message, naming the
  // interval (the corner itself is a stop: each side is planned on its own).
  const std::string at_floor = plan_error(kCorner + "  tolerance: 3.3e-9\n" + kLimits);
  EXPECT_THAT(at_floor, HasSubstr("path.tolerance 3.3e-09 m cannot be met"));
  EXPECT_THAT(at_floor, HasSubstr("from the path between knots"));
}

// A jerk-limited task on a geometric path solved the jerk-limited NLP in every
// refinement round (16 rounds at the tolerance floor: minutes). The tip path phi(s)
// does not depend on the time law, so the rounds plan jerk-free and the jerk-limited
// solve runs once: the same knots, refinements and deviation as without jerk limits.
TEST(Budget, JerkLimitedGeometricPlanRefinesWithTheJerkFreeLaw) {
  // A half circle: no corner (a corner splits the path into parts of its own).
  const std::string arc = "path:\n  start: [1.0, 1.0]\n  segments:\n"
                          "    - arc: {center: [1.3, 1.0], sweep_deg: -180}\n";
  io::Config c = parse("method: optimal\n" + arc + "  tolerance: 1.0e-3\n" + kLimits);
  const Result free = plan(c.problem, c.method);
  c.problem.limits.jerk = Vec2(2.0, 4.0);
  const Result jerk = plan(c.problem, c.method);
  ASSERT_TRUE(jerk.details_as<OptimalDetails>() && jerk.details_as<OptimalDetails>()->jerk);
  EXPECT_GT(jerk.path_refinements, 0);
  EXPECT_EQ(jerk.path_refinements, free.path_refinements);
  EXPECT_EQ(jerk.problem.knots, free.problem.knots);
  EXPECT_EQ(jerk.max_path_deviation, free.max_path_deviation);
  EXPECT_GT(jerk.duration, free.duration);
}

// ---- cancellation ------------------------------------------------------------------

// The hook is asked at the loops' check points and ends the plan with its own status.
TEST(Cancel, StopRequestedEndsEveryMethodWithStatusCancelled) {
  struct Case {
    const char* name;
    std::string yaml;
    Method method;
    const char* where;
  };
  const std::vector<Case> cases = {
      {"speed fit", std::string(io::paper_example_yaml(61)), Method::paper, "speed-fit iterations"},
      {"refinement", kCorner + kLimits, Method::paper, "refinement rounds"},
      {"optimal", std::string(io::paper_example_yaml(61)), Method::optimal,
       "refinements of the time-optimal grid"},
      {"jerk-limited",
       "path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n"
       "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], jerk: [2.0, 4.0]}\n",
       Method::optimal, "jerk-limited"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    io::Config config = parse(c.yaml);
    config.method.method = c.method;
    // How often an uncancelled plan asks; stopped at the last ask, the plan ends
    // in the loop that asks last.
    int asked = 0;
    config.method.stop_requested = [&asked] { return ++asked < 0; };
    Planner planner;
    Result result;
    ASSERT_NE(planner.plan(config.problem, config.method, result).code, StatusCode::cancelled);
    const int total = asked;
    ASSERT_GE(total, 2);
    asked = 0;
    config.method.stop_requested = [&asked, total] { return ++asked >= total; };
    const Status status = planner.plan(config.problem, config.method, result);
    EXPECT_EQ(status.code, StatusCode::cancelled);
    EXPECT_EQ(status.name(), "cancelled");
    EXPECT_THAT(status.message, HasSubstr("stopped: stop_requested returned true"));
    EXPECT_THAT(status.message, HasSubstr(c.where));
    EXPECT_EQ(asked, total);  // not asked again once it said stop
    EXPECT_LT(result.breaks().size(), 2u);
    // plan() reports it the same way, and the planner plans again afterwards.
    asked = 0;
    EXPECT_EQ(plan(config.problem, config.method).status.code, StatusCode::cancelled);
    config.method.stop_requested = nullptr;
    EXPECT_NE(planner.plan(config.problem, config.method, result).code, StatusCode::cancelled);
  }
}

// ---- quietly wrong values --------------------------------------------------------

// Result.state(nan) returned the start state.
TEST(Values, StateOfNanThrowsAndAtTimeGivesNan) {
  const Result r = plan(paper_problem({{1.0, 1.0}, {1.5, 1.5}, {2.0, 1.0}}));
  EXPECT_EQ(input_error_message([&] { r.state(std::nan("")); }),
            "state(t): t must be a time in seconds, got nan");
  // at_time never throws (a control loop calls it) and passes the NaN on, so no
  // real state is ever taken for a time that is none.
  JointState s;
  r.at_time(std::nan(""), s);
  EXPECT_TRUE(s.phi.array().isNaN().all());
  EXPECT_TRUE(s.dphi.array().isNaN().all());
}

// With tolerance 1000 m no knot is inserted, and final.max_path_deviation was
// below a dense sampling of the tip path: 10 % here, where the speed fit stretched
// one knot interval to 4000 s and the peak hid between its 33 samples.
TEST(Values, PathDeviationBoundsADenseSamplingWithoutRefinement) {
  const std::string stretched =
      "elbow: negative\npath:\n  start: [1.020438546285013, 2.0988376053489675]\n"
      "  segments:\n"
      "    - arc: {center: [0.069913398295559911, 0.028681600351756494], sweep_deg: "
      "68.284941292894899}\n"
      "    - arc: {center: [0.041960392737031199, 0.014057672771801309], sweep_deg: "
      "31.109918366926799}\n"
      "    - line: {to: [-0.55264367772533474, 1.37352456456307]}\n"
      "  tolerance: 1000\n" +
      kLimits +
      "speed_profile: {arc_length: [[0, 0], [2.6156548417853163, 0.47980055045856851], "
      "[5.6946612969362604, 0]]}\n";
  for (const std::string& yaml : {kCorner + "  tolerance: 1000\n" + kLimits, stretched}) {
    for (const Method& method : {Method::paper, Method::optimal}) {
      SCOPED_TRACE(std::string(to_string(method)) + "\n" + yaml);
      io::Config c = parse(yaml);
      c.method.method = method;
      const Result r = plan(c.problem, c.method);
      ASSERT_EQ(r.path_refinements, 0);
      ASSERT_TRUE(r.max_path_deviation);
      // The tip is measured against the stretch between two stop corners it is on.
      const GeometricPath& g = *c.problem.geometry;
      std::vector<double> corner_times;
      for (double corner : g.corners())
        for (std::size_t k = 0; k < r.problem.knots.size(); ++k)
          if ((r.problem.knots[k] - g.point(corner)).norm() < 1e-12)
            corner_times.push_back(r.knot_times[k]);
      ASSERT_EQ(corner_times.size(), g.corners().size());
      std::vector<double> ends{0.0};
      for (double corner : g.corners()) ends.push_back(corner);
      ends.push_back(g.length());
      double dense = 0.0;
      for (double t : test::evenly_spaced_times(r.duration, 200000)) {
        const auto stretch = static_cast<std::size_t>(
            std::lower_bound(corner_times.begin(), corner_times.end(), t) - corner_times.begin());
        dense = std::max(dense, g.between(ends[stretch], ends[stretch + 1]).distance(r.tip(t)));
      }
      EXPECT_GE(*r.max_path_deviation, dense);
      EXPECT_LE(*r.max_path_deviation, dense * (1.0 + 1e-5));
    }
  }
}

// ---- one status, the real cause ---------------------------------------------------

// The paper method planned a task whose torque limit gravity alone exceeds and
// exited 3 (limits_exceeded, 234 %); the optimal method said infeasible.
TEST(Status, GravityBeyondATorqueLimitIsInfeasibleForEveryMethod) {
  const std::string yaml =
      "path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n"
      "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], torque: [40, 100]}\n";
  std::vector<std::string> messages;
  for (const Method& method : {Method::paper, Method::optimal}) {
    io::Config c = parse(yaml);
    c.method.method = method;
    const Result r = plan(c.problem, c.method);
    EXPECT_EQ(r.status.code, StatusCode::infeasible) << r.status.message;
    EXPECT_LT(r.breaks().size(), 2u);
    messages.push_back(r.status.message);
  }
  EXPECT_EQ(messages[0], messages[1]);
  EXPECT_THAT(messages[0], HasSubstr("limits.torque of joint 1 (40 N m) cannot hold the arm at "
                                     "rest at knot 1 (y=1, z=1): gravity needs"));
}

// speed_limit: 1e-9 blamed a speed_profile the configuration does not have.
TEST(Status, TinySpeedLimitIsNamedNotTheProfile) {
  const std::string what = plan_error("path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n" +
                                      kLimits + "speed_limit: 1.0e-9\n");
  EXPECT_THAT(what, HasSubstr("speed_limit 1e-09 m/s makes the motion take"));
  EXPECT_THAT(what, HasSubstr("raise speed_limit"));
  EXPECT_THAT(what, Not(HasSubstr("speed_profile")));
}

// An arc of 1e-12 degrees gave "needs at least 2 knots" without naming the
// segment; a 1e-13 m line between two lines gave "cannot be met in 16 rounds".
TEST(Status, DegenerateSegmentIsNamed) {
  EXPECT_THAT(plan_error("path:\n  start: [1.0, 1.0]\n  segments:\n"
                         "    - arc: {center: [1.0, 1.5], sweep_deg: 1.0e-12}\n" +
                         kLimits),
              HasSubstr("path.segments[0] is "));
  const std::string line =
      plan_error("path:\n  start: [1.0, 1.0]\n  segments:\n    - line: {to: [1.5, 1.0]}\n"
                 "    - line: {to: [1.5, 1.0000000000001]}\n    - line: {to: [1.5, 1.5]}\n" +
                 kLimits);
  EXPECT_THAT(line, HasSubstr("path.segments[1] is 9.99201e-14 m long"));
  EXPECT_THAT(line, HasSubstr("a degenerate segment"));
}

// A profile that is zero between two breakpoints blamed "the limits".
TEST(Status, ZeroOptimalProfileIsNamed) {
  io::Config c = parse("method: optimal\npath: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n" +
                       kLimits + "speed_profile: [[1, 0], [3, 0]]\n");
  const Result r = plan(c.problem, c.method);
  EXPECT_EQ(r.status.code, StatusCode::infeasible);
  EXPECT_THAT(r.status.message, HasSubstr("speed_profile is 0 m/s from knot 1 to knot 3"));
}

// The message did not say that the angles are not taken modulo 2 pi.
TEST(Status, PositionLimitMessageSaysNotModuloTwoPi) {
  EXPECT_THAT(plan_error("path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n"
                         "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8], "
                         "position: [[-0.1, 0.1], [-3, 3]]}\n"),
              HasSubstr("not taken modulo 2 pi"));
}

// ---- strict input ------------------------------------------------------------------

// --set 'arm.l1=1\n---\n2' dropped the second document; a key with a newline
// printed a two-line error.
TEST(Input, OverrideWithASecondDocumentOrAControlCharacterIsRefusedOnOneLine) {
  const std::string base = "path: {knots: [[1.0, 1.0], [1.5, 1.5]]}\n" + kLimits;
  EXPECT_EQ(input_error_message([&] { parse(base, {"arm.l1=1\n---\n2"}); }),
            "--set 'arm.l1=1\\n---\\n2': the value must be one YAML document, but a second one "
            "starts after '---'");
  const std::string key = input_error_message([&] { parse(base, {"arm.l\n1=2"}); });
  EXPECT_EQ(key, "--set 'arm.l\\n1=2': the key 'arm.l\\n1' holds a control character (\\n)");
  EXPECT_EQ(std::count(key.begin(), key.end(), '\n'), 0);
  EXPECT_EQ(input_error_message([&] { parse(base, {"arm.l1=1.7\n---\n"}); }), "no error");
}

// Python's load_config took a 17 MiB text the CLI refuses.
TEST(Input, ConfigurationTextAboveTheBoundIsRefused) {
  const std::string text =
      std::string(io::paper_example_yaml(61)) + std::string(17 * 1024 * 1024, '#') + "\n";
  EXPECT_THAT(input_error_message([&] { io::parse_config(text, "<text>"); }),
              HasSubstr("<text> is "));
  EXPECT_THAT(input_error_message([&] { io::parse_config(text, "<text>"); }),
              HasSubstr("bytes, more than the 16777216 bytes (16 MiB) twolink reads from a "
                        "configuration"));
}

}  // namespace
