// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 1 of its
// 1 entries below the diagonal, 1 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_pendulum {

namespace {

// One sample (double) or kLanes samples (hybridyn::Lane, arrays interleaved by lane): the same
// operations in the same order, so that each lane is, bit for bit, the one-sample call.
template <class T>
struct KktIo;
template <>
struct KktIo<double> {
  static double get(const double* x, int i) noexcept { return x[i]; }
  static void put(double* x, int i, double v) noexcept { x[i] = v; }
  static bool all() noexcept { return true; }
  // The pivot of the expected sign (d > 0 for a coordinate, < 0 for a constraint), it and its reciprocal finite.
  static bool good(double d, double s, bool positive) noexcept {
    const double signed_pivot = positive ? d : -d;
    return (signed_pivot > 0) & (signed_pivot - signed_pivot == 0) & (s - s == 0);
  }
  static unsigned bits(bool ok) noexcept { return ok ? 1u : 0u; }
};
template <>
struct KktIo<hybridyn::Lane> {
  using T = hybridyn::Lane;
  using Mask = decltype(T{} == T{});
  static T get(const double* x, int i) noexcept { return hybridyn::lanes::load(x + i * hybridyn::kLanes); }
  static void put(double* x, int i, T v) noexcept { hybridyn::lanes::store(x + i * hybridyn::kLanes, v); }
  static Mask all() noexcept { return T{} == T{}; }
  static Mask good(T d, T s, bool positive) noexcept {
    const T signed_pivot = positive ? d : -d;
    return (signed_pivot > 0) & (signed_pivot - signed_pivot == 0) & (s - s == 0);
  }
  static unsigned bits(Mask ok) noexcept {
    unsigned b = 0;
    for (int l = 0; l < hybridyn::kLanes; ++l) b |= (ok[l] != 0 ? 1u : 0u) << l;
    return b;
  }
};

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 2): Q column-major, d_j on its diagonal and L(i, j) below;
// Lt row i holds d_k L(i, k), k < i; inverse_pivot 1 / d. Q's diagonal and strict lower triangle and Lt's strict
// lower triangle are written (zeros where L has none); their upper triangles are not touched.
// Every column is computed; the result says for which samples every pivot had its sign and was finite.
template <class T>
unsigned factor(const double* A, const double* B, double* Q, double* Lt, double* inverse_pivot) noexcept {
  using Io = KktIo<T>;
  (void)A;
  (void)B;
  (void)Q;
  (void)Lt;  // not all read or written by every model
  auto ok = Io::all();
  // column 0
  const T c0_0 = Io::get(A, 0);
  const T c1_0 = Io::get(A, 1);
  const T s0 = 1.0 / c0_0;
  ok = ok & Io::good(c0_0, s0, true);
  Io::put(inverse_pivot, 0, s0);
  Io::put(Q, 0, c0_0);
  const T l1_0 = c1_0 * s0;
  Io::put(Q, 1, l1_0);
  Io::put(Lt, 2, c1_0);
  // column 1
  const T c1_1 = Io::get(A, 3) - l1_0 * c1_0;
  const T s1 = 1.0 / c1_1;
  ok = ok & Io::good(c1_1, s1, true);
  Io::put(inverse_pivot, 1, s1);
  Io::put(Q, 3, c1_1);
  return Io::bits(ok);
}

// x = K^-1 v for K = [A, -B^T; B, 0] from the factors above; v is read before x is written (x may be v).
template <class T>
void solve(const double* Q, const double* Lt, const double* B, const double* inverse_pivot, const double* v,
           double* x) noexcept {
  using Io = KktIo<T>;
  (void)Q;
  (void)Lt;
  (void)B;  // not all read by every model
  const T w0 = Io::get(v, 0);
  const T w1 = Io::get(v, 1);
  const T y0 = w0;
  const T y1 = w1 - Io::get(Q, 1) * y0;
  const T z1 = y1 * Io::get(inverse_pivot, 1);
  const T z0 = (y0 - Io::get(Lt, 2) * z1) * Io::get(inverse_pivot, 0);
  Io::put(x, 0, z0);
  Io::put(x, 1, z1);
}

// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < 2 A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),
// and adds B entry plus_entry[p] times x[plus_x[p]].
constexpr int minus_start[] = {0, 2, 4};
constexpr int minus_entry[] = {0, 1, 2, 3};
constexpr int minus_x[] = {0, 1, 0, 1};
constexpr int plus_start[] = {0, 0, 0};
constexpr int plus_entry[] = {0};
constexpr int plus_x[] = {0};

// r = v - K x with its sums in long double, for lanes l to l + P - 1 of S interleaved samples (S = 1: one
// sample), P = 1 or 2 lanes side by side (two x87 accumulation chains; an array of long double sums would
// live in memory): each lane's sums in the same order as one sample's.
template <int S, int P>
void residual(const double* A, const double* B, const double* x, const double* v, double* r, int l) noexcept {
  using L = long double;
  (void)B;  // not read by a model without constraints
  for (int i = 0; i < 2; ++i) {
    const double* K = i < 2 ? A : B;
    L s0 = v[i * S + l], s1 = P > 1 ? v[i * S + l + 1] : 0.0;
    for (int p = minus_start[i]; p < minus_start[i + 1]; ++p) {
      const double* k = K + minus_entry[p] * S + l;
      const double* y = x + minus_x[p] * S + l;
      s0 -= static_cast<L>(k[0]) * y[0];
      if (P > 1) s1 -= static_cast<L>(k[1]) * y[1];
    }
    for (int p = plus_start[i]; p < plus_start[i + 1]; ++p) {
      const double* k = B + plus_entry[p] * S + l;
      const double* y = x + plus_x[p] * S + l;
      s0 += static_cast<L>(k[0]) * y[0];
      if (P > 1) s1 += static_cast<L>(k[1]) * y[1];
    }
    r[i * S + l] = static_cast<double>(s0);
    if (P > 1) r[i * S + l + 1] = static_cast<double>(s1);
  }
}

template <class T, int S>
unsigned factor_and_solve(const double* A, const double* B, const double* rhs, double* Q, double* Lt,
                          double* inverse_pivot, double* x) noexcept {
  const unsigned regular = factor<T>(A, B, Q, Lt, inverse_pivot);
  if (!regular) return 0;
  solve<T>(Q, Lt, B, inverse_pivot, rhs, x);
  double r[2 * S], correction[2 * S];
  if (S == 1) residual<S, 1>(A, B, x, rhs, r, 0);
  else
    for (int l = 0; l < S; l += 2) residual<S, 2>(A, B, x, rhs, r, l);  // kLanes is even
  solve<T>(Q, Lt, B, inverse_pivot, r, correction);
  for (int i = 0; i < 2 * S; ++i) x[i] += correction[i];
  return regular;
}

}  // namespace

unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q, double* Lt,
                              double* inverse_pivot, double* x) noexcept {
  return factor_and_solve<double, 1>(A, B, rhs, Q, Lt, inverse_pivot, x);
}
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q, double* Lt,
                                    double* inverse_pivot, double* x) noexcept {
  return factor_and_solve<hybridyn::Lane, hybridyn::kLanes>(A, B, rhs, Q, Lt, inverse_pivot, x);
}

}  // namespace hybridyn_pendulum
