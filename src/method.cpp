#include <twolink/method.hpp>
#include <twolink/problem.hpp>

#include "methods.hpp"
#include "program/joined.hpp"

#include <deque>
#include <mutex>
#include <ostream>
#include <shared_mutex>

namespace twolink {

std::string_view to_string(const Method& method) { return method.name(); }

std::ostream& operator<<(std::ostream& out, const Method& method) { return out << method.name(); }

std::string_view config_key(LimitKind kind) {
  switch (kind) {
    case LimitKind::velocity: return "limits.velocity";
    case LimitKind::acceleration: return "limits.acceleration";
    case LimitKind::jerk: return "limits.jerk";
    case LimitKind::torque: return "limits.torque";
    case LimitKind::position: return "limits.position";
    case LimitKind::speed_limit: return "speed_limit";
    case LimitKind::speed_profile: return "speed_profile";
    case LimitKind::moving_obstacles: return "cell.obstacles.motion";
  }
  return "unknown";
}

bool sets(const Problem& problem, LimitKind kind) {
  switch (kind) {
    case LimitKind::velocity:
    case LimitKind::acceleration: return true;  // every problem must set them
    case LimitKind::jerk: return problem.limits.jerk.has_value();
    case LimitKind::torque: return problem.limits.torque.has_value();
    case LimitKind::position: return problem.limits.position.has_value();
    case LimitKind::speed_limit: return problem.speed_limit.has_value();
    case LimitKind::speed_profile:
      return problem.profile.has_value() || problem.arc_length_profile.has_value();
    case LimitKind::moving_obstacles: return problem.cell && problem.cell->has_moving();
  }
  return false;
}

std::string_view to_string(LimitHandling handling) {
  switch (handling) {
    case LimitHandling::imposes: return "imposes";
    case LimitHandling::follows: return "follows";
    case LimitHandling::reports: return "reports";
    case LimitHandling::refuses: return "refuses";
  }
  return "unknown";
}

namespace {

// The table: built-in methods first, each entry at a stable address (a deque
// only appends), read concurrently by planners, written by register_method.
struct Registry {
  std::shared_mutex mutex;
  std::deque<MethodEntry> entries;
  Registry() {
    for (auto make : {detail::paper_method_entry, detail::optimal_method_entry})
      entries.push_back(detail::with_joined_parts(make()));
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string names(const std::deque<MethodEntry>& entries) {
  std::string out;
  for (const auto& e : entries) out += (out.empty() ? "'" : ", '") + e.method.name() + "'";
  return out;
}

}  // namespace

void register_method(MethodEntry entry) {
  const std::string& name = entry.method.name();
  if (name.empty()) throw InputError("register_method: the method needs a name");
  if (!entry.plan || !entry.validate_options || !entry.read_options || !entry.report_options ||
      !entry.report || !entry.profile_speed)
    throw InputError("register_method: method '" + name +
                     "' must give plan, validate_options, read_options, report_options, report "
                     "and profile_speed");
  Registry& r = registry();
  const std::unique_lock lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.method == entry.method)
      throw InputError("register_method: a method named '" + name + "' is registered already");
  r.entries.push_back(detail::with_joined_parts(std::move(entry)));
}

const MethodEntry& method_entry(const Method& method) {
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.method == method) return e;
  throw InputError("method: unknown method '" + method.name() +
                   "' (registered: " + names(r.entries) + ")");
}

std::optional<Method> method_from_string(std::string_view name) {
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.method.name() == name) return e.method;
  return std::nullopt;
}

std::vector<Method> registered_methods() {
  Registry& r = registry();
  const std::shared_lock lock(r.mutex);
  std::vector<Method> out;
  for (const auto& e : r.entries) out.push_back(e.method);
  return out;
}

}  // namespace twolink
