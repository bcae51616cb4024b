// Internal to the dedicated interior point (ipm.hpp): the block LDL^T of the 7x7
// stage blocks and the block tridiagonal Newton system (see ipm.cpp for the method).
#pragma once

#include "jerk/detail.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace twolink::jerk::ipm {

constexpr int kB = 7;  // block size: sdot, sddot, h, v, 3 multipliers
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- LDL^T with Bunch-Kaufman pivoting of one symmetric 7x7 block ---------
// Only the lower triangle is read and written (LAPACK's dsytf2, lower variant).
struct BlockLdl {
  double a[kB][kB];  // lower triangle: input, then L below the diagonal and D
  int perm[kB];
  int size[kB];  // pivot size at its first index, 0 at the second of a 2x2

  double& low(int i, int j) { return i >= j ? a[i][j] : a[j][i]; }

  // Pivots of magnitude <= tiny count as zero. Adds the signs of D to pos/neg/zero.
  void factor(double tiny, int& pos, int& neg, int& zero);

  // X := A^-1 X for m right-hand sides stored with stride kB (zero pivots give zeros).
  template <int m>
  void solve_many(double* x) const {
    double z[m][kB];
    for (int c = 0; c < m; ++c)
      for (int p = 0; p < kB; ++p) z[c][p] = x[c * kB + perm[p]];
    for (int k = 0; k < kB;) {
      const int p = size[k];
      for (int i = k + p; i < kB; ++i)
        for (int q = k; q < k + p; ++q) {
          const double l = a[i][q];
          for (int c = 0; c < m; ++c) z[c][i] -= l * z[c][q];
        }
      k += p;
    }
    for (int k = 0; k < kB;) {
      if (size[k] == 1) {
        const double inv = a[k][k] != 0.0 ? 1.0 / a[k][k] : 0.0;
        for (int c = 0; c < m; ++c) z[c][k] *= inv;
        ++k;
      } else {
        const double d11 = a[k][k], d21 = a[k + 1][k], d22 = a[k + 1][k + 1];
        const double det = d11 * d22 - d21 * d21;
        for (int c = 0; c < m; ++c) {
          const double z1 = z[c][k], z2 = z[c][k + 1];
          z[c][k] = (d22 * z1 - d21 * z2) / det;
          z[c][k + 1] = (d11 * z2 - d21 * z1) / det;
        }
        k += 2;
      }
    }
    for (int k = kB - 1; k >= 0; --k) {
      if (size[k] == 0) continue;
      const int p = size[k];
      for (int q = k; q < k + p; ++q)
        for (int i = k + p; i < kB; ++i) {
          const double l = a[i][q];
          for (int c = 0; c < m; ++c) z[c][q] -= l * z[c][i];
        }
    }
    for (int c = 0; c < m; ++c)
      for (int p = 0; p < kB; ++p) x[c * kB + perm[p]] = z[c][p];
  }
  void solve(double* x) const { solve_many<1>(x); }
};

// ---- the block tridiagonal system: blocks D_k (7x7), couplings E_k (Cx7) -----
// E_k: the first kC rows of block k+1 against block k, nonzero only in the
// columns [kE0, kE1) of block k (sdot_k, sddot_k, h_k, v_k: the stage's unknowns
// are all that its dynamics and jerk rows share with the next block); the
// products skip the other columns, add() refuses them.
constexpr int kC = 4;
constexpr int kE0 = 2, kE1 = 6;
struct BlockSystem {
  std::vector<std::array<double, std::size_t{kB} * kB>> D;
  std::vector<std::array<double, std::size_t{kC} * kB>> E;
  std::vector<BlockLdl> F;
  std::vector<std::array<double, std::size_t{kC} * kB>>
      G;                             // S_k^-1 E_k^T, column-major (kC columns)
  std::vector<double> reg_w, reg_c;  // 1 where a regularisation applies (unknowns / multipliers)

  void resize(std::size_t blocks) {
    D.resize(blocks);
    E.resize(blocks);
    F.resize(blocks);
    G.resize(blocks);
    reg_w.assign(blocks * kB, 0.0);
    reg_c.assign(blocks * kB, 0.0);
  }
  // The blocks are contiguous: one fill each for D and E (a fill per block ran
  // as a string store per block, whose start-up cost more than the stores).
  void clear() {
    static_assert(
        sizeof(D[0]) == sizeof(double) * kB * kB && sizeof(E[0]) == sizeof(double) * kC * kB,
        "blocks without padding");
    if (D.empty()) return;
    std::fill_n(D.front().data(), D.size() * D.front().size(), 0.0);
    std::fill_n(E.front().data(), E.size() * E.front().size(), 0.0);
  }
  // A position as (block, place in the block).
  struct Pos {
    std::size_t block;
    int at;
  };
  // Symmetric entry between global positions P and Q (added once for P == Q).
  void add(std::size_t P, std::size_t Q, double w) {
    add(Pos{P / kB, static_cast<int>(P % kB)}, Pos{Q / kB, static_cast<int>(Q % kB)}, w);
  }
  // The same with the blocks and places known (no division by kB).
  void add(Pos P, Pos Q, double w) {
    std::size_t bp = P.block, bq = Q.block;
    int p = P.at, q = Q.at;
    if (bp == bq) {
      D[bp][p * kB + q] += w;
      if (p != q) D[bp][q * kB + p] += w;
      return;
    }
    if (bp > bq) std::swap(bp, bq), std::swap(p, q);
    assert(bq == bp + 1 && q < kC && p >= kE0 && p < kE1);  // the coupling's pattern
    E[bp][q * kB + p] += w;
  }
  // Position P becomes an identity row and column.
  void identity(std::size_t P) {
    const std::size_t b = P / kB;
    const int p = static_cast<int>(P % kB);
    for (int j = 0; j < kB; ++j) D[b][p * kB + j] = D[b][j * kB + p] = 0.0;
    D[b][p * kB + p] = 1.0;
    if (b > 0 && p < kC)
      for (int q = 0; q < kB; ++q) E[b - 1][p * kB + q] = 0.0;
    if (b + 1 < D.size())
      for (int r = 0; r < kC; ++r) E[b][r * kB + p] = 0.0;
  }

  bool factor(double tiny, int expected_neg, double delta_w, double delta_c, int& neg_out);

  // x := K^-1 x, x laid out block after block.
  void solve(double* x) const;

  // y = K x with the regularisation.
  void multiply(const double* x, double* y, double delta_w, double delta_c) const;
};

}  // namespace twolink::jerk::ipm
