// A controller's use of twolink: a Planner (it owns the scratch memory, so planning
// again reuses it and never throws), one plan, then a 1 kHz loop that evaluates
// the plan into caller storage with Result::at_time (no allocation, safe in a
// real-time loop) and computes the feed-forward torque with inverse_dynamics.
//   ./build/examples/02_control_loop
#include <twolink/twolink.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main() {
  // Path H: a half circle of radius 2 m about (0, 1), the paper's arm and limits.
  std::vector<twolink::Vec2> knots;
  for (int k = 0; k <= 60; ++k) {
    const double theta = 3.141592653589793 * k / 60;
    knots.emplace_back(2.0 * std::cos(theta), 1.0 + std::sin(theta));
  }
  const twolink::Problem problem = twolink::paper_problem(knots);
  twolink::MethodOptions options;
  options.method = twolink::Method::optimal;

  twolink::Planner planner;  // once, outside the loop
  twolink::Result result;
  const twolink::Status status = planner.plan(problem, options, result);
  if (!status.ok()) {
    std::fprintf(stderr, "plan: %s: %s\n", std::string(status.name()).c_str(),
                 status.message.c_str());
    return 1;
  }
  std::printf("planned %.4f s (%s); 1 kHz loop, every second printed:\n", result.duration,
              std::string(status.name()).c_str());

  constexpr double kRate = 1000.0;  // [Hz]
  twolink::JointState state;        // caller storage, reused every cycle
  twolink::Vec2 peak_tau = twolink::Vec2::Zero();
  const auto cycles = static_cast<long>(std::ceil(result.duration * kRate)) + 100;  // and rest
  for (long k = 0; k <= cycles; ++k) {
    const double t = static_cast<double>(k) / kRate;
    result.at_time(t, state);  // after the duration: the end position, at rest
    const twolink::Vec2 tau =
        twolink::inverse_dynamics(problem.arm, state.phi, state.dphi, state.ddphi);  // [N m]
    peak_tau = peak_tau.cwiseMax(tau.cwiseAbs());
    // Here a controller would send state.phi, state.dphi and tau to the drives.
    if (k % 1000 == 0 || k == cycles)
      std::printf("t %7.3f s  phi (%+.4f, %+.4f) rad  dphi (%+.4f, %+.4f) rad/s  "
                  "tau_ff (%+8.3f, %+8.3f) N m\n",
                  t, state.phi[0], state.phi[1], state.dphi[0], state.dphi[1], tau[0], tau[1]);
  }
  std::printf("%ld cycles, peak feed-forward torque (%.3f, %.3f) N m\n", cycles + 1, peak_tau[0],
              peak_tau[1]);
  return 0;
}
