// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 10 of its
// 10 entries below the diagonal, 20 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_fourbar_spring {

namespace {

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 5): Q column-major, d_j on its diagonal and L(i, j) below;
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
  const T c0_0 = Io::get(A, 0) + Io::get(B, 0) * Io::get(B, 0) + Io::get(B, 3) * Io::get(B, 3);
  const T c1_0 = Io::get(A, 1) + Io::get(B, 1) * Io::get(B, 0) + Io::get(B, 4) * Io::get(B, 3);
  const T c2_0 = Io::get(B, 2) * Io::get(B, 0) + Io::get(B, 5) * Io::get(B, 3);
  const T c3_0 = Io::get(B, 0);
  const T c4_0 = Io::get(B, 3);
  const T s0 = 1.0 / c0_0;
  ok = ok & Io::good(c0_0, s0, true);
  Io::put(inverse_pivot, 0, s0);
  Io::put(Q, 0, c0_0);
  const T l1_0 = c1_0 * s0;
  Io::put(Q, 1, l1_0);
  Io::put(Lt, 5, c1_0);
  const T l2_0 = c2_0 * s0;
  Io::put(Q, 2, l2_0);
  Io::put(Lt, 10, c2_0);
  const T l3_0 = c3_0 * s0;
  Io::put(Q, 3, l3_0);
  Io::put(Lt, 15, c3_0);
  const T l4_0 = c4_0 * s0;
  Io::put(Q, 4, l4_0);
  Io::put(Lt, 20, c4_0);
  // column 1
  const T c1_1 = Io::get(A, 4) + Io::get(B, 1) * Io::get(B, 1) + Io::get(B, 4) * Io::get(B, 4) - l1_0 * c1_0;
  const T c2_1 = Io::get(B, 2) * Io::get(B, 1) + Io::get(B, 5) * Io::get(B, 4) - l2_0 * c1_0;
  const T c3_1 = Io::get(B, 1) - l3_0 * c1_0;
  const T c4_1 = Io::get(B, 4) - l4_0 * c1_0;
  const T s1 = 1.0 / c1_1;
  ok = ok & Io::good(c1_1, s1, true);
  Io::put(inverse_pivot, 1, s1);
  Io::put(Q, 6, c1_1);
  const T l2_1 = c2_1 * s1;
  Io::put(Q, 7, l2_1);
  Io::put(Lt, 11, c2_1);
  const T l3_1 = c3_1 * s1;
  Io::put(Q, 8, l3_1);
  Io::put(Lt, 16, c3_1);
  const T l4_1 = c4_1 * s1;
  Io::put(Q, 9, l4_1);
  Io::put(Lt, 21, c4_1);
  // column 2
  const T c2_2 = Io::get(A, 8) + Io::get(B, 2) * Io::get(B, 2) + Io::get(B, 5) * Io::get(B, 5) - l2_0 * c2_0 - l2_1 * c2_1;
  const T c3_2 = Io::get(B, 2) - l3_0 * c2_0 - l3_1 * c2_1;
  const T c4_2 = Io::get(B, 5) - l4_0 * c2_0 - l4_1 * c2_1;
  const T s2 = 1.0 / c2_2;
  ok = ok & Io::good(c2_2, s2, true);
  Io::put(inverse_pivot, 2, s2);
  Io::put(Q, 12, c2_2);
  const T l3_2 = c3_2 * s2;
  Io::put(Q, 13, l3_2);
  Io::put(Lt, 17, c3_2);
  const T l4_2 = c4_2 * s2;
  Io::put(Q, 14, l4_2);
  Io::put(Lt, 22, c4_2);
  // column 3
  const T c3_3 = -(l3_0 * c3_0) - l3_1 * c3_1 - l3_2 * c3_2;
  const T c4_3 = -(l4_0 * c3_0) - l4_1 * c3_1 - l4_2 * c3_2;
  const T s3 = 1.0 / c3_3;
  ok = ok & Io::good(c3_3, s3, false);
  Io::put(inverse_pivot, 3, s3);
  Io::put(Q, 18, c3_3);
  const T l4_3 = c4_3 * s3;
  Io::put(Q, 19, l4_3);
  Io::put(Lt, 23, c4_3);
  // column 4
  const T c4_4 = -(l4_0 * c4_0) - l4_1 * c4_1 - l4_2 * c4_2 - l4_3 * c4_3;
  const T s4 = 1.0 / c4_4;
  ok = ok & Io::good(c4_4, s4, false);
  Io::put(inverse_pivot, 4, s4);
  Io::put(Q, 24, c4_4);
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
  const T w3 = Io::get(v, 3);
  const T w4 = Io::get(v, 4);
  const T w0 = Io::get(v, 0) + Io::get(B, 0) * w3 + Io::get(B, 3) * w4;
  const T w1 = Io::get(v, 1) + Io::get(B, 1) * w3 + Io::get(B, 4) * w4;
  const T w2 = Io::get(v, 2) + Io::get(B, 2) * w3 + Io::get(B, 5) * w4;
  const T y0 = w0;
  const T y1 = w1 - Io::get(Q, 1) * y0;
  const T y2 = w2 - Io::get(Q, 2) * y0 - Io::get(Q, 7) * y1;
  const T y3 = w3 - Io::get(Q, 3) * y0 - Io::get(Q, 8) * y1 - Io::get(Q, 13) * y2;
  const T y4 = w4 - Io::get(Q, 4) * y0 - Io::get(Q, 9) * y1 - Io::get(Q, 14) * y2 - Io::get(Q, 19) * y3;
  const T z4 = y4 * Io::get(inverse_pivot, 4);
  const T z3 = (y3 - Io::get(Lt, 23) * z4) * Io::get(inverse_pivot, 3);
  const T z2 = (y2 - Io::get(Lt, 22) * z4 - Io::get(Lt, 17) * z3) * Io::get(inverse_pivot, 2);
  const T z1 = (y1 - Io::get(Lt, 21) * z4 - Io::get(Lt, 16) * z3 - Io::get(Lt, 11) * z2) * Io::get(inverse_pivot, 1);
  const T z0 = (y0 - Io::get(Lt, 20) * z4 - Io::get(Lt, 15) * z3 - Io::get(Lt, 10) * z2 - Io::get(Lt, 5) * z1) * Io::get(inverse_pivot, 0);
  Io::put(x, 0, z0);
  Io::put(x, 1, z1);
  Io::put(x, 2, z2);
  Io::put(x, 3, -z3);
  Io::put(x, 4, -z4);
}

// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < 3 A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),
// and adds B entry plus_entry[p] times x[plus_x[p]].
constexpr int minus_start[] = {0, 2, 4, 5, 8, 11};
constexpr int minus_entry[] = {0, 1, 3, 4, 8, 0, 1, 2, 3, 4, 5};
constexpr int minus_x[] = {0, 1, 0, 1, 2, 0, 1, 2, 0, 1, 2};
constexpr int plus_start[] = {0, 2, 4, 6, 6, 6};
constexpr int plus_entry[] = {0, 3, 1, 4, 2, 5};
constexpr int plus_x[] = {3, 4, 3, 4, 3, 4};
constexpr hybridyn::kkt::Tables tables = {5, 3, minus_start, minus_entry, minus_x, plus_start, plus_entry, plus_x};

}  // namespace

unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<double, 1, 5>(
      [](auto... a) { return factor<double>(a...); },
      [](auto... a) { solve<double>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<hybridyn::Lane, hybridyn::kLanes, 5>(
      [](auto... a) { return factor<hybridyn::Lane>(a...); },
      [](auto... a) { solve<hybridyn::Lane>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}

}  // namespace hybridyn_fourbar_spring
