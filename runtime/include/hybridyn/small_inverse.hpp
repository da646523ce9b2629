// The inverse of a small matrix of fixed size N (the loops of a robot close
// through at most a few constraints: the 3PRS-RRP's J_p is 6 x 6), by
// Gauss-Jordan elimination with partial pivoting on [A | I].
//
// Why an explicit inverse for these: the solve that uses it (inverse dynamics'
// J_p^T lambda = tau_p) needs the 1-norm condition number as well as the
// solution and a refinement step. With X = A^-1, kappa_1 = |A|_1 |X|_1 is exact
// rather than estimated, and the solution and its correction are two
// matrix-vector products; with an LU they are seven dependent triangular
// solves (two for the solution, five for Hager's estimate), whose latency
// cost more than the whole elimination here. The loops have compile-time
// bounds, so the compiler unrolls and vectorizes them across each row.
//
// Accuracy: the computed X satisfies |X A - I| <= c N u |X| |L| |U| with L U
// the factors partial pivoting would give (Higham, Accuracy and Stability of
// Numerical Algorithms, section 14.4): the order of solving with that LU,
// |A| up to the growth factor. The caller's refinement step with an
// extended-precision residual takes the solution's error to rounding level
// for the conditions it accepts (tests Conditioning.SmallInverse* and the
// efforts against extended precision in
// Dynamics.ForwardDynamicsIsAccurateAgainstAnExtendedPrecisionSolve).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>

namespace hybridyn {

// X = A^-1. False (and X all NaN) when a pivot is zero or not finite: A is
// singular to working precision, or holds a NaN or an infinity.
template <int N>
bool small_inverse(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& X) {
  static_assert(N >= 1 && N <= 16, "small_inverse is for small fixed sizes");
  // On [A | I] rather than in place: the in-place form (N^3 instead of 2 N^3
  // multiply-adds) must permute the columns back at the end and measured
  // twice as slow at N = 6.
  double a[N][2 * N];  // the rows of [A | I]
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      a[i][j] = A(i, j);
      a[i][N + j] = i == j ? 1.0 : 0.0;
    }
  for (int k = 0; k < N; ++k) {
    int p = k;
    double best = std::fabs(a[k][k]);
    for (int i = k + 1; i < N; ++i)
      if (std::fabs(a[i][k]) > best) best = std::fabs(a[i][k]), p = i;
    if (!(best > 0) || !std::isfinite(best)) {
      X.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    if (p != k)
      for (int j = 0; j < 2 * N; ++j) std::swap(a[p][j], a[k][j]);
    // Columns before k are unit columns already: row k is zero there.
    const double inv = 1.0 / a[k][k];
    for (int j = k; j < 2 * N; ++j) a[k][j] *= inv;
    for (int i = 0; i < N; ++i) {
      if (i == k) continue;
      const double f = a[i][k];
      for (int j = k; j < 2 * N; ++j) a[i][j] -= f * a[k][j];
    }
  }
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) X(i, j) = a[i][N + j];
  if (X.allFinite()) return true;
  X.setConstant(std::numeric_limits<double>::quiet_NaN());
  return false;
}

}  // namespace hybridyn
