// Cancellation of a running plan: MethodOptions::stop_requested, asked at the
// loops' check points. Planner::plan and plan() install the hook for the plan
// running on their thread (a StopScope); the loops call check_stop between
// refinement rounds, speed-fit iterations and solver iterations, which throws
// Cancelled once the hook has returned true. The planner catches it and ends the
// plan with StatusCode::cancelled and no motion. No hook: check_stop is one load
// of a thread-local pointer and a branch.
#pragma once

#include <functional>
#include <string>

namespace twolink::detail {

/// Thrown by check_stop; caught by the planner (never escapes it).
struct Cancelled {
  std::string where;  // the loop that asked, for the status message
};

/// Installs `hook` (may be empty) for the plans on this thread while it lives; the
/// one installed before is restored after (plans may nest).
class StopScope {
 public:
  explicit StopScope(const std::function<bool()>& hook);
  ~StopScope();
  StopScope(const StopScope&) = delete;
  StopScope& operator=(const StopScope&) = delete;

 private:
  const std::function<bool()>* previous_hook_;
  bool previous_stopped_;
};

/// True once the running plan's hook has returned true (it is not asked again).
bool stop_requested();

/// Throws Cancelled{where} when stop_requested().
void check_stop(const char* where);

}  // namespace twolink::detail
