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
// fraction to the boundary, backtracking on the l1 exact penalty merit function
// with one second-order correction. Anything short of convergence is reported
// (the caller then runs Ipopt), never returned as a solution.
#include "jerk/detail.hpp"
#include "jerk/ipm_blocks.hpp"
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

// Iteration limit of one attempt: it converges in 30-50 on the test paths; one
// that needs more has stalled and Ipopt takes over.
constexpr int kMaxIterations = 150;

NlpOutcome Ipm::solve(const Iterate& start, const JerkLimitedOptions& options, const IpmDuals* warm,
                      double mu_init) {
  NlpOutcome out;
  const double L = length_, T = time_;
  const bool hot =
      warm && !warm->lambda.empty() && warm->lambda.size() == 3 * n_ && warm->y.size() == mi_;
  // Bound push: the feasible start is inside every bound already (Ipopt's 1e-2
  // would move sdot near rest far off and start the NLP infeasible); 1e-6 warm
  // (the warm_start_bound_push the Ipopt rounds use).
  const double push = hot ? 1e-6 : 1e-8;
  double mu = mu_init;
  const double tol = options.tolerance, mu_min = tol / 10.0;
  constexpr double kKappaEps = 10.0, kKappaMu = 0.2, kThetaMu = 1.5, kTauMin = 0.99,
                   kKappaSigma = 1e10;
  constexpr double kSmax = 100.0, kArmijo = 1e-4;
  const int max_iter = std::min(options.max_iterations, kMaxIterations);

  std::vector<double> x(nx_), s(mi_), lam(3 * n_, 0.0), y(mi_, 0.0);
  std::vector<double> zl(nx_, 0.0), zu(nx_, 0.0), zls(mi_, 1.0), zus(mi_, 1.0);
  for (std::size_t i = 0; i <= n_; ++i) {
    x[idx(i, 0)] = start.sdot[i] * T / L;
    x[idx(i, 1)] = start.sddot[i] * T * T / L;
    if (i == n_) break;
    x[idx(i, 2)] = start.h[i] / T;
    x[idx(i, 3)] = start.v[i] * T * T * T / L;
  }
  const auto push_inside = [&](double value, double lo, double hi) {
    const double pl = lo > -kInf ? std::min(push * std::max(1.0, std::abs(lo)),
                                            hi < kInf ? push * (hi - lo) : kInf)
                                 : 0.0;
    const double pu = hi < kInf ? std::min(push * std::max(1.0, std::abs(hi)),
                                           lo > -kInf ? push * (hi - lo) : kInf)
                                : 0.0;
    if (lo > -kInf) value = std::max(value, lo + pl);
    if (hi < kInf) value = std::min(value, hi - pu);
    return value;
  };
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) {
      x[q] = xl_[q];
      continue;
    }
    x[q] = push_inside(x[q], xl_[q], xu_[q]);
    if (xl_[q] > -kInf) zl[q] = 1.0;
    if (xu_[q] < kInf) zu[q] = 1.0;
  }
  std::vector<double> ce, ci;
  constraints(x, ce, ci);
  for (std::size_t r = 0; r < mi_; ++r) s[r] = push_inside(ci[r], gl_[r], gu_[r]);
  if (hot) {
    lam = warm->lambda;
    y = warm->y;
    for (std::size_t q = 0; q < nx_; ++q) {
      if (xl_[q] > -kInf && !fixed_[q]) zl[q] = std::max(warm->zl[q], push);
      if (xu_[q] < kInf && !fixed_[q]) zu[q] = std::max(warm->zu[q], push);
    }
    for (std::size_t r = 0; r < mi_; ++r)
      zls[r] = std::max(warm->zls[r], push), zus[r] = std::max(warm->zus[r], push);
  }

  std::vector<double> gx, sigma_x(nx_), sigma_s(mi_), rx(nx_), rs(mi_), rhs((n_ + 1) * kB),
      sol((n_ + 1) * kB), res((n_ + 1) * kB), dx(nx_), ds(mi_), dlam(3 * n_), dy(mi_), dzl(nx_),
      dzu(nx_), dzls(mi_), dzus(mi_), jdx, xt(nx_), st(mi_), cet, cit;
  double delta_w_last = 0.0, theta_max = 0.0, theta_min = 0.0;
  bool filter_reset = true;
  std::vector<std::pair<double, double>> filter;
  double tau = std::max(kTauMin, 1.0 - mu);
  const int expected_neg = static_cast<int>(3 * n_);
  std::string failure;
  int iter = 0;
  bool converged = false;
  for (;; ++iter) {
    twolink::detail::check_stop("between the jerk-limited interior point's iterations");
    constraints(x, ce, ci);
    gradient(x, lam, y, gx);
    // Optimality error (Ipopt's scaled KKT error) for a given mu.
    const auto error = [&](double m) {
      double dual = 0.0, primal = 0.0, compl_ = 0.0, zsum = 0.0, lsum = 0.0;
      std::size_t nz = 0;
      for (std::size_t q = 0; q < nx_; ++q) {
        if (fixed_[q]) continue;
        dual = std::max(dual, std::abs(gx[q] - zl[q] + zu[q]));
        if (xl_[q] > -kInf)
          compl_ = std::max(compl_, std::abs((x[q] - xl_[q]) * zl[q] - m)), zsum += zl[q], ++nz;
        if (xu_[q] < kInf)
          compl_ = std::max(compl_, std::abs((xu_[q] - x[q]) * zu[q] - m)), zsum += zu[q], ++nz;
      }
      for (std::size_t r = 0; r < mi_; ++r) {
        dual = std::max(dual, std::abs(-y[r] - zls[r] + zus[r]));
        compl_ = std::max(compl_, std::max(std::abs((s[r] - gl_[r]) * zls[r] - m),
                                           std::abs((gu_[r] - s[r]) * zus[r] - m)));
        zsum += zls[r] + zus[r];
        nz += 2;
        primal = std::max(primal, std::abs(ci[r] - s[r]));
        lsum += std::abs(y[r]);
      }
      for (std::size_t r = 0; r < ce.size(); ++r)
        primal = std::max(primal, std::abs(ce[r])), lsum += std::abs(lam[r]);
      const double sd =
          std::max(kSmax, (lsum + zsum) / static_cast<double>(3 * n_ + mi_ + nz)) / kSmax;
      const double sc =
          std::max(kSmax, zsum / static_cast<double>(std::max<std::size_t>(nz, 1))) / kSmax;
      return std::max({dual / sd, primal, compl_ / sc});
    };
    if (!std::isfinite(error(0.0))) {
      failure = "invalid number in the iterate";
      break;
    }
    if (error(0.0) <= tol) {
      converged = true;
      break;
    }
    while (mu > mu_min && error(mu) <= kKappaEps * mu) {
      mu = std::max(mu_min, std::min(kKappaMu * mu, std::pow(mu, kThetaMu)));
      tau = std::max(kTauMin, 1.0 - mu);
      filter_reset = true;
    }
    if (iter >= max_iter) {
      failure = "iteration limit";
      break;
    }
    // Barrier gradient and Sigma.
    for (std::size_t q = 0; q < nx_; ++q) {
      sigma_x[q] = 0.0;
      rx[q] = gx[q];
      if (fixed_[q]) continue;
      if (xl_[q] > -kInf) sigma_x[q] += zl[q] / (x[q] - xl_[q]), rx[q] -= mu / (x[q] - xl_[q]);
      if (xu_[q] < kInf) sigma_x[q] += zu[q] / (xu_[q] - x[q]), rx[q] += mu / (xu_[q] - x[q]);
    }
    for (std::size_t r = 0; r < mi_; ++r) {
      sigma_s[r] = zls[r] / (s[r] - gl_[r]) + zus[r] / (gu_[r] - s[r]);
      rs[r] = -y[r] - mu / (s[r] - gl_[r]) + mu / (gu_[r] - s[r]);
    }
    assemble(x, lam, y, sigma_x, sigma_s);
    // Right-hand side: -(r_x + J_I^T (Sigma_s (c_I - s) + r_s)), -c_E; `e` stands for c_E and
    // `q` for c_I - s (a second-order correction replaces both).
    std::vector<double> qres(mi_), w(mi_), jtw, zero_lam(3 * n_, 0.0);
    const auto build_rhs = [&](const std::vector<double>& e, const std::vector<double>& q,
                               std::vector<double>& b) {
      for (std::size_t r = 0; r < mi_; ++r) w[r] = sigma_s[r] * q[r] + rs[r];
      gradient(x, zero_lam, w, jtw);  // J_I^T w + grad f
      std::fill(b.begin(), b.end(), 0.0);
      for (std::size_t v = 0; v < nx_; ++v) {
        if (fixed_[v]) continue;
        const double grad_f = (v % 4 == 2) ? 1.0 : 0.0;
        b[posx(v / 4, static_cast<int>(v % 4))] = -(rx[v] + jtw[v] - grad_f);
      }
      for (std::size_t k = 0; k < n_; ++k)
        for (int r = 0; r < 3; ++r) b[posl(k, r)] = -e[3 * k + r];
    };
    for (std::size_t r = 0; r < mi_; ++r) qres[r] = ci[r] - s[r];
    build_rhs(ce, qres, rhs);
    // Factorisation with inertia correction (Ipopt's rules).
    double delta_w = 0.0, delta_c = 0.0;
    int neg = 0;
    const double tiny = 1e-14;
    bool ok = sys_.factor(tiny, expected_neg, 0.0, 0.0, neg);
    if (!ok) {
      // A zero pivot or too few negative ones: regularise the multipliers too.
      delta_c = 1e-8 * std::pow(mu, 0.25);
      ok = sys_.factor(tiny, expected_neg, 0.0, delta_c, neg);
      for (int attempt = 0; !ok; ++attempt) {
        delta_w = attempt == 0 ? (delta_w_last == 0.0 ? 1e-4 : std::max(1e-20, delta_w_last / 3.0))
                               : delta_w * (delta_w_last == 0.0 ? 100.0 : 8.0);
        if (delta_w > 1e40) break;
        ok = sys_.factor(tiny, expected_neg, delta_w, delta_c, neg);
      }
      if (!ok) {
        failure = "no inertia correction worked";
        break;
      }
      if (delta_w > 0.0) delta_w_last = delta_w;
    }
    const auto kkt_solve = [&](std::vector<double>& b, std::vector<double>& xs) {
      xs = b;
      sys_.solve(xs.data());
      for (int refine = 0; refine < 3; ++refine) {
        sys_.multiply(xs.data(), res.data(), delta_w, delta_c);
        double rmax = 0.0, bmax = 0.0;
        for (std::size_t q = 0; q < res.size(); ++q)
          res[q] = b[q] - res[q], rmax = std::max(rmax, std::abs(res[q])),
          bmax = std::max(bmax, std::abs(b[q]));
        if (rmax <= 1e-12 * std::max(1.0, bmax)) break;
        sys_.solve(res.data());
        for (std::size_t q = 0; q < res.size(); ++q) xs[q] += res[q];
      }
    };
    kkt_solve(rhs, sol);
    const auto unpack = [&](const std::vector<double>& q) {
      for (std::size_t v = 0; v < nx_; ++v)
        dx[v] = fixed_[v] ? 0.0 : sol[posx(v / 4, static_cast<int>(v % 4))];
      for (std::size_t k = 0; k < n_; ++k)
        for (int r = 0; r < 3; ++r) dlam[3 * k + r] = sol[posl(k, r)];
      jac_i(x, dx, jdx);
      for (std::size_t r = 0; r < mi_; ++r) {
        ds[r] = jdx[r] + q[r];
        dy[r] = sigma_s[r] * ds[r] + rs[r];
      }
    };
    unpack(qres);
    // Fraction to the boundary.
    const auto max_step = [&](const std::vector<double>& v, const std::vector<double>& dv,
                              const std::vector<double>& lo, const std::vector<double>& hi,
                              bool skip_fixed) {
      double a = 1.0;
      for (std::size_t q = 0; q < v.size(); ++q) {
        if (skip_fixed && fixed_[q]) continue;
        if (dv[q] < 0.0 && lo[q] > -kInf) a = std::min(a, -tau * (v[q] - lo[q]) / dv[q]);
        if (dv[q] > 0.0 && hi[q] < kInf) a = std::min(a, tau * (hi[q] - v[q]) / dv[q]);
      }
      return a;
    };
    double alpha = std::min(max_step(x, dx, xl_, xu_, true), max_step(s, ds, gl_, gu_, false));
    // Ipopt's filter line search on (theta = l1 violation, phi = barrier objective).
    const double theta = violation(ce, ci, s);
    double dphi = 0.0;
    for (std::size_t q = 0; q < nx_; ++q) {
      if (fixed_[q]) continue;
      double g = (q % 4 == 2 && q < 4 * n_) ? 1.0 : 0.0;
      if (xl_[q] > -kInf) g -= mu / (x[q] - xl_[q]);
      if (xu_[q] < kInf) g += mu / (xu_[q] - x[q]);
      dphi += g * dx[q];
    }
    for (std::size_t r = 0; r < mi_; ++r)
      dphi += (-mu / (s[r] - gl_[r]) + mu / (gu_[r] - s[r])) * ds[r];
    const double phi0 = barrier(x, s, mu);
    if (iter == 0 || filter_reset) {
      theta_max = 1e4 * std::max(1.0, theta);
      theta_min = 1e-4 * std::max(1.0, theta);
      filter.clear();
      filter_reset = false;
    }
    constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kSPhi = 2.3, kSTheta = 1.1, kDelta = 1.0;
    const auto acceptable = [&](double th, double ph, double a, bool& f_type) {
      f_type = false;
      if (!std::isfinite(th) || !std::isfinite(ph) || th > theta_max) return false;
      for (const auto& [ft, fp] : filter)
        if (th >= ft && ph >= fp) return false;
      const bool switching =
          dphi < 0.0 && a * std::pow(-dphi, kSPhi) > kDelta * std::pow(theta, kSTheta);
      if (switching && theta <= theta_min) {
        f_type = true;
        return ph <= phi0 + kArmijo * a * dphi;
      }
      return th <= (1.0 - kGammaTheta) * theta || ph <= phi0 - kGammaPhi * theta;
    };
    double theta_t = 0.0;
    const auto trial = [&](double a, const std::vector<double>& px, const std::vector<double>& ps) {
      for (std::size_t q = 0; q < nx_; ++q) xt[q] = x[q] + a * px[q];
      for (std::size_t r = 0; r < mi_; ++r) st[r] = s[r] + a * ps[r];
      constraints(xt, cet, cit);
      theta_t = violation(cet, cit, st);
      return barrier(xt, st, mu);
    };
    const double alpha_min =
        0.05 * (dphi < 0.0 ? std::min({kGammaTheta, kGammaPhi * theta / -dphi,
                                       kDelta * std::pow(theta, kSTheta) / std::pow(-dphi, kSPhi)})
                           : kGammaTheta);
    bool accepted = false, f_type = false;
    {
      double phi = trial(alpha, dx, ds);
      if (acceptable(theta_t, phi, alpha, f_type))
        accepted = true;
      else if (theta_t >= theta) {
        // One second-order correction (Ipopt's): c_soc = alpha c(x) + c(x + alpha d).
        std::vector<double> e2(3 * n_), q2(mi_), rhs2(rhs.size()),
            sol_keep = sol, dx_keep = dx, ds_keep = ds, dlam_keep = dlam, dy_keep = dy;
        for (std::size_t r = 0; r < 3 * n_; ++r) e2[r] = alpha * ce[r] + cet[r];
        for (std::size_t r = 0; r < mi_; ++r) q2[r] = alpha * qres[r] + (cit[r] - st[r]);
        build_rhs(e2, q2, rhs2);
        kkt_solve(rhs2, sol);
        unpack(q2);
        const double a2 =
            std::min(max_step(x, dx, xl_, xu_, true), max_step(s, ds, gl_, gu_, false));
        const double phi2 = trial(a2, dx, ds);
        if (acceptable(theta_t, phi2, alpha, f_type)) {
          accepted = true;
          alpha = a2;
          ++soc_;
        } else {
          sol = sol_keep, dx = dx_keep, ds = ds_keep, dlam = dlam_keep, dy = dy_keep;
        }
      }
      while (!accepted && alpha > alpha_min) {
        alpha *= 0.5;
        phi = trial(alpha, dx, ds);
        if (acceptable(theta_t, phi, alpha, f_type)) accepted = true;
      }
      if (accepted && !f_type)
        filter.emplace_back((1.0 - kGammaTheta) * theta, phi0 - kGammaPhi * theta);
    }
    if (!accepted) {
      failure = "line search failed";
      break;
    }
    // Dual step length.
    for (std::size_t q = 0; q < nx_; ++q) {
      dzl[q] = dzu[q] = 0.0;
      if (fixed_[q]) continue;
      if (xl_[q] > -kInf) dzl[q] = mu / (x[q] - xl_[q]) - zl[q] - zl[q] / (x[q] - xl_[q]) * dx[q];
      if (xu_[q] < kInf) dzu[q] = mu / (xu_[q] - x[q]) - zu[q] + zu[q] / (xu_[q] - x[q]) * dx[q];
    }
    for (std::size_t r = 0; r < mi_; ++r) {
      dzls[r] = mu / (s[r] - gl_[r]) - zls[r] - zls[r] / (s[r] - gl_[r]) * ds[r];
      dzus[r] = mu / (gu_[r] - s[r]) - zus[r] + zus[r] / (gu_[r] - s[r]) * ds[r];
    }
    double alpha_z = 1.0;
    const auto zstep = [&](const std::vector<double>& z, const std::vector<double>& dz) {
      for (std::size_t q = 0; q < z.size(); ++q)
        if (dz[q] < 0.0 && z[q] > 0.0) alpha_z = std::min(alpha_z, -tau * z[q] / dz[q]);
    };
    zstep(zl, dzl), zstep(zu, dzu), zstep(zls, dzls), zstep(zus, dzus);
    for (std::size_t q = 0; q < nx_; ++q) x[q] += alpha * dx[q];
    for (std::size_t r = 0; r < mi_; ++r) s[r] += alpha * ds[r], y[r] += alpha * dy[r];
    for (std::size_t r = 0; r < 3 * n_; ++r) lam[r] += alpha * dlam[r];
    for (std::size_t q = 0; q < nx_; ++q) {
      if (fixed_[q]) continue;
      if (xl_[q] > -kInf) {
        const double gap = x[q] - xl_[q];
        zl[q] =
            std::clamp(zl[q] + alpha_z * dzl[q], mu / (kKappaSigma * gap), kKappaSigma * mu / gap);
      }
      if (xu_[q] < kInf) {
        const double gap = xu_[q] - x[q];
        zu[q] =
            std::clamp(zu[q] + alpha_z * dzu[q], mu / (kKappaSigma * gap), kKappaSigma * mu / gap);
      }
    }
    for (std::size_t r = 0; r < mi_; ++r) {
      const double gl = s[r] - gl_[r], gu = gu_[r] - s[r];
      zls[r] =
          std::clamp(zls[r] + alpha_z * dzls[r], mu / (kKappaSigma * gl), kKappaSigma * mu / gl);
      zus[r] =
          std::clamp(zus[r] + alpha_z * dzus[r], mu / (kKappaSigma * gu), kKappaSigma * mu / gu);
    }
  }
  out.iterations = iter;
  out.status = converged ? JerkSolverStatus::converged : JerkSolverStatus::not_converged;
  out.message = converged ? "interior point: converged" : "interior point: " + failure;
  out.x.sdot.resize(n_ + 1);
  out.x.sddot.resize(n_ + 1);
  out.x.h.resize(n_);
  out.x.v.resize(n_);
  for (std::size_t i = 0; i <= n_; ++i) {
    out.x.sdot[i] = x[idx(i, 0)] * L / T;
    out.x.sddot[i] = x[idx(i, 1)] * L / (T * T);
    if (i == n_) break;
    out.x.h[i] = x[idx(i, 2)] * T;
    out.x.v[i] = x[idx(i, 3)] * L / (T * T * T);
  }
  out.duals.lambda = std::move(lam);
  out.duals.y = std::move(y);
  out.duals.zl = std::move(zl);
  out.duals.zu = std::move(zu);
  out.duals.zls = std::move(zls);
  out.duals.zus = std::move(zus);
  return out;
}

}  // namespace ipm

NlpOutcome solve_ipm(const Problem& problem, const Grid& grid, const Tightening& tightening,
                     const Iterate& start, double time_scale, const JerkLimitedOptions& options,
                     const IpmDuals* warm) {
  ipm::Ipm ipm(problem, grid, tightening, time_scale);
  if (warm) return ipm.solve(start, options, warm, kWarmMu);
  // From the feasible start: a small barrier parameter first (fewest iterations
  // on path H), Ipopt's default where that stalls.
  NlpOutcome out = ipm.solve(start, options, nullptr, kColdMu);
  if (out.status != JerkSolverStatus::not_converged) return out;
  const int spent = out.iterations;
  out = ipm.solve(start, options, nullptr, kDefaultMu);
  out.iterations += spent;
  return out;
}

}  // namespace twolink::jerk
