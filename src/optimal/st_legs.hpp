// The pieces of the moving-obstacle search (st_speed.hpp): legs, each the
// method's greedy law from a stop to the next one, and the clearance checks of a
// leg and of a wait, certified between samples by the distance's Lipschitz bounds.
#pragma once

#include "optimal/lp.hpp"
#include "optimal/st_speed.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace twolink::detail {

/// The law from grid point `first` (at rest, or at the start speed when first
/// is 0) to grid point `last` (at rest, or the path's end state at the end).
struct Leg {
  std::size_t first = 0, last = 0;
  std::vector<double> x;   // x = sdot^2 at grid points first..last
  std::vector<double> t;   // [s] from the leg's departure, at the same points
  std::vector<double> u;   // sddot on each stage
  double top_speed = 0.0;  // largest sdot [1/s]
  double duration() const { return t.back(); }
};

/// Where a check found the arm too close.
struct StHit {
  double t = 0.0;  // [s] plan clock
  double s = 0.0;  // [m]
  StDistance d;
};

/// Legs between the grid points of a solved grid: the braking sets to rest at a
/// stop are computed once per stop, only where they differ from the method's
/// controllable sets, and the greedy law from rest joins the free law where it
/// meets it.
class LegBuilder {
 public:
  LegBuilder(const StageConstraints& stages, const OptimalWorkspace& ws);

  /// Whether the arm may rest at grid point k (0 < k < n): rest is in its
  /// controllable set and the rows hold at rest (gravity within the torque limits).
  bool can_rest(std::size_t k) const;
  /// The leg, or nullopt when no law goes from `first` to rest at `last`.
  std::optional<Leg> leg(std::size_t first, std::size_t last);
  /// `law` (a leg, or one this made from a leg) slowed down so that it reaches
  /// grid point h no earlier than `t_min` [s] after its departure and does not
  /// stop: x capped at the largest constant that is late enough before h, then
  /// the greedy pass from there back up to `law`. Every stage's rows are checked;
  /// nullopt when the capped law leaves one (the arm cannot cruise there) or
  /// when law already reaches h that late.
  std::optional<Leg> passing_behind(const Leg& law, std::size_t h, double t_min);

 private:
  // The braking sets ending at rest at a stop, computed down to `from`:
  // reversed[j] is the set at stop - j. Below `from` they are the controllable
  // sets once `merged`; `blocked`: no state below `from` stops there.
  struct Braking {
    std::size_t from = 0;
    std::vector<Interval> reversed;
    bool ok = false, merged = false, blocked = false;
  };
  const Braking& braking(std::size_t stop, std::size_t down_to);
  // The set a leg ending at `last` must keep at grid point i (its braking set
  // where that differs from the method's).
  Interval target(std::size_t last, std::size_t i);
  double start_cap(std::size_t i) const;

  const StageConstraints& stages_;
  const OptimalWorkspace& ws_;
  std::vector<std::optional<Braking>> braking_;
};

/// The leg (from rest) leaving at `depart` and slowed down (passing_behind) to
/// pass behind the first obstacle it meets: the delay at the grid point before
/// the hit scanned from when that point is clear again, doubling, then bisected.
/// nullopt when no such law keeps the clearance and arrives before `beat`. Each
/// check counts in `checks` (none past `most_checks`) and its hit goes to `on_hit`.
std::optional<Leg> pass_behind_slowed(LegBuilder& legs, const Leg& leg,
                                      const StageConstraints& stages, double depart, double beat,
                                      const MovingClearance& c, int& checks, int most_checks,
                                      const std::function<void(const StHit&)>& on_hit);

/// The first time at which a leg departing at `depart` comes too close, or
/// nullopt when it keeps the clearance over its whole duration.
std::optional<StHit> check_leg(const Leg& leg, const StageConstraints& stages, double depart,
                               const MovingClearance& c);

/// The path parameter of the leg at time `since` after its departure, starting
/// the search at stage `*stage` (advanced; the walk is forward only).
double leg_s(const Leg& leg, const StageConstraints& stages, double since, std::size_t& stage);

/// The first time from t [s] at which the arm at rest at path parameter s is
/// clear of the obstacles by twice the margin again (as a check asks of every
/// sample); infinity when it is still too close once nothing moves.
double blocked_until(double s, double t, const MovingClearance& c);

/// The windows in which the arm may rest at path parameter s: [start, end] in
/// time order, end infinite for the last when it is clear after `settle`.
struct Window {
  double start, end;
};
std::vector<Window> rest_windows(double s, const MovingClearance& c);

}  // namespace twolink::detail
