#include "cell/clearance_check.hpp"

#include <twolink/arm.hpp>

#include "check.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace twolink::detail {

namespace {

// [m] the farthest any body point moves between the first samples of a piece.
constexpr double kClearanceStep = 2e-3;
// Samples of a piece at most (a piece that sweeps further is sampled coarser
// and refined where its bound reaches the least sample).
constexpr double kMaxPieceSamples = 4096.0;
// Distances evaluated in the refinement at most; past it the remaining
// intervals' bounds are reported as they are (still below every instant).
constexpr std::size_t kMaxRefinements = 200000;

// An interval between two samples, the distance at its ends and a bound on the
// rate [m/s] at which the distance can change on it.
struct Interval {
  double a, b, da, db, rate;
  double lower() const { return 0.5 * (da + db - rate * (b - a)); }
};

std::string tip_text(const Vec2& tip) {
  return "tip (y=" + num(tip[0]) + ", z=" + num(tip[1]) + ")";
}

const Cell* cell_with_obstacles(const Problem& p) {
  return p.cell && !p.cell->obstacles.empty() ? &*p.cell : nullptr;
}

std::string too_close(const Cell& cell, const Clearance& c) {
  return "obstacle '" + cell.obstacles[c.obstacle].name + "': " + std::string(body_name(c.body)) +
         " comes " + num(c.distance) + " m from it, closer than " + "cell.clearance " +
         num(cell.clearance) + " m";
}

std::string branch(Elbow elbow) {
  return elbow == Elbow::negative ? "negative elbow branch" : "positive elbow branch";
}

}  // namespace

ObstacleMinimum continuous_clearance(const ArmParams& arm, const Cell& cell, std::size_t index,
                                     const Motion& motion, double clock) {
  const Obstacle& o = cell.obstacles[index];
  // Any point of link 1 moves at most l1 |phi1'|, any point of link 2 or the tool
  // at most l1 |phi1'| + l2 |phi1' + phi2'|: with w the larger joint rate, at most
  // (l1 + 2 l2) w; the obstacle adds its own speed.
  const double reach = arm.l1 + 2.0 * arm.l2;
  const double obstacle_speed = o.motion ? o.motion->max_speed() : 0.0;
  JointState state;
  const auto at = [&](double t) {
    motion.at_time(t, state);
    return clearance_to(arm, cell, index, state.phi, t + clock);
  };
  ObstacleMinimum best{at(0.0), 0.0};
  const auto take = [&](const Clearance& c, double t) {
    if (c.distance < best.clearance.distance) best = {c, t};
  };
  std::vector<Interval> open;
  const auto breaks = motion.breaks();
  double d_prev = best.clearance.distance;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double t0 = breaks[i], t1 = breaks[i + 1];
    if (!(t1 > t0)) continue;
    const double rate = reach * motion.piece_speed_bound(i) + obstacle_speed;
    const double n =
        std::clamp(std::ceil(rate * (t1 - t0) / kClearanceStep), 1.0, kMaxPieceSamples);
    const auto count = static_cast<int>(n);
    double a = t0;
    for (int k = 1; k <= count; ++k) {
      const double b = k == count ? t1 : t0 + (t1 - t0) * k / n;
      const Clearance c = at(b);
      take(c, b);
      open.push_back({a, b, d_prev, c.distance, rate});
      a = b;
      d_prev = c.distance;
    }
  }
  // Halve every interval whose bound can lie below the least sample.
  double lowest = best.clearance.distance;
  double lowest_t = best.t;
  std::size_t evaluations = 0;
  while (!open.empty()) {
    const Interval iv = open.back();
    open.pop_back();
    const double lower = iv.lower();
    if (lower >= best.clearance.distance - kClearanceResolution || iv.b - iv.a <= 0.0 ||
        evaluations >= kMaxRefinements) {
      if (lower < lowest) {
        lowest = lower;
        lowest_t = 0.5 * (iv.a + iv.b);
      }
      continue;
    }
    const double m = 0.5 * (iv.a + iv.b);
    if (!(m > iv.a && m < iv.b)) {  // no time between: the bound stands
      if (lower < lowest) {
        lowest = lower;
        lowest_t = m;
      }
      continue;
    }
    const Clearance c = at(m);
    ++evaluations;
    take(c, m);
    open.push_back({iv.a, m, iv.da, c.distance, iv.rate});
    open.push_back({m, iv.b, c.distance, iv.db, iv.rate});
  }
  if (best.clearance.distance < lowest) return best;
  ObstacleMinimum out = best;
  out.clearance.distance = lowest;
  // The sample nearest the bound's place gives the body (the distance is the bound).
  if (lowest_t != best.t) {
    const Clearance near = at(lowest_t);
    out.clearance.body = near.body;
    out.t = lowest_t;
  }
  return out;
}

double tip_arc_length(const ArmParams& arm, const Motion& motion, double t) {
  // Simpson's rule on each piece (the tip speed is smooth within a piece).
  constexpr int kSimpsonIntervals = 8;  // even
  JointState state;
  const auto speed = [&](double time) {
    motion.at_time(time, state);
    return tip_velocity(arm, state.phi, state.dphi).norm();
  };
  const auto breaks = motion.breaks();
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size() && breaks[i] < t; ++i) {
    const double a = breaks[i], b = std::min(breaks[i + 1], t);
    const double h = (b - a) / kSimpsonIntervals;
    double sum = speed(a) + speed(b);
    for (int k = 1; k < kSimpsonIntervals; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * speed(a + k * h);
    length += sum * h / 3.0;
  }
  return length;
}

void check_knot_clearance(const Problem& problem) {
  const Cell* cell = cell_with_obstacles(problem);
  if (cell == nullptr || !cell->has_static()) return;
  const auto angles = inverse_kinematics(problem.arm, problem.knots, problem.elbow);
  double s = 0.0;
  for (std::size_t k = 0; k < angles.size(); ++k) {
    if (k > 0) s += (problem.knots[k] - problem.knots[k - 1]).norm();
    const Clearance c = clearance(problem.arm, *cell, angles[k], 0.0, ObstacleSet::static_only);
    if (c.distance >= cell->clearance - kClearanceTolerance) continue;
    throw ClearanceError(too_close(*cell, c) + ", at knot " + std::to_string(k + 1) + ", " +
                         tip_text(problem.knots[k]) + ", arc length s = " + num(s) +
                         " m along the knots, on the " + branch(problem.elbow));
  }
}

namespace {

// The least distance over the obstacles of one kind (fixed or moving) and its place.
struct Least {
  ObstacleMinimum at;
  bool found = false;
};

}  // namespace

void check_path_clearance(const Result& path) {
  const Cell* cell = cell_with_obstacles(path.problem);
  if (cell == nullptr || path.motion.empty()) return;
  for (std::size_t i = 0; i < cell->obstacles.size(); ++i) {
    if (cell->obstacles[i].moves()) continue;
    const ObstacleMinimum m = continuous_clearance(path.problem.arm, *cell, i, path.motion);
    if (m.clearance.distance >= cell->clearance - kClearanceTolerance) continue;
    JointState state;
    path.motion.at_time(m.t, state);
    throw ClearanceError(
        too_close(*cell, m.clearance) + ", on the joint path at " +
        tip_text(forward_kinematics(path.problem.arm, state.phi)) +
        ", arc length s = " + num(tip_arc_length(path.problem.arm, path.motion, m.t)) +
        " m, on the " + branch(path.problem.elbow));
  }
}

void finish_clearance(Result& result) {
  const Cell* cell = cell_with_obstacles(result.problem);
  result.min_clearance.reset();
  if (cell == nullptr || !result.has_motion()) return;
  const ArmParams& arm = result.problem.arm;
  Least overall, fixed, moving;
  for (std::size_t i = 0; i < cell->obstacles.size(); ++i) {
    // A program's move meets the moving obstacles at its start time (Problem::cell_time).
    const ObstacleMinimum m =
        continuous_clearance(arm, *cell, i, result.motion, result.problem.cell_time);
    for (Least* l : {&overall, cell->obstacles[i].moves() ? &moving : &fixed})
      if (!l->found || m.clearance.distance < l->at.clearance.distance) *l = {m, true};
  }
  const auto& least = overall.at;
  result.min_clearance =
      MinClearance{least.clearance.distance, least.clearance.obstacle, least.clearance.body,
                   least.t, tip_arc_length(arm, result.motion, least.t)};
  const auto tip_at = [&](double t) {
    JointState state;
    result.motion.at_time(t, state);
    return forward_kinematics(arm, state.phi);
  };
  const double keep = cell->clearance - kClearanceTolerance;
  if (fixed.found && fixed.at.clearance.distance < keep)
    throw ClearanceError(
        too_close(*cell, fixed.at.clearance) + ", at " + tip_text(tip_at(fixed.at.t)) +
        ", arc length s = " + num(tip_arc_length(arm, result.motion, fixed.at.t)) +
        " m, t = " + num(fixed.at.t) + " s, on the " + branch(result.problem.elbow));
  if (moving.found && moving.at.clearance.distance < keep)
    throw ClearanceError("moving " + too_close(*cell, moving.at.clearance) + " at t = " +
                         num(moving.at.t) + " s (" + tip_text(tip_at(moving.at.t)) + ")");
}

void finish_clearance_status(Result& result) {
  try {
    finish_clearance(result);
  } catch (const ClearanceError& e) {
    Result failed;
    failed.method = result.method;
    failed.options = result.options;
    failed.problem = result.problem;
    failed.status = {StatusCode::infeasible, e.what()};
    result = std::move(failed);
  }
}

}  // namespace twolink::detail
