// The interior point's view of the transcription (ipm.cpp): unknowns, bounds and
// scaling, the constraint residuals, gradients and Jacobian products, the condensed
// Newton matrix and the merit terms.
#include "jerk/ipm.hpp"

#include <algorithm>
#include <cmath>

namespace twolink::jerk::ipm {

void Ipm::setup(const Problem& problem, const Grid& grid, const Tightening& tight,
                double time_scale) {
  n_ = grid.stages();
  torque_ = problem.limits.torque.has_value();
  length_ = grid.nodes.back().s - grid.nodes.front().s;
  time_ = time_scale;
  path_.assign(grid, length_, time_);
  const double L = length_, T = time_;
  step_.resize(n_);
  for (std::size_t k = 0; k < n_; ++k) step_[k] = grid.step(k) / L;
  nr_ = torque_ ? 4 : 2;
  nx_ = 4 * n_ + 2;
  mi_ = 4 * n_ + nr_ * (n_ - 1);
  xl_.assign(nx_, -kInf);
  xu_.assign(nx_, kInf);
  fixed_.assign(nx_, 0);
  const double speed = T / L;
  for (std::size_t i = 0; i <= n_; ++i) {
    if (i == 0 || i == n_) {
      fixed_[idx(i, 0)] = fixed_[idx(i, 1)] = 1;
      xl_[idx(i, 0)] = xu_[idx(i, 0)] = xl_[idx(i, 1)] = xu_[idx(i, 1)] = 0.0;
    } else {
      xl_[idx(i, 0)] = 0.0;
      const double cap = grid.nodes[i].cap * tight.cap[i] * speed;
      if (std::isfinite(cap)) xu_[idx(i, 0)] = cap;
      // A cap of 0 (the bound stops the tip there) leaves no interior: sdot is fixed.
      if (!(xu_[idx(i, 0)] > 0.0)) fixed_[idx(i, 0)] = 1, xu_[idx(i, 0)] = 0.0;
    }
    if (i < n_) xl_[idx(i, 2)] = 0.0;
  }
  gl_.resize(mi_);
  gu_.resize(mi_);
  const Vec2 acc = problem.limits.acceleration * (T * T), jerk = problem.jerk * (T * T * T);
  for (std::size_t k = 0; k < n_; ++k)
    for (int j = 0; j < 2; ++j) {
      const double jl = jerk[j] * tight.jerk[k][j];
      for (int e : {0, 2}) gl_[4 * k + e + j] = -jl, gu_[4 * k + e + j] = jl;
    }
  for (std::size_t i = 1; i < n_; ++i)
    for (int j = 0; j < 2; ++j) {
      const std::size_t r = node_row(i);
      const double al = acc[j] * tight.acceleration[i][j];
      gl_[r + j] = -al, gu_[r + j] = al;
      if (torque_) {
        const double tl = (*problem.limits.torque)[j] * tight.torque[i][j];
        gl_[r + 2 + j] = -tl - grid.nodes[i].g[j];
        gu_[r + 2 + j] = tl - grid.nodes[i].g[j];
      }
    }
  sys_.resize(n_ + 1);
  used_.assign((n_ + 1) * kB, 0);
  identity_.clear();
  for (std::size_t q = 0; q < nx_; ++q) {
    const std::size_t P = posx(q / 4, static_cast<int>(q % 4));
    used_[P] = 1;
    if (fixed_[q])
      identity_.push_back(P);
    else
      sys_.reg_w[P] = 1.0;
  }
  for (std::size_t k = 0; k < n_; ++k)
    for (int r = 0; r < 3; ++r) used_[posl(k, r)] = 1, sys_.reg_c[posl(k, r)] = 1.0;
  for (std::size_t P = 0; P < used_.size(); ++P)
    if (!used_[P]) identity_.push_back(P);
  // The iteration's arrays at their sizes (kept between solves).
  const std::size_t nk = (n_ + 1) * kB;
  for (auto* v : {&sigma_x_, &rx_, &dx_, &dzl_, &dzu_, &xt_, &mu_gap_xl_, &mu_gap_xu_, &z_gap_xl_,
                  &z_gap_xu_})
    v->resize(nx_);
  for (auto* v : {&sigma_s_, &rs_, &qres_, &w_, &ds_, &dy_, &dzls_, &dzus_, &st_, &q2_, &mu_gap_sl_,
                  &mu_gap_su_, &z_gap_sl_, &z_gap_su_})
    v->resize(mi_);
  for (auto* v : {&rhs_, &sol_, &res_, &rhs2_}) v->resize(nk);
  dlam_.resize(3 * n_);
  e2_.resize(3 * n_);
  zero_lam_.assign(3 * n_, 0.0);
  filter_.reserve(kMaxIterations + 1);  // one entry per iteration at most
}

void Ipm::constraints(const std::vector<double>& x, std::vector<double>& ce,
                      std::vector<double>& ci) const {
  ce.resize(3 * n_);
  ci.resize(mi_);
  for (std::size_t k = 0; k < n_; ++k) {
    const double sd = x[idx(k, 0)], u = x[idx(k, 1)], h = x[idx(k, 2)], v = x[idx(k, 3)];
    const double sd1 = x[idx(k + 1, 0)], u1 = x[idx(k + 1, 1)];
    ce[3 * k] = ((v * h / 6.0 + 0.5 * u) * h + sd) * h - step_[k];
    ce[3 * k + 1] = (0.5 * v * h + u) * h + sd - sd1;
    ce[3 * k + 2] = u + v * h - u1;
    for (int j = 0; j < 2; ++j) {
      ci[4 * k + j] =
          path_.d1[k][j] * v + 3.0 * path_.d2[k][j] * sd * u + path_.d3[k][j] * sd * sd * sd;
      ci[4 * k + 2 + j] = path_.d1[k + 1][j] * v + 3.0 * path_.d2[k + 1][j] * sd1 * u1 +
                          path_.d3[k][j] * sd1 * sd1 * sd1;
    }
  }
  for (std::size_t i = 1; i < n_; ++i) {
    const double sd = x[idx(i, 0)], u = x[idx(i, 1)];
    const std::size_t r = node_row(i);
    for (int j = 0; j < 2; ++j) {
      ci[r + j] = path_.d1[i][j] * u + path_.d2[i][j] * sd * sd;
      if (torque_) ci[r + 2 + j] = path_.A[i][j] * u + path_.B[i][j] * sd * sd;
    }
  }
}

void Ipm::gradient(const std::vector<double>& x, const std::vector<double>& lam,
                   const std::vector<double>& y, std::vector<double>& gx) const {
  gx.assign(nx_, 0.0);
  for (std::size_t k = 0; k < n_; ++k) {
    const double sd = x[idx(k, 0)], u = x[idx(k, 1)], h = x[idx(k, 2)], v = x[idx(k, 3)];
    const double sd1 = x[idx(k + 1, 0)], u1 = x[idx(k + 1, 1)];
    const double l0 = lam[3 * k], l1 = lam[3 * k + 1], l2 = lam[3 * k + 2];
    double* g = gx.data() + 4 * k;
    g[2] += 1.0;
    g[0] += l0 * h + l1;
    g[1] += l0 * 0.5 * h * h + l1 * h + l2;
    g[2] += l0 * (sd + u * h + 0.5 * v * h * h) + l1 * (u + v * h) + l2 * v;
    g[3] += l0 * h * h * h / 6.0 + l1 * 0.5 * h * h + l2 * h;
    g[4] -= l1;
    g[5] -= l2;
    for (int j = 0; j < 2; ++j) {
      const double ys = y[4 * k + j], ye = y[4 * k + 2 + j];
      const double d2 = path_.d2[k][j], d3 = path_.d3[k][j], e2 = path_.d2[k + 1][j];
      g[0] += ys * (3.0 * d2 * u + 3.0 * d3 * sd * sd);
      g[1] += ys * 3.0 * d2 * sd;
      g[3] += ys * path_.d1[k][j] + ye * path_.d1[k + 1][j];
      g[4] += ye * (3.0 * e2 * u1 + 3.0 * d3 * sd1 * sd1);
      g[5] += ye * 3.0 * e2 * sd1;
    }
  }
  for (std::size_t i = 1; i < n_; ++i) {
    const double sd = x[idx(i, 0)];
    const std::size_t r = node_row(i);
    double* g = gx.data() + 4 * i;
    for (int j = 0; j < 2; ++j) {
      g[0] += y[r + j] * 2.0 * path_.d2[i][j] * sd;
      g[1] += y[r + j] * path_.d1[i][j];
      if (torque_) {
        g[0] += y[r + 2 + j] * 2.0 * path_.B[i][j] * sd;
        g[1] += y[r + 2 + j] * path_.A[i][j];
      }
    }
  }
  for (std::size_t q = 0; q < nx_; ++q)
    if (fixed_[q]) gx[q] = 0.0;
}

void Ipm::jac_i(const std::vector<double>& x, const std::vector<double>& dx,
                std::vector<double>& out) const {
  out.resize(mi_);
  for (std::size_t k = 0; k < n_; ++k) {
    const double sd = x[idx(k, 0)], u = x[idx(k, 1)], sd1 = x[idx(k + 1, 0)], u1 = x[idx(k + 1, 1)];
    const double* d = dx.data() + 4 * k;
    for (int j = 0; j < 2; ++j) {
      const double d2 = path_.d2[k][j], d3 = path_.d3[k][j], e2 = path_.d2[k + 1][j];
      out[4 * k + j] =
          (3.0 * d2 * u + 3.0 * d3 * sd * sd) * d[0] + 3.0 * d2 * sd * d[1] + path_.d1[k][j] * d[3];
      out[4 * k + 2 + j] = (3.0 * e2 * u1 + 3.0 * d3 * sd1 * sd1) * d[4] + 3.0 * e2 * sd1 * d[5] +
                           path_.d1[k + 1][j] * d[3];
    }
  }
  for (std::size_t i = 1; i < n_; ++i) {
    const double sd = x[idx(i, 0)];
    const std::size_t r = node_row(i);
    const double* d = dx.data() + 4 * i;
    for (int j = 0; j < 2; ++j) {
      out[r + j] = 2.0 * path_.d2[i][j] * sd * d[0] + path_.d1[i][j] * d[1];
      if (torque_) out[r + 2 + j] = 2.0 * path_.B[i][j] * sd * d[0] + path_.A[i][j] * d[1];
    }
  }
}

void Ipm::assemble(const std::vector<double>& x, const std::vector<double>& lam,
                   const std::vector<double>& y, const std::vector<double>& sigma_x,
                   const std::vector<double>& sigma_s) {
  sys_.clear();
  // posx() and posl() as (block, place): X and L: the places are constants here.
  using Pos = BlockSystem::Pos;
  const auto X = [](std::size_t i, int w) { return Pos{i, 2 + w}; };
  const auto L = [](std::size_t k, int r) { return r == 0 ? Pos{k, 6} : Pos{k + 1, r - 1}; };
  for (std::size_t k = 0; k < n_; ++k) {
    const double sd = x[idx(k, 0)], u = x[idx(k, 1)], h = x[idx(k, 2)], v = x[idx(k, 3)];
    const double sd1 = x[idx(k + 1, 0)], u1 = x[idx(k + 1, 1)];
    const double l0 = lam[3 * k], l1 = lam[3 * k + 1], l2 = lam[3 * k + 2];
    // Hessian of the dynamics rows.
    sys_.add(X(k, 2), X(k, 0), l0);
    sys_.add(X(k, 2), X(k, 1), l0 * h + l1);
    sys_.add(X(k, 2), X(k, 2), l0 * (u + v * h) + l1 * v);
    sys_.add(X(k, 3), X(k, 2), l0 * 0.5 * h * h + l1 * h + l2);
    // Jacobian of the dynamics rows.
    const double je[3][4] = {{h, 0.5 * h * h, sd + u * h + 0.5 * v * h * h, h * h * h / 6.0},
                             {1.0, h, u + v * h, 0.5 * h * h},
                             {0.0, 1.0, v, h}};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        if (je[r][c] != 0.0) sys_.add(L(k, r), X(k, c), je[r][c]);
    sys_.add(L(k, 1), X(k + 1, 0), -1.0);
    sys_.add(L(k, 2), X(k + 1, 1), -1.0);
    // Jerk rows: Hessian and the condensed J^T Sigma J.
    for (int j = 0; j < 2; ++j) {
      const double ys = y[4 * k + j], ye = y[4 * k + 2 + j];
      const double d2 = path_.d2[k][j], d3 = path_.d3[k][j], e2 = path_.d2[k + 1][j];
      sys_.add(X(k, 0), X(k, 0), ys * 6.0 * d3 * sd);
      sys_.add(X(k, 1), X(k, 0), ys * 3.0 * d2);
      sys_.add(X(k + 1, 0), X(k + 1, 0), ye * 6.0 * d3 * sd1);
      sys_.add(X(k + 1, 1), X(k + 1, 0), ye * 3.0 * e2);
      const Pos ps[3] = {X(k, 0), X(k, 1), X(k, 3)};
      const double a[3] = {3.0 * d2 * u + 3.0 * d3 * sd * sd, 3.0 * d2 * sd, path_.d1[k][j]};
      const Pos pe[3] = {X(k + 1, 0), X(k + 1, 1), X(k, 3)};
      const double b[3] = {3.0 * e2 * u1 + 3.0 * d3 * sd1 * sd1, 3.0 * e2 * sd1,
                           path_.d1[k + 1][j]};
      const double ss = sigma_s[4 * k + j], se = sigma_s[4 * k + 2 + j];
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q <= p; ++q) {
          sys_.add(ps[p], ps[q], ss * a[p] * a[q]);
          sys_.add(pe[p], pe[q], se * b[p] * b[q]);
        }
    }
  }
  for (std::size_t i = 1; i < n_; ++i) {
    const double sd = x[idx(i, 0)];
    const std::size_t r = node_row(i);
    const Pos ps[2] = {X(i, 0), X(i, 1)};
    for (int j = 0; j < 2; ++j) {
      sys_.add(ps[0], ps[0], y[r + j] * 2.0 * path_.d2[i][j]);
      const double a[2] = {2.0 * path_.d2[i][j] * sd, path_.d1[i][j]};
      const double w = sigma_s[r + j];
      sys_.add(ps[0], ps[0], w * a[0] * a[0]);
      sys_.add(ps[1], ps[0], w * a[1] * a[0]);
      sys_.add(ps[1], ps[1], w * a[1] * a[1]);
      if (torque_) {
        sys_.add(ps[0], ps[0], y[r + 2 + j] * 2.0 * path_.B[i][j]);
        const double c[2] = {2.0 * path_.B[i][j] * sd, path_.A[i][j]};
        const double wt = sigma_s[r + 2 + j];
        sys_.add(ps[0], ps[0], wt * c[0] * c[0]);
        sys_.add(ps[1], ps[0], wt * c[1] * c[0]);
        sys_.add(ps[1], ps[1], wt * c[1] * c[1]);
      }
    }
  }
  for (std::size_t q = 0; q < nx_; ++q)
    sys_.add(X(q / 4, static_cast<int>(q % 4)), X(q / 4, static_cast<int>(q % 4)), sigma_x[q]);
  for (std::size_t P : identity_) sys_.identity(P);
}

double Ipm::barrier(const std::vector<double>& x, const std::vector<double>& s, double mu) const {
  double f = 0.0;
  for (std::size_t k = 0; k < n_; ++k) f += x[idx(k, 2)];
  double b = 0.0;
  for (std::size_t q = 0; q < nx_; ++q) {
    if (fixed_[q]) continue;
    if (xl_[q] > -kInf) b -= std::log(x[q] - xl_[q]);
    if (xu_[q] < kInf) b -= std::log(xu_[q] - x[q]);
  }
  for (std::size_t r = 0; r < mi_; ++r) b -= std::log(s[r] - gl_[r]) + std::log(gu_[r] - s[r]);
  return f + mu * b;
}

double Ipm::violation(const std::vector<double>& ce, const std::vector<double>& ci,
                      const std::vector<double>& s) const {
  double v = 0.0;
  for (double c : ce) v += std::abs(c);
  for (std::size_t r = 0; r < mi_; ++r) v += std::abs(ci[r] - s[r]);
  return v;
}

}  // namespace twolink::jerk::ipm
