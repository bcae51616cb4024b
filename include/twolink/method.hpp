// The methods, as a table: each method registers once, with its name for
// `method:`, how it treats each kind of limit, its options (read from the
// configuration, checked, reported), its plan entry and its report. The planner,
// the configuration reader and every writer go through this table, so a new
// method is its own folder plus one entry (see the README's library section).
#pragma once

#include <twolink/report.hpp>

#include <array>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twolink {

struct Problem;
struct MethodOptions;
class Result;

/// A method, by its registered name ("paper", "optimal", or one registered later).
class Method {
 public:
  explicit Method(std::string name) : name_(std::move(name)) {}
  static const Method paper;    // the paper's two phases: linear scaling, then the speed fit
  static const Method optimal;  // time-optimal along the fixed path, jerk-limited with limits.jerk

  const std::string& name() const { return name_; }
  friend bool operator==(const Method& a, const Method& b) { return a.name_ == b.name_; }

 private:
  std::string name_;
};
inline const Method Method::paper{"paper"};
inline const Method Method::optimal{"optimal"};

std::string_view to_string(const Method& method);
/// Writes the method's name (test output, logs).
std::ostream& operator<<(std::ostream& out, const Method& method);
/// The registered method of that name; nullopt for anything else.
std::optional<Method> method_from_string(std::string_view name);

/// Every kind of limit a problem can set, declared once.
enum class LimitKind {
  velocity,          // limits.velocity [rad/s]
  acceleration,      // limits.acceleration [rad/s^2]
  jerk,              // limits.jerk [rad/s^3]
  torque,            // limits.torque [N m]
  position,          // limits.position [rad]
  speed_limit,       // speed_limit: the tip-speed cap [m/s]
  speed_profile,     // speed_profile: the tip speed along the path [m/s]
  moving_obstacles,  // cell.obstacles with a motion: kept clear of at every instant
};
inline constexpr std::array kLimitKinds{LimitKind::velocity,      LimitKind::acceleration,
                                        LimitKind::jerk,          LimitKind::torque,
                                        LimitKind::position,      LimitKind::speed_limit,
                                        LimitKind::speed_profile, LimitKind::moving_obstacles};
/// The configuration key of a kind: "limits.velocity", ..., "speed_limit", "speed_profile",
/// "cell.obstacles.motion".
std::string_view config_key(LimitKind kind);
/// Whether the problem sets a limit of this kind.
bool sets(const Problem& problem, LimitKind kind);

/// How a method treats a kind of limit it is given.
enum class LimitHandling {
  imposes,  // the motion keeps it (a plan that cannot is infeasible)
  follows,  // the motion is fitted to it (a profile), the knot speed error reported
  reports,  // the motion is checked against it: a plan beyond it is limits_exceeded
  refuses,  // a problem that sets it is invalid input naming the method and the key
};
std::string_view to_string(LimitHandling handling);

/// The configuration's keys, as a method's option reader sees them: `key` is a
/// dotted path from the configuration's root (e.g. "speed_fit.iterations").
/// Messages from fail() name the source and line.
class OptionReader {
 public:
  virtual ~OptionReader() = default;
  virtual bool has(std::string_view key) const = 0;
  /// Whether `key` is the plain word `word` (e.g. tf: auto).
  virtual bool is_word(std::string_view key, std::string_view word) const = 0;
  virtual double number(std::string_view key) const = 0;
  virtual int integer(std::string_view key) const = 0;
  virtual bool flag(std::string_view key) const = 0;
  virtual std::string text(std::string_view key) const = 0;
  virtual std::vector<double> numbers(std::string_view key, std::size_t count) const = 0;
  /// Fails unless `key` is a mapping whose keys are all in `allowed`.
  virtual void only_keys(std::string_view key, const std::vector<std::string>& allowed) const = 0;
  [[noreturn]] virtual void fail(std::string_view key, const std::string& what) const = 0;
};

/// A method's scratch memory, made once per Planner and reused by every plan.
class MethodWorkspace {
 public:
  virtual ~MethodWorkspace() = default;
};

struct MethodEntry {
  Method method{""};
  std::string summary;  // one line: what the method does
  /// How the method treats each kind, indexed by LimitKind.
  std::array<LimitHandling, kLimitKinds.size()> limits{};
  /// Whether the method plans from and to a moving tip (path.start_speed,
  /// path.end_speed, their accelerations, start_state); a method that does not
  /// refuses a problem that sets them, naming the method and the key.
  bool moving_ends = false;

  /// Fills the result (motion, knot times, maxima, details, status) from a
  /// validated problem whose every set kind the method does not refuse. Throws
  /// InputError on invalid input; may leave result.status infeasible or
  /// not_converged with nothing planned.
  std::function<void(const Problem&, const MethodOptions&, MethodWorkspace*, Result&)> plan;
  /// Optional, for a method whose joint path does not depend on its time law:
  /// the problem's joint path alone (result.problem, knot_angles and
  /// motion.path, with a placeholder time law). The refinement of a geometric
  /// path, which measures the path only, then plans the time law once, on the
  /// refined knots, instead of in every round.
  std::function<void(const Problem&, Result&)> plan_path;
  /// The method's workspace (nullptr: it needs none).
  std::function<std::unique_ptr<MethodWorkspace>()> make_workspace;
  /// Throws InputError naming the first invalid option.
  std::function<void(const MethodOptions&)> validate_options;

  /// Configuration keys at the root that hold this method's options.
  std::vector<std::string> option_keys;
  /// Reads those keys into the options.
  std::function<void(const OptionReader&, MethodOptions&)> read_options;
  /// The options as summary.json's "options".
  std::function<ReportValue(const MethodOptions&)> report_options;

  /// The method's report of a planned result, for the writers; `rate` [Hz] is
  /// the output rate (for sampled stage files).
  std::function<MethodReport(const Result&, double rate)> report;
  /// The profile's tip speed at time t [m/s] of a result planned with a profile,
  /// as the method follows it.
  std::function<double(const Result&, double t)> profile_speed;

  LimitHandling handling(LimitKind kind) const { return limits[static_cast<std::size_t>(kind)]; }
};

/// Adds a method to the table. Throws InputError when its name is taken or an
/// entry function is missing.
void register_method(MethodEntry entry);
/// The entry of a registered method; throws InputError naming the method and the
/// registered ones otherwise.
const MethodEntry& method_entry(const Method& method);
/// Every registered method, the built-in ones first.
std::vector<Method> registered_methods();

}  // namespace twolink
