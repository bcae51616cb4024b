// The step of the interior point (ipm.cpp): the fraction to the boundary, Ipopt's
// filter line search on (theta = l1 constraint violation, phi = barrier objective)
// with one second-order correction, and the bound duals' step.
#include "jerk/ipm.hpp"

#include <algorithm>
#include <cmath>

namespace twolink::jerk::ipm {

namespace {

// Ipopt's filter line search constants (gamma_theta, gamma_phi, s_phi, s_theta,
// delta) and its Armijo factor eta_phi.
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kSPhi = 2.3, kSTheta = 1.1, kDelta = 1.0;
constexpr double kArmijo = 1e-4;
// Ipopt's bound on the bound duals against mu / gap (kappa_Sigma).
constexpr double kKappaSigma = 1e10;
// Relative slack of the safeguard's quick test by products: far above their
// rounding (a few ulps), so a z it passes lies strictly inside the clamp.
constexpr double kClampSlack = 1e-12;
// The filter's envelope: theta_max and theta_min relative to max(1, theta_0).
constexpr double kThetaMaxFactor = 1e4, kThetaMinFactor = 1e-4;
// The least step, as a fraction of the one the conditions below ask for.
constexpr double kAlphaMinFactor = 0.05;

}  // namespace

bool Ipm::line_search() {
  double alpha = step_to_boundary();
  if (!(alpha > 0.0)) return false;  // no step keeps the iterate inside its bounds
  const double theta = violation(ce_, ci_, s_);
  // Directional derivative of the barrier objective.
  double dphi = 0.0;
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) continue;
    double g = (q % 4 == 2 && q < 4 * n_) ? 1.0 : 0.0;
    if (xl_[q] > -kInf) g -= mu_gap_xl_[q];
    if (xu_[q] < kInf) g += mu_gap_xu_[q];
    dphi += g * dx_[q];
  }
  for (std::size_t r = 0; r < mi_; ++r) dphi += (-mu_gap_sl_[r] + mu_gap_su_[r]) * ds_[r];
  // The last accepted trial is this iterate: its barrier objective is known
  // unless the barrier parameter has changed since.
  const double phi0 = phi_known_ && phi_mu_ == mu_ ? phi_accepted_ : barrier(x_, s_, mu_);
  if (filter_reset_) {
    theta_max_ = kThetaMaxFactor * std::max(1.0, theta);
    theta_min_ = kThetaMinFactor * std::max(1.0, theta);
    filter_.clear();
    filter_reset_ = false;
  }
  const auto acceptable = [&](double th, double ph, double a, bool& f_type) {
    f_type = false;
    if (!std::isfinite(th) || !std::isfinite(ph) || th > theta_max_) return false;
    for (const auto& [ft, fp] : filter_)
      if (th >= ft && ph >= fp) return false;
    const bool switching =
        dphi < 0.0 && a * std::pow(-dphi, kSPhi) > kDelta * std::pow(theta, kSTheta);
    if (switching && theta <= theta_min_) {
      f_type = true;
      return ph <= phi0 + kArmijo * a * dphi;
    }
    return th <= (1.0 - kGammaTheta) * theta || ph <= phi0 - kGammaPhi * theta;
  };
  // The trial point x + a dx, s + a ds into xt_, st_: its violation and barrier
  // objective (infinite on or beyond a bound, so never accepted there).
  double theta_t = 0.0;
  const auto trial = [&](double a) {
    for (std::size_t q = 0; q < nx_; ++q) xt_[q] = x_[q] + a * dx_[q];
    for (std::size_t r = 0; r < mi_; ++r) st_[r] = s_[r] + a * ds_[r];
    constraints(xt_, cet_, cit_);
    theta_t = violation(cet_, cit_, st_);
    return barrier(xt_, st_, mu_);
  };
  const double alpha_min =
      kAlphaMinFactor *
      (dphi < 0.0 ? std::min({kGammaTheta, kGammaPhi * theta / -dphi,
                              kDelta * std::pow(theta, kSTheta) / std::pow(-dphi, kSPhi)})
                  : kGammaTheta);
  bool accepted = false, f_type = false;
  double phi = trial(alpha);
  if (acceptable(theta_t, phi, alpha, f_type)) {
    accepted = true;
  } else if (theta_t >= theta) {
    // One second-order correction (Ipopt's): c_soc = alpha c(x) + c(x + alpha d).
    sol_keep_ = sol_, dx_keep_ = dx_, ds_keep_ = ds_, dlam_keep_ = dlam_, dy_keep_ = dy_;
    for (std::size_t r = 0; r < 3 * n_; ++r) e2_[r] = alpha * ce_[r] + cet_[r];
    for (std::size_t r = 0; r < mi_; ++r) q2_[r] = alpha * qres_[r] + (cit_[r] - st_[r]);
    build_rhs(e2_, q2_, rhs2_);
    solve_kkt(rhs2_, sol_);
    direction(q2_);
    const double a2 = step_to_boundary();
    const double phi2 = a2 > 0.0 ? trial(a2) : kInf;
    if (a2 > 0.0 && acceptable(theta_t, phi2, alpha, f_type)) {
      accepted = true;
      alpha = a2;
      phi = phi2;
      ++soc_;
    } else {
      sol_.swap(sol_keep_), dx_.swap(dx_keep_), ds_.swap(ds_keep_), dlam_.swap(dlam_keep_),
          dy_.swap(dy_keep_);
    }
  }
  while (!accepted && alpha > alpha_min) {
    alpha *= 0.5;
    phi = trial(alpha);
    if (acceptable(theta_t, phi, alpha, f_type)) accepted = true;
  }
  if (!accepted) return false;
  if (!f_type) filter_.emplace_back((1.0 - kGammaTheta) * theta, phi0 - kGammaPhi * theta);
  // The trial point becomes the iterate: its barrier objective and constraints.
  phi_accepted_ = phi, phi_mu_ = mu_, phi_known_ = trial_constraints_ = true;
  update_bound_duals(alpha);
  return true;
}

void Ipm::update_bound_duals(double alpha) {
  // The duals' Newton step at the current iterate, then their own fraction to
  // the boundary (at zero).
  for (std::size_t q = 0; q < nx_; ++q) {
    dzl_[q] = dzu_[q] = 0.0;
    if (fixed_[q]) continue;
    if (xl_[q] > -kInf) dzl_[q] = mu_gap_xl_[q] - zl_[q] - z_gap_xl_[q] * dx_[q];
    if (xu_[q] < kInf) dzu_[q] = mu_gap_xu_[q] - zu_[q] + z_gap_xu_[q] * dx_[q];
  }
  for (std::size_t r = 0; r < mi_; ++r) {
    dzls_[r] = mu_gap_sl_[r] - zls_[r] - z_gap_sl_[r] * ds_[r];
    dzus_[r] = mu_gap_su_[r] - zus_[r] + z_gap_su_[r] * ds_[r];
  }
  double alpha_z = 1.0;
  const auto zstep = [&](const std::vector<double>& z, const std::vector<double>& dz) {
    for (std::size_t q = 0; q < z.size(); ++q)
      if (dz[q] < 0.0 && z[q] > 0.0) alpha_z = std::min(alpha_z, -tau_ * z[q] / dz[q]);
  };
  zstep(zl_, dzl_), zstep(zu_, dzu_), zstep(zls_, dzls_), zstep(zus_, dzus_);
  // The accepted trial point is the new iterate (strictly inside: its barrier is finite).
  x_.swap(xt_);
  s_.swap(st_);
  for (std::size_t r = 0; r < mi_; ++r) y_[r] += alpha * dy_[r];
  for (std::size_t r = 0; r < 3 * n_; ++r) lam_[r] += alpha * dlam_[r];
  // The duals stay within a factor kKappaSigma of mu / gap (Ipopt's safeguard).
  // The quotients are formed only where a product says z is within a few ulps of
  // a bound of the clamp or beyond it (rarely): elsewhere z is returned as it is.
  const auto safeguard = [&](double z, double gap) {
    const double zg = z * gap;
    if (zg * kKappaSigma > mu_ * (1.0 + kClampSlack) &&
        zg < kKappaSigma * mu_ * (1.0 - kClampSlack))
      return z;
    return std::clamp(z, mu_ / (kKappaSigma * gap), kKappaSigma * mu_ / gap);
  };
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) continue;
    if (xl_[q] > -kInf) zl_[q] = safeguard(zl_[q] + alpha_z * dzl_[q], x_[q] - xl_[q]);
    if (xu_[q] < kInf) zu_[q] = safeguard(zu_[q] + alpha_z * dzu_[q], xu_[q] - x_[q]);
  }
  for (std::size_t r = 0; r < mi_; ++r) {
    zls_[r] = safeguard(zls_[r] + alpha_z * dzls_[r], s_[r] - gl_[r]);
    zus_[r] = safeguard(zus_[r] + alpha_z * dzus_[r], gu_[r] - s_[r]);
  }
}

}  // namespace twolink::jerk::ipm
