// How every solve of the runtime judges whether a matrix is too close to
// singular to give meaningful results: one measure, one policy.
//
// Measure: the 1-norm condition number kappa_1(A) = |A|_1 |A^-1|_1, with
// |A^-1|_1 estimated from the LU factors already computed for the solve
// (Hager's method with Higham's refinement, as LAPACK's dgecon; a few extra
// triangular solves, no allocation). The estimate never exceeds the true
// kappa_1 and is almost always within a factor of 3 of it. A pivot ratio is no
// substitute: [[1, 1e8], [0, 1]] has pivots 1 and 1 but kappa_1 = 1e16.
// Where a solve only needs to know whether kappa_1 is within its limit, an
// upper bound from the same factors (condition_bound, two triangular solves)
// decides first, and the estimate runs only where the bound exceeds the limit
// (condition_for_limit): the refusals are the same, for less work.
//
// Policy: a solve refuses (SingularConfigurationError, with the estimate)
// when kappa_1 > max_condition, by default kMaxCondition = 1e10: a relative
// error of rounding size (1e-16) in the matrix then moves the solution by at
// most about 1e-6 relative, so a result that is returned keeps at least six
// significant digits. Every algorithm takes its limit from its options, all
// defaulting to kMaxCondition.
//
// Reports of closeness to a singularity (singularity.hpp) give instead the
// exact sigma_min / sigma_max of a Jacobian block from its SVD (1 / kappa_2),
// and locate singular points by sign changes of det J_p; neither refuses.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hybridyn {

constexpr double kMaxCondition = 1e10;

// Small dense blocks of the solves live on the stack (at most this many
// constraints), so that per-sample calls allocate nothing.
constexpr int kMaxConstraints = 32;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConstraints, kMaxConstraints>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;

// A configuration where a matrix to be solved is too ill-conditioned for
// meaningful results (a singular configuration). condition() is the kappa_1
// estimate (inf for an exactly singular matrix).
class SingularConfigurationError : public std::runtime_error {
 public:
  SingularConfigurationError(const std::string& what, double condition)
      : std::runtime_error(what), condition_(condition) {}
  double condition() const { return condition_; }

 private:
  double condition_;
};

// The numerical rank of A: its singular values above margin * max(1, sigma_max).
// The one rank rule of the runtime (mobility counts, independence of the
// constraints, undetermined directions of inverse kinematics); the generator
// uses the same margin.
constexpr double kRankMargin = 1e-9;
template <class Matrix>
int numerical_rank(const Matrix& A, double margin = kRankMargin) {
  if (A.size() == 0) return 0;
  const Eigen::MatrixXd dense = A;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(dense).singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i)
    if (sv[i] > margin * std::max(1.0, sv[0])) ++rank;
  return rank;
}

// Equilibration and refinement, for the solves whose matrices mix units
// (m and rad, kg and kg m^2): the power of two that scales v into [1, 2)
// (1 for v = 0, subnormal, 2^1023 or more, or not finite), so that scaling by it is exact and the scaled system has the
// same solution; and the residual b - A x with its sums in long double, for
// one step of mixed-precision iterative refinement (the error then falls from
// about kappa * 1e-16 towards rounding level).
inline double inverse_power_of_two(double v) {
  // From the bits (IEEE 754 binary64), not frexp/ldexp: this runs a dozen
  // times per sample. v = 1.f 2^(E - 1023) -> 2^(1023 - E) for normal v.
  if (!(v > 0) || !std::isfinite(v)) return 1.0;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  const int e = 2046 - biased;  // biased exponent of 2^(1023 - E)
  if (biased == 0 || e <= 0 || e >= 2047) return 1.0;  // subnormal or out of range: leave unscaled
  const std::uint64_t out = static_cast<std::uint64_t>(e) << 52;
  double r = 0;
  std::memcpy(&r, &out, sizeof r);
  return r;
}
// The power of two near 1 / sqrt(v) that equilibration scales by,
// 2^-floor(E / 2) for v = 1.f 2^E (normal, finite, positive; 1 otherwise,
// as above): within a factor sqrt(2) of 1 / sqrt(v), so that v times its
// square lies in [1, 4). From the exponent bits alone: no square root on the
// equilibration's path. With the biased exponent b = E + 1023 (odd 1023),
// floor(E / 2) = floor((b + 1) / 2) - 512, and the result's biased exponent
// is 1535 - (b + 1) / 2.
inline double inverse_sqrt_power_of_two(double v) {
  if (!(v >= std::numeric_limits<double>::min()) || !(v < std::numeric_limits<double>::infinity())) return 1.0;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const std::uint64_t out = (1535 - (((bits >> 52) + 1) >> 1)) << 52;
  double r = 0;
  std::memcpy(&r, &out, sizeof r);
  return r;
}

template <class Matrix, class X, class B, class R>
void extended_residual(const Matrix& A, const X& x, const B& b, R& r) {
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    long double acc = b[i];
    for (Eigen::Index j = 0; j < A.cols(); ++j) acc -= static_cast<long double>(A(i, j)) * x[j];
    r[i] = static_cast<double>(acc);
  }
}

// max(a, b), NaN when either is: std::max(a, NaN) is a, and a NaN kept by
// "if (!(b <= a)) a = b" is dropped again by the next number.
inline double max_keeping_nan(double a, double b) { return std::isnan(a) || b <= a ? a : b; }

// |A|_1: the largest column sum of absolute values (NaN when A holds one).
template <class Matrix>
double norm_1(const Matrix& A) {
  double best = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) best = max_keeping_nan(best, A.col(j).cwiseAbs().sum());
  return best;
}

// Higham's alternating vector x, which guards Hager's estimator against its
// blind spots, and the bound from |A^-1 x|_1 and Hager's estimate.
template <class Vector>
void higham_vector(Vector& x) {
  const Eigen::Index n = x.size();
  for (Eigen::Index i = 0; i < n; ++i)
    x[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(std::max<Eigen::Index>(1, n - 1)));
}
inline double higham_bound(double hager, double alternating_norm, Eigen::Index n) {
  return std::max(hager, 2.0 * alternating_norm / (3.0 * static_cast<double>(n)));
}

// Hager's lower bound of |A^-1|_1 with Higham's alternating vector (as
// LAPACK's dlacn2), for an n x n matrix seen only through its solves:
// solve() sets y = A^-1 x, solve_transposed() sets z = A^-T y (y may be
// overwritten). x, y, z: sized n by the caller, reused, so that repeated calls
// allocate nothing. Used by condition_estimate (partial-pivot LU). The forward
// dynamics' structured KKT solve runs the same two steps batched with its
// other solves (forward_dynamics.cpp, solve_kkt_structured), sharing
// higham_vector and higham_bound; a change here belongs there too.
template <class Vector, class Solve, class SolveTransposed>
double inverse_norm_1_estimate(Vector& x, Vector& y, Vector& z, Solve&& solve, SolveTransposed&& solve_transposed) {
  const Eigen::Index n = x.size();
  // Hager's iteration almost always settles in its second step (LAPACK
  // allows five); Higham's extra vector below covers the cases it misses.
  constexpr int kIterations = 2;
  x.setConstant(1.0 / static_cast<double>(n));
  double est = 0;
  for (int it = 0; it < kIterations; ++it) {
    solve();
    const double ny = y.cwiseAbs().sum();
    if (it > 0 && !(ny > est)) break;  // no better lower bound of |A^-1|_1
    est = ny;
    if (it + 1 == kIterations) break;
    for (Eigen::Index i = 0; i < n; ++i) y[i] = y[i] >= 0 ? 1.0 : -1.0;
    solve_transposed();
    Eigen::Index j = 0;
    const double zmax = z.cwiseAbs().maxCoeff(&j);
    if (it > 0 && zmax <= z.dot(x)) break;  // x is already a local maximum
    x.setZero();
    x[j] = 1.0;
  }
  higham_vector(x);
  solve();
  return higham_bound(est, y.cwiseAbs().sum(), n);
}

// kappa_1 estimate of the matrix A whose factorization P A = L U is lu (an
// Eigen::PartialPivLU). x, y, z: scratch vectors, resized to A's size once and
// reused, so repeated calls allocate nothing. Infinite when a pivot is zero
// or not finite.
template <class LU, class Matrix, class Vector>
double condition_estimate(const LU& lu, const Matrix& A, Vector& x, Vector& y, Vector& z) {
  const Eigen::Index n = A.rows();
  if (n == 0) return 1.0;
  const auto& LUm = lu.matrixLU();
  const auto d = LUm.diagonal().cwiseAbs();
  if (!(d.minCoeff() > 0) || !d.allFinite()) return std::numeric_limits<double>::infinity();
  x.resize(n);
  y.resize(n);
  z.resize(n);
  // Plain loops over the factors (column-major), through restrict pointers so
  // that the compiler keeps values in registers and vectorizes: for the small
  // matrices here this is several times faster than Eigen's general solvers.
  static_assert(!std::decay_t<decltype(LUm)>::IsRowMajor, "condition_estimate: column-major LU expected");
  const double* __restrict F = LUm.data();
  const Eigen::Index ld = LUm.outerStride();
  const auto* __restrict perm = lu.permutationP().indices().data();
  double* __restrict xv = x.data();
  double* __restrict yv = y.data();
  double* __restrict zv = z.data();
  // Reciprocal pivots: a multiplication instead of a division on the
  // solves' critical path.
  double inv_stack[64];
  double* inv = n <= 64 ? inv_stack : nullptr;
  std::unique_ptr<double[]> inv_heap;
  if (!inv) {
    inv_heap.reset(new double[n]);
    inv = inv_heap.get();
  }
  for (Eigen::Index i = 0; i < n; ++i) inv[i] = 1.0 / F[i + i * ld];
  // The size and stride as compile-time constants where the matrix has a
  // fixed size (for fixed-size callers; the runtime's own solves are of
  // run-time size, or use small_inverse.hpp): the lambdas below would
  // otherwise read them through their captures, and loops of unknown length
  // are not unrolled.
  constexpr Eigen::Index kFixed = std::decay_t<decltype(LUm)>::RowsAtCompileTime;
  constexpr Eigen::Index kFixedStride = std::decay_t<decltype(LUm)>::InnerStrideAtCompileTime == 1 &&
                                                std::decay_t<decltype(LUm)>::MaxRowsAtCompileTime == kFixed
                                            ? kFixed
                                            : Eigen::Dynamic;
  const Eigen::Index n_any = n, ld_any = ld;
  auto solve = [&]() {  // y = A^-1 x = U^-1 L^-1 P x, column-oriented (no reduction chains)
    const Eigen::Index n = kFixed > 0 ? kFixed : n_any;
    const Eigen::Index ld = kFixedStride > 0 ? kFixedStride : ld_any;
    for (Eigen::Index i = 0; i < n; ++i) yv[perm[i]] = xv[i];
    for (Eigen::Index j = 0; j < n; ++j) {
      const double v = yv[j];
      const double* col = F + j * ld;
      for (Eigen::Index i = j + 1; i < n; ++i) yv[i] -= col[i] * v;
    }
    for (Eigen::Index j = n - 1; j >= 0; --j) {
      const double* col = F + j * ld;
      const double v = yv[j] *= inv[j];
      for (Eigen::Index i = 0; i < j; ++i) yv[i] -= col[i] * v;
    }
  };
  auto solve_transposed = [&]() {  // z = A^-T y = P^T L^-T U^-T y (y is overwritten); dots along columns
    const Eigen::Index n = kFixed > 0 ? kFixed : n_any;
    const Eigen::Index ld = kFixedStride > 0 ? kFixedStride : ld_any;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double* col = F + i * ld;
      double v = yv[i];
      for (Eigen::Index j = 0; j < i; ++j) v -= col[j] * yv[j];
      yv[i] = v * inv[i];
    }
    for (Eigen::Index i = n - 2; i >= 0; --i) {
      const double* col = F + i * ld;
      double v = yv[i];
      for (Eigen::Index j = i + 1; j < n; ++j) v -= col[j] * yv[j];
      yv[i] = v;
    }
    for (Eigen::Index i = 0; i < n; ++i) zv[i] = yv[perm[i]];
  };
  const double k = norm_1(A) * inverse_norm_1_estimate(x, y, z, solve, solve_transposed);
  return std::isfinite(k) ? k : std::numeric_limits<double>::infinity();
}

// An upper bound of kappa_1(A) from the same LU factors (P A = L U), for two
// triangular solves with nonnegative entries: |A^-1| <= |U^-1| |L^-1| P <=
// C(U)^-1 C(L)^-1 P entrywise, with C the comparison matrix (|diagonal|,
// -|off-diagonal|; Higham, Accuracy and Stability of Numerical Algorithms,
// 2nd ed., Thm 8.12), so |A^-1|_1 <= max_i z_i for z = C(L)^-T C(U)^-T e.
// It can overestimate by far (the comparison matrices lose every
// cancellation: up to 1e17 times on the graded random 60 x 60 matrices of the
// test Conditioning.TheBoundIsAboveKappaAndDecidesALimitAsTheEstimateDoes); where it is within a limit, kappa_1 is too, and the
// estimate, a lower bound, need not run (condition_for_limit). y: scratch,
// resized to A's size once. Infinite when a pivot is zero or not finite.
template <class LU, class Matrix, class Vector>
double condition_bound(const LU& lu, const Matrix& A, Vector& y) {
  const Eigen::Index n = A.rows();
  if (n == 0) return 1.0;
  const auto& LUm = lu.matrixLU();
  static_assert(!std::decay_t<decltype(LUm)>::IsRowMajor, "condition_bound: column-major LU expected");
  const auto d = LUm.diagonal().cwiseAbs();
  if (!(d.minCoeff() > 0) || !d.allFinite()) return std::numeric_limits<double>::infinity();
  const double* __restrict F = LUm.data();
  const Eigen::Index ld = LUm.outerStride();
  y.resize(n);
  double* __restrict v = y.data();
  for (Eigen::Index i = 0; i < n; ++i) {  // C(U)^T v = e: column i of U, rows k < i
    const double* col = F + i * ld;
    double s = 1.0;
    for (Eigen::Index k = 0; k < i; ++k) s += std::fabs(col[k]) * v[k];
    v[i] = s / std::fabs(col[i]);
  }
  double best = 0;
  for (Eigen::Index i = n - 1; i >= 0; --i) {  // C(L)^T z = v (L unit): column i of L, rows k > i
    const double* col = F + i * ld;
    double s = v[i];
    for (Eigen::Index k = i + 1; k < n; ++k) s += std::fabs(col[k]) * v[k];
    v[i] = s;
    best = max_keeping_nan(best, s);
  }
  const double k = norm_1(A) * best;
  return k >= 0 && std::isfinite(k) ? k : std::numeric_limits<double>::infinity();  // a NaN too
}

// Whether an upper bound of kappa_1 of an n x n matrix proves that the
// estimate is within limit: the estimate is a lower bound of kappa_1 up to
// its own rounding (its solves carry a relative error of about n u kappa_1),
// so the bound must clear the limit by that margin.
inline bool bound_proves_limit(double bound, Eigen::Index n, double limit) {
  constexpr double u = std::numeric_limits<double>::epsilon() / 2;
  return bound * (1 + 64 * static_cast<double>(n) * u * bound) <= limit;
}

// kappa_1 as far as a limit needs it: the bound where it proves
// kappa_1 <= limit (bound_proves_limit), else the estimate
// (condition_estimate). Either is <= limit when the estimate is, so a solve
// that refuses above the limit refuses the same; the value reported with a
// refusal is the estimate. For solves that only refuse; those that report
// kappa_1 call condition_estimate. x, y, z as there. LimitCondition also
// says which ran, for callers that record it (forward dynamics' workspace).
struct LimitCondition {
  double value;    // the bound where it proves the limit, else the estimate
  double bound;    // condition_bound's value
  bool estimated;  // whether the estimate ran
};
template <class LU, class Matrix, class Vector>
LimitCondition condition_against_limit(const LU& lu, const Matrix& A, double limit, Vector& x, Vector& y, Vector& z) {
  const double bound = condition_bound(lu, A, y);
  if (bound_proves_limit(bound, A.rows(), limit)) return {bound, bound, false};
  return {condition_estimate(lu, A, x, y, z), bound, true};
}
template <class LU, class Matrix, class Vector>
double condition_for_limit(const LU& lu, const Matrix& A, double limit, Vector& x, Vector& y, Vector& z) {
  return condition_against_limit(lu, A, limit, x, y, z).value;
}

}  // namespace hybridyn
