#include "stop.hpp"

namespace twolink::detail {

namespace {

// The hook of the plan running on this thread, and whether it has asked to stop:
// one per thread, since a Planner per thread plans in parallel (plan_many).
struct ActiveHook {
  const std::function<bool()>* hook = nullptr;
  bool stopped = false;
};

thread_local ActiveHook active;

}  // namespace

StopScope::StopScope(const std::function<bool()>& hook)
    : previous_hook_(active.hook), previous_stopped_(active.stopped) {
  active = {hook ? &hook : nullptr, false};
}

StopScope::~StopScope() { active = {previous_hook_, previous_stopped_}; }

bool stop_requested() {
  if (active.hook == nullptr) return false;
  if (!active.stopped && (*active.hook)()) active.stopped = true;
  return active.stopped;
}

void check_stop(const char* where) {
  if (stop_requested()) throw Cancelled{where};
}

}  // namespace twolink::detail
