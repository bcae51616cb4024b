// Internal pieces of the jerk-limited method: the grid, the jerk-free bound
// that starts the NLP, the NLP itself and the continuous check.
#pragma once

#include "jerk/solver.hpp"
#include "optimal/path.hpp"
#include "stage_check.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace twolink::jerk {

/// What the constraints need at one grid point s: the optimal method's path
/// point (piece: of the stage that starts here, the last node's of the one ending
/// there; torque tau = A sddot + B sdot^2 + g) and the bound on sdot.
struct Node : detail::PathPoint {
  double cap = 0.0;  // bound on sdot from the velocity limits and the profile [m/s]
};

/// The grid and the per-stage third derivative of the path.
struct Grid {
  std::vector<Node> nodes;  // n + 1
  std::vector<Vec2> d3;     // n: phi_sss on each stage (constant on a spline piece)
  std::size_t stages() const { return d3.size(); }
  double step(std::size_t k) const { return nodes[k + 1].s - nodes[k].s; }
};

/// The grid's path derivatives and torque coefficients in the solvers' scaled
/// variables: arc length over the path length L, time over the time scale T (both
/// the interior point and Ipopt solve in these, where the unknowns are of order 1).
struct ScaledPath {
  ScaledPath() = default;
  ScaledPath(const Grid& grid, double length, double time_scale) {
    assign(grid, length, time_scale);
  }
  void assign(const Grid& grid, double length, double time_scale);  // keeps the arrays
  std::vector<Vec2> d1, d2, A, B;                                   // n + 1: at the nodes
  std::vector<Vec2> d3;                                             // n: on the stages
};

/// The problem as given, validated.
struct Problem {
  const ArmParams& arm;
  const std::array<CubicSpline, 2>& path;
  const JointLimits& limits;
  Vec2 jerk;
  const std::function<double(double)>* profile;  // may be null
  EndConditions ends{};                          // at rest at both by default
};

Node make_node(const Problem& problem, std::size_t piece, double s);

/// Every knot interval split evenly into stages no longer than length / min_stages,
/// the first and last stage further split geometrically (end_grading times) into
/// `grid`; `points` holds the (piece, s) pairs of the even grid.
void make_grid(const Problem& problem, int min_stages, int end_grading,
               std::vector<std::pair<std::size_t, double>>& points, Grid& grid);

/// A jerk-free speed bound: forward and backward passes of constant sddot per
/// stage under the acceleration and torque limits, below every node's cap.
/// Not exact (it only starts the NLP and sets its time scale): sdot at each node
/// [m/s] and the duration [s].
struct JerkFreeBound {
  std::vector<double> sdot;
  double duration = 0.0;
};
void jerk_free_bound(const Problem& problem, const Grid& grid, JerkFreeBound& b);

/// Per-stage and per-node tightening factors (1: the limit itself) and caps.
struct Tightening {
  std::vector<Vec2> jerk;          // per stage
  std::vector<Vec2> acceleration;  // per node
  std::vector<Vec2> torque;        // per node
  std::vector<double> cap;         // per node, factor on Node::cap
  explicit Tightening(std::size_t stages = 0) { reset(stages); }
  void reset(std::size_t stages) {  // no tightening; keeps the arrays
    jerk.assign(stages, Vec2::Ones());
    acceleration.assign(stages + 1, Vec2::Ones());
    torque.assign(stages + 1, Vec2::Ones());
    cap.assign(stages + 1, 1.0);
  }
};

/// The NLP's unknowns in SI units.
struct Iterate {
  std::vector<double> sdot, sddot;  // per node
  std::vector<double> h, v;         // per stage: duration [s], jerk of s [m/s^3]
};

/// A feasible start into `it`: a 7-segment profile of s under limits on sdot,
/// sddot and s''' that keep every joint limit on the whole path; its duration
/// [s]. With `torque` false the torque limits are left out (where gravity alone
/// exceeds them somewhere, no such profile keeps them: the NLP starts infeasible).
void feasible_start(const Problem& problem, const Grid& grid, double& duration, bool torque,
                    Iterate& it);

/// The solver's multipliers in its scaled units (bounds below and above, then
/// constraints), to warm-start the next solve on the same grid.
struct Multipliers {
  std::vector<double> z_lower, z_upper, lambda;
  bool empty() const { return lambda.empty(); }
};

/// The dedicated interior point's multipliers (its scaled units): dynamics rows,
/// inequality rows, bounds of the unknowns and of the inequality slacks.
struct IpmDuals {
  std::vector<double> lambda, y, zl, zu, zls, zus;
  bool empty() const { return lambda.empty(); }
};

struct NlpOutcome {
  /// Ready for the next solve: not converged, no solution (the arrays kept).
  void reset() {
    status = JerkSolverStatus::not_converged;
    x.h.clear();
    multipliers.lambda.clear();
    duals.lambda.clear();
    message.clear();
    iterations = 0;
  }
  JerkSolver solver = JerkSolver::interior_point;
  Iterate x;
  Multipliers multipliers;  // Ipopt's
  IpmDuals duals;           // the interior point's
  JerkSolverStatus status = JerkSolverStatus::not_converged;
  std::string message;
  int iterations = 0;
};

/// Whether the Ipopt fallback (solve_nlp) is built in (CMake TWOLINK_WITH_IPOPT).
#ifdef TWOLINK_WITH_IPOPT
inline constexpr bool kIpoptBuiltIn = true;
#else
inline constexpr bool kIpoptBuiltIn = false;
#endif

/// Solves the transcription on `grid` from `start` with Ipopt into `out`;
/// time_scale [s] sets the NLP's unit of time (about the duration). Without the
/// fallback built in: not_converged at once, saying so.
void solve_nlp(const Problem& problem, const Grid& grid, const Tightening& tightening,
               const Iterate& start, double time_scale, const JerkSolverSettings& settings,
               const Multipliers* warm, NlpOutcome& out);

namespace ipm {
class Ipm;
}

/// The same transcription solved by a primal-dual interior point written for its
/// stage structure (src/jerk/ipm.cpp) into `out`: block-tridiagonal Newton
/// systems, O(n) per iteration. `warm`, when not null, starts from those
/// multipliers with a small barrier parameter (a tightening round). not_converged
/// when it fails: the caller falls back to solve_nlp. `ipm` keeps its arrays.
void solve_ipm(const Problem& problem, const Grid& grid, const Tightening& tightening,
               const Iterate& start, double time_scale, const JerkSolverSettings& settings,
               const IpmDuals* warm, ipm::Ipm& ipm, NlpOutcome& out);

/// The continuous maxima of every stage of `law` (stages = grid stages) into
/// `out`: velocity, acceleration, jerk and torque with their ratios, and the
/// tip speed over its bound as profile_ratio.
void check_law(const Problem& problem, const Grid& grid, const TimeLaw& law,
               std::vector<detail::StageCheck>& out);

/// The largest ratio of a stage check to its limits, the tip-speed bound included.
inline double worst(const detail::StageCheck& c) { return std::max(c.worst(), c.profile_ratio); }

}  // namespace twolink::jerk
