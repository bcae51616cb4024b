#include "optimal/reachability.hpp"

#include "multiversion.hpp"
#include "optimal/stage_lp.hpp"

#include <twolink/optimal.hpp>

#include <algorithm>
#include <cmath>

namespace twolink::detail {

namespace {
constexpr double kStartCapSlack = 2.0 * kOptimalLimitTolerance;
}  // namespace

double end_x(const StageConstraints& stages, bool start) {
  const Problem& p = stages.problem();
  const double speed = start ? p.start_speed : p.end_speed;  // [m/s] of the tip
  if (speed == 0.0) return 0.0;
  const double w = stages.grid(start ? 0 : stages.stages()).w;
  return (speed / w) * (speed / w);
}

TWOLINK_HOT_PATH std::optional<std::size_t> controllable_sets(const StageConstraints& stages,
                                                              OptimalWorkspace& ws) {
  const std::size_t n = stages.stages();
  auto& k = ws.k;
  const double x_end = end_x(stages, false);
  if (x_end > stages.cap(n) * (1.0 + kSetSlack)) return n;  // the end speed is beyond a limit
  k[n] = {x_end, x_end};                                    // the end speed (rest by default)
  const double x0 = end_x(stages, true);
  const int count = stages.line_count();
  const auto lines = static_cast<std::size_t>(count);
  Rows rows{};
  for (std::size_t i = n; i-- > 0;) {
    stages.stage_rows(i, rows);
    // A start state sampled from a plan holds the limits to kOptimalLimitTolerance,
    // so its x = sdot^2 may exceed the cap by twice that: it starts there all the same.
    const double cap = i == 0 && x0 <= stages.cap(0) * (1.0 + kStartCapSlack)
                           ? std::max(stages.cap(0), x0)
                           : stages.cap(i);
    const std::size_t at = i * lines;  // the stage's lines, for the greedy pass
    k[i] = project_stage(rows, count, cap, stages.step(i), k[i + 1], &ws.line_q[at],
                         &ws.line_pl[at], &ws.line_pu[at]);
    if (!(k[i].lo <= k[i].hi) || !std::isfinite(k[i].hi)) return i;
  }
  if (k[0].lo > x0 + kSetSlack || k[0].hi < x0 * (1.0 - kStartCapSlack)) return 0;  // nor at x0
  return std::nullopt;
}

TWOLINK_HOT_PATH void greedy_forward(const StageConstraints& stages, OptimalWorkspace& ws) {
  const std::size_t n = stages.stages();
  const auto& k = ws.k;
  auto& x = ws.x;
  const int count = stages.line_count();
  const auto lines = static_cast<std::size_t>(count);
  x[0] = std::clamp(end_x(stages, true), k[0].lo, k[0].hi);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = stages.step(i);
    // The lines the backward pass prepared.
    const double u_max =
        max_u_stage(&ws.line_q[i * lines], &ws.line_pu[i * lines], count, x[i], k[i + 1].hi, d);
    // The greedy step, kept inside K_{i+1} against round-off.
    x[i + 1] = std::clamp(x[i] + 2.0 * d * u_max, k[i + 1].lo, k[i + 1].hi);
    ws.u[i] = (x[i + 1] - x[i]) / (2.0 * d);
  }
}

std::optional<std::size_t> solve(const StageConstraints& stages, OptimalWorkspace& ws) {
  if (const auto stuck = controllable_sets(stages, ws)) return stuck;
  greedy_forward(stages, ws);
  return std::nullopt;
}

}  // namespace twolink::detail
