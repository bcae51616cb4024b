// The clearance checks of every plan: the knots and the joint path before the
// time law is planned (a branch that hits a fixed obstacle fails fast), then the
// planned motion, continuously (a lower bound between samples from how fast the
// bodies and the obstacle can move), for result.min_clearance.
#pragma once

#include <twolink/cell.hpp>
#include <twolink/motion.hpp>
#include <twolink/result.hpp>

#include <stdexcept>

namespace twolink::detail {

/// A branch that comes closer than cell.clearance to an obstacle: the plan is
/// infeasible, and elbow: auto tries the other branch.
class ClearanceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Plans as twolink::plan does, except that a branch (problem.elbow positive or
/// negative) that does not keep cell.clearance throws ClearanceError instead of
/// returning an infeasible result: a program's elbow: auto then tries the other.
Result plan_keeping_clearance_errors(const Problem& problem, const MethodOptions& options);

/// [m] the bound between samples is refined until it lies within this of the
/// least distance sampled: far below any clearance a cell keeps (millimetres).
inline constexpr double kClearanceResolution = 1e-5;
/// [m] a distance this little below cell.clearance still keeps it: the reported
/// distance is a lower bound, up to kClearanceResolution under the true one.
inline constexpr double kClearanceTolerance = 2.0 * kClearanceResolution;

/// The least distance to one obstacle over the motion and where it is.
struct ObstacleMinimum {
  Clearance clearance;
  double t = 0.0;  // [s]
};

/// The least distance between the bodies and cell.obstacles[index] over
/// [0, motion.duration()]: never above the distance at any instant. Each piece
/// of the motion is sampled so that no point of a body moves more than a couple
/// of millimetres between samples, then every interval whose bound can lie below
/// the least sample is halved until it is within kClearanceResolution of it.
/// The moving obstacles are placed at time t + clock.
ObstacleMinimum continuous_clearance(const ArmParams& arm, const Cell& cell, std::size_t index,
                                     const Motion& motion, double clock = 0.0);

/// [m] the tip's arc length along the motion from 0 to t.
double tip_arc_length(const ArmParams& arm, const Motion& motion, double t);

/// Before timing: the knots' poses on problem.elbow (positive or negative) against
/// the fixed obstacles. Throws ClearanceError naming the obstacle, the body, the
/// knot, the tip, the arc length along the knots and the distance.
void check_knot_clearance(const Problem& problem);

/// Before timing: a method's joint path (its plan_path result, a placeholder time
/// law) against the fixed obstacles, continuously. Throws ClearanceError.
void check_path_clearance(const Result& path);

/// After planning: sets result.min_clearance (a cell with obstacles and a motion).
/// Throws ClearanceError when a fixed obstacle comes closer than cell.clearance
/// (naming the obstacle, body, tip, arc length and distance) or a moving one
/// does (naming the obstacle and the time).
void finish_clearance(Result& result);

/// finish_clearance, with a ClearanceError made the result's infeasible status
/// (its motion dropped): for a motion joined from parts (a program).
void finish_clearance_status(Result& result);

}  // namespace twolink::detail
