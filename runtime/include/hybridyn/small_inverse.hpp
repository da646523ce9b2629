// The inverse of a small matrix of fixed size N (the loops of a robot close
// through at most a few constraints: the 3PRS-RRP's J_p is 6 x 6), by
// Gauss-Jordan elimination with partial pivoting, in place.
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
//
// In place (Numerical Recipes' gaussj, with row rather than full pivoting):
// once column k has been eliminated it holds no information, so it stores
// the column of the inverse that [A | I] would carry in its right half (that
// column is the unit vector e_k until step k, so the values are those of the
// [A | I] form, bit for bit, up to the sign of zeros). N^3 multiply-adds
// instead of about 1.6 N^3, and the row swaps of the pivoting become a
// permutation of X's columns, applied when X is written. The loops are
// unrolled and the pivot's choice is written without branches (g++ 12 still
// compiles most of its comparisons to jumps). Benchmark SmallInverse6, on
// random matrices whose pivots change from call to call, measures it.
// On arrays: A[i][j] is entry (i, j). False, and X all NaN, for a matrix
// that is singular to working precision (a zero or non-finite pivot, or a
// non-finite inverse).
template <int N>
bool small_inverse_rows(const double (&A)[N][N], double (&X)[N][N]) {
  static_assert(N >= 1 && N <= 16, "small_inverse is for small fixed sizes");
  double a[N][N];    // the rows of A, becoming those of (P A)^-1 in the order row[]
  double* row[N];    // row[k]: the row of a now in position k (an exchange swaps two pointers)
  int row_of[N];     // row_of[k]: the row of A now in position k
  const auto fail = [&] {
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) X[i][j] = std::numeric_limits<double>::quiet_NaN();
    return false;
  };
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    row_of[i] = i;
    row[i] = a[i];
#pragma GCC unroll 16
    for (int j = 0; j < N; ++j) a[i][j] = A[i][j];
  }
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {
    int p = k;
    double best = std::fabs(row[k][k]);
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      const double v = std::fabs(row[i][k]);
      const bool larger = v > best;
      p = larger ? i : p;
      best = larger ? v : best;
    }
    if (!(best > 0) || !std::isfinite(best)) return fail();
    std::swap(row[p], row[k]);
    std::swap(row_of[p], row_of[k]);
    double* __restrict pivot = row[k];
    const double inv = 1.0 / pivot[k];
    pivot[k] = 1.0;  // column k now holds the inverse's column: e_k before this step
#pragma GCC unroll 16
    for (int j = 0; j < N; ++j) pivot[j] *= inv;
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      if (i == k) continue;
      double* __restrict r = row[i];
      const double f = r[k];
      r[k] = 0.0;
#pragma GCC unroll 16
      for (int j = 0; j < N; ++j) r[j] -= f * pivot[j];
    }
  }
  // A^-1 = (P A)^-1 P: column k of (P A)^-1 is column row_of[k] of A^-1.
  bool finite = true;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < N; ++k) {
      X[i][row_of[k]] = row[i][k];
      finite = finite && std::isfinite(row[i][k]);
    }
  return finite || fail();
}

// The same on Eigen matrices.
template <int N>
bool small_inverse(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& X) {
  double a[N][N], x[N][N];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) a[i][j] = A(i, j);
  const bool regular = small_inverse_rows<N>(a, x);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) X(i, j) = x[i][j];
  return regular;
}

}  // namespace hybridyn
