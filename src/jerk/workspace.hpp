// The arrays of the jerk-limited solve, owned by the Planner (src/methods.hpp)
// like the optimal method's: repeated plans of one problem size reuse them, so
// the solve allocates nothing after the first (Ipopt, the fallback, aside).
#pragma once

#include "jerk/detail.hpp"
#include "jerk/ipm.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace twolink::jerk {

struct JerkWorkspace {
  Grid grid;
  std::vector<std::pair<std::size_t, double>> grid_points;  // (piece, s) while gridding
  JerkFreeBound bound;
  Iterate start;
  Tightening tight;
  ipm::Ipm ipm;
  NlpOutcome out, next;  // the accepted solve and the one under way
  std::vector<detail::StageCheck> checks;
  JerkLimitedResult result;
};

}  // namespace twolink::jerk
