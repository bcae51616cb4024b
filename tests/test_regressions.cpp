// Regression tests for bugs found by the fuzzers (fuzz/) and for the resource
// bounds of docs/resources.md. Each test is named after the bug it keeps fixed.
#include "invariants.hpp"
#include "support/input_error.hpp"

#include <twolink/io/config.hpp>
#include <twolink/paper_arm.hpp>
#include <twolink/planner.hpp>
#include <twolink/version.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace twolink;
using test::input_error_message;

const char* const kLimits = "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n";

// yaml-cpp 0.7's LoadAll never returned on a ',' outside a flow collection: it
// produced empty documents without end until memory ran out (fuzz_config).
TEST(Regression, StrayCommaInConfigHungTheYamlParser) {
  for (const std::string& text :
       std::vector<std::string>{",", ",a: b", ",\xbfpath: \xbf", "\"x\",a"}) {
    SCOPED_TRACE(text);
    const auto t0 = std::chrono::steady_clock::now();
    const std::string what = input_error_message([&] { io::parse_config(text, "c.yaml"); });
    EXPECT_NE(what.find("c.yaml:1: malformed YAML"), std::string::npos) << what;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  }
  // A second document is still named, and empty ones after the first are harmless.
  EXPECT_NE(input_error_message([&] {
              io::parse_config(
                  std::string("path: {knots: [[1, 1], [1.1, 1]]}\n") + kLimits + "---\na: 1\n",
                  "c.yaml");
            }).find("c.yaml:4: the configuration must be one YAML document"),
            std::string::npos);
  EXPECT_EQ(input_error_message([&] {
              io::parse_config(
                  std::string("path: {knots: [[1, 1], [1.1, 1]]}\n") + kLimits + "---\n---\n",
                  "c.yaml");
            }),
            "no error");
}

// speed_fit.iterations: 2147483647 asked for an N x 2(iterations + 1) history
// matrix, terabytes: std::bad_alloc (exit 1) or memory exhaustion.
TEST(Regression, HugeSpeedFitIterationsAllocatedTheWholeHistory) {
  const std::string config = std::string("path: {knots: [[1, 1], [1.1, 1], [1.2, 1]]}\n") +
                             kLimits + "speed_profile: [[1, 0], [2, 0.1], [3, 0]]\n";
  const std::string what = input_error_message(
      [&] { io::parse_config(config + "speed_fit: {iterations: 2147483647}\n", "c.yaml"); });
  EXPECT_NE(what.find("speed_fit.iterations must be at most 10000, got 2147483647"),
            std::string::npos)
      << what;
  EXPECT_EQ(input_error_message(
                [&] { io::parse_config(config + "speed_fit: {iterations: 10000}\n", "c.yaml"); }),
            "no error");
  // The library itself, without the configuration.
  Problem p = io::parse_config(config, "c.yaml").problem;
  MethodOptions options;
  options.paper.speed_fit.iterations = INT_MAX;
  EXPECT_NE(input_error_message([&] { twolink::plan(p, options); }).find("at most 10000"),
            std::string::npos);
}

// Within the iteration bound, knots x (iterations + 1) is bounded too: 4000
// knots x 8001 entries is 512 MB of history and a 2.4 GB iteration_knots.csv.
TEST(Regression, SpeedFitHistoryOfManyKnotsAndIterationsIsBounded) {
  Problem p = paper_problem({});
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double th = std::numbers::pi / 2.0 * k / (n - 1);
    p.knots.emplace_back(2.5 * std::cos(th), 2.5 * std::sin(th));
  }
  p.profile = SpeedProfile{{{1, 0.0}, {n / 2, 0.2}, {n, 0.0}}};
  MethodOptions options;
  options.paper.speed_fit.iterations = 8000;
  const std::string what = input_error_message([&] { twolink::plan(p, options); });
  EXPECT_NE(what.find("speed_fit.iterations = 8000 with 4000 knots"), std::string::npos) << what;
  EXPECT_NE(what.find("more than 3.2e+07"), std::string::npos) << what;
  Planner planner;
  Result result;
  EXPECT_EQ(planner.plan(p, options, result).code, StatusCode::invalid_input);
}

// optimal.min_stages: INT_MAX built a grid of two billion stages (about 1 TB).
TEST(Regression, HugeOptimalMinStagesBuiltAHugeGrid) {
  OptimalOptions o;
  o.min_stages = INT_MAX;
  EXPECT_NE(
      input_error_message([&] { validate(o); }).find("optimal.min_stages must be at most 1000000"),
      std::string::npos);
  o.min_stages = 1'000'000;
  EXPECT_EQ(input_error_message([&] { validate(o); }), "no error");
  o.refine_factor = 9;
  EXPECT_NE(input_error_message([&] { validate(o); }).find("min_stages x optimal.refine_factor"),
            std::string::npos);
  o.min_stages = 1;
  o.refine_factor = INT_MAX;
  EXPECT_NE(input_error_message([&] { validate(o); }).find("must be at most 8e+06"),
            std::string::npos);
}

// fuzz_plan: a jerk-limited solve that Ipopt left at a locally infeasible point
// returned its last iterate, whose stages did not join (end states 0.4 % of the
// path apart): the position jumped at stage ends and knot 4 was missed by 1.7e-3
// rad, under a not_converged status. Such an iterate is no motion: none is
// returned, and the message says why. Where the solve converges (the last digits
// differ between compilers), the plan must hold every invariant.
TEST(Regression, UnconvergedJerkSolveWhoseStagesDoNotJoinReturnsNoMotion) {
  Problem p;
  p.arm.l1 = 0.36451470326826219;
  p.arm.l2 = 0.36451474642944653;
  p.arm.lc1 = 0.15724163670395624;
  p.arm.lc2 = 0.15724165532250636;
  p.arm.m1 = 0.5314093126673104;
  p.arm.m2 = 0.53148416736859672;
  p.arm.ma = p.arm.mb = p.arm.I1 = p.arm.I2 = 0.0;
  p.arm.g = -0.46863928214449402;
  p.elbow = Elbow::negative;
  p.knots = {{-0.091673756884913776, -1.1226797293492229e-17},
             {0.00063974561677900606, -0.0003494946233130224},
             {0.00039387294930993792, -0.00061342077378790597},
             {5.1566447050458488e-05, -0.00072716012504210831}};
  p.limits.velocity = {0.001, 0.001};
  p.limits.acceleration = {0.001, 0.001};
  p.limits.jerk = Vec2(0.01, 0.01);
  p.speed_limit = 0.001;
  MethodOptions options;
  options.method = Method::optimal;
  options.optimal.min_stages = 1;
  options.optimal.refine_factor = 1;
  options.optimal.max_refinements = 0;
  // Ipopt's failure on this input, not the time limit, is what is pinned.
  options.optimal.jerk.time_limit = 120.0;
  Planner planner;
  Result result;
  const Status status = planner.plan(p, options, result);
  ASSERT_TRUE(test::planned(status.code)) << status.message;
  if (test::has_motion(result)) {
    EXPECT_EQ(test::check_plan(result), "") << status.message;
  } else {
    EXPECT_EQ(status.code, StatusCode::not_converged);
    // Without Ipopt the interior point's failure ends the solve (its iterate is never a law).
    const char* why = kWithIpopt ? "stages do not join" : "the Ipopt fallback is not built in";
    EXPECT_NE(status.message.find(why), std::string::npos) << status.message;
    EXPECT_NE(status.message.find("no motion returned"), std::string::npos) << status.message;
  }
}

}  // namespace
