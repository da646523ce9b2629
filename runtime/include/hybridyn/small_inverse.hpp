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
namespace small_inverse_detail {
// Two adjacent entries of a row: the elimination's updates written on these
// (GCC's vector extension, one SSE2 register) run two columns per operation.
// g++ 12 leaves the same loops on doubles scalar: through the row pointers it
// cannot prove the rows apart.
typedef double Pair __attribute__((vector_size(2 * sizeof(double))));
}  // namespace small_inverse_detail

template <int N>
bool small_inverse_rows(const double (&A)[N][N], double (&X)[N][N]) {
  static_assert(N >= 1 && N <= 16, "small_inverse is for small fixed sizes");
  using Pair = small_inverse_detail::Pair;
  constexpr int W = (N + 1) / 2;  // Pairs per row; an odd N pads each row with a 0
  Pair a[N][W];     // the rows of A, becoming those of (P A)^-1 in the order row[]
  Pair* row[N];     // row[k]: the row of a now in position k (an exchange swaps two pointers)
  int row_of[N];    // row_of[k]: the row of A now in position k
  const auto at = [](const Pair* r, int j) { return r[j / 2][j % 2]; };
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
    for (int w = 0; w < W; ++w) a[i][w] = Pair{A[i][2 * w], 2 * w + 1 < N ? A[i][2 * w + 1] : 0.0};
  }
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {
    int p = k;
    double best = std::fabs(at(row[k], k));
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      const double v = std::fabs(at(row[i], k));
      const bool larger = v > best;
      p = larger ? i : p;
      best = larger ? v : best;
    }
    if (!(best > 0) || !std::isfinite(best)) return fail();
    // The exchange by selects over the candidate rows, not by row[p]: with
    // every index a constant of the unrolled loops, the pointers stay in
    // registers instead of a store and a load on the pivot's dependence chain.
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      const bool here = p == i;
      Pair* const ri = row[i];
      const int oi = row_of[i];
      row[i] = here ? row[k] : ri;
      row_of[i] = here ? row_of[k] : oi;
      row[k] = here ? ri : row[k];
      row_of[k] = here ? oi : row_of[k];
    }
    Pair* __restrict pivot = row[k];
    const double inv = 1.0 / at(pivot, k);
    Pair pk = pivot[k / 2];
    pk[k % 2] = 1.0;  // column k now holds the inverse's column: e_k before this step
    pivot[k / 2] = pk;
    const Pair inv2 = {inv, inv};
#pragma GCC unroll 16
    for (int w = 0; w < W; ++w) pivot[w] *= inv2;
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      if (i == k) continue;
      Pair* __restrict r = row[i];
      const double f = at(r, k);
      Pair rk = r[k / 2];
      rk[k % 2] = 0.0;
      r[k / 2] = rk;
      const Pair f2 = {f, f};
#pragma GCC unroll 16
      for (int w = 0; w < W; ++w) r[w] -= f2 * pivot[w];
    }
  }
  // A^-1 = (P A)^-1 P: column k of (P A)^-1 is column row_of[k] of A^-1.
  bool finite = true;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < N; ++k) {
      const double v = at(row[i], k);
      X[i][row_of[k]] = v;
      finite = finite && std::isfinite(v);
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
