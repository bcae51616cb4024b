// The CLI's commands on a written plan: `simulate` (tracking on the real arm) and
// `check` (the plan against changed arm parameters or limits, without replanning).
#pragma once

#include <string>
#include <vector>

namespace twolink::app {

struct SimulateCommand {
  std::string dir;
  std::vector<std::string> overrides;  // --set KEY=VALUE of the simulate: keys
  std::string output;                  // -o OUT; empty: into DIR
  bool plot = false;
};
/// Returns the exit code (0).
int run_simulate(const SimulateCommand& cmd);

struct CheckCommand {
  std::string dir;
  std::vector<std::string> overrides;  // --set arm.*, limits.*, speed_limit
  bool json = false;
};
/// Returns 0 when every limit holds, 3 when one is exceeded.
int run_check(const CheckCommand& cmd);

}  // namespace twolink::app
