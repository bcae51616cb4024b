// Plans a quarter circle for the paper's arm with the installed twolink library:
// knots in, joint limits and a tip-speed profile, one call, a controller-rate loop.
#include <twolink/twolink.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
  std::vector<twolink::Vec2> knots;
  for (int k = 0; k <= 30; ++k) {
    const double theta = std::numbers::pi / 2 * k / 30;  // a quarter circle, radius 2 m
    knots.emplace_back(2.0 * std::cos(theta), 0.5 + 2.0 * std::sin(theta));
  }
  // The paper's arm and limits (VL = 0.35, 0.5 rad/s; AL = 0.4, 0.8 rad/s^2).
  twolink::Problem problem = twolink::paper_problem(knots);
  problem.profile = twolink::SpeedProfile{{{1, 0.0}, {6, 0.2}, {26, 0.2}, {31, 0.0}}};  // [m/s]

  twolink::MethodOptions options;  // the paper's method, tf auto
  const twolink::Result result = twolink::plan(problem, options);
  std::printf("twolink %s: %s, duration %.3f s, error norm %.5f, limits %s\n", twolink::kVersion,
              std::string(result.status.name()).c_str(), result.duration,
              result.knot_speed_error->error_norm, result.checks.all_hold() ? "hold" : "exceeded");
  for (const auto& s : twolink::sample(result, 1.0))  // 1 Hz here; a controller runs at 100+
    std::printf("t %6.2f s  phi (%+.4f, %+.4f) rad  tau (%+8.3f, %+8.3f) N m\n", s.t, s.phi[0],
                s.phi[1], s.tau[0], s.tau[1]);
  return result.status.ok() ? 0 : 1;
}
