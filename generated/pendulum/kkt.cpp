// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 1 of its
// 1 entries below the diagonal, 1 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_pendulum {

namespace {

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 2): Q column-major, d_j on its diagonal and L(i, j) below;
// Lt row i holds d_k L(i, k), k < i; inverse_pivot 1 / d. Q's diagonal and strict lower triangle and Lt's strict
// lower triangle are written (zeros where L has none); their upper triangles are not touched.
// Every column is computed; the result says for which samples every pivot had its sign and was finite.
template <class T>
unsigned factor(const double* A, const double* B, double* Q, double* Lt, double* inverse_pivot) noexcept {
  using Io = hybridyn::kkt::Io<T>;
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
  using Io = hybridyn::kkt::Io<T>;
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
constexpr hybridyn::kkt::Tables tables = {2, 2, minus_start, minus_entry, minus_x, plus_start, plus_entry, plus_x};

}  // namespace

unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<double, 1, 2>(
      [](auto... a) { return factor<double>(a...); },
      [](auto... a) { solve<double>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<hybridyn::Lane, hybridyn::kLanes, 2>(
      [](auto... a) { return factor<hybridyn::Lane>(a...); },
      [](auto... a) { solve<hybridyn::Lane>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}

}  // namespace hybridyn_pendulum
