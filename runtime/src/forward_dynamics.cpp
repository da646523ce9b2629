#include "hybridyn/forward_dynamics.hpp"

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <type_traits>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/lanes.hpp"

namespace hybridyn {

ForwardDynamicsWorkspace::ForwardDynamicsWorkspace(const Model& m)
    : terms(dynamics_terms_size(m)), B(m.nc(), m.nq()), h(m.nq()), g(m.nq()), bias(m.nc()), gamma(m.nc()),
      Jqd(m.nc()), friction(m.nq()), applied(m.nq()), rhs(m.nq() + m.nc()), x(m.nq() + m.nc()),
      cx(m.nq() + m.nc()), cy(m.nq() + m.nc()), cz(m.nq() + m.nc()), scale(m.nq() + m.nc()),
      residual(m.nq() + m.nc()), inverse_pivot(m.nq() + m.nc()), solve_scratch(3 * (m.nq() + m.nc())), A(m.nq(), m.nq()),
      Q(m.nq() + m.nc(), m.nq() + m.nc()), Lt(m.nq() + m.nc(), m.nq() + m.nc()), K(m.nq() + m.nc(), m.nq() + m.nc()), lu(m.nq() + m.nc()) {}

namespace {

// The structured solve below runs on T = double (one sample, on the
// workspace's arrays) or T = Lane (kLanes samples, forward_dynamics_lanes),
// every operation element by element and in the same order for both, so that
// each lane is, bit for bit, one call. KktArrays points at its arrays: M and
// J row-major as dynamics_terms writes them, the others as in the workspace.
template <class T>
struct KktArrays {
  const T *M, *J;
  T *A, *B, *scale, *rhs, *Q, *Lt, *inverse_pivot, *solve_scratch, *x, *cx, *cy, *cz, *residual;
};
// M and J are read where dynamics_terms wrote them, in ws.terms.
KktArrays<double> arrays(ForwardDynamicsWorkspace& ws, const Model& m) {
  const DynamicsTermsLayout at = dynamics_terms_layout(m);
  return {ws.terms.data() + at.M, ws.terms.data() + at.J, ws.A.data(), ws.B.data(), ws.scale.data(), ws.rhs.data(),
          ws.Q.data(), ws.Lt.data(), ws.inverse_pivot.data(), ws.solve_scratch.data(), ws.x.data(),
          ws.cx.data(), ws.cy.data(), ws.cz.data(), ws.residual.data()};
}

// |K|_1 of the equilibrated K and |T|_1 of the structured solve's T =
// [I B^T; 0 I] (kkt_condition_bound), from the loops that scale.
// Also the smallest and largest |J_r D|_2^2 over the constraint rows r (the
// row scaling's norms, before rounding to powers of two).
template <class T>
struct KktNorms {
  T k{}, t = T{} + 1.0;
  T row_min2 = T{} + std::numeric_limits<double>::infinity(), row_max2{};
};

// A constraint row of J D this much smaller than the largest is taken for
// rounding noise: where the constraints are written in comparable units
// (lengths with lengths), a row's terms are of the size of the others', each
// rounded (u = 2^-53, up to 128 terms: 2^-46 = 1.4e-14). There the
// constraint no longer sees any coordinate (the five-bar's loop x equation at
// its forward, type II, singularity, theta1 = pi, theta2 = 0: the whole x row
// of J is 1e-17), and the row scaling would bring that noise back to unit
// size: the equilibrated K reads well conditioned, but its noise row
// constrains the accelerations along a direction of rounding (at that pose
// at rest they came out [35.6, -35.6, -59.3, 59.3] rad/s^2, where they have
// no value: their limit is [71.2, -71.2, -13.1, 13.1] along (pi - d, d),
// [64.8, -80.5, -20.5, 25.8] along (pi + d, 0)) and its multiplier was 7e15.
// Rows compared with each other: a model's only constraint, or all rows
// vanishing at once, is not seen. Only at rounding level: a motion through such a pose
// (the passive five-bar falling through it) has stages 1.7e-7 rad from it,
// where the accelerations and the (large) multipliers are those of the limit
// to about u / distance.
constexpr double kNoiseRow = 0x1p-46;

// Equilibrates the KKT system before it is factorized: inertias of one robot
// span many orders of magnitude (1e-6 kg m^2 for a light arm link, 26 kg for a
// platform), and an unscaled solve then loses up to 1e-5 of the light
// coordinates' accelerations. Coordinates are scaled symmetrically by about
// 1/sqrt(M_ii) (the scaled M's diagonal in [1, 4); a coordinate without
// inertia, M_ii below DBL_MIN = 2.2e-308, keeps scale 1, and so does a
// constraint row with |row of J D|^2 below it), constraint rows by about
// 1/|row of J D|, each a
// power of two, so that the scaling is exact (inverse_sqrt_power_of_two,
// from the exponent of M_ii and of |row of J D|^2: no square root):
//   K = [A  -B^T] [D^-1 qdd   ]   [D f]      A = D M D,  B = S J D.
//       [B   0  ] [S^-1 lambda] = [S b],
// The condition estimate is then of the scaled K (a property of the
// configuration, not of the units). Returns |K|_1 and |T|_1.
template <class T>
KktNorms<T> equilibrate(int nq, int nc, const KktArrays<T>& a) {
  T* __restrict sc = a.scale;
  const T* __restrict M = a.M;  // row-major, symmetric: row j is column j
  const T* __restrict J = a.J;  // row-major
  T* __restrict A = a.A;        // column-major
  T* __restrict B = a.B;        // row-major
  for (int i = 0; i < nq; ++i) sc[i] = lane_inverse_sqrt_power_of_two(M[i * nq + i]);
  KktNorms<T> norms;
  for (int r = 0; r < nc; ++r) {
    const T* row = J + r * nq;
    T norm2{};
    for (int j = 0; j < nq; ++j) norm2 += row[j] * row[j] * sc[j] * sc[j];
    norms.row_min2 = lane_min(norms.row_min2, norm2);
    norms.row_max2 = lane_max(norms.row_max2, norm2);
    const T s = sc[nq + r] = lane_inverse_sqrt_power_of_two(norm2);
    T sum{};
    for (int j = 0; j < nq; ++j) sum += lane_abs(B[r * nq + j] = s * row[j] * sc[j]);
    norms.k = lane_max(norms.k, sum);  // column nq + r of K: row r of B
    norms.t = lane_max(norms.t, 1.0 + sum);
  }
  for (int j = 0; j < nq; ++j) {
    T sum{};
    for (int i = 0; i < nq; ++i) sum += lane_abs(A[j * nq + i] = sc[i] * M[j * nq + i] * sc[j]);
    for (int r = 0; r < nc; ++r) sum += lane_abs(B[r * nq + j]);
    norms.k = lane_max(norms.k, sum);
  }
  for (int i = 0; i < nq + nc; ++i) a.rhs[i] *= sc[i];
  return norms;
}

// The structured factorization of K. Adding B^T times the constraint rows to
// the coordinate rows (B y = S b) leaves the solution unchanged and makes the
// leading block A + B^T B, positive definite whenever K is regular: M is
// positive semidefinite (a kinetic energy), and a direction it does not see
// (a link without mass) is one the constraints see, or K is singular. M alone
// is never factored; it may be singular (URDF links without mass, an arm whose
// inertia about an axis vanishes in a pose). The symmetric quasi-definite
//   Q = [A + B^T B   B^T]  = L D L^T,  L unit lower triangular,
//       [B           0  ]             D = diag(d), d_j > 0 for j < nq, < 0 after,
// then has an LDL^T factorization without pivoting (its Schur complement
// -B (A + B^T B)^-1 B^T is negative definite when B has full rank). About a
// quarter of the flops of a partial-pivot LU of K, no row exchanges, no
// square roots (on this loop's critical path: one pivot after the other).
// In place: column j of Q holds d_j on its diagonal and L below it; row i of
// Lt holds d_k L(i, k), k < i (the unscaled values, for the updates and the
// backward substitution); inverse_pivot 1 / d. False on a pivot of the wrong
// sign or not finite, and then the LU of K decides.
template <class T>
unsigned factor_structured(int nq, int nc, const KktArrays<T>& a) {
  const int n = nq + nc;
  T* __restrict Q = a.Q;
  T* __restrict Lt = a.Lt;
  const T* __restrict A = a.A;
  const T* __restrict B = a.B;
  T* __restrict inv = a.inverse_pivot;
  unsigned regular = lane_count<T> == 1 ? 1u : kAllLanes;
  for (int j = 0; j < nq; ++j) {  // A + B^T B, two constraint rows per pass
    T* col = Q + j * n;
    const T* aj = A + j * nq;
    for (int i = j; i < nq; ++i) col[i] = aj[i];
    int r = 0;
    for (; r + 2 <= nc; r += 2) {
      const T* b0 = B + r * nq;
      const T* b1 = b0 + nq;
      const T b0j = b0[j], b1j = b1[j];
      for (int i = j; i < nq; ++i) col[i] += b0[i] * b0j + b1[i] * b1j;
    }
    for (; r < nc; ++r) {
      const T* b = B + r * nq;
      const T bj = b[j];
      for (int i = j; i < nq; ++i) col[i] += b[i] * bj;
    }
    for (r = 0; r < nc; ++r) col[nq + r] = B[r * nq + j];
  }
  for (int j = nq; j < n; ++j)
    for (int i = j; i < n; ++i) Q[i + j * n] = T{};
  for (int j = 0; j < n; ++j) {
    T* col = Q + j * n;
    const T* row = Lt + j * n;
    // Column j less its projections on the earlier columns k,
    // sum_k L(i, k) d_k L(j, k), four of them per pass over col: a quarter of
    // the read-modify-write chains through memory, which bound this loop at
    // these sizes (18 x 18 for the 3PRS-RRP), not its flops.
    int k = 0;
    for (; k + 4 <= j; k += 4) {
      const T* c0 = Q + k * n;
      const T* c1 = c0 + n;
      const T* c2 = c1 + n;
      const T* c3 = c2 + n;
      const T v0 = row[k], v1 = row[k + 1], v2 = row[k + 2], v3 = row[k + 3];
      for (int i = j; i < n; ++i) col[i] -= (c0[i] * v0 + c1[i] * v1) + (c2[i] * v2 + c3[i] * v3);
    }
    for (; k + 2 <= j; k += 2) {
      const T* c0 = Q + k * n;
      const T* c1 = c0 + n;
      const T v0 = row[k], v1 = row[k + 1];
      for (int i = j; i < n; ++i) col[i] -= c0[i] * v0 + c1[i] * v1;
    }
    for (; k < j; ++k) {
      const T* c0 = Q + k * n;
      const T v0 = row[k];
      for (int i = j; i < n; ++i) col[i] -= c0[i] * v0;
    }
    const T pivot = col[j];
    const T signed_pivot = j < nq ? pivot : -pivot;
    const T s = inv[j] = 1.0 / pivot;
    // Also a subnormal pivot, whose reciprocal overflows: the LU decides (a
    // lane that breaks down goes on, on meaningless numbers, and is not used).
    regular &= lane_bits((signed_pivot > 0) & lane_finite(signed_pivot) & lane_finite(s));
    if (!regular) return 0;
    for (int i = j + 1; i < n; ++i) {
      Lt[i * n + j] = col[i];
      col[i] *= s;
    }
  }
  return regular;
}

// x_r = K^-1 v_r for R right-hand sides at once (the R substitutions
// interleaved, so that their independent chains share the pipeline), from
// the structured factors; v_r may be x_r:
//   K [y; mu] = v  <=>  Q [y; -mu] = [v_h + B^T v_t; v_t].
// Both substitutions as column updates (no reduction chains).
template <int R, class T>
void solve_structured(int nq, int nc, const KktArrays<T>& a, const T* const (&v)[R], T* const (&x)[R]) {
  const int n = nq + nc;
  const T* __restrict Q = a.Q;
  const T* __restrict Lt = a.Lt;
  const T* __restrict B = a.B;
  const T* __restrict inv = a.inverse_pivot;
  T* __restrict w = a.solve_scratch;
  for (int c = 0; c < R; ++c) {
    T* wc = w + c * n;
    for (int i = 0; i < n; ++i) wc[i] = v[c][i];
    for (int r = 0; r < nc; ++r) {
      const T* b = B + r * nq;
      const T vr = v[c][nq + r];
      for (int j = 0; j < nq; ++j) wc[j] += b[j] * vr;
    }
  }
  // L w' = w (L unit lower), two columns of L per pass (the two new values
  // in registers, half the store-to-load chains of one column at a time).
  int j = 0;
  for (; j + 2 <= n; j += 2) {
    const T* c0 = Q + j * n;
    const T* c1 = c0 + n;
    for (int c = 0; c < R; ++c) {
      T* wc = w + c * n;
      const T w0 = wc[j];
      const T w1 = wc[j + 1] -= c0[j + 1] * w0;
      for (int i = j + 2; i < n; ++i) wc[i] -= c0[i] * w0 + c1[i] * w1;
    }
  }
  for (; j < n; ++j) {
    const T* col = Q + j * n;
    for (int c = 0; c < R; ++c) {
      T* wc = w + c * n;
      const T wj = wc[j];
      for (int i = j + 1; i < n; ++i) wc[i] -= col[i] * wj;
    }
  }
  // D L^T z = w' by rows of D L^T (Lt: row i holds d_k L(i, k)): z_i = w'_i / d_i,
  // then w'_k -= d_k L(i, k) z_i, the same as L^T z = D^-1 w' scaled by D.
  int i = n - 1;
  for (; i - 1 >= 0; i -= 2) {
    const T* r0 = Lt + i * n;  // rows i and i - 1
    const T* r1 = r0 - n;
    for (int c = 0; c < R; ++c) {
      T* wc = w + c * n;
      const T z0 = wc[i] * inv[i];
      const T z1 = (wc[i - 1] - r0[i - 1] * z0) * inv[i - 1];
      wc[i] = z0;
      wc[i - 1] = z1;
      for (int k = 0; k < i - 1; ++k) wc[k] -= r0[k] * z0 + r1[k] * z1;
    }
  }
  for (; i >= 0; --i) {
    const T* row = Lt + i * n;
    for (int c = 0; c < R; ++c) {
      T* wc = w + c * n;
      const T zi = wc[i] *= inv[i];
      for (int k = 0; k < i; ++k) wc[k] -= row[k] * zi;
    }
  }
  for (int c = 0; c < R; ++c) {
    const T* wc = w + c * n;
    for (int i = 0; i < nq; ++i) x[c][i] = wc[i];
    for (int i = nq; i < n; ++i) x[c][i] = -wc[i];  // mu = -z_t
  }
}

// r = v - K x with its sums in long double, from the blocks (one step of
// mixed-precision refinement: the error falls from about kappa 1e-16 towards
// rounding level).
// Two rows per pass: two independent x87 accumulation chains (each row's
// sum in the same order as one at a time).
// Lane by lane (no vector unit has long double): lane_count<T> samples.
template <class T>
void kkt_residual(int nq, int nc, const KktArrays<T>& ka, const T* xv, const T* vv, T* rv) {
  using L = long double;
  for (int l = 0; l < lane_count<T>; ++l) {
    const T* __restrict A = ka.A;  // column-major, symmetric: column i is row i
    const T* __restrict B = ka.B;  // row-major
    const auto x = [&](int j) { return lane_get(xv[j], l); };
    const auto v = [&](int j) { return lane_get(vv[j], l); };
    const auto a = [&](int j) { return lane_get(A[j], l); };
    const auto b = [&](int j) { return lane_get(B[j], l); };
    const auto set = [&](int i, L s) { lane_set(rv[i], l, static_cast<double>(s)); };
    int i = 0;
    for (; i + 2 <= nq; i += 2) {
      const int a0 = i * nq, a1 = a0 + nq;
      L s0 = v(i), s1 = v(i + 1);
      for (int j = 0; j < nq; ++j) {
        const L xj = x(j);
        s0 -= a(a0 + j) * xj;
        s1 -= a(a1 + j) * xj;
      }
      for (int k = 0; k < nc; ++k) {
        const L xk = x(nq + k);
        s0 += b(k * nq + i) * xk;
        s1 += b(k * nq + i + 1) * xk;
      }
      set(i, s0);
      set(i + 1, s1);
    }
    for (; i < nq; ++i) {
      L s0 = v(i);
      for (int j = 0; j < nq; ++j) s0 -= a(i * nq + j) * static_cast<L>(x(j));
      for (int k = 0; k < nc; ++k) s0 += b(k * nq + i) * static_cast<L>(x(nq + k));
      set(i, s0);
    }
    int k = 0;
    for (; k + 2 <= nc; k += 2) {
      const int b0 = k * nq, b1 = b0 + nq;
      L s0 = v(nq + k), s1 = v(nq + k + 1);
      for (int j = 0; j < nq; ++j) {
        const L xj = x(j);
        s0 -= b(b0 + j) * xj;
        s1 -= b(b1 + j) * xj;
      }
      set(nq + k, s0);
      set(nq + k + 1, s1);
    }
    for (; k < nc; ++k) {
      L s0 = v(nq + k);
      for (int j = 0; j < nq; ++j) s0 -= b(k * nq + j) * static_cast<L>(x(j));
      set(nq + k, s0);
    }
  }
}

// A constraint row that is rounding noise (kNoiseRow); false for a NaN.
template <class T>
auto noise_row(const KktNorms<T>& norms) {
  return norms.row_min2 < (kNoiseRow * kNoiseRow) * norms.row_max2;
}

// Names the noise row, from the row norms recomputed (only on this path).
[[noreturn]] void refuse_noise_row(const Model& m, const ForwardDynamicsWorkspace& ws) {
  const int nq = m.nq(), nc = m.nc();
  const Eigen::Map<const RowMatrix> J(ws.terms.data() + dynamics_terms_layout(m).J, nc, nq);
  Eigen::VectorXd norm(nc);
  for (int r = 0; r < nc; ++r) norm[r] = (J.row(r).transpose().array() * ws.scale.head(nq).array()).matrix().norm();
  Eigen::Index weakest = 0;
  const double ratio = norm.minCoeff(&weakest) / norm.maxCoeff();
  std::ostringstream os;
  os << "forward dynamics: singular configuration, the constraint '" << m.generated().constraint_names[weakest]
     << "' no longer sees the coordinates: its row of J is " << ratio
     << " times the largest row's (|J_r D|_2, D = diag(about 1/sqrt(M_ii))), rounding noise (below " << kNoiseRow
     << "): a forward (type II) singularity, where the KKT matrix is singular and the accelerations and "
        "multipliers have no value";
  throw SingularConfigurationError(os.str(), ratio > 0 ? 1 / ratio : std::numeric_limits<double>::infinity());
}

[[noreturn]] void refuse(double cond, double limit) {
  std::ostringstream os;
  os << "forward dynamics: the KKT matrix is singular (condition number of the equilibrated matrix, kappa_1 "
        "estimate, " << cond << ", limit " << limit << "): a singular configuration, or a coordinate "
        "without inertia";
  throw SingularConfigurationError(os.str(), cond);
}

// A bound kappa_1(K) <= |K|_1 |G^-1|_inf |G^-1|_1 |T|_1 from the structured
// factors, for two triangular solves: K^-1 = E Q^-1 T (solve_structured's
// identity, T = [I B^T; 0 I], E = diag(I, -I)) and, with G = L |D|^(1/2),
// Q^-1 = G^-T E G^-1, give |K^-1|_1 <= |G^-1|_inf |G^-1|_1 |T|_1; the
// comparison matrix C of G (|diagonal|, -|off-diagonal|) bounds the inverse
// entrywise, |G^-1| <= C^-1 (Higham, Accuracy and Stability of Numerical
// Algorithms, 2nd ed., Thm 8.12), so |G^-1|_inf <= |C^-1 e|_inf and
// |G^-1|_1 <= |C^-T e|_inf: solves with nonnegative entries only. In terms of
// L and d: C u = e is u_j = t_j / sqrt|d_j| with t = e + |strict L| t, and
// C^T v = e is v = 1/sqrt|d| + |strict L|^T v. The bound is an upper one
// (of kappa_1 of the matrix the computed factors represent, which differs
// from K's by about n u kappa_1 relative) and overestimates: 9 to 10 times
// near the start of the 3PRS-RRP's case studies, where the equilibrated
// kappa_1 is about 20 (printed by Dynamics.StructuredKktSolveHoldsUpToASingularKktMatrix),
// 1 to 210 times on the shipped models (printed by
// GeneralRuntime.StructuredKktSolveOfEveryModelAgreesWithTheLuAndBoundsTheCondition):
// so far below any refusal limit that the estimate is only needed where the
// bound fails to prove the matrix regular.
template <class T>
T kkt_condition_bound(int nq, int nc, const KktArrays<T>& a, const KktNorms<T>& norms) {
  const int n = nq + nc;
  const T* __restrict Q = a.Q;
  const T* __restrict Lt = a.Lt;
  const T* __restrict inv = a.inverse_pivot;
  T* __restrict t = a.cy;
  T* __restrict v = a.cz;
  T* __restrict root = a.cx;  // 1/sqrt|d|
  for (int i = 0; i < n; ++i) {
    root[i] = lane_sqrt(lane_abs(inv[i]));
    t[i] = T{} + 1.0;
    v[i] = root[i];
  }
  // By columns of L (Q) and by rows of L (Lt, d_k L(i, k)), interleaved: two
  // independent chains.
  for (int j = 0; j < n; ++j) {
    const T* col = Q + j * n;
    const T tj = t[j];
    for (int i = j + 1; i < n; ++i) t[i] += lane_abs(col[i]) * tj;
    const int r = n - 1 - j;
    const T* row = Lt + r * n;
    const T vr = v[r];
    for (int k = 0; k < r; ++k) v[k] += lane_abs(row[k] * inv[k]) * vr;
  }
  T u_max{}, v_max{};  // entries positive
  for (int i = 0; i < n; ++i) {  // a NaN kept, though finite factors give none
    u_max = lane_max_keeping_nan(u_max, t[i] * root[i]);
    v_max = lane_max_keeping_nan(v_max, v[i]);
  }
  const T bound = norms.k * u_max * v_max * norms.t;
  return lane_finite(bound) ? bound : T{} + std::numeric_limits<double>::infinity();
}

// The factorization, the solution and its refinement step; the lanes whose
// factorization did not break down. The generator's kkt_factor_and_solve
// (its kkt.cpp: this function written out for the model's sparsity, without
// its zeros; the same arrays written, Q's and Lt's lower triangles with L's
// zeros, which the condition's bound and estimate read; its residual and
// correction on its own stack), for one sample or lane-wise; the loops above
// where it wrote none.
double* raw(double* x) { return x; }
double* raw(Lane* x) { return reinterpret_cast<double*>(x); }  // interleaved by lane, as the generated code reads them
template <class T>
unsigned factor_and_solve_structured(const GeneratedModel& g, int nq, int nc, const KktArrays<T>& a) {
  const GeneratedKktFunction written =
      std::is_same<T, double>::value ? g.kkt_factor_and_solve : g.kkt_factor_and_solve_lanes;
  if (written) return written(raw(a.A), raw(a.B), raw(a.rhs), raw(a.Q), raw(a.Lt), raw(a.inverse_pivot), raw(a.x));
  const unsigned regular = factor_structured(nq, nc, a);
  if (!regular) return 0;
  solve_structured<1, T>(nq, nc, a, {a.rhs}, {a.x});
  kkt_residual(nq, nc, a, a.x, a.rhs, a.residual);
  solve_structured<1, T>(nq, nc, a, {a.residual}, {a.cx});
  for (int i = 0; i < nq + nc; ++i) a.x[i] += a.cx[i];
  return regular;
}

// The structured solve; false when its factorization breaks down. The
// solution with one step of refinement, then the conditioning: when the bound
// above is within the limit, the (lower) estimate cannot exceed it, and the
// estimate is skipped; otherwise Hager's estimate (conditioning.hpp, two steps
// and Higham's vector, as inverse_norm_1_estimate), its solves batched by
// dependence: y1 = K^-1 (1/n) with Higham's y3 = K^-1 x_alt, then
// z = K^-T E sign(y1) (K^-T = E K^-1 E), then y2 = K^-1 e_argmax|z|.
bool solve_kkt_structured(const Model& m, int nq, int nc, ForwardDynamicsWorkspace& ws, const ForwardDynamicsOptions& o,
                          const KktNorms<double>& norms) {
  const KktArrays<double> a = arrays(ws, m);
  if (!factor_and_solve_structured(m.generated(), nq, nc, a)) return false;
  const int n = nq + nc;
  if (o.max_condition == std::numeric_limits<double>::infinity()) return true;  // an infinite limit skips the conditioning
  ws.condition_bound = kkt_condition_bound(nq, nc, a, norms);
  if (bound_proves_limit(ws.condition_bound, n, o.max_condition)) return true;
  ws.condition_estimated = true;
  ws.cy.setConstant(1.0 / n);
  higham_vector(ws.cz);
  solve_structured<2, double>(nq, nc, a, {a.cy, a.cz}, {a.cy, a.cz});
  double est = ws.cy.cwiseAbs().sum();
  const double alternating = ws.cz.cwiseAbs().sum();
  for (int i = 0; i < n; ++i) ws.cy[i] = (ws.cy[i] >= 0) == (i < nq) ? 1.0 : -1.0;  // E sign(y1)
  solve_structured<1, double>(nq, nc, a, {a.cy}, {a.cy});
  ws.cy.tail(nc) = -ws.cy.tail(nc);
  Eigen::Index j = 0;
  ws.cy.cwiseAbs().maxCoeff(&j);
  ws.cz.setZero();
  ws.cz[j] = 1.0;
  solve_structured<1, double>(nq, nc, a, {a.cz}, {a.cy});
  est = higham_bound(std::max(est, ws.cy.cwiseAbs().sum()), alternating, n);
  double cond = norms.k * est;
  if (!std::isfinite(cond)) cond = std::numeric_limits<double>::infinity();
  if (!(cond <= o.max_condition)) refuse(cond, o.max_condition);
  return true;
}

// The general solve: partial-pivot LU of K (any K; the reference the
// structured solve is checked against, and its fallback).
void solve_kkt_lu(int nq, int nc, ForwardDynamicsWorkspace& ws, const ForwardDynamicsOptions& o) {
  ws.K.topLeftCorner(nq, nq) = ws.A;
  ws.K.bottomLeftCorner(nc, nq) = ws.B;
  ws.K.topRightCorner(nq, nc) = -ws.B.transpose();
  ws.K.bottomRightCorner(nc, nc).setZero();
  ws.lu.compute(ws.K);
  // An infinite limit skips the conditioning; the estimate runs where the
  // bound from the LU factors does not prove the limit.
  if (o.max_condition != std::numeric_limits<double>::infinity()) {
    const LimitCondition c = condition_against_limit(ws.lu, ws.K, o.max_condition, ws.cx, ws.cy, ws.cz);
    ws.condition_bound = c.bound;
    ws.condition_estimated = c.estimated;
    if (!(c.value <= o.max_condition)) refuse(c.value, o.max_condition);
  }
  ws.x = ws.lu.solve(ws.rhs);
  extended_residual(ws.K, ws.x, ws.rhs, ws.residual);  // one step of mixed-precision refinement
  ws.cx = ws.lu.solve(ws.residual);  // into a workspace vector: no temporary
  ws.x += ws.cx;
}

}  // namespace

void forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& u,
                      ForwardDynamicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> qdd, Eigen::Ref<Eigen::VectorXd> lambda,
                      const ForwardDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc();
  if (u.size() != m.nu())
    throw std::invalid_argument("forward_dynamics: " + std::to_string(u.size()) + " efforts, expected " +
                                std::to_string(m.nu()));
  // M, h, g, J and Jdot qd from one generated call (shared temporaries).
  dynamics_terms(m, q, qd, ws.terms);
  {
    const double* t = ws.terms.data();
    const DynamicsTermsLayout at = dynamics_terms_layout(m);
    ws.h = Eigen::Map<const Eigen::VectorXd>(t + at.h, nq);
    ws.g = Eigen::Map<const Eigen::VectorXd>(t + at.g, nq);
    ws.bias = Eigen::Map<const Eigen::VectorXd>(t + at.bias, nc);
  }
  if (m.has_friction()) friction_forces(m, q, qd, ws.friction);
  else ws.friction.setZero();
  if (m.has_forces()) {
    applied_forces(m, q, qd, o.time, ws.applied);
    check_applied_forces(m, ws.applied, "forward dynamics");
  } else {
    ws.applied.setZero();
  }
  ws.rhs.head(nq) = ws.friction + ws.applied - ws.h - ws.g;
  for (int i = 0; i < m.nu(); ++i) ws.rhs[m.generated().actuated_coordinates[i]] += u[i];
  ws.rhs.tail(nc) = -ws.bias;
  if (o.stabilization == Stabilization::Baumgarte) {
    constraints(m, q, ws.gamma);
    const double w = o.baumgarte_omega;
    ws.Jqd.noalias() = Eigen::Map<const RowMatrix>(ws.terms.data() + dynamics_terms_layout(m).J, nc, nq) * qd;
    ws.rhs.tail(nc) -= 2 * w * ws.Jqd + w * w * ws.gamma;
  }
  const KktNorms<double> norms = equilibrate(nq, nc, arrays(ws, m));
  if (o.max_condition != std::numeric_limits<double>::infinity() && noise_row(norms)) refuse_noise_row(m, ws);
  ws.solved_by = KktSolver::Structured;
  ws.condition_bound = std::nan("");  // until the solve that is used computes them
  ws.condition_estimated = false;
  if (!(o.kkt_solver == KktSolver::Structured && solve_kkt_structured(m, nq, nc, ws, o, norms))) {
    ws.solved_by = KktSolver::Lu;
    solve_kkt_lu(nq, nc, ws, o);
  }
  ws.x.array() *= ws.scale.array();
  if (!ws.x.allFinite())
    throw std::domain_error(std::string("forward dynamics: the accelerations ") +
                            (ws.x.hasNaN() ? "are not numbers (NaN)" : "overflowed") +
                            "; the state's or efforts' values are too large for double precision");
  qdd = ws.x.head(nq);
  lambda = ws.x.tail(nc);
}

ForwardDynamicsLanes::ForwardDynamicsLanes(const Model& m)
    : q(m.nq() * kLanes), qd(m.nq() * kLanes), terms(dynamics_terms_size(m) * kLanes) {
  const std::size_t nq = m.nq(), nc = m.nc(), n = nq + nc;
  for (auto* v : {&M}) v->resize(nq * nq);
  for (auto* v : {&J, &B}) v->resize(nc * nq);
  for (auto* v : {&h, &g, &friction, &applied}) v->resize(nq);
  bias.resize(nc);
  A.resize(nq * nq);
  for (auto* v : {&Q, &Lt}) v->resize(n * n);
  for (auto* v : {&scale, &rhs, &inverse_pivot, &x, &cx, &cy, &cz, &residual}) v->resize(n);
  solve_scratch.resize(3 * n);
}

unsigned forward_dynamics_lanes(const Model& m, const double* const (&q)[kLanes], const double* const (&qd)[kLanes],
                                const double* const (&u)[kLanes], ForwardDynamicsWorkspace& ws,
                                ForwardDynamicsLanes& lw, double* const (&qdd)[kLanes],
                                double* const (&lambda)[kLanes], const ForwardDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc(), nu = m.nu(), n = nq + nc;
  // Baumgarte's J qd is Eigen's product (its own order of sums); the LU and
  // the estimate are the single call's.
  if (o.kkt_solver != KktSolver::Structured || o.stabilization == Stabilization::Baumgarte) return 0;
  const std::size_t snq = nq, sn = n;
  if (!m.generated().dynamics_terms_lanes || lw.M.size() != snq * snq ||
      lw.J.size() != static_cast<std::size_t>(nc) * snq || lw.rhs.size() != sn || lw.solve_scratch.size() != 3 * sn ||
      lw.q.size() != snq * kLanes || lw.terms.size() != static_cast<std::size_t>(dynamics_terms_size(m)) * kLanes ||
      ws.friction.size() != nq || ws.applied.size() != nq)
    return 0;
  if (m.has_forces() && !std::isfinite(o.time)) return 0;  // applied_forces refuses it
  unsigned done = finite_lanes(q, nq) & finite_lanes(qd, nq) & finite_lanes(u, nu);
  if (!done) return 0;
  // The generated terms of all kLanes samples in one call (a lane left to
  // the single call is computed too: its results are not used).
  const double* qs[kLanes];
  const double* qds[kLanes];
  int any = 0;
  while (!(done >> any & 1)) ++any;
  for (int l = 0; l < kLanes; ++l) {
    qs[l] = done >> l & 1 ? q[l] : q[any];
    qds[l] = done >> l & 1 ? qd[l] : qd[any];
  }
  interleave(qs, nq, lw.q.data());
  interleave(qds, nq, lw.qd.data());
  m.generated().dynamics_terms_lanes(lw.q.data(), lw.qd.data(), nullptr, m.evaluation_parameters().data(),
                                     lw.terms.data());
  const DynamicsTermsLayout at = dynamics_terms_layout(m);
  const auto take = [&](std::vector<Lane>& dst, int offset, int count) {
    if (count == 0) return;  // no constraints: J and bias are empty (memcpy wants a non-null pointer)
    std::memcpy(dst.data(), lw.terms.data() + static_cast<std::size_t>(offset) * kLanes, count * sizeof(Lane));
  };
  take(lw.M, at.M, nq * nq);
  take(lw.h, at.h, nq);
  take(lw.g, at.g, nq);
  take(lw.J, at.J, nc * nq);
  take(lw.bias, at.bias, nc);
  // Friction and the force elements sample by sample.
  for (int l = 0; l < kLanes; ++l) {
    const Eigen::Map<const Eigen::VectorXd> ql(qs[l], nq), qdl(qds[l], nq);
    if (m.has_friction()) friction_forces(m, ql, qdl, ws.friction);
    else ws.friction.setZero();
    if (m.has_forces()) applied_forces(m, ql, qdl, o.time, ws.applied);
    else ws.applied.setZero();
    for (int i = 0; i < nq; ++i) {
      lw.friction[i][l] = ws.friction[i];
      lw.applied[i][l] = ws.applied[i];
    }
  }
  // The right-hand side as forward_dynamics forms it.
  for (int i = 0; i < nq; ++i) lw.rhs[i] = lw.friction[i] + lw.applied[i] - lw.h[i] - lw.g[i];
  for (int i = 0; i < nu; ++i) {
    const int c = m.generated().actuated_coordinates[i];
    for (int l = 0; l < kLanes; ++l) lw.rhs[c][l] += u[done >> l & 1 ? l : any][i];
  }
  for (int r = 0; r < nc; ++r) lw.rhs[nq + r] = -lw.bias[r];
  const KktArrays<Lane> a{lw.M.data(), lw.J.data(), lw.A.data(), lw.B.data(), lw.scale.data(), lw.rhs.data(),
                          lw.Q.data(), lw.Lt.data(), lw.inverse_pivot.data(), lw.solve_scratch.data(), lw.x.data(),
                          lw.cx.data(), lw.cy.data(), lw.cz.data(), lw.residual.data()};
  const KktNorms<Lane> norms = equilibrate(nq, nc, a);
  if (o.max_condition != std::numeric_limits<double>::infinity()) done &= ~lane_bits(noise_row(norms));  // the single call refuses
  if (!done) return 0;
  done &= factor_and_solve_structured(m.generated(), nq, nc, a);
  if (!done) return 0;
  if (o.max_condition != std::numeric_limits<double>::infinity()) {
    const Lane bound = kkt_condition_bound(nq, nc, a, norms);
    for (int l = 0; l < kLanes; ++l)
      if (!bound_proves_limit(bound[l], n, o.max_condition)) done &= ~(1u << l);
  }
  LaneMask finite = lane_mask(true);
  for (int i = 0; i < n; ++i) finite &= lane_finite(lw.x[i] *= lw.scale[i]);
  done &= lane_bits(finite);
  for (int l = 0; l < kLanes; ++l) {
    if (!(done >> l & 1)) continue;
    for (int i = 0; i < nq; ++i) qdd[l][i] = lw.x[i][l];
    for (int r = 0; r < nc; ++r) lambda[l][r] = lw.x[nq + r][l];
  }
  return done;
}

ForwardDynamicsResult forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& u, const ForwardDynamicsOptions& o) {
  ForwardDynamicsWorkspace ws(m);
  ForwardDynamicsResult r;
  r.qdd.resize(m.nq());
  r.multipliers.resize(m.nc());
  forward_dynamics(m, q, qd, u, ws, r.qdd, r.multipliers, o);
  return r;
}

void project_onto_constraints(const Model& m, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  if (m.nc() == 0) return;
  double residual = 0;
  for (int it = 0;; ++it) {
    Eigen::VectorXd G = constraints(m, q);
    residual = G.cwiseAbs().maxCoeff();
    if (!(residual > 1e-14) || it == 20) break;
    q -= constraint_jacobian(m, q).completeOrthogonalDecomposition().solve(G);
  }
  if (!(residual <= 1e-10)) {
    std::ostringstream os;
    os << "projection onto the constraints did not converge: max |Gamma| = " << residual
       << " after 20 Gauss-Newton iterations (the state drifted too far from the constraints)";
    throw SimulationError(os.str());
  }
  RowMatrix J = constraint_jacobian(m, q);
  qd -= J.completeOrthogonalDecomposition().solve(J * qd);
}

SimulationResult simulate(const Model& m, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, double t_end,
                          const EffortFunction& efforts, const ForwardDynamicsOptions& o) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  const int nq = m.nq(), nu = m.nu();
  if (q0.size() != nq || qd0.size() != nq) throw std::invalid_argument("simulate: the state must have nq entries");
  if (!q0.allFinite() || !qd0.allFinite()) throw std::invalid_argument("simulate: the initial state is not finite");
  if (!(t_end >= 0) || !std::isfinite(t_end)) throw std::invalid_argument("simulate: t_end must be finite and >= 0");
  if (!(o.output_step > 0) || !(o.max_step > 0)) throw std::invalid_argument("simulate: steps must be > 0");
  // A NaN or negative tolerance would make the controller accept any step (a
  // wrong trajectory, silently); a relative one of 1 or more accepts errors
  // as large as the state; both zero, no step. A zero one alone is pure
  // absolute (or relative) control.
  if (!(o.relative_tolerance >= 0 && o.relative_tolerance < 1) || !(o.absolute_tolerance >= 0) ||
      !std::isfinite(o.absolute_tolerance) || !(o.relative_tolerance > 0 || o.absolute_tolerance > 0)) {
    std::ostringstream os;
    os << "simulate: the error tolerances must be relative in [0, 1) and absolute finite and >= 0, not both 0, got "
          "relative " << o.relative_tolerance << ", absolute " << o.absolute_tolerance;
    throw std::invalid_argument(os.str());
  }
  if (!(o.max_steps >= 1))
    throw std::invalid_argument("simulate: max_steps must be at least 1, got " + std::to_string(o.max_steps));
  // A span that cannot be recorded or run: --to 1e308 grew memory without end.
  {
    const double samples = t_end / o.output_step, steps = t_end / o.max_step;
    std::ostringstream os;
    os.precision(3);
    if (samples > kMaxSimulationSamples)
      os << "simulate: " << t_end << " s recorded every " << o.output_step << " s is "
         << (std::isfinite(samples) ? "" : "over ") << (std::isfinite(samples) ? samples : DBL_MAX) << " samples, more than " << kMaxSimulationSamples << " (" << kMaxSimulationSamples * 16 * nq / 1e9
         << " GB of q and qd): shorten the span or record less often (output_step; Python output_step=)";
    else if (steps > kMaxSimulationSteps)
      os << "simulate: " << t_end << " s in steps of at most " << o.max_step << " s is at least "
         << (std::isfinite(steps) ? steps : DBL_MAX)
         << " steps, more than " << kMaxSimulationSteps << ": shorten the span or lengthen max_step";
    if (!os.str().empty()) throw std::invalid_argument(os.str());
  }
  // From a state that is no motion of the mechanism, the trajectory, its
  // drift and its energy balance would mean nothing.
  const MotionInconsistency c =
      o.allow_inconsistent_start ? MotionInconsistency{} : motion_inconsistency(m, q0, qd0);
  const char* allow = " (or allow an inconsistent start: allow_inconsistent_start; Python allow_inconsistent=True)";
  if (c.what == MotionInconsistency::What::Position)
    throw std::invalid_argument("simulate: the initial state's " + c.message +
                                "; assemble it first from its actuated values, seeded by it (C++ assemble, Python "
                                "forward_kinematics)" + allow);
  if (c.what != MotionInconsistency::What::None)
    throw std::invalid_argument("simulate: the initial state's " + c.message +
                                "; consistent_rates gives the rates the mechanism can have" + allow);
  ForwardDynamicsWorkspace ws(m);
  Eigen::VectorXd q(nq), qd(nq), qdd(nq), lambda(m.nc()), u(nu);
  // State: q, qd, input work, dissipated work.
  const double t0 = o.start_time;
  if (!std::isfinite(t0)) throw std::invalid_argument("simulate: the start time must be finite");
  ForwardDynamicsOptions at = o;  // at.time: the simulation's time
  auto system = [&](const State& x, State& dx, double t) {
    q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
    qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
    u.setZero();
    efforts(t0 + t, q, qd, u);
    try {
      at.time = t0 + t;
      forward_dynamics(m, q, qd, u, ws, qdd, lambda, at);
    } catch (const SingularConfigurationError& e) {
      std::ostringstream os;
      os << e.what() << ", at t = " << t0 + t << " s";
      throw SingularConfigurationError(os.str(), e.condition());
    } catch (const std::domain_error& e) {
      // The time, and the state's size: rates of 1e10 rad/s grow it beyond
      // double precision at a stage of a step, where the message blamed a
      // force element (same type: Python's ValueError, as before).
      std::ostringstream os;
      os.precision(3);
      const double q_max = nq ? q.cwiseAbs().maxCoeff() : 0.0, qd_max = nq ? qd.cwiseAbs().maxCoeff() : 0.0;
      os << "simulate: at t = " << t0 + t << " s (a stage of a step): " << e.what() << "; the state there: max |q| = "
         << q_max << ", max |qd| = " << qd_max;
      if (std::max(q_max, qd_max) > 1e100) os << " (rates or efforts far beyond the model's scale)";
      throw std::domain_error(os.str());
    }
    for (int i = 0; i < nq; ++i) {
      dx[i] = qd[i];
      dx[nq + i] = qdd[i];
    }
    double p_in = 0;
    for (int i = 0; i < nu; ++i) p_in += u[i] * qd[m.generated().actuated_coordinates[i]];
    dx[2 * nq] = p_in;
    // Dissipated power 2F = -Q_f . qd, from the friction forces forward_dynamics just evaluated.
    dx[2 * nq + 1] = -ws.friction.dot(qd);
    // The force elements' work and their dampers' part of it.
    dx[2 * nq + 2] = ws.applied.dot(qd);
    dx[2 * nq + 3] = m.has_forces() ? damping_power(m, q, qd) : 0.0;
  };
  State x(2 * nq + 4, 0.0);
  for (int i = 0; i < nq; ++i) {
    x[i] = q0[i];
    x[nq + i] = qd0[i];
  }
  SimulationResult r;
  auto record = [&](double t) {
    SimulationSample s;
    s.t = t0 + t;
    s.q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
    s.qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
    s.kinetic = kinetic_energy(m, s.q, s.qd);
    s.potential = potential_energy(m, s.q);
    s.input_work = x[2 * nq];
    s.dissipated_work = x[2 * nq + 1];
    s.spring_energy = spring_energy(m, s.q);
    s.force_work = x[2 * nq + 2];
    s.damping_work = x[2 * nq + 3];
    if (m.nc() > 0) {  // no constraints, no drift
      s.position_drift = constraints(m, s.q).cwiseAbs().maxCoeff();
      s.velocity_drift = (constraint_jacobian(m, s.q) * s.qd).cwiseAbs().maxCoeff();
    }
    r.samples.push_back(s);
  };
  auto stepper = odeint::make_controlled(o.absolute_tolerance, o.relative_tolerance, odeint::runge_kutta_cash_karp54<State>());
  double t = 0, dt = std::min(o.max_step, 1e-3);
  record(t);
  int next = 1;
  // The budget: steps the error control makes shorter than 1e-4 of
  // max_step (1e-6 s by default), at most max_steps of them. A long run at
  // ordinary step sizes never meets it (a 5100 s passive four-bar takes a
  // million steps of 5e-3 s); efforts of 1e12 make every step 1e-11 s.
  const double small_step = 1e-4 * o.max_step;
  long long small_steps = 0;
  while (t < t_end - 1e-12) {
    if (dt < small_step) ++small_steps;
    if (small_steps >= o.max_steps) {
      // The fastest coordinate says why the steps are small.
      Eigen::Index fastest = 0;
      const double rate = nq ? Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq).cwiseAbs().maxCoeff(&fastest) : 0.0;
      std::ostringstream os;
      os << "simulate: " << small_steps << " steps shorter than " << small_step << " s (1e-4 of max_step; max_steps "
         << o.max_steps << ") by t = " << t0 + t << " s of " << t0 + t_end << " s; the step size is now " << dt << " s";
      if (nq) os << ", the fastest coordinate " << m.generated().coordinate_names[fastest] << " at " << rate
                 << (m.generated().coordinate_is_angle[fastest] ? " rad/s" : " m/s");
      os << ": efforts or a state far beyond the model's scale, or a stiff motion, make the steps this small; raise "
            "max_steps (--max-steps) for a run that is meant";
      throw SimulationError(os.str());
    }
    const double t_out = std::min(t_end, next * o.output_step);
    dt = std::min({dt, o.max_step, t_out - t});
    if (stepper.try_step(system, x, t, dt) == odeint::success) {
      ++r.accepted_steps;
      if (o.stabilization == Stabilization::Projection) {
        q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
        qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
        try {
          project_onto_constraints(m, q, qd);
        } catch (const SimulationError& e) {
          std::ostringstream os;
          os << "simulate: at t = " << t0 + t << " s: " << e.what();
          throw SimulationError(os.str());
        }
        for (int i = 0; i < nq; ++i) {
          x[i] = q[i];
          x[nq + i] = qd[i];
        }
      }
      if (t >= t_out - 1e-12) {
        record(t);
        ++next;
      }
    } else {
      ++r.rejected_steps;
      if (dt < 1e-12) {
        std::ostringstream os;
        os << "simulate: the step size fell below 1e-12 s at t = " << t0 + t
           << " s: the error tolerances (absolute " << o.absolute_tolerance << ", relative " << o.relative_tolerance
           << ") cannot be met; the motion is too stiff or the efforts jump";
        throw SimulationError(os.str());
      }
    }
  }
  return r;
}

}  // namespace hybridyn
