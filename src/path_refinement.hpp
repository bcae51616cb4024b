// The geometry of a task (problem.hpp): a tip-speed profile by arc length turned
// into one by knot, the deviation of a planned tip path from the geometric path,
// and the loop "plan, measure, insert knots, plan again" that keeps it within
// the tolerance, for either method.
#pragma once

#include <twolink/problem.hpp>
#include <twolink/result.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace twolink::detail {

/// Plans a problem (valid, elbow resolved, profile by knot) into a result.
using PlanMethod = std::function<void(const Problem&, Result&)>;

/// The problem with `arc_length_profile` turned into `profile`: with a geometry,
/// knots are inserted at the breakpoints' arc lengths (unless one lies within
/// kSameKnot of a knot, which then takes it); without, each breakpoint goes to
/// the knot nearest in chord length. Throws InputError when two breakpoints
/// fall on one knot.
Problem with_knot_profile(const Problem& problem);

/// The tip at fraction r in [0, 1] of knot interval i of the result's motion.
Vec2 interval_tip(const Result& result, std::size_t interval, double r);

/// max over the continuous tip path of knot interval i of its distance to the
/// geometry [m]: sampled, every local peak refined, then widened by
/// kDeviationMargin, so a dense sampling never finds more.
double interval_deviation(const Result& result, const GeometricPath& geometry,
                          std::size_t interval);

/// max over every knot interval of the planned tip path's distance from the
/// chord between its knots [m] (interval_deviation on each chord).
double max_chord_deviation(const Result& result);

/// Plans `problem` (which has a geometry); with a tolerance, inserts knots
/// where the planned tip path leaves it and plans again, in bounded rounds.
/// Sets result.max_path_deviation and path_refinements. Throws InputError when
/// the tolerance cannot be met within kMaxKnots knots or kMaxRounds rounds,
/// naming the interval, its tip position and the nearest corner.
void plan_on_geometry(const Problem& problem, const PlanMethod& plan_method,
                      const std::function<void(const Result&)>& check_round, Result& result);

/// Smallest path.tolerance, relative to the arm's reach l1 + l2: below it the
/// deviation is round-off of the kinematics and of the distance (about 1e-13 m
/// for ellipses), and the refinement would run out of knots chasing it.
inline constexpr double kMinRelativeTolerance = 1e-9;

/// Throws InputError when a problem with a geometry has a tolerance below
/// kMinRelativeTolerance x (l1 + l2), stating both.
void validate_tolerance(const Problem& problem);

/// Knot budget of the refinement: the methods stay fast (both are O(N)).
inline constexpr std::size_t kMaxKnots = 4000;
/// Rounds of the refinement: each halves the offending intervals.
inline constexpr int kMaxRounds = 16;
/// Relative widening of a measured deviation against round-off in any other
/// evaluation of the same curves.
inline constexpr double kDeviationMargin = 1e-6;

}  // namespace twolink::detail
