// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 27 of its
// 36 entries below the diagonal, 65 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_delta {

namespace {

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 9): Q column-major, d_j on its diagonal and L(i, j) below;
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
  const T c0_0 = Io::get(A, 0) + Io::get(B, 0) * Io::get(B, 0);
  const T c3_0 = Io::get(A, 3) + Io::get(B, 3) * Io::get(B, 0);
  const T c4_0 = Io::get(B, 4) * Io::get(B, 0);
  const T c5_0 = Io::get(A, 5) + Io::get(B, 5) * Io::get(B, 0);
  const T c6_0 = Io::get(B, 0);
  const T s0 = 1.0 / c0_0;
  ok = ok & Io::good(c0_0, s0, true);
  Io::put(inverse_pivot, 0, s0);
  Io::put(Q, 0, c0_0);
  Io::put(Q, 1, T{});
  Io::put(Lt, 9, T{});
  Io::put(Q, 2, T{});
  Io::put(Lt, 18, T{});
  const T l3_0 = c3_0 * s0;
  Io::put(Q, 3, l3_0);
  Io::put(Lt, 27, c3_0);
  const T l4_0 = c4_0 * s0;
  Io::put(Q, 4, l4_0);
  Io::put(Lt, 36, c4_0);
  const T l5_0 = c5_0 * s0;
  Io::put(Q, 5, l5_0);
  Io::put(Lt, 45, c5_0);
  const T l6_0 = c6_0 * s0;
  Io::put(Q, 6, l6_0);
  Io::put(Lt, 54, c6_0);
  Io::put(Q, 7, T{});
  Io::put(Lt, 63, T{});
  Io::put(Q, 8, T{});
  Io::put(Lt, 72, T{});
  // column 1
  const T c1_1 = Io::get(A, 7) + Io::get(B, 7) * Io::get(B, 7);
  const T c3_1 = Io::get(A, 9) + Io::get(B, 9) * Io::get(B, 7);
  const T c4_1 = Io::get(A, 10) + Io::get(B, 10) * Io::get(B, 7);
  const T c5_1 = Io::get(A, 11) + Io::get(B, 11) * Io::get(B, 7);
  const T c7_1 = Io::get(B, 7);
  const T s1 = 1.0 / c1_1;
  ok = ok & Io::good(c1_1, s1, true);
  Io::put(inverse_pivot, 1, s1);
  Io::put(Q, 10, c1_1);
  Io::put(Q, 11, T{});
  Io::put(Lt, 19, T{});
  const T l3_1 = c3_1 * s1;
  Io::put(Q, 12, l3_1);
  Io::put(Lt, 28, c3_1);
  const T l4_1 = c4_1 * s1;
  Io::put(Q, 13, l4_1);
  Io::put(Lt, 37, c4_1);
  const T l5_1 = c5_1 * s1;
  Io::put(Q, 14, l5_1);
  Io::put(Lt, 46, c5_1);
  Io::put(Q, 15, T{});
  Io::put(Lt, 55, T{});
  const T l7_1 = c7_1 * s1;
  Io::put(Q, 16, l7_1);
  Io::put(Lt, 64, c7_1);
  Io::put(Q, 17, T{});
  Io::put(Lt, 73, T{});
  // column 2
  const T c2_2 = Io::get(A, 14) + Io::get(B, 14) * Io::get(B, 14);
  const T c3_2 = Io::get(A, 15) + Io::get(B, 15) * Io::get(B, 14);
  const T c4_2 = Io::get(A, 16) + Io::get(B, 16) * Io::get(B, 14);
  const T c5_2 = Io::get(A, 17) + Io::get(B, 17) * Io::get(B, 14);
  const T c8_2 = Io::get(B, 14);
  const T s2 = 1.0 / c2_2;
  ok = ok & Io::good(c2_2, s2, true);
  Io::put(inverse_pivot, 2, s2);
  Io::put(Q, 20, c2_2);
  const T l3_2 = c3_2 * s2;
  Io::put(Q, 21, l3_2);
  Io::put(Lt, 29, c3_2);
  const T l4_2 = c4_2 * s2;
  Io::put(Q, 22, l4_2);
  Io::put(Lt, 38, c4_2);
  const T l5_2 = c5_2 * s2;
  Io::put(Q, 23, l5_2);
  Io::put(Lt, 47, c5_2);
  Io::put(Q, 24, T{});
  Io::put(Lt, 56, T{});
  Io::put(Q, 25, T{});
  Io::put(Lt, 65, T{});
  const T l8_2 = c8_2 * s2;
  Io::put(Q, 26, l8_2);
  Io::put(Lt, 74, c8_2);
  // column 3
  const T c3_3 = Io::get(A, 21) + Io::get(B, 3) * Io::get(B, 3) + Io::get(B, 9) * Io::get(B, 9) + Io::get(B, 15) * Io::get(B, 15) - l3_0 * c3_0 - l3_1 * c3_1 - l3_2 * c3_2;
  const T c4_3 = Io::get(B, 4) * Io::get(B, 3) + Io::get(B, 10) * Io::get(B, 9) + Io::get(B, 16) * Io::get(B, 15) - l4_0 * c3_0 - l4_1 * c3_1 - l4_2 * c3_2;
  const T c5_3 = Io::get(B, 5) * Io::get(B, 3) + Io::get(B, 11) * Io::get(B, 9) + Io::get(B, 17) * Io::get(B, 15) - l5_0 * c3_0 - l5_1 * c3_1 - l5_2 * c3_2;
  const T c6_3 = Io::get(B, 3) - l6_0 * c3_0;
  const T c7_3 = Io::get(B, 9) - l7_1 * c3_1;
  const T c8_3 = Io::get(B, 15) - l8_2 * c3_2;
  const T s3 = 1.0 / c3_3;
  ok = ok & Io::good(c3_3, s3, true);
  Io::put(inverse_pivot, 3, s3);
  Io::put(Q, 30, c3_3);
  const T l4_3 = c4_3 * s3;
  Io::put(Q, 31, l4_3);
  Io::put(Lt, 39, c4_3);
  const T l5_3 = c5_3 * s3;
  Io::put(Q, 32, l5_3);
  Io::put(Lt, 48, c5_3);
  const T l6_3 = c6_3 * s3;
  Io::put(Q, 33, l6_3);
  Io::put(Lt, 57, c6_3);
  const T l7_3 = c7_3 * s3;
  Io::put(Q, 34, l7_3);
  Io::put(Lt, 66, c7_3);
  const T l8_3 = c8_3 * s3;
  Io::put(Q, 35, l8_3);
  Io::put(Lt, 75, c8_3);
  // column 4
  const T c4_4 = Io::get(A, 28) + Io::get(B, 4) * Io::get(B, 4) + Io::get(B, 10) * Io::get(B, 10) + Io::get(B, 16) * Io::get(B, 16) - l4_0 * c4_0 - l4_1 * c4_1 - l4_2 * c4_2 - l4_3 * c4_3;
  const T c5_4 = Io::get(B, 5) * Io::get(B, 4) + Io::get(B, 11) * Io::get(B, 10) + Io::get(B, 17) * Io::get(B, 16) - l5_0 * c4_0 - l5_1 * c4_1 - l5_2 * c4_2 - l5_3 * c4_3;
  const T c6_4 = Io::get(B, 4) - l6_0 * c4_0 - l6_3 * c4_3;
  const T c7_4 = Io::get(B, 10) - l7_1 * c4_1 - l7_3 * c4_3;
  const T c8_4 = Io::get(B, 16) - l8_2 * c4_2 - l8_3 * c4_3;
  const T s4 = 1.0 / c4_4;
  ok = ok & Io::good(c4_4, s4, true);
  Io::put(inverse_pivot, 4, s4);
  Io::put(Q, 40, c4_4);
  const T l5_4 = c5_4 * s4;
  Io::put(Q, 41, l5_4);
  Io::put(Lt, 49, c5_4);
  const T l6_4 = c6_4 * s4;
  Io::put(Q, 42, l6_4);
  Io::put(Lt, 58, c6_4);
  const T l7_4 = c7_4 * s4;
  Io::put(Q, 43, l7_4);
  Io::put(Lt, 67, c7_4);
  const T l8_4 = c8_4 * s4;
  Io::put(Q, 44, l8_4);
  Io::put(Lt, 76, c8_4);
  // column 5
  const T c5_5 = Io::get(A, 35) + Io::get(B, 5) * Io::get(B, 5) + Io::get(B, 11) * Io::get(B, 11) + Io::get(B, 17) * Io::get(B, 17) - l5_0 * c5_0 - l5_1 * c5_1 - l5_2 * c5_2 - l5_3 * c5_3 - l5_4 * c5_4;
  const T c6_5 = Io::get(B, 5) - l6_0 * c5_0 - l6_3 * c5_3 - l6_4 * c5_4;
  const T c7_5 = Io::get(B, 11) - l7_1 * c5_1 - l7_3 * c5_3 - l7_4 * c5_4;
  const T c8_5 = Io::get(B, 17) - l8_2 * c5_2 - l8_3 * c5_3 - l8_4 * c5_4;
  const T s5 = 1.0 / c5_5;
  ok = ok & Io::good(c5_5, s5, true);
  Io::put(inverse_pivot, 5, s5);
  Io::put(Q, 50, c5_5);
  const T l6_5 = c6_5 * s5;
  Io::put(Q, 51, l6_5);
  Io::put(Lt, 59, c6_5);
  const T l7_5 = c7_5 * s5;
  Io::put(Q, 52, l7_5);
  Io::put(Lt, 68, c7_5);
  const T l8_5 = c8_5 * s5;
  Io::put(Q, 53, l8_5);
  Io::put(Lt, 77, c8_5);
  // column 6
  const T c6_6 = -(l6_0 * c6_0) - l6_3 * c6_3 - l6_4 * c6_4 - l6_5 * c6_5;
  const T c7_6 = -(l7_3 * c6_3) - l7_4 * c6_4 - l7_5 * c6_5;
  const T c8_6 = -(l8_3 * c6_3) - l8_4 * c6_4 - l8_5 * c6_5;
  const T s6 = 1.0 / c6_6;
  ok = ok & Io::good(c6_6, s6, false);
  Io::put(inverse_pivot, 6, s6);
  Io::put(Q, 60, c6_6);
  const T l7_6 = c7_6 * s6;
  Io::put(Q, 61, l7_6);
  Io::put(Lt, 69, c7_6);
  const T l8_6 = c8_6 * s6;
  Io::put(Q, 62, l8_6);
  Io::put(Lt, 78, c8_6);
  // column 7
  const T c7_7 = -(l7_1 * c7_1) - l7_3 * c7_3 - l7_4 * c7_4 - l7_5 * c7_5 - l7_6 * c7_6;
  const T c8_7 = -(l8_3 * c7_3) - l8_4 * c7_4 - l8_5 * c7_5 - l8_6 * c7_6;
  const T s7 = 1.0 / c7_7;
  ok = ok & Io::good(c7_7, s7, false);
  Io::put(inverse_pivot, 7, s7);
  Io::put(Q, 70, c7_7);
  const T l8_7 = c8_7 * s7;
  Io::put(Q, 71, l8_7);
  Io::put(Lt, 79, c8_7);
  // column 8
  const T c8_8 = -(l8_2 * c8_2) - l8_3 * c8_3 - l8_4 * c8_4 - l8_5 * c8_5 - l8_6 * c8_6 - l8_7 * c8_7;
  const T s8 = 1.0 / c8_8;
  ok = ok & Io::good(c8_8, s8, false);
  Io::put(inverse_pivot, 8, s8);
  Io::put(Q, 80, c8_8);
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
  const T w6 = Io::get(v, 6);
  const T w7 = Io::get(v, 7);
  const T w8 = Io::get(v, 8);
  const T w0 = Io::get(v, 0) + Io::get(B, 0) * w6;
  const T w1 = Io::get(v, 1) + Io::get(B, 7) * w7;
  const T w2 = Io::get(v, 2) + Io::get(B, 14) * w8;
  const T w3 = Io::get(v, 3) + Io::get(B, 3) * w6 + Io::get(B, 9) * w7 + Io::get(B, 15) * w8;
  const T w4 = Io::get(v, 4) + Io::get(B, 4) * w6 + Io::get(B, 10) * w7 + Io::get(B, 16) * w8;
  const T w5 = Io::get(v, 5) + Io::get(B, 5) * w6 + Io::get(B, 11) * w7 + Io::get(B, 17) * w8;
  const T y0 = w0;
  const T y1 = w1;
  const T y2 = w2;
  const T y3 = w3 - Io::get(Q, 3) * y0 - Io::get(Q, 12) * y1 - Io::get(Q, 21) * y2;
  const T y4 = w4 - Io::get(Q, 4) * y0 - Io::get(Q, 13) * y1 - Io::get(Q, 22) * y2 - Io::get(Q, 31) * y3;
  const T y5 = w5 - Io::get(Q, 5) * y0 - Io::get(Q, 14) * y1 - Io::get(Q, 23) * y2 - Io::get(Q, 32) * y3 - Io::get(Q, 41) * y4;
  const T y6 = w6 - Io::get(Q, 6) * y0 - Io::get(Q, 33) * y3 - Io::get(Q, 42) * y4 - Io::get(Q, 51) * y5;
  const T y7 = w7 - Io::get(Q, 16) * y1 - Io::get(Q, 34) * y3 - Io::get(Q, 43) * y4 - Io::get(Q, 52) * y5 - Io::get(Q, 61) * y6;
  const T y8 = w8 - Io::get(Q, 26) * y2 - Io::get(Q, 35) * y3 - Io::get(Q, 44) * y4 - Io::get(Q, 53) * y5 - Io::get(Q, 62) * y6 - Io::get(Q, 71) * y7;
  const T z8 = y8 * Io::get(inverse_pivot, 8);
  const T z7 = (y7 - Io::get(Lt, 79) * z8) * Io::get(inverse_pivot, 7);
  const T z6 = (y6 - Io::get(Lt, 78) * z8 - Io::get(Lt, 69) * z7) * Io::get(inverse_pivot, 6);
  const T z5 = (y5 - Io::get(Lt, 77) * z8 - Io::get(Lt, 68) * z7 - Io::get(Lt, 59) * z6) * Io::get(inverse_pivot, 5);
  const T z4 = (y4 - Io::get(Lt, 76) * z8 - Io::get(Lt, 67) * z7 - Io::get(Lt, 58) * z6 - Io::get(Lt, 49) * z5) * Io::get(inverse_pivot, 4);
  const T z3 = (y3 - Io::get(Lt, 75) * z8 - Io::get(Lt, 66) * z7 - Io::get(Lt, 57) * z6 - Io::get(Lt, 48) * z5 - Io::get(Lt, 39) * z4) * Io::get(inverse_pivot, 3);
  const T z2 = (y2 - Io::get(Lt, 74) * z8 - Io::get(Lt, 47) * z5 - Io::get(Lt, 38) * z4 - Io::get(Lt, 29) * z3) * Io::get(inverse_pivot, 2);
  const T z1 = (y1 - Io::get(Lt, 64) * z7 - Io::get(Lt, 46) * z5 - Io::get(Lt, 37) * z4 - Io::get(Lt, 28) * z3) * Io::get(inverse_pivot, 1);
  const T z0 = (y0 - Io::get(Lt, 54) * z6 - Io::get(Lt, 45) * z5 - Io::get(Lt, 36) * z4 - Io::get(Lt, 27) * z3) * Io::get(inverse_pivot, 0);
  Io::put(x, 0, z0);
  Io::put(x, 1, z1);
  Io::put(x, 2, z2);
  Io::put(x, 3, z3);
  Io::put(x, 4, z4);
  Io::put(x, 5, z5);
  Io::put(x, 6, -z6);
  Io::put(x, 7, -z7);
  Io::put(x, 8, -z8);
}

// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < 6 A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),
// and adds B entry plus_entry[p] times x[plus_x[p]].
constexpr int minus_start[] = {0, 3, 7, 11, 15, 18, 22, 26, 30, 34};
constexpr int minus_entry[] = {0, 3, 5, 7, 9, 10, 11, 14, 15, 16, 17, 18, 19, 20, 21, 25, 26, 28, 30, 31,
    32, 35, 0, 3, 4, 5, 7, 9, 10, 11, 14, 15, 16, 17};
constexpr int minus_x[] = {0, 3, 5, 1, 3, 4, 5, 2, 3, 4, 5, 0, 1, 2, 3, 1, 2, 4, 0, 1,
    2, 5, 0, 3, 4, 5, 1, 3, 4, 5, 2, 3, 4, 5};
constexpr int plus_start[] = {0, 1, 2, 3, 6, 9, 12, 12, 12, 12};
constexpr int plus_entry[] = {0, 7, 14, 3, 9, 15, 4, 10, 16, 5, 11, 17};
constexpr int plus_x[] = {6, 7, 8, 6, 7, 8, 6, 7, 8, 6, 7, 8};
constexpr hybridyn::kkt::Tables tables = {9, 6, minus_start, minus_entry, minus_x, plus_start, plus_entry, plus_x};

}  // namespace

unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<double, 1, 9>(
      [](auto... a) { return factor<double>(a...); },
      [](auto... a) { solve<double>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<hybridyn::Lane, hybridyn::kLanes, 9>(
      [](auto... a) { return factor<hybridyn::Lane>(a...); },
      [](auto... a) { solve<hybridyn::Lane>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}

}  // namespace hybridyn_delta
