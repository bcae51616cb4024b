// The same Problem planned with each method through the one call,
// twolink::plan(problem, options): the paper's two phases and the time-optimal
// method. Prints each plan's duration, status and limit ratios.
//   ./build/examples/01_plan_with_each_method
#include <twolink/twolink.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

int main() {
  // A quarter circle of radius 2 m for the paper's arm, 31 knots, and a tip-speed
  // profile by knot: up to 0.2 m/s, held, and back to rest.
  std::vector<twolink::Vec2> knots;
  for (int k = 0; k <= 30; ++k) {
    const double theta = std::numbers::pi / 2 * k / 30;
    knots.emplace_back(2.0 * std::cos(theta), 0.5 + 2.0 * std::sin(theta));
  }
  twolink::Problem problem = twolink::paper_problem(knots);  // VL = (0.35, 0.5), AL = (0.4, 0.8)
  problem.profile = twolink::SpeedProfile{{{1, 0.0}, {6, 0.2}, {26, 0.2}, {31, 0.0}}};  // [m/s]

  int failures = 0;
  for (const twolink::Method& method : {twolink::Method::paper, twolink::Method::optimal}) {
    twolink::MethodOptions options;
    options.method = method;
    const twolink::Result result = twolink::plan(problem, options);  // throws only on bad input
    const auto& limits = result.checks;
    std::printf("%-7s  status %-15s  duration %8.4f s  max|phi'|/VL (%.4f, %.4f)  "
                "max|phi''|/AL (%.4f, %.4f)  error norm %.2e\n",
                std::string(twolink::to_string(method)).c_str(),
                std::string(result.status.name()).c_str(), result.duration,
                limits.velocity_ratio[0], limits.velocity_ratio[1], limits.acceleration_ratio[0],
                limits.acceleration_ratio[1],
                result.knot_speed_error ? result.knot_speed_error->error_norm : 0.0);
    if (!result.status.ok()) {
      std::printf("         %s\n", result.status.message.c_str());
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
