// The block LDL^T (Bunch-Kaufman inside each 7x7 block) and the block tridiagonal
// Newton system of the interior point (ipm.cpp).
#include "jerk/ipm_blocks.hpp"

#include <algorithm>
#include <cmath>

namespace twolink::jerk::ipm {

void BlockLdl::factor(double tiny, int& pos, int& neg, int& zero) {
  constexpr double alpha = 0.6403882032022076;  // (1 + sqrt(17)) / 8
  for (int p = 0; p < kB; ++p) perm[p] = p;
  int k = 0;
  while (k < kB) {
    const double akk = std::abs(a[k][k]);
    int r = k;
    double colmax = 0.0;
    for (int i = k + 1; i < kB; ++i)
      if (std::abs(a[i][k]) > colmax) colmax = std::abs(a[i][k]), r = i;
    if (std::max(akk, colmax) <= tiny) {
      ++zero;
      size[k] = 1;
      a[k][k] = 0.0;
      for (int i = k + 1; i < kB; ++i) a[i][k] = 0.0;
      ++k;
      continue;
    }
    int p = 1, kp = k;
    if (akk < alpha * colmax) {
      double rowmax = 0.0;
      for (int j = k; j < r; ++j) rowmax = std::max(rowmax, std::abs(a[r][j]));
      for (int j = r + 1; j < kB; ++j) rowmax = std::max(rowmax, std::abs(a[j][r]));
      if (akk * rowmax >= alpha * colmax * colmax) {
      } else if (std::abs(a[r][r]) >= alpha * rowmax) {
        kp = r;
      } else {
        p = 2;
        kp = r;
      }
    }
    const int kk = k + p - 1;
    if (kp != kk) {  // symmetric swap of kk < kp in lower storage
      for (int j = 0; j < kk; ++j) std::swap(a[kk][j], a[kp][j]);
      for (int j = kk + 1; j < kp; ++j) std::swap(a[j][kk], a[kp][j]);
      for (int j = kp + 1; j < kB; ++j) std::swap(a[j][kk], a[j][kp]);
      std::swap(a[kk][kk], a[kp][kp]);
      std::swap(perm[kk], perm[kp]);
    }
    if (p == 1) {
      const double d = a[k][k];
      if (std::abs(d) <= tiny)
        ++zero;
      else
        (d > 0.0 ? pos : neg) += 1;
      size[k] = 1;
      double c[kB], l[kB];
      const double inv = 1.0 / d;
      for (int i = k + 1; i < kB; ++i) c[i] = a[i][k], l[i] = c[i] * inv;
      for (int i = k + 1; i < kB; ++i)
        for (int j = k + 1; j <= i; ++j) a[i][j] -= l[i] * c[j];
      for (int i = k + 1; i < kB; ++i) a[i][k] = l[i];
    } else {
      const double d11 = a[k][k], d21 = a[k + 1][k], d22 = a[k + 1][k + 1];
      const double det = d11 * d22 - d21 * d21;
      if (det < 0.0)
        ++pos, ++neg;
      else if (det == 0.0)
        ++zero, (d11 + d22 > 0.0 ? pos : neg) += 1;
      else
        (d11 > 0.0 ? pos : neg) += 2;
      size[k] = 2;
      size[k + 1] = 0;
      double c1[kB], c2[kB], l1[kB], l2[kB];
      for (int i = k + 2; i < kB; ++i) {
        c1[i] = a[i][k];
        c2[i] = a[i][k + 1];
        l1[i] = (c1[i] * d22 - c2[i] * d21) / det;
        l2[i] = (c2[i] * d11 - c1[i] * d21) / det;
      }
      for (int i = k + 2; i < kB; ++i)
        for (int j = k + 2; j <= i; ++j) a[i][j] -= l1[i] * c1[j] + l2[i] * c2[j];
      for (int i = k + 2; i < kB; ++i) a[i][k] = l1[i], a[i][k + 1] = l2[i];
    }
    k += p;
  }
}

bool BlockSystem::factor(double tiny, int expected_neg, double delta_w, double delta_c,
                         int& neg_out) {
  int pos = 0, neg = 0, zero = 0;
  double U[kC][kC] = {};
  const std::size_t nb = D.size();
  for (std::size_t k = 0; k < nb; ++k) {
    BlockLdl& f = F[k];
    for (int i = 0; i < kB; ++i)
      for (int j = 0; j <= i; ++j) f.a[i][j] = D[k][i * kB + j];
    for (int i = 0; i < kB; ++i)
      f.a[i][i] += reg_w[k * kB + i] * delta_w - reg_c[k * kB + i] * delta_c;
    for (int i = 0; i < kC; ++i)
      for (int j = 0; j <= i; ++j) f.a[i][j] -= U[i][j];
    f.factor(tiny, pos, neg, zero);
    if (zero > 0 || neg > expected_neg) {
      neg_out = neg;
      return false;
    }
    if (k + 1 < nb) {
      auto& g = G[k];
      g = E[k];
      f.solve_many<kC>(g.data());
      // The lower triangle of U = E_k G_k is all the next block reads.
      for (int i = 0; i < kC; ++i)
        for (int j = 0; j <= i; ++j) {
          double s = 0.0;
          for (int q = kE0; q < kE1; ++q) s += E[k][i * kB + q] * g[j * kB + q];
          U[i][j] = s;
        }
    }
  }
  neg_out = neg;
  return neg == expected_neg && zero == 0;
}

void BlockSystem::solve(double* x) const {
  const std::size_t nb = D.size();
  for (std::size_t k = 0; k < nb; ++k) {
    double* xk = x + k * kB;
    F[k].solve(xk);
    if (k + 1 < nb) {
      double* xn = x + (k + 1) * kB;
      for (int i = 0; i < kC; ++i) {
        double s = 0.0;
        for (int q = kE0; q < kE1; ++q) s += E[k][i * kB + q] * xk[q];
        xn[i] -= s;
      }
    }
  }
  for (std::size_t k = nb - 1; k-- > 0;) {
    double* xk = x + k * kB;
    const double* xn = x + (k + 1) * kB;
    for (int q = 0; q < kB; ++q) {
      double s = 0.0;
      for (int c = 0; c < kC; ++c) s += G[k][c * kB + q] * xn[c];
      xk[q] -= s;
    }
  }
}

void BlockSystem::multiply(const double* x, double* y, double delta_w, double delta_c) const {
  const std::size_t nb = D.size();
  for (std::size_t k = 0; k < nb; ++k) {
    const double* xk = x + k * kB;
    double* yk = y + k * kB;
    for (int i = 0; i < kB; ++i) {
      double s = 0.0;
      for (int j = 0; j < kB; ++j) s += D[k][i * kB + j] * xk[j];
      s += (reg_w[k * kB + i] * delta_w - reg_c[k * kB + i] * delta_c) * xk[i];
      yk[i] = s;
    }
    if (k > 0) {
      const double* xp = x + (k - 1) * kB;
      for (int i = 0; i < kC; ++i) {
        double s = 0.0;
        for (int q = kE0; q < kE1; ++q) s += E[k - 1][i * kB + q] * xp[q];
        yk[i] += s;
      }
    }
    if (k + 1 < nb) {
      const double* xn = x + (k + 1) * kB;
      for (int q = kE0; q < kE1; ++q) {
        double s = 0.0;
        for (int c = 0; c < kC; ++c) s += E[k][c * kB + q] * xn[c];
        yk[q] += s;
      }
    }
  }
}

}  // namespace twolink::jerk::ipm
