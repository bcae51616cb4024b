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
constexpr std::size_t kStops = 24;
// A departure found too close is retried at least this much later, so that the
// scan ends (a clear window of departures shorter than this may be missed).
constexpr double kDepartureStep = 1e-4;  // [s]
// Rests shorter than this are none.
constexpr double kShortestWait = 1e-9;  // [s]
// Legs timed before the search settles for the best law it has found: it
// bounds the work on inputs with many obstacles and windows.
constexpr int kMostLegChecks = 20000;

struct Node {
  std::size_t stop;      // index into the stops
  double arrive;         // [s] at rest there (0 at the start)
  double window_end;     // [s] it may rest until then
  int parent;            // node it came from, -1 at the start
  double depart_parent;  // [s] when it left the parent
};

struct Item {
  double key;
  int node;            // the node to expand, or the edge's parent
  std::size_t target;  // the edge's stop; npos for a node
  int window;          // the target's rest window the edge aims at, -1: the earliest
  bool operator>(const Item& o) const { return key > o.key; }
};
constexpr std::size_t kNodeItem = static_cast<std::size_t>(-1);

class Search {
 public:
  Search(const StageConstraints& stages, const OptimalWorkspace& ws, const MovingClearance& c)
      : stages_(stages), ws_(ws), c_(c), legs_(stages, ws) {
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
    rest_left_.assign(stops_.size(), kInf);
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
  // The least time from rest at stop a (the start state at the start) to the end.
  double rest_left(std::size_t a) {
    if (std::isinf(rest_left_[a]) && a != goal()) {
      const auto& l = leg(a, goal());
      if (l) rest_left_[a] = l->duration();
    }
    return a == goal() ? 0.0 : rest_left_[a];
  }
  const std::vector<Window>& windows(std::size_t a) {
    if (!windows_[a]) windows_[a] = rest_windows(stages_.grid(stops_[a]).s, c_);
    return *windows_[a];
  }
  std::optional<double> earliest_departure(const Leg& l, double lo, double hi);
  void expand(int node);
  void time_edge(const Item& item);
  StLaw assemble(int goal_node) const;
  [[noreturn]] void infeasible();

  const StageConstraints& stages_;
  const OptimalWorkspace& ws_;
  const MovingClearance& c_;
  LegBuilder legs_;
  std::vector<std::size_t> stops_;  // grid indices: the start, the stops, the end
  std::vector<double> free_t_;      // [s] the free law's time at each grid point
  std::vector<double> rest_left_;
  std::vector<std::optional<std::vector<Window>>> windows_;
  std::map<std::pair<std::size_t, std::size_t>, std::optional<Leg>> legs_cache_;
  std::map<std::pair<std::size_t, int>, double> best_;  // earliest arrival per (stop, window)
  std::vector<Node> nodes_;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue_;
  int checks_ = 0;
  double bound_ = kInf;
  std::optional<StHit> bound_hit_;  // the last conflict of the wait-at-start law
  int best_goal_ = -1;
};

std::optional<double> Search::earliest_departure(const Leg& l, double lo, double hi) {
  // From `settle` on nothing moves: a departure then that is too close stays so.
  const double last = std::min(hi, std::max(lo, c_.settle));
  const bool bound_leg = l.first == 0 && l.last == stages_.stages();
  for (double depart = lo;;) {
    ++checks_;
    const auto hit = check_leg(l, stages_, depart, c_);
    if (!hit) return depart;
    if (bound_leg) bound_hit_ = hit;
    if (depart >= last || !(c_.rate_t > 0.0) || checks_ > kMostLegChecks) return std::nullopt;
    // The arm reaches hit->s at hit->t + (later - depart) when it leaves later;
    // it cannot be far enough from the obstacles there before the distance has
    // had time to grow by the margin it lacks.
    const double lacking = c_.required + kStClearanceMargin - hit->d.distance;
    depart = std::min(last, depart + std::max(lacking / c_.rate_t, kDepartureStep));
  }
}

void Search::expand(int index) {
  const Node node = nodes_[static_cast<std::size_t>(index)];
  const double base = node.arrive - free_t_[stops_[node.stop]];
  for (std::size_t b = node.stop + 1; b < stops_.size(); ++b) {
    const double rest = rest_left(b);
    if (std::isinf(rest)) continue;  // no leg from rest there to the end
    queue_.push({base + free_t_[stops_[b]] + rest, index, b, -1});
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
  const auto depart = earliest_departure(*l, lo, hi);
  if (parent.parent < 0 && to_goal && item.window < 0) bound_ = depart ? *depart + d : kInf;
  if (!depart) return;
  const double arrive = *depart + d;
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
        queue_.push(
            {(*ws)[k].start + rest_left(item.target), item.node, item.target, static_cast<int>(k)});
  if (window >= 0) {
    auto [it, fresh] = best_.try_emplace({item.target, window}, arrive);
    if (!fresh) {
      if (it->second <= arrive) return;
      it->second = arrive;
    }
  }
  nodes_.push_back({item.target, arrive, end, item.node, *depart});
  const int id = static_cast<int>(nodes_.size() - 1);
  if (to_goal && (best_goal_ < 0 || arrive < nodes_[static_cast<std::size_t>(best_goal_)].arrive))
    best_goal_ = id;
  queue_.push({arrive + rest_left(item.target), id, kNodeItem, -1});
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
  queue_.push({rest_left(0), 0, kNodeItem, -1});
  while (!queue_.empty()) {
    const Item item = queue_.top();
    queue_.pop();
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
    const Leg& l = *legs_cache_.at({p.stop, n.stop});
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
    message += ": obstacle '" + c_.names.at(h.d.obstacle) + "' comes within " + num(h.d.distance) +
               " m of the arm at s = " + num(h.s) + " m, t = " + num(h.t + c_.clock) + " s";
    if (h.t >= c_.settle)
      message += ", after it has stopped moving (t = " + num(c_.settle + c_.clock) +
                 " s): it blocks the path for ever";
  }
  const auto& start = *windows_[0];
  if (!start.empty() && std::isfinite(start.front().end)) {
    const double t = start.front().end;
    const StDistance d = c_.at(0.0, t + kDepartureStep);
    message += "; obstacle '" + c_.names.at(d.obstacle) +
               "' reaches the arm at rest at the start at t = " + num(t + c_.clock) + " s";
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
