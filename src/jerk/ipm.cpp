// A primal-dual interior point written for exactly the transcription of nlp.cpp
// (same unknowns, constraints, bounds and scaling), not a general NLP solver:
// it knows the stage structure and nothing else. Inequalities get slacks that are
// eliminated per row, the bound duals per variable, so each Newton step is the
// system [H J_E^T; J_E 0] in (dx, dlambda) with H = W + Sigma_x + J_I^T Sigma_s
// J_I. Ordered per stage [sdot_k, sddot_k, h_k, v_k, lambda_k(3)], that system is
// block tridiagonal with 7x7 blocks coupled only through (sdot, sddot) of the next
// grid point: a block LDL^T with Bunch-Kaufman pivoting inside each block, O(n),
// whose pivot signs give the inertia (Sylvester) for Ipopt's inertia correction.
// Globalisation: monotone barrier (Fiacco-McCormick, Ipopt's defaults),
// fraction to the boundary, Ipopt's filter line search with one second-order
// correction. Every iterate stays strictly inside its bounds (the barrier terms
// divide by the distance to them). Anything short of convergence is reported
// (the caller then runs Ipopt), never returned as a solution.
#include "jerk/ipm.hpp"

#include "check.hpp"
#include "stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace twolink::jerk {

namespace {

constexpr double kColdMu = 1e-3;    // barrier parameter from the feasible start
constexpr double kDefaultMu = 0.1;  // Ipopt's mu_init: the second try
constexpr double kWarmMu = 1e-6;    // a tightening round (as for Ipopt)

}  // namespace

namespace ipm {

namespace {

// Ipopt's barrier update (kappa_eps, kappa_mu, theta_mu) and its least fraction
// to the boundary (tau_min).
constexpr double kKappaEps = 10.0, kKappaMu = 0.2, kThetaMu = 1.5, kTauMin = 0.99;
// Ipopt's scaling threshold of the optimality error (s_max).
constexpr double kSmax = 100.0;
// Pivots of the Newton system below this count as zero (inertia).
constexpr double kZeroPivot = 1e-14;
// Iterative refinement of a Newton solve: at most this many steps, until the
// residual is this small relative to the right-hand side.
constexpr int kRefineSteps = 3;
constexpr double kRefineResidual = 1e-12;
// A solve that stops with its constraints violated by more than this many times
// its tolerance has found no feasible point (it may be locally infeasible): said so.
constexpr double kInfeasibleFactor = 100.0;
// Halvings of a step that rounding would put on a bound: 2^-64 of a step is
// below the last bit of any gap it could close.
constexpr int kBoundaryHalvings = 64;

const char* describe(Failure f) {
  switch (f) {
    case Failure::none: return "converged";
    case Failure::invalid_number: return "invalid number in the iterate";
    case Failure::iteration_limit: return "iteration limit";
    case Failure::no_inertia: return "no inertia correction worked";
    case Failure::line_search: return "line search failed";
    case Failure::time_limit: return "stopped at the time limit";
  }
  return "unknown failure";
}

}  // namespace

double push_inside(double value, double lo, double hi, double push) {
  const double pl =
      lo > -kInf ? std::min(push * std::max(1.0, std::abs(lo)), hi < kInf ? push * (hi - lo) : kInf)
                 : 0.0;
  const double pu =
      hi < kInf ? std::min(push * std::max(1.0, std::abs(hi)), lo > -kInf ? push * (hi - lo) : kInf)
                : 0.0;
  if (lo > -kInf) value = std::max(value, lo + pl);
  if (hi < kInf) value = std::min(value, hi - pu);
  if (value > lo && value < hi) return value;
  // A push below the bound's last bit (a range of a few ulps, or one that
  // underflows) leaves the value on the bound: the middle of the range instead.
  if (lo > -kInf && hi < kInf) return lo + 0.5 * (hi - lo);
  return lo > -kInf ? lo + push * std::max(1.0, std::abs(lo))
                    : hi - push * std::max(1.0, std::abs(hi));
}

double fraction_to_boundary(const std::vector<double>& v, const std::vector<double>& dv,
                            const std::vector<double>& lo, const std::vector<double>& hi,
                            double tau, const std::vector<char>* skip) {
  double a = 1.0;
  for (std::size_t q = 0; q < v.size(); ++q) {
    if (skip && (*skip)[q]) continue;
    if (dv[q] < 0.0 && lo[q] > -kInf) a = std::min(a, -tau * (v[q] - lo[q]) / dv[q]);
    if (dv[q] > 0.0 && hi[q] < kInf) a = std::min(a, tau * (hi[q] - v[q]) / dv[q]);
  }
  // In exact arithmetic the step stops short of every bound; in floating point a
  // gap of a few ulps can close. v + a dv is monotone in a, so halving helps.
  const auto inside = [&](double step) {
    for (std::size_t q = 0; q < v.size(); ++q) {
      if (skip && (*skip)[q]) continue;
      const double t = v[q] + step * dv[q];
      if (!(t > lo[q] && t < hi[q])) return false;
    }
    return true;
  };
  for (int halving = 0; !inside(a); ++halving) {
    if (halving == kBoundaryHalvings) return 0.0;
    a *= 0.5;
  }
  return a;
}

void Ipm::initial_point(const Iterate& start, const IpmDuals* warm, double push) {
  const double L = length_, T = time_;
  x_.resize(nx_);
  s_.resize(mi_);
  lam_.assign(3 * n_, 0.0);
  y_.assign(mi_, 0.0);
  zl_.assign(nx_, 0.0);
  zu_.assign(nx_, 0.0);
  zls_.assign(mi_, 1.0);
  zus_.assign(mi_, 1.0);
  for (std::size_t i = 0; i <= n_; ++i) {
    x_[idx(i, 0)] = start.sdot[i] * T / L;
    x_[idx(i, 1)] = start.sddot[i] * T * T / L;
    if (i == n_) break;
    x_[idx(i, 2)] = start.h[i] / T;
    x_[idx(i, 3)] = start.v[i] * T * T * T / L;
  }
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) {
      x_[q] = xl_[q];
      continue;
    }
    x_[q] = push_inside(x_[q], xl_[q], xu_[q], push);
    if (xl_[q] > -kInf) zl_[q] = 1.0;
    if (xu_[q] < kInf) zu_[q] = 1.0;
  }
  constraints(x_, ce_, ci_);
  for (std::size_t r = 0; r < mi_; ++r) s_[r] = push_inside(ci_[r], gl_[r], gu_[r], push);
  if (!warm) return;
  lam_ = warm->lambda;
  y_ = warm->y;
  for (std::size_t q = 0; q < nx_; ++q) {
    if (xl_[q] > -kInf && !fixed_[q]) zl_[q] = std::max(warm->zl[q], push);
    if (xu_[q] < kInf && !fixed_[q]) zu_[q] = std::max(warm->zu[q], push);
  }
  for (std::size_t r = 0; r < mi_; ++r)
    zls_[r] = std::max(warm->zls[r], push), zus_[r] = std::max(warm->zus[r], push);
}

double Ipm::optimality_error(double m) const {
  double zero = 0.0, at_m = 0.0;
  optimality_errors(m, zero, at_m);
  return at_m;
}

void Ipm::optimality_errors(double m, double& error_zero, double& error_m) const {
  double dual = 0.0, primal = 0.0, compl0 = 0.0, compl_m = 0.0, zsum = 0.0, lsum = 0.0;
  std::size_t nz = 0;
  const auto complementarity = [&](double product) {
    compl0 = std::max(compl0, std::abs(product));
    compl_m = std::max(compl_m, std::abs(product - m));
  };
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) continue;
    dual = std::max(dual, std::abs(gx_[q] - zl_[q] + zu_[q]));
    if (xl_[q] > -kInf) complementarity((x_[q] - xl_[q]) * zl_[q]), zsum += zl_[q], ++nz;
    if (xu_[q] < kInf) complementarity((xu_[q] - x_[q]) * zu_[q]), zsum += zu_[q], ++nz;
  }
  for (std::size_t r = 0; r < mi_; ++r) {
    dual = std::max(dual, std::abs(-y_[r] - zls_[r] + zus_[r]));
    complementarity((s_[r] - gl_[r]) * zls_[r]);
    complementarity((gu_[r] - s_[r]) * zus_[r]);
    zsum += zls_[r] + zus_[r];
    nz += 2;
    primal = std::max(primal, std::abs(ci_[r] - s_[r]));
    lsum += std::abs(y_[r]);
  }
  for (std::size_t r = 0; r < ce_.size(); ++r)
    primal = std::max(primal, std::abs(ce_[r])), lsum += std::abs(lam_[r]);
  const double sd = std::max(kSmax, (lsum + zsum) / static_cast<double>(3 * n_ + mi_ + nz)) / kSmax;
  const double sc =
      std::max(kSmax, zsum / static_cast<double>(std::max<std::size_t>(nz, 1))) / kSmax;
  error_zero = std::max({dual / sd, primal, compl0 / sc});
  error_m = std::max({dual / sd, primal, compl_m / sc});
}

void Ipm::reduce_barrier(double mu_min, double error_mu) {
  while (mu_ > mu_min && error_mu <= kKappaEps * mu_) {
    mu_ = std::max(mu_min, std::min(kKappaMu * mu_, std::pow(mu_, kThetaMu)));
    tau_ = std::max(kTauMin, 1.0 - mu_);
    filter_reset_ = true;
    error_mu = optimality_error(mu_);
  }
}

void Ipm::barrier_terms() {
  for (std::size_t q = 0; q < nx_; ++q) {
    sigma_x_[q] = 0.0;
    rx_[q] = gx_[q];
    mu_gap_xl_[q] = mu_gap_xu_[q] = z_gap_xl_[q] = z_gap_xu_[q] = 0.0;
    if (fixed_[q]) continue;
    if (xl_[q] > -kInf) {
      const double gap = x_[q] - xl_[q];
      z_gap_xl_[q] = zl_[q] / gap, mu_gap_xl_[q] = mu_ / gap;
      sigma_x_[q] += z_gap_xl_[q], rx_[q] -= mu_gap_xl_[q];
    }
    if (xu_[q] < kInf) {
      const double gap = xu_[q] - x_[q];
      z_gap_xu_[q] = zu_[q] / gap, mu_gap_xu_[q] = mu_ / gap;
      sigma_x_[q] += z_gap_xu_[q], rx_[q] += mu_gap_xu_[q];
    }
  }
  for (std::size_t r = 0; r < mi_; ++r) {
    const double lower = s_[r] - gl_[r], upper = gu_[r] - s_[r];
    z_gap_sl_[r] = zls_[r] / lower, z_gap_su_[r] = zus_[r] / upper;
    mu_gap_sl_[r] = mu_ / lower, mu_gap_su_[r] = mu_ / upper;
    sigma_s_[r] = z_gap_sl_[r] + z_gap_su_[r];
    rs_[r] = -y_[r] - mu_gap_sl_[r] + mu_gap_su_[r];
  }
}

// Right-hand side: -(r_x + J_I^T (Sigma_s (c_I - s) + r_s)), -c_E; `e` stands for c_E
// and `q` for c_I - s (a second-order correction replaces both).
void Ipm::build_rhs(const std::vector<double>& e, const std::vector<double>& q,
                    std::vector<double>& b) {
  for (std::size_t r = 0; r < mi_; ++r) w_[r] = sigma_s_[r] * q[r] + rs_[r];
  gradient(x_, zero_lam_, w_, jtw_);  // J_I^T w + grad f
  std::fill(b.begin(), b.end(), 0.0);
  for (std::size_t v = 0; v < nx_; ++v) {
    if (fixed_[v]) continue;
    const double grad_f = (v % 4 == 2) ? 1.0 : 0.0;
    b[posx(v / 4, static_cast<int>(v % 4))] = -(rx_[v] + jtw_[v] - grad_f);
  }
  for (std::size_t k = 0; k < n_; ++k)
    for (int r = 0; r < 3; ++r) b[posl(k, r)] = -e[3 * k + r];
}

// Ipopt's rules: first unregularised; on too many negative pivots (the Hessian
// not convex on the constraints' null space) the unknowns are regularised by a
// growing delta_w; on a zero pivot or too few negative ones (the constraints'
// Jacobian short of full rank) the multipliers first, by delta_c.
bool Ipm::factor_kkt() {
  const int expected_neg = static_cast<int>(3 * n_);
  delta_w_ = delta_c_ = 0.0;
  int neg = 0;
  bool ok = sys_.factor(kZeroPivot, expected_neg, 0.0, 0.0, neg);
  for (int attempt = 0; !ok;) {
    if (neg <= expected_neg && delta_c_ == 0.0) {
      delta_c_ = 1e-8 * std::pow(mu_, 0.25);
    } else {
      delta_w_ = attempt == 0 ? (delta_w_last_ == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last_ / 3.0))
                              : delta_w_ * (delta_w_last_ == 0.0 ? 100.0 : 8.0);
      ++attempt;
      if (delta_w_ > 1e40) return false;
    }
    ok = sys_.factor(kZeroPivot, expected_neg, delta_w_, delta_c_, neg);
  }
  if (delta_w_ > 0.0) delta_w_last_ = delta_w_;
  return true;
}

void Ipm::solve_kkt(const std::vector<double>& b, std::vector<double>& xs) {
  xs = b;
  sys_.solve(xs.data());
  for (int refine = 0; refine < kRefineSteps; ++refine) {
    sys_.multiply(xs.data(), res_.data(), delta_w_, delta_c_);
    double rmax = 0.0, bmax = 0.0;
    for (std::size_t q = 0; q < res_.size(); ++q)
      res_[q] = b[q] - res_[q], rmax = std::max(rmax, std::abs(res_[q])),
      bmax = std::max(bmax, std::abs(b[q]));
    if (rmax <= kRefineResidual * std::max(1.0, bmax)) break;
    sys_.solve(res_.data());
    for (std::size_t q = 0; q < res_.size(); ++q) xs[q] += res_[q];
  }
}

void Ipm::direction(const std::vector<double>& q) {
  for (std::size_t v = 0; v < nx_; ++v)
    dx_[v] = fixed_[v] ? 0.0 : sol_[posx(v / 4, static_cast<int>(v % 4))];
  for (std::size_t k = 0; k < n_; ++k)
    for (int r = 0; r < 3; ++r) dlam_[3 * k + r] = sol_[posl(k, r)];
  jac_i(x_, dx_, jdx_);
  for (std::size_t r = 0; r < mi_; ++r) {
    ds_[r] = jdx_[r] + q[r];
    dy_[r] = sigma_s_[r] * ds_[r] + rs_[r];
  }
}

double Ipm::step_to_boundary() const {
  return std::min(fraction_to_boundary(x_, dx_, xl_, xu_, tau_, &fixed_),
                  fraction_to_boundary(s_, ds_, gl_, gu_, tau_, nullptr));
}

double Ipm::primal_violation() const {
  double v = 0.0;
  for (double c : ce_) v = std::max(v, std::abs(c));
  for (std::size_t r = 0; r < mi_; ++r) v = std::max(v, std::abs(ci_[r] - s_[r]));
  return v;
}

void Ipm::write_outcome(NlpOutcome& out) const {
  const double L = length_, T = time_;
  out.solver = JerkSolver::interior_point;
  out.status =
      failure_ == Failure::none ? JerkSolverStatus::converged : JerkSolverStatus::not_converged;
  out.message.assign("interior point: ").append(describe(failure_));
  if (failure_ != Failure::none && failure_ != Failure::invalid_number &&
      primal_violation() > kInfeasibleFactor * tolerance_)
    out.message.append("; no feasible point found (the constraints stay violated by ")
        .append(detail::num(primal_violation()))
        .append(", scaled; tolerance ")
        .append(detail::num(tolerance_))
        .append(")");
  out.x.sdot.resize(n_ + 1);
  out.x.sddot.resize(n_ + 1);
  out.x.h.resize(n_);
  out.x.v.resize(n_);
  for (std::size_t i = 0; i <= n_; ++i) {
    out.x.sdot[i] = x_[idx(i, 0)] * L / T;
    out.x.sddot[i] = x_[idx(i, 1)] * L / (T * T);
    if (i == n_) break;
    out.x.h[i] = x_[idx(i, 2)] * T;
    out.x.v[i] = x_[idx(i, 3)] * L / (T * T * T);
  }
  out.multipliers.lambda.clear();  // Ipopt's: none from here
  out.multipliers.z_lower.clear();
  out.multipliers.z_upper.clear();
  out.duals.lambda = lam_;
  out.duals.y = y_;
  out.duals.zl = zl_;
  out.duals.zu = zu_;
  out.duals.zls = zls_;
  out.duals.zus = zus_;
}

void Ipm::solve(const Iterate& start, const JerkSolverSettings& options, const IpmDuals* warm,
                double mu_init, NlpOutcome& out) {
  const bool hot =
      warm && !warm->lambda.empty() && warm->lambda.size() == 3 * n_ && warm->y.size() == mi_;
  // Bound push: the feasible start is inside every bound already (Ipopt's 1e-2
  // would move sdot near rest far off and start the NLP infeasible); 1e-6 warm
  // (the warm_start_bound_push the Ipopt rounds use).
  initial_point(start, hot ? warm : nullptr, hot ? 1e-6 : 1e-8);
  mu_ = mu_init;
  tau_ = std::max(kTauMin, 1.0 - mu_);
  phi_known_ = trial_constraints_ = false;
  delta_w_last_ = 0.0;
  filter_reset_ = true;
  filter_.clear();
  failure_ = Failure::none;
  tolerance_ = options.tolerance;
  const double tol = options.tolerance, mu_min = tol / 10.0;
  const int max_iter = std::min(options.max_iterations, kMaxIterations);
  int iter = 0;
  for (;; ++iter) {
    twolink::detail::check_stop("between the jerk-limited interior point's iterations");
    if (trial_constraints_)
      ce_.swap(cet_), ci_.swap(cit_);
    else
      constraints(x_, ce_, ci_);
    trial_constraints_ = false;
    gradient(x_, lam_, y_, gx_);
    double error = 0.0, error_mu = 0.0;
    optimality_errors(mu_, error, error_mu);
    if (!std::isfinite(error)) {
      failure_ = Failure::invalid_number;
      break;
    }
    if (error <= tol) break;
    reduce_barrier(mu_min, error_mu);
    if (iter >= max_iter) {
      failure_ = Failure::iteration_limit;
      break;
    }
    if (options.past_deadline()) {
      failure_ = Failure::time_limit;
      break;
    }
    barrier_terms();
    assemble(x_, lam_, y_, sigma_x_, sigma_s_);
    for (std::size_t r = 0; r < mi_; ++r) qres_[r] = ci_[r] - s_[r];
    build_rhs(ce_, qres_, rhs_);
    if (!factor_kkt()) {
      failure_ = Failure::no_inertia;
      break;
    }
    solve_kkt(rhs_, sol_);
    direction(qres_);
    if (!line_search()) {
      failure_ = Failure::line_search;
      break;
    }
  }
  out.iterations = iter;
  write_outcome(out);
}

}  // namespace ipm

void solve_ipm(const Problem& problem, const Grid& grid, const Tightening& tightening,
               const Iterate& start, double time_scale, const JerkSolverSettings& settings,
               const IpmDuals* warm, ipm::Ipm& ipm, NlpOutcome& out) {
  ipm.setup(problem, grid, tightening, time_scale);
  if (warm) {
    ipm.solve(start, settings, warm, kWarmMu, out);
    return;
  }
  // From the feasible start: a small barrier parameter first (fewest iterations
  // on path H), Ipopt's default where that stalls.
  ipm.solve(start, settings, nullptr, kColdMu, out);
  if (out.status != JerkSolverStatus::not_converged || settings.past_deadline()) return;
  const int spent = out.iterations;
  ipm.solve(start, settings, nullptr, kDefaultMu, out);
  out.iterations += spent;
}

}  // namespace twolink::jerk
