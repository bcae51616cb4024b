// Internal: the interior point on the jerk-limited transcription (see ipm.cpp for
// the method), its state and its named steps. One Ipm is kept in the jerk-limited
// workspace: setup() and solve() reuse its arrays, so repeated solves of one
// problem size allocate nothing.
#pragma once

#include "jerk/detail.hpp"
#include "jerk/ipm_blocks.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace twolink::jerk::ipm {

/// Iteration limit of one attempt: it converges in 30-50 on the test paths; one
/// that needs more has stalled and Ipopt takes over.
inline constexpr int kMaxIterations = 150;

/// The largest step a in (0, 1] with v + a dv at least the fraction tau of the way
/// from v to each bound lo or hi (the fraction to the boundary), and, as computed
/// in floating point, strictly inside both: where rounding puts v + a dv on a bound
/// (a gap of a few ulps), a is halved until it does not. Needs lo < v < hi where a
/// bound is finite; entries with skip[q] set (may be null) are left out. 0 when no
/// step keeps the iterate inside.
double fraction_to_boundary(const std::vector<double>& v, const std::vector<double>& dv,
                            const std::vector<double>& lo, const std::vector<double>& hi,
                            double tau, const std::vector<char>* skip);

/// A value strictly inside (lo, hi), moved in from a bound by `push` relative
/// (Ipopt's bound push). Needs lo < hi with a double strictly between them.
double push_inside(double value, double lo, double hi, double push);

/// Why a solve stopped short of convergence.
enum class Failure { none, invalid_number, iteration_limit, no_inertia, line_search, time_limit };

class Ipm {
 public:
  /// The bounds and scaling of the transcription on `grid`; keeps the arrays.
  void setup(const Problem& problem, const Grid& grid, const Tightening& tight, double time_scale);

  /// One attempt from `start` (warm: its multipliers, with a smaller bound push)
  /// with the barrier parameter mu_init; the outcome into `out`.
  void solve(const Iterate& start, const JerkSolverSettings& options, const IpmDuals* warm,
             double mu_init, NlpOutcome& out);

  // Positions in the Newton system: block k = [lambda_{k-1,1}, lambda_{k-1,2},
  // sdot_k, sddot_k, h_k, v_k, lambda_k0] (the first block's two leading and
  // the last block's three trailing positions are unused identity rows).
  static std::size_t posx(std::size_t i, int w) { return kB * i + 2 + static_cast<std::size_t>(w); }
  static std::size_t posl(std::size_t k, int r) {
    return r == 0 ? kB * k + 6 : kB * (k + 1) + static_cast<std::size_t>(r - 1);
  }

  int second_order_corrections() const { return soc_; }

 private:
  static std::size_t idx(std::size_t i, int w) { return 4 * i + static_cast<std::size_t>(w); }
  std::size_t node_row(std::size_t i) const { return 4 * n_ + nr_ * (i - 1); }

  // The steps of one iteration (ipm.cpp).
  void initial_point(const Iterate& start, const IpmDuals* warm, double push);
  double optimality_error(double mu) const;  // Ipopt's scaled KKT error at the iterate
  // The error for mu = 0 and for mu = m, in one pass (each as optimality_error gives it).
  void optimality_errors(double m, double& error_zero, double& error_m) const;
  // mu and tau, while the error allows; error_mu: optimality_error(mu_) at entry.
  void reduce_barrier(double mu_min, double error_mu);
  void barrier_terms();  // Sigma and the barrier gradients, and the quotients below
  bool factor_kkt();     // with inertia correction
  void solve_kkt(const std::vector<double>& b, std::vector<double>& xs);
  void build_rhs(const std::vector<double>& e, const std::vector<double>& q,
                 std::vector<double>& b);
  void direction(const std::vector<double>& q);  // dx, dlambda, ds, dy from sol_
  double step_to_boundary() const;               // of x and the slacks
  bool line_search();                            // accepts a step into x_, s_, lam_, y_
  void update_bound_duals(double alpha);
  double primal_violation() const;  // largest |c_E|, |c_I - s| at the iterate (infeasibility)
  void write_outcome(NlpOutcome& out) const;

  // Transcription pieces (ipm_kkt.cpp).
  void constraints(const std::vector<double>& x, std::vector<double>& ce,
                   std::vector<double>& ci) const;
  // gx = J_E^T lambda + J_I^T y (plus the objective gradient).
  void gradient(const std::vector<double>& x, const std::vector<double>& lam,
                const std::vector<double>& y, std::vector<double>& gx) const;
  // out = J_I dx
  void jac_i(const std::vector<double>& x, const std::vector<double>& dx,
             std::vector<double>& out) const;
  // The condensed matrix (without regularisation) into sys_.
  void assemble(const std::vector<double>& x, const std::vector<double>& lam,
                const std::vector<double>& y, const std::vector<double>& sigma_x,
                const std::vector<double>& sigma_s);
  // Merit: barrier objective and l1 constraint violation.
  double barrier(const std::vector<double>& x, const std::vector<double>& s, double mu) const;
  double violation(const std::vector<double>& ce, const std::vector<double>& ci,
                   const std::vector<double>& s) const;

  // The transcription.
  std::size_t n_ = 0;
  bool torque_ = false;
  double length_ = 0.0, time_ = 0.0;
  std::size_t nr_ = 2, nx_ = 0, mi_ = 0;
  ScaledPath path_;
  std::vector<double> step_;
  std::vector<double> xl_, xu_, gl_, gu_;
  std::vector<char> fixed_;
  std::vector<std::size_t> identity_;
  std::vector<char> used_;
  BlockSystem sys_;

  // The iterate: unknowns, slacks, multipliers of the equalities and
  // inequalities, bound duals of the unknowns and of the slacks.
  std::vector<double> x_, s_, lam_, y_, zl_, zu_, zls_, zus_;
  // At the iterate: constraints, Lagrangian gradient, Sigma, barrier gradients.
  std::vector<double> ce_, ci_, gx_, sigma_x_, sigma_s_, rx_, rs_;
  // mu / gap and dual / gap of every lower and upper bound of the unknowns (x) and
  // of the slacks (s), from barrier_terms(): the line search and the duals' step
  // at the same iterate reuse them (0 where there is no bound).
  std::vector<double> mu_gap_xl_, mu_gap_xu_, z_gap_xl_, z_gap_xu_;
  std::vector<double> mu_gap_sl_, mu_gap_su_, z_gap_sl_, z_gap_su_;
  // The Newton system's right-hand side and solution, and the step.
  std::vector<double> rhs_, sol_, res_, qres_, w_, jtw_, zero_lam_;
  std::vector<double> dx_, ds_, dlam_, dy_, dzl_, dzu_, dzls_, dzus_, jdx_;
  // Trial points of the line search and the second-order correction.
  std::vector<double> xt_, st_, cet_, cit_, e2_, q2_, rhs2_;
  std::vector<double> sol_keep_, dx_keep_, ds_keep_, dlam_keep_, dy_keep_;
  std::vector<std::pair<double, double>> filter_;  // (theta, phi) pairs
  double mu_ = 0.0, tau_ = 0.0, tolerance_ = 0.0;
  double delta_w_ = 0.0, delta_c_ = 0.0, delta_w_last_ = 0.0;
  double theta_max_ = 0.0, theta_min_ = 0.0;
  bool filter_reset_ = true;
  // The accepted trial's barrier objective, at the barrier parameter phi_mu_
  // (the next line search starts from that point), when phi_known_.
  double phi_accepted_ = 0.0, phi_mu_ = 0.0;
  bool phi_known_ = false;
  // Whether cet_, cit_ hold the constraints at x_ (the accepted trial's).
  bool trial_constraints_ = false;
  bool first_iteration_ = true;
  int soc_ = 0;
  Failure failure_ = Failure::none;
};

}  // namespace twolink::jerk::ipm
