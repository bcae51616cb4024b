// The search over stops and rest windows (st_speed.hpp): safe-interval A* on
// the stops' rest windows. A node is the arm at rest at a stop (or at the start)
// at its earliest arrival in one rest window, where it may wait to the window's
// end; an edge is a leg to a later stop or to the end, departing as early as the
// leg is clear. Edges are pushed with a lower bound of their arrival and timed
// only when they come first (lazy A*), so a law the obstacles never meet costs
// one clearance check; the heuristic, the free time from rest at a stop to the
// end, is never above what is left.
#include "optimal/reachability.hpp"
#include "optimal/st_legs.hpp"
#include "optimal/st_speed.hpp"

#include "check.hpp"
#include "outcomes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>

namespace twolink::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Stops tried along the path, evenly spaced in s (and the start): where the arm
// may wait for an obstacle to pass.
constexpr std::size_t kStops = 16;
// The resolution of a departure time.
constexpr double kDepartureStep = 1e-4;  // [s]
// Departures are tried at least this far apart, then bisected to kDepartureStep
// (a clear window of departures shorter than this between two departures too
// close may be missed).
constexpr double kDepartureScan = 5e-3;  // [s]
// Rests shorter than this are none.
constexpr double kShortestWait = 1e-9;  // [s]
// Legs timed before the search settles for the best law it has found: it
// bounds the work on inputs with many obstacles and windows.
constexpr int kMostLegChecks = 20000;
// The search ends when no law left can arrive this much earlier than the best
// found. Its lower bounds let a law pass a point once the obstacles there are
// one margin away, at the free law's speed, where an accepted law keeps twice
// the margin at its samples and what certifies it between them: the bounds stay
// a few milliseconds below the best law, and a tighter end times every leg.
constexpr double kGoodEnough = 5e-3;  // [s]
// Samples searched after a hit for the time its point is within the margin.
constexpr int kConflictProbes = 50;
// Conflicts kept for the lower bounds.
constexpr std::size_t kMostConflicts = 64;
// Steps of kDepartureStep searched for the time an obstacle reaches the arm, for a message.
constexpr int kMessageSteps = 10000;

struct Node {
  std::size_t stop;      // index into the stops
  double arrive;         // [s] at rest there (0 at the start)
  double window_end;     // [s] it may rest until then
  int parent;            // node it came from, -1 at the start
  double depart_parent;  // [s] when it left the parent
  int passing = -1;      // the law from the parent: a passing law (index), -1: the leg
};

// A grid point and a time interval in which no law the search accepts passes
// there (the obstacles are closer than the margin): every law from a stop must
// pass it before or after, which bounds its arrival at the end from below.
struct Conflict {
  std::size_t grid;
  double lo, hi;  // [s]
};

struct Item {
  double key;
  int node;            // the node to expand, or the edge's parent
  std::size_t target;  // the edge's stop; npos for a node
  int window;          // the target's rest window the edge aims at, -1: the earliest
  std::size_t reach;   // the stop the item gets to (the node's own for a node)
  // Equal keys: the item that gets farther first (a goal found early ends the
  // search sooner).
  bool operator>(const Item& o) const { return key > o.key || (key == o.key && reach < o.reach); }
};
constexpr std::size_t kNodeItem = static_cast<std::size_t>(-1);

class Search {
 public:
  Search(const StageConstraints& stages, const OptimalWorkspace& ws, const MovingClearance& c)
      : stages_(stages), c_(c), legs_(stages, ws) {
    const std::size_t n = stages.stages();
    stops_.push_back(0);
    for (std::size_t k = 1; k <= kStops; ++k) {
      const auto g =
          static_cast<std::size_t>(std::lround(static_cast<double>(k * n) / (kStops + 1)));
      if (g > stops_.back() && g < n && legs_.can_rest(g)) stops_.push_back(g);
    }
    stops_.push_back(n);  // the end
    free_t_.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      free_t_[i + 1] =
          free_t_[i] + 2.0 * stages.step(i) / (std::sqrt(ws.x[i]) + std::sqrt(ws.x[i + 1]));
    windows_.resize(stops_.size());
  }

  StLaw run();

 private:
  std::size_t goal() const { return stops_.size() - 1; }
  const std::optional<Leg>& leg(std::size_t a, std::size_t b) {
    auto it = legs_cache_.find({a, b});
    if (it == legs_cache_.end())
      it = legs_cache_.emplace(std::make_pair(a, b), legs_.leg(stops_[a], stops_[b])).first;
    return it->second;
  }
  // A lower bound on the time from stop a to the end: the free law's, the
  // fastest from anywhere.
  double rest_left(std::size_t a) const { return free_t_.back() - free_t_[stops_[a]]; }
  const std::vector<Window>& windows(std::size_t a) {
    if (!windows_[a]) windows_[a] = rest_windows(stages_.grid(stops_[a]).s, c_);
    return *windows_[a];
  }
  std::optional<double> earliest_departure(const Leg& l, double lo, double hi);
  // The leg slowed down so that it leaves at `depart` and passes behind every
  // obstacle it meets, arriving before `beat`: its index in passing_, or -1.
  int pass_behind(const Leg& l, double depart, double beat);
  void add_conflict(const StHit& hit);
  // A lower bound on the arrival at the end of every law leaving stop a no
  // earlier than `arrive`: the free time from rest, and the conflicts.
  double lower_bound(std::size_t a, double arrive);
  double key(const Item& item);
  void expand(int index);
  void time_edge(const Item& item);
  StLaw assemble(int goal_node) const;
  [[noreturn]] void infeasible();

  const StageConstraints& stages_;
  const MovingClearance& c_;
  LegBuilder legs_;
  std::vector<std::size_t> stops_;  // grid indices: the start, the stops, the end
  std::vector<double> free_t_;      // [s] the free law's time at each grid point
  std::vector<std::optional<std::vector<Window>>> windows_;
  std::map<std::pair<std::size_t, std::size_t>, std::optional<Leg>> legs_cache_;
  std::vector<Leg> passing_;  // the laws that slow down without stopping, of the nodes
  std::map<std::pair<std::size_t, int>, double> best_;  // earliest arrival per (stop, window)
  std::vector<Node> nodes_;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue_;
  int checks_ = 0;
  double bound_ = kInf;
  std::optional<StHit> bound_hit_;  // the last conflict of the wait-at-start law
  int best_goal_ = -1;
  std::vector<Conflict> conflicts_;
};

void Search::add_conflict(const StHit& hit) {
  if (conflicts_.size() >= kMostConflicts || !(c_.rate_t > 0.0)) return;
  std::size_t k = 0;
  for (std::size_t lo = 0, hi = stages_.stages(); lo <= hi;) {  // the last grid point <= s
    const std::size_t mid = (lo + hi) / 2;
    if (stages_.grid(mid).s <= hit.s) {
      k = mid;
      lo = mid + 1;
    } else {
      if (mid == 0) break;
      hi = mid - 1;
    }
  }
  for (const Conflict& c : conflicts_)
    if (c.grid == k && c.lo <= hit.t && hit.t <= c.hi) return;
  const double s = stages_.grid(k).s;
  const auto gap = [&](double t) { return c_.at(s, t).distance - c_.required; };
  // A hit is a sample within twice the margin: the point is within the margin
  // itself (no accepted law passes then) a little before (an obstacle the arm
  // follows) or after (one it runs into), if at all.
  const auto probe = [&](double direction) {
    double t = hit.t;
    for (int i = 0; i < kConflictProbes; ++i) {
      const double g = gap(t);
      if (g < kStClearanceMargin || t <= 0.0 || t >= c_.settle) break;
      t = std::clamp(t + direction * std::max((g - kStClearanceMargin) / c_.rate_t, kDepartureStep),
                     0.0, c_.settle);
    }
    return t;
  };
  double t = probe(-1.0);
  if (gap(t) >= kStClearanceMargin) t = probe(1.0);
  if (gap(t) >= kStClearanceMargin) return;
  double lo = t, hi = t;
  while (lo > 0.0) {  // back while too close: the distance changes at most rate_t
    const double g = gap(lo);
    if (g >= kStClearanceMargin) break;
    lo = std::max(0.0, lo - std::max((kStClearanceMargin - g) / c_.rate_t, kDepartureStep));
  }
  for (;;) {
    const double g = gap(hi);
    if (g >= kStClearanceMargin) break;
    if (hi >= c_.settle) {
      hi = kInf;
      break;
    }
    hi = std::min(c_.settle, hi + std::max((kStClearanceMargin - g) / c_.rate_t, kDepartureStep));
  }
  conflicts_.push_back({k, lo, hi});
}

double Search::lower_bound(std::size_t a, double arrive) {
  if (a == goal()) return arrive;
  // The leg from rest there to the end is the fastest way on from there.
  const auto& l = leg(a, goal());
  if (!l) return kInf;
  double bound = arrive + l->duration();
  for (const Conflict& c : conflicts_) {
    if (c.grid <= l->first) continue;
    double at = arrive + l->t[c.grid - l->first];  // the earliest it can pass there
    if (at > c.lo && at < c.hi) at = c.hi;
    bound = std::max(bound, at + free_t_.back() - free_t_[c.grid]);
  }
  return bound;
}

double Search::key(const Item& item) {
  const Node& n = nodes_[static_cast<std::size_t>(item.node)];
  return std::max(item.key, lower_bound(n.stop, n.arrive));
}

std::optional<double> Search::earliest_departure(const Leg& l, double lo, double hi) {
  // From `settle` on nothing moves: a departure then that is too close stays so.
  const double last = std::min(hi, std::max(lo, c_.settle));
  const bool bound_leg = l.first == 0 && l.last == stages_.stages();
  const auto hit_at = [&](double depart) {
    ++checks_;
    const auto hit = check_leg(l, stages_, depart, c_);
    if (hit && bound_leg) bound_hit_ = hit;
    if (hit) add_conflict(*hit);
    return hit;
  };
  double blocked = lo;  // the last departure found too close
  for (double depart = lo;;) {
    const auto hit = hit_at(depart);
    if (!hit) {
      if (depart == lo) return depart;
      // Between a departure too close and a clear one: bisect to the first clear
      // one (a clear one is always kept, so the result is clear).
      double too_close = blocked, ok = depart;
      while (ok - too_close > kDepartureStep && checks_ <= kMostLegChecks)
        if (const double mid = 0.5 * (too_close + ok); hit_at(mid))
          too_close = mid;
        else
          ok = mid;
      return ok;
    }
    blocked = depart;
    if (depart >= last || !(c_.rate_t > 0.0) || checks_ > kMostLegChecks) return std::nullopt;
    // The arm reaches hit->s at hit->t + (later - depart) when it leaves later:
    // not before that point is clear again. Coarse steps, then the bisection.
    depart = std::min(
        last, depart + std::max(blocked_until(hit->s, hit->t, c_) - hit->t, kDepartureScan));
  }
}

int Search::pass_behind(const Leg& l, double depart, double beat) {
  const auto on_hit = [this](const StHit& hit) { add_conflict(hit); };
  auto law =
      pass_behind_slowed(legs_, l, stages_, depart, beat, c_, checks_, kMostLegChecks, on_hit);
  if (!law) return -1;
  passing_.push_back(std::move(*law));
  return static_cast<int>(passing_.size() - 1);
}

void Search::expand(int index) {
  const Node node = nodes_[static_cast<std::size_t>(index)];
  const double base = node.arrive - free_t_[stops_[node.stop]];
  for (std::size_t b = node.stop + 1; b < stops_.size(); ++b) {
    queue_.push({base + free_t_[stops_[b]] + rest_left(b), index, b, -1, b});
  }
}

void Search::time_edge(const Item& item) {
  const Node parent = nodes_[static_cast<std::size_t>(item.node)];
  const auto& l = leg(parent.stop, item.target);
  if (!l) return;
  const double d = l->duration();
  double lo = parent.arrive, hi = parent.window_end;
  const bool to_goal = item.target == goal();
  const std::vector<Window>* ws = to_goal ? nullptr : &windows(item.target);
  if (item.window >= 0) {
    const Window& w = (*ws)[static_cast<std::size_t>(item.window)];
    lo = std::max(lo, w.start - d);
    hi = std::min(hi, w.end - d);
    if (lo > hi) return;
  }
  auto depart = earliest_departure(*l, lo, hi);
  if (parent.parent < 0 && to_goal && item.window < 0) bound_ = depart ? *depart + d : kInf;
  double arrive = depart ? *depart + d : kInf;
  // Where the leg cannot leave within its rest window (an obstacle comes to the
  // stop), it may leave at once and slow down to pass behind one further on.
  // Where it may wait it waits: leaving later passes an obstacle as late, at the
  // leg's full speed. (Slowing down after passing ahead of one obstacle, for the
  // next, is left out: tried on every waiting leg, it found no faster law on
  // the tests' and examples' cases and took a quarter more time.)
  int passing = -1;
  if (item.window < 0 && !depart) {
    passing = pass_behind(*l, lo, arrive);
    if (passing >= 0) {
      depart = lo;
      arrive = lo + passing_[static_cast<std::size_t>(passing)].duration();
    }
  }
  if (!depart) return;
  int window = -1;
  double end = arrive;  // no window: it leaves at once
  if (ws)
    for (std::size_t k = 0; k < ws->size(); ++k)
      if ((*ws)[k].start <= arrive && arrive <= (*ws)[k].end) {
        window = static_cast<int>(k);
        end = (*ws)[k].end;
      }
  if (ws && item.window < 0)  // the later windows, by leaving later
    for (std::size_t k = 0; k < ws->size(); ++k)
      if ((*ws)[k].start > arrive)
        queue_.push({(*ws)[k].start + rest_left(item.target), item.node, item.target,
                     static_cast<int>(k), item.target});
  if (window >= 0) {
    auto [it, fresh] = best_.try_emplace({item.target, window}, arrive);
    if (!fresh) {
      if (it->second <= arrive) return;
      it->second = arrive;
    }
  }
  nodes_.push_back({item.target, arrive, end, item.node, *depart, passing});
  const int id = static_cast<int>(nodes_.size() - 1);
  if (to_goal && (best_goal_ < 0 || arrive < nodes_[static_cast<std::size_t>(best_goal_)].arrive))
    best_goal_ = id;
  queue_.push({arrive + rest_left(item.target), id, kNodeItem, -1, item.target});
}

StLaw Search::run() {
  const auto& start = windows(0);
  const bool at_rest = end_x(stages_, true) == 0.0;
  if (start.empty() || start.front().start > 0.0) {
    const StDistance d = c_.at(0.0, 0.0);
    throw Infeasible{"moving obstacle '" + c_.names.at(d.obstacle) + "' is " + num(d.distance) +
                     " m from the arm at the start at t = " + num(c_.clock) +
                     " s, closer than cell.clearance " + num(c_.required) + " m"};
  }
  nodes_.push_back({0, 0.0, at_rest ? start.front().end : 0.0, -1, 0.0});
  queue_.push({rest_left(0), 0, kNodeItem, -1, 0});
  while (!queue_.empty()) {
    Item item = queue_.top();
    queue_.pop();
    if (best_goal_ >= 0 &&
        item.key >= nodes_[static_cast<std::size_t>(best_goal_)].arrive - kGoodEnough)
      return assemble(best_goal_);
    // Conflicts found since it was pushed may raise its bound: back in the queue.
    if (const double k = key(item); k > item.key) {
      item.key = k;
      queue_.push(item);
      continue;
    }
    if (item.target == kNodeItem) {
      if (nodes_[static_cast<std::size_t>(item.node)].stop == goal()) return assemble(item.node);
      expand(item.node);
    } else {
      time_edge(item);
    }
    if (checks_ > kMostLegChecks && best_goal_ >= 0) return assemble(best_goal_);
  }
  infeasible();
}

StLaw Search::assemble(int goal_node) const {
  StLaw law;
  law.x.assign(stages_.stages() + 1, 0.0);
  law.duration = nodes_[static_cast<std::size_t>(goal_node)].arrive;
  law.bound = bound_;
  for (int k = goal_node; nodes_[static_cast<std::size_t>(k)].parent >= 0;) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    const Node& p = nodes_[static_cast<std::size_t>(n.parent)];
    const Leg& l = n.passing >= 0 ? passing_[static_cast<std::size_t>(n.passing)]
                                  : *legs_cache_.at({p.stop, n.stop});
    std::copy(l.x.begin(), l.x.end(), law.x.begin() + static_cast<std::ptrdiff_t>(l.first));
    if (n.depart_parent - p.arrive > kShortestWait)
      law.waits.push_back({l.first, p.arrive, n.depart_parent});
    k = n.parent;
  }
  std::reverse(law.waits.begin(), law.waits.end());
  return law;
}

void Search::infeasible() {
  std::string message = "no time law along the path keeps cell.clearance " + num(c_.required) +
                        " m from the moving obstacles";
  if (bound_hit_) {
    const StHit& h = *bound_hit_;
    message += ": waiting at the start as long as it is clear, obstacle '" +
               c_.names.at(h.d.obstacle) + "' comes within " + num(h.d.distance) +
               " m of the arm at s = " + num(h.s) + " m, t = " + num(h.t + c_.clock) + " s";
    if (h.t >= c_.settle)
      message += ", after it has stopped moving (t = " + num(c_.settle + c_.clock) +
                 " s): it blocks the path for ever";
  }
  const auto& start = *windows_[0];
  if (!start.empty() && std::isfinite(start.front().end)) {
    // The first time after the window that the arm at rest there is too close.
    double t = start.front().end;
    StDistance d = c_.at(0.0, t);
    for (int k = 0; k < kMessageSteps && d.distance >= c_.required; ++k)
      d = c_.at(0.0, t += kDepartureStep);
    message += "; obstacle '" + c_.names.at(d.obstacle) +
               "' reaches the arm at rest at the start (" + num(d.distance) +
               " m at t = " + num(t + c_.clock) + " s)";
  }
  throw Infeasible{message};
}

}  // namespace

StLaw plan_around_moving(const StageConstraints& stages, const OptimalWorkspace& ws,
                         const MovingClearance& clearance) {
  Search search(stages, ws, clearance);
  return search.run();
}

}  // namespace twolink::detail
