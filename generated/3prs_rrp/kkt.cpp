// Generated from 3prs_rrp.yaml (sha256 f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 125 of its
// 153 entries below the diagonal, 630 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_3prs_rrp {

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

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 18): Q column-major, d_j on its diagonal and L(i, j) below;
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
  const T c0_0 = Io::get(A, 0) + Io::get(B, 0) * Io::get(B, 0);
  const T c3_0 = Io::get(A, 3) + Io::get(B, 3) * Io::get(B, 0);
  const T c4_0 = Io::get(A, 4) + Io::get(B, 4) * Io::get(B, 0);
  const T c5_0 = Io::get(A, 5) + Io::get(B, 5) * Io::get(B, 0);
  const T c6_0 = Io::get(A, 6) + Io::get(B, 6) * Io::get(B, 0);
  const T c7_0 = Io::get(B, 7) * Io::get(B, 0);
  const T c8_0 = Io::get(A, 8) + Io::get(B, 8) * Io::get(B, 0);
  const T c12_0 = Io::get(B, 0);
  const T s0 = 1.0 / c0_0;
  ok = ok & Io::good(c0_0, s0, true);
  Io::put(inverse_pivot, 0, s0);
  Io::put(Q, 0, c0_0);
  Io::put(Q, 1, T{});
  Io::put(Lt, 18, T{});
  Io::put(Q, 2, T{});
  Io::put(Lt, 36, T{});
  const T l3_0 = c3_0 * s0;
  Io::put(Q, 3, l3_0);
  Io::put(Lt, 54, c3_0);
  const T l4_0 = c4_0 * s0;
  Io::put(Q, 4, l4_0);
  Io::put(Lt, 72, c4_0);
  const T l5_0 = c5_0 * s0;
  Io::put(Q, 5, l5_0);
  Io::put(Lt, 90, c5_0);
  const T l6_0 = c6_0 * s0;
  Io::put(Q, 6, l6_0);
  Io::put(Lt, 108, c6_0);
  const T l7_0 = c7_0 * s0;
  Io::put(Q, 7, l7_0);
  Io::put(Lt, 126, c7_0);
  const T l8_0 = c8_0 * s0;
  Io::put(Q, 8, l8_0);
  Io::put(Lt, 144, c8_0);
  Io::put(Q, 9, T{});
  Io::put(Lt, 162, T{});
  Io::put(Q, 10, T{});
  Io::put(Lt, 180, T{});
  Io::put(Q, 11, T{});
  Io::put(Lt, 198, T{});
  const T l12_0 = c12_0 * s0;
  Io::put(Q, 12, l12_0);
  Io::put(Lt, 216, c12_0);
  Io::put(Q, 13, T{});
  Io::put(Lt, 234, T{});
  Io::put(Q, 14, T{});
  Io::put(Lt, 252, T{});
  Io::put(Q, 15, T{});
  Io::put(Lt, 270, T{});
  Io::put(Q, 16, T{});
  Io::put(Lt, 288, T{});
  Io::put(Q, 17, T{});
  Io::put(Lt, 306, T{});
  // column 1
  const T c1_1 = Io::get(A, 13) + Io::get(B, 13) * Io::get(B, 13);
  const T c3_1 = Io::get(A, 15) + Io::get(B, 15) * Io::get(B, 13);
  const T c4_1 = Io::get(A, 16) + Io::get(B, 16) * Io::get(B, 13);
  const T c5_1 = Io::get(A, 17) + Io::get(B, 17) * Io::get(B, 13);
  const T c6_1 = Io::get(A, 18) + Io::get(B, 18) * Io::get(B, 13);
  const T c7_1 = Io::get(A, 19) + Io::get(B, 19) * Io::get(B, 13);
  const T c8_1 = Io::get(A, 20) + Io::get(B, 20) * Io::get(B, 13);
  const T c13_1 = Io::get(B, 13);
  const T s1 = 1.0 / c1_1;
  ok = ok & Io::good(c1_1, s1, true);
  Io::put(inverse_pivot, 1, s1);
  Io::put(Q, 19, c1_1);
  Io::put(Q, 20, T{});
  Io::put(Lt, 37, T{});
  const T l3_1 = c3_1 * s1;
  Io::put(Q, 21, l3_1);
  Io::put(Lt, 55, c3_1);
  const T l4_1 = c4_1 * s1;
  Io::put(Q, 22, l4_1);
  Io::put(Lt, 73, c4_1);
  const T l5_1 = c5_1 * s1;
  Io::put(Q, 23, l5_1);
  Io::put(Lt, 91, c5_1);
  const T l6_1 = c6_1 * s1;
  Io::put(Q, 24, l6_1);
  Io::put(Lt, 109, c6_1);
  const T l7_1 = c7_1 * s1;
  Io::put(Q, 25, l7_1);
  Io::put(Lt, 127, c7_1);
  const T l8_1 = c8_1 * s1;
  Io::put(Q, 26, l8_1);
  Io::put(Lt, 145, c8_1);
  Io::put(Q, 27, T{});
  Io::put(Lt, 163, T{});
  Io::put(Q, 28, T{});
  Io::put(Lt, 181, T{});
  Io::put(Q, 29, T{});
  Io::put(Lt, 199, T{});
  Io::put(Q, 30, T{});
  Io::put(Lt, 217, T{});
  const T l13_1 = c13_1 * s1;
  Io::put(Q, 31, l13_1);
  Io::put(Lt, 235, c13_1);
  Io::put(Q, 32, T{});
  Io::put(Lt, 253, T{});
  Io::put(Q, 33, T{});
  Io::put(Lt, 271, T{});
  Io::put(Q, 34, T{});
  Io::put(Lt, 289, T{});
  Io::put(Q, 35, T{});
  Io::put(Lt, 307, T{});
  // column 2
  const T c2_2 = Io::get(A, 26) + Io::get(B, 26) * Io::get(B, 26);
  const T c3_2 = Io::get(A, 27) + Io::get(B, 27) * Io::get(B, 26);
  const T c4_2 = Io::get(A, 28) + Io::get(B, 28) * Io::get(B, 26);
  const T c5_2 = Io::get(A, 29) + Io::get(B, 29) * Io::get(B, 26);
  const T c6_2 = Io::get(A, 30) + Io::get(B, 30) * Io::get(B, 26);
  const T c7_2 = Io::get(A, 31) + Io::get(B, 31) * Io::get(B, 26);
  const T c8_2 = Io::get(A, 32) + Io::get(B, 32) * Io::get(B, 26);
  const T c14_2 = Io::get(B, 26);
  const T s2 = 1.0 / c2_2;
  ok = ok & Io::good(c2_2, s2, true);
  Io::put(inverse_pivot, 2, s2);
  Io::put(Q, 38, c2_2);
  const T l3_2 = c3_2 * s2;
  Io::put(Q, 39, l3_2);
  Io::put(Lt, 56, c3_2);
  const T l4_2 = c4_2 * s2;
  Io::put(Q, 40, l4_2);
  Io::put(Lt, 74, c4_2);
  const T l5_2 = c5_2 * s2;
  Io::put(Q, 41, l5_2);
  Io::put(Lt, 92, c5_2);
  const T l6_2 = c6_2 * s2;
  Io::put(Q, 42, l6_2);
  Io::put(Lt, 110, c6_2);
  const T l7_2 = c7_2 * s2;
  Io::put(Q, 43, l7_2);
  Io::put(Lt, 128, c7_2);
  const T l8_2 = c8_2 * s2;
  Io::put(Q, 44, l8_2);
  Io::put(Lt, 146, c8_2);
  Io::put(Q, 45, T{});
  Io::put(Lt, 164, T{});
  Io::put(Q, 46, T{});
  Io::put(Lt, 182, T{});
  Io::put(Q, 47, T{});
  Io::put(Lt, 200, T{});
  Io::put(Q, 48, T{});
  Io::put(Lt, 218, T{});
  Io::put(Q, 49, T{});
  Io::put(Lt, 236, T{});
  const T l14_2 = c14_2 * s2;
  Io::put(Q, 50, l14_2);
  Io::put(Lt, 254, c14_2);
  Io::put(Q, 51, T{});
  Io::put(Lt, 272, T{});
  Io::put(Q, 52, T{});
  Io::put(Lt, 290, T{});
  Io::put(Q, 53, T{});
  Io::put(Lt, 308, T{});
  // column 3
  const T c3_3 = Io::get(A, 39) + Io::get(B, 3) * Io::get(B, 3) + Io::get(B, 15) * Io::get(B, 15) + Io::get(B, 27) * Io::get(B, 27) + Io::get(B, 51) * Io::get(B, 51) + Io::get(B, 63) * Io::get(B, 63) - l3_0 * c3_0 - l3_1 * c3_1 - l3_2 * c3_2;
  const T c4_3 = Io::get(A, 40) + Io::get(B, 4) * Io::get(B, 3) + Io::get(B, 16) * Io::get(B, 15) + Io::get(B, 28) * Io::get(B, 27) + Io::get(B, 52) * Io::get(B, 51) + Io::get(B, 64) * Io::get(B, 63) - l4_0 * c3_0 - l4_1 * c3_1 - l4_2 * c3_2;
  const T c5_3 = Io::get(A, 41) + Io::get(B, 5) * Io::get(B, 3) + Io::get(B, 17) * Io::get(B, 15) + Io::get(B, 29) * Io::get(B, 27) + Io::get(B, 53) * Io::get(B, 51) + Io::get(B, 65) * Io::get(B, 63) - l5_0 * c3_0 - l5_1 * c3_1 - l5_2 * c3_2;
  const T c6_3 = Io::get(A, 42) + Io::get(B, 6) * Io::get(B, 3) + Io::get(B, 18) * Io::get(B, 15) + Io::get(B, 30) * Io::get(B, 27) + Io::get(B, 54) * Io::get(B, 51) + Io::get(B, 66) * Io::get(B, 63) - l6_0 * c3_0 - l6_1 * c3_1 - l6_2 * c3_2;
  const T c7_3 = Io::get(B, 7) * Io::get(B, 3) + Io::get(B, 19) * Io::get(B, 15) + Io::get(B, 31) * Io::get(B, 27) + Io::get(B, 55) * Io::get(B, 51) + Io::get(B, 67) * Io::get(B, 63) - l7_0 * c3_0 - l7_1 * c3_1 - l7_2 * c3_2;
  const T c8_3 = Io::get(A, 44) + Io::get(B, 8) * Io::get(B, 3) + Io::get(B, 20) * Io::get(B, 15) + Io::get(B, 32) * Io::get(B, 27) - l8_0 * c3_0 - l8_1 * c3_1 - l8_2 * c3_2;
  const T c9_3 = Io::get(A, 45);
  const T c10_3 = Io::get(A, 46);
  const T c11_3 = Io::get(A, 47);
  const T c12_3 = Io::get(B, 3) - l12_0 * c3_0;
  const T c13_3 = Io::get(B, 15) - l13_1 * c3_1;
  const T c14_3 = Io::get(B, 27) - l14_2 * c3_2;
  const T c16_3 = Io::get(B, 51);
  const T c17_3 = Io::get(B, 63);
  const T s3 = 1.0 / c3_3;
  ok = ok & Io::good(c3_3, s3, true);
  Io::put(inverse_pivot, 3, s3);
  Io::put(Q, 57, c3_3);
  const T l4_3 = c4_3 * s3;
  Io::put(Q, 58, l4_3);
  Io::put(Lt, 75, c4_3);
  const T l5_3 = c5_3 * s3;
  Io::put(Q, 59, l5_3);
  Io::put(Lt, 93, c5_3);
  const T l6_3 = c6_3 * s3;
  Io::put(Q, 60, l6_3);
  Io::put(Lt, 111, c6_3);
  const T l7_3 = c7_3 * s3;
  Io::put(Q, 61, l7_3);
  Io::put(Lt, 129, c7_3);
  const T l8_3 = c8_3 * s3;
  Io::put(Q, 62, l8_3);
  Io::put(Lt, 147, c8_3);
  const T l9_3 = c9_3 * s3;
  Io::put(Q, 63, l9_3);
  Io::put(Lt, 165, c9_3);
  const T l10_3 = c10_3 * s3;
  Io::put(Q, 64, l10_3);
  Io::put(Lt, 183, c10_3);
  const T l11_3 = c11_3 * s3;
  Io::put(Q, 65, l11_3);
  Io::put(Lt, 201, c11_3);
  const T l12_3 = c12_3 * s3;
  Io::put(Q, 66, l12_3);
  Io::put(Lt, 219, c12_3);
  const T l13_3 = c13_3 * s3;
  Io::put(Q, 67, l13_3);
  Io::put(Lt, 237, c13_3);
  const T l14_3 = c14_3 * s3;
  Io::put(Q, 68, l14_3);
  Io::put(Lt, 255, c14_3);
  Io::put(Q, 69, T{});
  Io::put(Lt, 273, T{});
  const T l16_3 = c16_3 * s3;
  Io::put(Q, 70, l16_3);
  Io::put(Lt, 291, c16_3);
  const T l17_3 = c17_3 * s3;
  Io::put(Q, 71, l17_3);
  Io::put(Lt, 309, c17_3);
  // column 4
  const T c4_4 = Io::get(A, 52) + Io::get(B, 4) * Io::get(B, 4) + Io::get(B, 16) * Io::get(B, 16) + Io::get(B, 28) * Io::get(B, 28) + Io::get(B, 40) * Io::get(B, 40) + Io::get(B, 52) * Io::get(B, 52) + Io::get(B, 64) * Io::get(B, 64) - l4_0 * c4_0 - l4_1 * c4_1 - l4_2 * c4_2 - l4_3 * c4_3;
  const T c5_4 = Io::get(A, 53) + Io::get(B, 5) * Io::get(B, 4) + Io::get(B, 17) * Io::get(B, 16) + Io::get(B, 29) * Io::get(B, 28) + Io::get(B, 41) * Io::get(B, 40) + Io::get(B, 53) * Io::get(B, 52) + Io::get(B, 65) * Io::get(B, 64) - l5_0 * c4_0 - l5_1 * c4_1 - l5_2 * c4_2 - l5_3 * c4_3;
  const T c6_4 = Io::get(A, 54) + Io::get(B, 6) * Io::get(B, 4) + Io::get(B, 18) * Io::get(B, 16) + Io::get(B, 30) * Io::get(B, 28) + Io::get(B, 54) * Io::get(B, 52) + Io::get(B, 66) * Io::get(B, 64) - l6_0 * c4_0 - l6_1 * c4_1 - l6_2 * c4_2 - l6_3 * c4_3;
  const T c7_4 = Io::get(A, 55) + Io::get(B, 7) * Io::get(B, 4) + Io::get(B, 19) * Io::get(B, 16) + Io::get(B, 31) * Io::get(B, 28) + Io::get(B, 43) * Io::get(B, 40) + Io::get(B, 55) * Io::get(B, 52) + Io::get(B, 67) * Io::get(B, 64) - l7_0 * c4_0 - l7_1 * c4_1 - l7_2 * c4_2 - l7_3 * c4_3;
  const T c8_4 = Io::get(A, 56) + Io::get(B, 8) * Io::get(B, 4) + Io::get(B, 20) * Io::get(B, 16) + Io::get(B, 32) * Io::get(B, 28) - l8_0 * c4_0 - l8_1 * c4_1 - l8_2 * c4_2 - l8_3 * c4_3;
  const T c9_4 = Io::get(A, 57) - l9_3 * c4_3;
  const T c10_4 = Io::get(A, 58) - l10_3 * c4_3;
  const T c11_4 = Io::get(A, 59) - l11_3 * c4_3;
  const T c12_4 = Io::get(B, 4) - l12_0 * c4_0 - l12_3 * c4_3;
  const T c13_4 = Io::get(B, 16) - l13_1 * c4_1 - l13_3 * c4_3;
  const T c14_4 = Io::get(B, 28) - l14_2 * c4_2 - l14_3 * c4_3;
  const T c15_4 = Io::get(B, 40);
  const T c16_4 = Io::get(B, 52) - l16_3 * c4_3;
  const T c17_4 = Io::get(B, 64) - l17_3 * c4_3;
  const T s4 = 1.0 / c4_4;
  ok = ok & Io::good(c4_4, s4, true);
  Io::put(inverse_pivot, 4, s4);
  Io::put(Q, 76, c4_4);
  const T l5_4 = c5_4 * s4;
  Io::put(Q, 77, l5_4);
  Io::put(Lt, 94, c5_4);
  const T l6_4 = c6_4 * s4;
  Io::put(Q, 78, l6_4);
  Io::put(Lt, 112, c6_4);
  const T l7_4 = c7_4 * s4;
  Io::put(Q, 79, l7_4);
  Io::put(Lt, 130, c7_4);
  const T l8_4 = c8_4 * s4;
  Io::put(Q, 80, l8_4);
  Io::put(Lt, 148, c8_4);
  const T l9_4 = c9_4 * s4;
  Io::put(Q, 81, l9_4);
  Io::put(Lt, 166, c9_4);
  const T l10_4 = c10_4 * s4;
  Io::put(Q, 82, l10_4);
  Io::put(Lt, 184, c10_4);
  const T l11_4 = c11_4 * s4;
  Io::put(Q, 83, l11_4);
  Io::put(Lt, 202, c11_4);
  const T l12_4 = c12_4 * s4;
  Io::put(Q, 84, l12_4);
  Io::put(Lt, 220, c12_4);
  const T l13_4 = c13_4 * s4;
  Io::put(Q, 85, l13_4);
  Io::put(Lt, 238, c13_4);
  const T l14_4 = c14_4 * s4;
  Io::put(Q, 86, l14_4);
  Io::put(Lt, 256, c14_4);
  const T l15_4 = c15_4 * s4;
  Io::put(Q, 87, l15_4);
  Io::put(Lt, 274, c15_4);
  const T l16_4 = c16_4 * s4;
  Io::put(Q, 88, l16_4);
  Io::put(Lt, 292, c16_4);
  const T l17_4 = c17_4 * s4;
  Io::put(Q, 89, l17_4);
  Io::put(Lt, 310, c17_4);
  // column 5
  const T c5_5 = Io::get(A, 65) + Io::get(B, 5) * Io::get(B, 5) + Io::get(B, 17) * Io::get(B, 17) + Io::get(B, 29) * Io::get(B, 29) + Io::get(B, 41) * Io::get(B, 41) + Io::get(B, 53) * Io::get(B, 53) + Io::get(B, 65) * Io::get(B, 65) - l5_0 * c5_0 - l5_1 * c5_1 - l5_2 * c5_2 - l5_3 * c5_3 - l5_4 * c5_4;
  const T c6_5 = Io::get(A, 66) + Io::get(B, 6) * Io::get(B, 5) + Io::get(B, 18) * Io::get(B, 17) + Io::get(B, 30) * Io::get(B, 29) + Io::get(B, 54) * Io::get(B, 53) + Io::get(B, 66) * Io::get(B, 65) - l6_0 * c5_0 - l6_1 * c5_1 - l6_2 * c5_2 - l6_3 * c5_3 - l6_4 * c5_4;
  const T c7_5 = Io::get(A, 67) + Io::get(B, 7) * Io::get(B, 5) + Io::get(B, 19) * Io::get(B, 17) + Io::get(B, 31) * Io::get(B, 29) + Io::get(B, 43) * Io::get(B, 41) + Io::get(B, 55) * Io::get(B, 53) + Io::get(B, 67) * Io::get(B, 65) - l7_0 * c5_0 - l7_1 * c5_1 - l7_2 * c5_2 - l7_3 * c5_3 - l7_4 * c5_4;
  const T c8_5 = Io::get(A, 68) + Io::get(B, 8) * Io::get(B, 5) + Io::get(B, 20) * Io::get(B, 17) + Io::get(B, 32) * Io::get(B, 29) - l8_0 * c5_0 - l8_1 * c5_1 - l8_2 * c5_2 - l8_3 * c5_3 - l8_4 * c5_4;
  const T c9_5 = Io::get(A, 69) - l9_3 * c5_3 - l9_4 * c5_4;
  const T c10_5 = Io::get(A, 70) - l10_3 * c5_3 - l10_4 * c5_4;
  const T c11_5 = Io::get(A, 71) - l11_3 * c5_3 - l11_4 * c5_4;
  const T c12_5 = Io::get(B, 5) - l12_0 * c5_0 - l12_3 * c5_3 - l12_4 * c5_4;
  const T c13_5 = Io::get(B, 17) - l13_1 * c5_1 - l13_3 * c5_3 - l13_4 * c5_4;
  const T c14_5 = Io::get(B, 29) - l14_2 * c5_2 - l14_3 * c5_3 - l14_4 * c5_4;
  const T c15_5 = Io::get(B, 41) - l15_4 * c5_4;
  const T c16_5 = Io::get(B, 53) - l16_3 * c5_3 - l16_4 * c5_4;
  const T c17_5 = Io::get(B, 65) - l17_3 * c5_3 - l17_4 * c5_4;
  const T s5 = 1.0 / c5_5;
  ok = ok & Io::good(c5_5, s5, true);
  Io::put(inverse_pivot, 5, s5);
  Io::put(Q, 95, c5_5);
  const T l6_5 = c6_5 * s5;
  Io::put(Q, 96, l6_5);
  Io::put(Lt, 113, c6_5);
  const T l7_5 = c7_5 * s5;
  Io::put(Q, 97, l7_5);
  Io::put(Lt, 131, c7_5);
  const T l8_5 = c8_5 * s5;
  Io::put(Q, 98, l8_5);
  Io::put(Lt, 149, c8_5);
  const T l9_5 = c9_5 * s5;
  Io::put(Q, 99, l9_5);
  Io::put(Lt, 167, c9_5);
  const T l10_5 = c10_5 * s5;
  Io::put(Q, 100, l10_5);
  Io::put(Lt, 185, c10_5);
  const T l11_5 = c11_5 * s5;
  Io::put(Q, 101, l11_5);
  Io::put(Lt, 203, c11_5);
  const T l12_5 = c12_5 * s5;
  Io::put(Q, 102, l12_5);
  Io::put(Lt, 221, c12_5);
  const T l13_5 = c13_5 * s5;
  Io::put(Q, 103, l13_5);
  Io::put(Lt, 239, c13_5);
  const T l14_5 = c14_5 * s5;
  Io::put(Q, 104, l14_5);
  Io::put(Lt, 257, c14_5);
  const T l15_5 = c15_5 * s5;
  Io::put(Q, 105, l15_5);
  Io::put(Lt, 275, c15_5);
  const T l16_5 = c16_5 * s5;
  Io::put(Q, 106, l16_5);
  Io::put(Lt, 293, c16_5);
  const T l17_5 = c17_5 * s5;
  Io::put(Q, 107, l17_5);
  Io::put(Lt, 311, c17_5);
  // column 6
  const T c6_6 = Io::get(A, 78) + Io::get(B, 6) * Io::get(B, 6) + Io::get(B, 18) * Io::get(B, 18) + Io::get(B, 30) * Io::get(B, 30) + Io::get(B, 54) * Io::get(B, 54) + Io::get(B, 66) * Io::get(B, 66) - l6_0 * c6_0 - l6_1 * c6_1 - l6_2 * c6_2 - l6_3 * c6_3 - l6_4 * c6_4 - l6_5 * c6_5;
  const T c7_6 = Io::get(B, 7) * Io::get(B, 6) + Io::get(B, 19) * Io::get(B, 18) + Io::get(B, 31) * Io::get(B, 30) + Io::get(B, 55) * Io::get(B, 54) + Io::get(B, 67) * Io::get(B, 66) - l7_0 * c6_0 - l7_1 * c6_1 - l7_2 * c6_2 - l7_3 * c6_3 - l7_4 * c6_4 - l7_5 * c6_5;
  const T c8_6 = Io::get(B, 8) * Io::get(B, 6) + Io::get(B, 20) * Io::get(B, 18) + Io::get(B, 32) * Io::get(B, 30) - l8_0 * c6_0 - l8_1 * c6_1 - l8_2 * c6_2 - l8_3 * c6_3 - l8_4 * c6_4 - l8_5 * c6_5;
  const T c9_6 = Io::get(A, 81) - l9_3 * c6_3 - l9_4 * c6_4 - l9_5 * c6_5;
  const T c10_6 = Io::get(A, 82) - l10_3 * c6_3 - l10_4 * c6_4 - l10_5 * c6_5;
  const T c11_6 = Io::get(A, 83) - l11_3 * c6_3 - l11_4 * c6_4 - l11_5 * c6_5;
  const T c12_6 = Io::get(B, 6) - l12_0 * c6_0 - l12_3 * c6_3 - l12_4 * c6_4 - l12_5 * c6_5;
  const T c13_6 = Io::get(B, 18) - l13_1 * c6_1 - l13_3 * c6_3 - l13_4 * c6_4 - l13_5 * c6_5;
  const T c14_6 = Io::get(B, 30) - l14_2 * c6_2 - l14_3 * c6_3 - l14_4 * c6_4 - l14_5 * c6_5;
  const T c15_6 = -(l15_4 * c6_4) - l15_5 * c6_5;
  const T c16_6 = Io::get(B, 54) - l16_3 * c6_3 - l16_4 * c6_4 - l16_5 * c6_5;
  const T c17_6 = Io::get(B, 66) - l17_3 * c6_3 - l17_4 * c6_4 - l17_5 * c6_5;
  const T s6 = 1.0 / c6_6;
  ok = ok & Io::good(c6_6, s6, true);
  Io::put(inverse_pivot, 6, s6);
  Io::put(Q, 114, c6_6);
  const T l7_6 = c7_6 * s6;
  Io::put(Q, 115, l7_6);
  Io::put(Lt, 132, c7_6);
  const T l8_6 = c8_6 * s6;
  Io::put(Q, 116, l8_6);
  Io::put(Lt, 150, c8_6);
  const T l9_6 = c9_6 * s6;
  Io::put(Q, 117, l9_6);
  Io::put(Lt, 168, c9_6);
  const T l10_6 = c10_6 * s6;
  Io::put(Q, 118, l10_6);
  Io::put(Lt, 186, c10_6);
  const T l11_6 = c11_6 * s6;
  Io::put(Q, 119, l11_6);
  Io::put(Lt, 204, c11_6);
  const T l12_6 = c12_6 * s6;
  Io::put(Q, 120, l12_6);
  Io::put(Lt, 222, c12_6);
  const T l13_6 = c13_6 * s6;
  Io::put(Q, 121, l13_6);
  Io::put(Lt, 240, c13_6);
  const T l14_6 = c14_6 * s6;
  Io::put(Q, 122, l14_6);
  Io::put(Lt, 258, c14_6);
  const T l15_6 = c15_6 * s6;
  Io::put(Q, 123, l15_6);
  Io::put(Lt, 276, c15_6);
  const T l16_6 = c16_6 * s6;
  Io::put(Q, 124, l16_6);
  Io::put(Lt, 294, c16_6);
  const T l17_6 = c17_6 * s6;
  Io::put(Q, 125, l17_6);
  Io::put(Lt, 312, c17_6);
  // column 7
  const T c7_7 = Io::get(A, 91) + Io::get(B, 7) * Io::get(B, 7) + Io::get(B, 19) * Io::get(B, 19) + Io::get(B, 31) * Io::get(B, 31) + Io::get(B, 43) * Io::get(B, 43) + Io::get(B, 55) * Io::get(B, 55) + Io::get(B, 67) * Io::get(B, 67) - l7_0 * c7_0 - l7_1 * c7_1 - l7_2 * c7_2 - l7_3 * c7_3 - l7_4 * c7_4 - l7_5 * c7_5 - l7_6 * c7_6;
  const T c8_7 = Io::get(B, 8) * Io::get(B, 7) + Io::get(B, 20) * Io::get(B, 19) + Io::get(B, 32) * Io::get(B, 31) - l8_0 * c7_0 - l8_1 * c7_1 - l8_2 * c7_2 - l8_3 * c7_3 - l8_4 * c7_4 - l8_5 * c7_5 - l8_6 * c7_6;
  const T c9_7 = Io::get(A, 93) - l9_3 * c7_3 - l9_4 * c7_4 - l9_5 * c7_5 - l9_6 * c7_6;
  const T c10_7 = Io::get(A, 94) - l10_3 * c7_3 - l10_4 * c7_4 - l10_5 * c7_5 - l10_6 * c7_6;
  const T c11_7 = Io::get(A, 95) - l11_3 * c7_3 - l11_4 * c7_4 - l11_5 * c7_5 - l11_6 * c7_6;
  const T c12_7 = Io::get(B, 7) - l12_0 * c7_0 - l12_3 * c7_3 - l12_4 * c7_4 - l12_5 * c7_5 - l12_6 * c7_6;
  const T c13_7 = Io::get(B, 19) - l13_1 * c7_1 - l13_3 * c7_3 - l13_4 * c7_4 - l13_5 * c7_5 - l13_6 * c7_6;
  const T c14_7 = Io::get(B, 31) - l14_2 * c7_2 - l14_3 * c7_3 - l14_4 * c7_4 - l14_5 * c7_5 - l14_6 * c7_6;
  const T c15_7 = Io::get(B, 43) - l15_4 * c7_4 - l15_5 * c7_5 - l15_6 * c7_6;
  const T c16_7 = Io::get(B, 55) - l16_3 * c7_3 - l16_4 * c7_4 - l16_5 * c7_5 - l16_6 * c7_6;
  const T c17_7 = Io::get(B, 67) - l17_3 * c7_3 - l17_4 * c7_4 - l17_5 * c7_5 - l17_6 * c7_6;
  const T s7 = 1.0 / c7_7;
  ok = ok & Io::good(c7_7, s7, true);
  Io::put(inverse_pivot, 7, s7);
  Io::put(Q, 133, c7_7);
  const T l8_7 = c8_7 * s7;
  Io::put(Q, 134, l8_7);
  Io::put(Lt, 151, c8_7);
  const T l9_7 = c9_7 * s7;
  Io::put(Q, 135, l9_7);
  Io::put(Lt, 169, c9_7);
  const T l10_7 = c10_7 * s7;
  Io::put(Q, 136, l10_7);
  Io::put(Lt, 187, c10_7);
  const T l11_7 = c11_7 * s7;
  Io::put(Q, 137, l11_7);
  Io::put(Lt, 205, c11_7);
  const T l12_7 = c12_7 * s7;
  Io::put(Q, 138, l12_7);
  Io::put(Lt, 223, c12_7);
  const T l13_7 = c13_7 * s7;
  Io::put(Q, 139, l13_7);
  Io::put(Lt, 241, c13_7);
  const T l14_7 = c14_7 * s7;
  Io::put(Q, 140, l14_7);
  Io::put(Lt, 259, c14_7);
  const T l15_7 = c15_7 * s7;
  Io::put(Q, 141, l15_7);
  Io::put(Lt, 277, c15_7);
  const T l16_7 = c16_7 * s7;
  Io::put(Q, 142, l16_7);
  Io::put(Lt, 295, c16_7);
  const T l17_7 = c17_7 * s7;
  Io::put(Q, 143, l17_7);
  Io::put(Lt, 313, c17_7);
  // column 8
  const T c8_8 = Io::get(A, 104) + Io::get(B, 8) * Io::get(B, 8) + Io::get(B, 20) * Io::get(B, 20) + Io::get(B, 32) * Io::get(B, 32) - l8_0 * c8_0 - l8_1 * c8_1 - l8_2 * c8_2 - l8_3 * c8_3 - l8_4 * c8_4 - l8_5 * c8_5 - l8_6 * c8_6 - l8_7 * c8_7;
  const T c9_8 = Io::get(A, 105) - l9_3 * c8_3 - l9_4 * c8_4 - l9_5 * c8_5 - l9_6 * c8_6 - l9_7 * c8_7;
  const T c10_8 = Io::get(A, 106) - l10_3 * c8_3 - l10_4 * c8_4 - l10_5 * c8_5 - l10_6 * c8_6 - l10_7 * c8_7;
  const T c11_8 = Io::get(A, 107) - l11_3 * c8_3 - l11_4 * c8_4 - l11_5 * c8_5 - l11_6 * c8_6 - l11_7 * c8_7;
  const T c12_8 = Io::get(B, 8) - l12_0 * c8_0 - l12_3 * c8_3 - l12_4 * c8_4 - l12_5 * c8_5 - l12_6 * c8_6 - l12_7 * c8_7;
  const T c13_8 = Io::get(B, 20) - l13_1 * c8_1 - l13_3 * c8_3 - l13_4 * c8_4 - l13_5 * c8_5 - l13_6 * c8_6 - l13_7 * c8_7;
  const T c14_8 = Io::get(B, 32) - l14_2 * c8_2 - l14_3 * c8_3 - l14_4 * c8_4 - l14_5 * c8_5 - l14_6 * c8_6 - l14_7 * c8_7;
  const T c15_8 = -(l15_4 * c8_4) - l15_5 * c8_5 - l15_6 * c8_6 - l15_7 * c8_7;
  const T c16_8 = -(l16_3 * c8_3) - l16_4 * c8_4 - l16_5 * c8_5 - l16_6 * c8_6 - l16_7 * c8_7;
  const T c17_8 = -(l17_3 * c8_3) - l17_4 * c8_4 - l17_5 * c8_5 - l17_6 * c8_6 - l17_7 * c8_7;
  const T s8 = 1.0 / c8_8;
  ok = ok & Io::good(c8_8, s8, true);
  Io::put(inverse_pivot, 8, s8);
  Io::put(Q, 152, c8_8);
  const T l9_8 = c9_8 * s8;
  Io::put(Q, 153, l9_8);
  Io::put(Lt, 170, c9_8);
  const T l10_8 = c10_8 * s8;
  Io::put(Q, 154, l10_8);
  Io::put(Lt, 188, c10_8);
  const T l11_8 = c11_8 * s8;
  Io::put(Q, 155, l11_8);
  Io::put(Lt, 206, c11_8);
  const T l12_8 = c12_8 * s8;
  Io::put(Q, 156, l12_8);
  Io::put(Lt, 224, c12_8);
  const T l13_8 = c13_8 * s8;
  Io::put(Q, 157, l13_8);
  Io::put(Lt, 242, c13_8);
  const T l14_8 = c14_8 * s8;
  Io::put(Q, 158, l14_8);
  Io::put(Lt, 260, c14_8);
  const T l15_8 = c15_8 * s8;
  Io::put(Q, 159, l15_8);
  Io::put(Lt, 278, c15_8);
  const T l16_8 = c16_8 * s8;
  Io::put(Q, 160, l16_8);
  Io::put(Lt, 296, c16_8);
  const T l17_8 = c17_8 * s8;
  Io::put(Q, 161, l17_8);
  Io::put(Lt, 314, c17_8);
  // column 9
  const T c9_9 = Io::get(A, 117) - l9_3 * c9_3 - l9_4 * c9_4 - l9_5 * c9_5 - l9_6 * c9_6 - l9_7 * c9_7 - l9_8 * c9_8;
  const T c10_9 = Io::get(A, 118) - l10_3 * c9_3 - l10_4 * c9_4 - l10_5 * c9_5 - l10_6 * c9_6 - l10_7 * c9_7 - l10_8 * c9_8;
  const T c11_9 = Io::get(A, 119) - l11_3 * c9_3 - l11_4 * c9_4 - l11_5 * c9_5 - l11_6 * c9_6 - l11_7 * c9_7 - l11_8 * c9_8;
  const T c12_9 = -(l12_3 * c9_3) - l12_4 * c9_4 - l12_5 * c9_5 - l12_6 * c9_6 - l12_7 * c9_7 - l12_8 * c9_8;
  const T c13_9 = -(l13_3 * c9_3) - l13_4 * c9_4 - l13_5 * c9_5 - l13_6 * c9_6 - l13_7 * c9_7 - l13_8 * c9_8;
  const T c14_9 = -(l14_3 * c9_3) - l14_4 * c9_4 - l14_5 * c9_5 - l14_6 * c9_6 - l14_7 * c9_7 - l14_8 * c9_8;
  const T c15_9 = -(l15_4 * c9_4) - l15_5 * c9_5 - l15_6 * c9_6 - l15_7 * c9_7 - l15_8 * c9_8;
  const T c16_9 = -(l16_3 * c9_3) - l16_4 * c9_4 - l16_5 * c9_5 - l16_6 * c9_6 - l16_7 * c9_7 - l16_8 * c9_8;
  const T c17_9 = -(l17_3 * c9_3) - l17_4 * c9_4 - l17_5 * c9_5 - l17_6 * c9_6 - l17_7 * c9_7 - l17_8 * c9_8;
  const T s9 = 1.0 / c9_9;
  ok = ok & Io::good(c9_9, s9, true);
  Io::put(inverse_pivot, 9, s9);
  Io::put(Q, 171, c9_9);
  const T l10_9 = c10_9 * s9;
  Io::put(Q, 172, l10_9);
  Io::put(Lt, 189, c10_9);
  const T l11_9 = c11_9 * s9;
  Io::put(Q, 173, l11_9);
  Io::put(Lt, 207, c11_9);
  const T l12_9 = c12_9 * s9;
  Io::put(Q, 174, l12_9);
  Io::put(Lt, 225, c12_9);
  const T l13_9 = c13_9 * s9;
  Io::put(Q, 175, l13_9);
  Io::put(Lt, 243, c13_9);
  const T l14_9 = c14_9 * s9;
  Io::put(Q, 176, l14_9);
  Io::put(Lt, 261, c14_9);
  const T l15_9 = c15_9 * s9;
  Io::put(Q, 177, l15_9);
  Io::put(Lt, 279, c15_9);
  const T l16_9 = c16_9 * s9;
  Io::put(Q, 178, l16_9);
  Io::put(Lt, 297, c16_9);
  const T l17_9 = c17_9 * s9;
  Io::put(Q, 179, l17_9);
  Io::put(Lt, 315, c17_9);
  // column 10
  const T c10_10 = Io::get(A, 130) - l10_3 * c10_3 - l10_4 * c10_4 - l10_5 * c10_5 - l10_6 * c10_6 - l10_7 * c10_7 - l10_8 * c10_8 - l10_9 * c10_9;
  const T c11_10 = -(l11_3 * c10_3) - l11_4 * c10_4 - l11_5 * c10_5 - l11_6 * c10_6 - l11_7 * c10_7 - l11_8 * c10_8 - l11_9 * c10_9;
  const T c12_10 = -(l12_3 * c10_3) - l12_4 * c10_4 - l12_5 * c10_5 - l12_6 * c10_6 - l12_7 * c10_7 - l12_8 * c10_8 - l12_9 * c10_9;
  const T c13_10 = -(l13_3 * c10_3) - l13_4 * c10_4 - l13_5 * c10_5 - l13_6 * c10_6 - l13_7 * c10_7 - l13_8 * c10_8 - l13_9 * c10_9;
  const T c14_10 = -(l14_3 * c10_3) - l14_4 * c10_4 - l14_5 * c10_5 - l14_6 * c10_6 - l14_7 * c10_7 - l14_8 * c10_8 - l14_9 * c10_9;
  const T c15_10 = -(l15_4 * c10_4) - l15_5 * c10_5 - l15_6 * c10_6 - l15_7 * c10_7 - l15_8 * c10_8 - l15_9 * c10_9;
  const T c16_10 = -(l16_3 * c10_3) - l16_4 * c10_4 - l16_5 * c10_5 - l16_6 * c10_6 - l16_7 * c10_7 - l16_8 * c10_8 - l16_9 * c10_9;
  const T c17_10 = -(l17_3 * c10_3) - l17_4 * c10_4 - l17_5 * c10_5 - l17_6 * c10_6 - l17_7 * c10_7 - l17_8 * c10_8 - l17_9 * c10_9;
  const T s10 = 1.0 / c10_10;
  ok = ok & Io::good(c10_10, s10, true);
  Io::put(inverse_pivot, 10, s10);
  Io::put(Q, 190, c10_10);
  const T l11_10 = c11_10 * s10;
  Io::put(Q, 191, l11_10);
  Io::put(Lt, 208, c11_10);
  const T l12_10 = c12_10 * s10;
  Io::put(Q, 192, l12_10);
  Io::put(Lt, 226, c12_10);
  const T l13_10 = c13_10 * s10;
  Io::put(Q, 193, l13_10);
  Io::put(Lt, 244, c13_10);
  const T l14_10 = c14_10 * s10;
  Io::put(Q, 194, l14_10);
  Io::put(Lt, 262, c14_10);
  const T l15_10 = c15_10 * s10;
  Io::put(Q, 195, l15_10);
  Io::put(Lt, 280, c15_10);
  const T l16_10 = c16_10 * s10;
  Io::put(Q, 196, l16_10);
  Io::put(Lt, 298, c16_10);
  const T l17_10 = c17_10 * s10;
  Io::put(Q, 197, l17_10);
  Io::put(Lt, 316, c17_10);
  // column 11
  const T c11_11 = Io::get(A, 143) - l11_3 * c11_3 - l11_4 * c11_4 - l11_5 * c11_5 - l11_6 * c11_6 - l11_7 * c11_7 - l11_8 * c11_8 - l11_9 * c11_9 - l11_10 * c11_10;
  const T c12_11 = -(l12_3 * c11_3) - l12_4 * c11_4 - l12_5 * c11_5 - l12_6 * c11_6 - l12_7 * c11_7 - l12_8 * c11_8 - l12_9 * c11_9 - l12_10 * c11_10;
  const T c13_11 = -(l13_3 * c11_3) - l13_4 * c11_4 - l13_5 * c11_5 - l13_6 * c11_6 - l13_7 * c11_7 - l13_8 * c11_8 - l13_9 * c11_9 - l13_10 * c11_10;
  const T c14_11 = -(l14_3 * c11_3) - l14_4 * c11_4 - l14_5 * c11_5 - l14_6 * c11_6 - l14_7 * c11_7 - l14_8 * c11_8 - l14_9 * c11_9 - l14_10 * c11_10;
  const T c15_11 = -(l15_4 * c11_4) - l15_5 * c11_5 - l15_6 * c11_6 - l15_7 * c11_7 - l15_8 * c11_8 - l15_9 * c11_9 - l15_10 * c11_10;
  const T c16_11 = -(l16_3 * c11_3) - l16_4 * c11_4 - l16_5 * c11_5 - l16_6 * c11_6 - l16_7 * c11_7 - l16_8 * c11_8 - l16_9 * c11_9 - l16_10 * c11_10;
  const T c17_11 = -(l17_3 * c11_3) - l17_4 * c11_4 - l17_5 * c11_5 - l17_6 * c11_6 - l17_7 * c11_7 - l17_8 * c11_8 - l17_9 * c11_9 - l17_10 * c11_10;
  const T s11 = 1.0 / c11_11;
  ok = ok & Io::good(c11_11, s11, true);
  Io::put(inverse_pivot, 11, s11);
  Io::put(Q, 209, c11_11);
  const T l12_11 = c12_11 * s11;
  Io::put(Q, 210, l12_11);
  Io::put(Lt, 227, c12_11);
  const T l13_11 = c13_11 * s11;
  Io::put(Q, 211, l13_11);
  Io::put(Lt, 245, c13_11);
  const T l14_11 = c14_11 * s11;
  Io::put(Q, 212, l14_11);
  Io::put(Lt, 263, c14_11);
  const T l15_11 = c15_11 * s11;
  Io::put(Q, 213, l15_11);
  Io::put(Lt, 281, c15_11);
  const T l16_11 = c16_11 * s11;
  Io::put(Q, 214, l16_11);
  Io::put(Lt, 299, c16_11);
  const T l17_11 = c17_11 * s11;
  Io::put(Q, 215, l17_11);
  Io::put(Lt, 317, c17_11);
  // column 12
  const T c12_12 = -(l12_0 * c12_0) - l12_3 * c12_3 - l12_4 * c12_4 - l12_5 * c12_5 - l12_6 * c12_6 - l12_7 * c12_7 - l12_8 * c12_8 - l12_9 * c12_9 - l12_10 * c12_10 - l12_11 * c12_11;
  const T c13_12 = -(l13_3 * c12_3) - l13_4 * c12_4 - l13_5 * c12_5 - l13_6 * c12_6 - l13_7 * c12_7 - l13_8 * c12_8 - l13_9 * c12_9 - l13_10 * c12_10 - l13_11 * c12_11;
  const T c14_12 = -(l14_3 * c12_3) - l14_4 * c12_4 - l14_5 * c12_5 - l14_6 * c12_6 - l14_7 * c12_7 - l14_8 * c12_8 - l14_9 * c12_9 - l14_10 * c12_10 - l14_11 * c12_11;
  const T c15_12 = -(l15_4 * c12_4) - l15_5 * c12_5 - l15_6 * c12_6 - l15_7 * c12_7 - l15_8 * c12_8 - l15_9 * c12_9 - l15_10 * c12_10 - l15_11 * c12_11;
  const T c16_12 = -(l16_3 * c12_3) - l16_4 * c12_4 - l16_5 * c12_5 - l16_6 * c12_6 - l16_7 * c12_7 - l16_8 * c12_8 - l16_9 * c12_9 - l16_10 * c12_10 - l16_11 * c12_11;
  const T c17_12 = -(l17_3 * c12_3) - l17_4 * c12_4 - l17_5 * c12_5 - l17_6 * c12_6 - l17_7 * c12_7 - l17_8 * c12_8 - l17_9 * c12_9 - l17_10 * c12_10 - l17_11 * c12_11;
  const T s12 = 1.0 / c12_12;
  ok = ok & Io::good(c12_12, s12, false);
  Io::put(inverse_pivot, 12, s12);
  Io::put(Q, 228, c12_12);
  const T l13_12 = c13_12 * s12;
  Io::put(Q, 229, l13_12);
  Io::put(Lt, 246, c13_12);
  const T l14_12 = c14_12 * s12;
  Io::put(Q, 230, l14_12);
  Io::put(Lt, 264, c14_12);
  const T l15_12 = c15_12 * s12;
  Io::put(Q, 231, l15_12);
  Io::put(Lt, 282, c15_12);
  const T l16_12 = c16_12 * s12;
  Io::put(Q, 232, l16_12);
  Io::put(Lt, 300, c16_12);
  const T l17_12 = c17_12 * s12;
  Io::put(Q, 233, l17_12);
  Io::put(Lt, 318, c17_12);
  // column 13
  const T c13_13 = -(l13_1 * c13_1) - l13_3 * c13_3 - l13_4 * c13_4 - l13_5 * c13_5 - l13_6 * c13_6 - l13_7 * c13_7 - l13_8 * c13_8 - l13_9 * c13_9 - l13_10 * c13_10 - l13_11 * c13_11 - l13_12 * c13_12;
  const T c14_13 = -(l14_3 * c13_3) - l14_4 * c13_4 - l14_5 * c13_5 - l14_6 * c13_6 - l14_7 * c13_7 - l14_8 * c13_8 - l14_9 * c13_9 - l14_10 * c13_10 - l14_11 * c13_11 - l14_12 * c13_12;
  const T c15_13 = -(l15_4 * c13_4) - l15_5 * c13_5 - l15_6 * c13_6 - l15_7 * c13_7 - l15_8 * c13_8 - l15_9 * c13_9 - l15_10 * c13_10 - l15_11 * c13_11 - l15_12 * c13_12;
  const T c16_13 = -(l16_3 * c13_3) - l16_4 * c13_4 - l16_5 * c13_5 - l16_6 * c13_6 - l16_7 * c13_7 - l16_8 * c13_8 - l16_9 * c13_9 - l16_10 * c13_10 - l16_11 * c13_11 - l16_12 * c13_12;
  const T c17_13 = -(l17_3 * c13_3) - l17_4 * c13_4 - l17_5 * c13_5 - l17_6 * c13_6 - l17_7 * c13_7 - l17_8 * c13_8 - l17_9 * c13_9 - l17_10 * c13_10 - l17_11 * c13_11 - l17_12 * c13_12;
  const T s13 = 1.0 / c13_13;
  ok = ok & Io::good(c13_13, s13, false);
  Io::put(inverse_pivot, 13, s13);
  Io::put(Q, 247, c13_13);
  const T l14_13 = c14_13 * s13;
  Io::put(Q, 248, l14_13);
  Io::put(Lt, 265, c14_13);
  const T l15_13 = c15_13 * s13;
  Io::put(Q, 249, l15_13);
  Io::put(Lt, 283, c15_13);
  const T l16_13 = c16_13 * s13;
  Io::put(Q, 250, l16_13);
  Io::put(Lt, 301, c16_13);
  const T l17_13 = c17_13 * s13;
  Io::put(Q, 251, l17_13);
  Io::put(Lt, 319, c17_13);
  // column 14
  const T c14_14 = -(l14_2 * c14_2) - l14_3 * c14_3 - l14_4 * c14_4 - l14_5 * c14_5 - l14_6 * c14_6 - l14_7 * c14_7 - l14_8 * c14_8 - l14_9 * c14_9 - l14_10 * c14_10 - l14_11 * c14_11 - l14_12 * c14_12 - l14_13 * c14_13;
  const T c15_14 = -(l15_4 * c14_4) - l15_5 * c14_5 - l15_6 * c14_6 - l15_7 * c14_7 - l15_8 * c14_8 - l15_9 * c14_9 - l15_10 * c14_10 - l15_11 * c14_11 - l15_12 * c14_12 - l15_13 * c14_13;
  const T c16_14 = -(l16_3 * c14_3) - l16_4 * c14_4 - l16_5 * c14_5 - l16_6 * c14_6 - l16_7 * c14_7 - l16_8 * c14_8 - l16_9 * c14_9 - l16_10 * c14_10 - l16_11 * c14_11 - l16_12 * c14_12 - l16_13 * c14_13;
  const T c17_14 = -(l17_3 * c14_3) - l17_4 * c14_4 - l17_5 * c14_5 - l17_6 * c14_6 - l17_7 * c14_7 - l17_8 * c14_8 - l17_9 * c14_9 - l17_10 * c14_10 - l17_11 * c14_11 - l17_12 * c14_12 - l17_13 * c14_13;
  const T s14 = 1.0 / c14_14;
  ok = ok & Io::good(c14_14, s14, false);
  Io::put(inverse_pivot, 14, s14);
  Io::put(Q, 266, c14_14);
  const T l15_14 = c15_14 * s14;
  Io::put(Q, 267, l15_14);
  Io::put(Lt, 284, c15_14);
  const T l16_14 = c16_14 * s14;
  Io::put(Q, 268, l16_14);
  Io::put(Lt, 302, c16_14);
  const T l17_14 = c17_14 * s14;
  Io::put(Q, 269, l17_14);
  Io::put(Lt, 320, c17_14);
  // column 15
  const T c15_15 = -(l15_4 * c15_4) - l15_5 * c15_5 - l15_6 * c15_6 - l15_7 * c15_7 - l15_8 * c15_8 - l15_9 * c15_9 - l15_10 * c15_10 - l15_11 * c15_11 - l15_12 * c15_12 - l15_13 * c15_13 - l15_14 * c15_14;
  const T c16_15 = -(l16_4 * c15_4) - l16_5 * c15_5 - l16_6 * c15_6 - l16_7 * c15_7 - l16_8 * c15_8 - l16_9 * c15_9 - l16_10 * c15_10 - l16_11 * c15_11 - l16_12 * c15_12 - l16_13 * c15_13 - l16_14 * c15_14;
  const T c17_15 = -(l17_4 * c15_4) - l17_5 * c15_5 - l17_6 * c15_6 - l17_7 * c15_7 - l17_8 * c15_8 - l17_9 * c15_9 - l17_10 * c15_10 - l17_11 * c15_11 - l17_12 * c15_12 - l17_13 * c15_13 - l17_14 * c15_14;
  const T s15 = 1.0 / c15_15;
  ok = ok & Io::good(c15_15, s15, false);
  Io::put(inverse_pivot, 15, s15);
  Io::put(Q, 285, c15_15);
  const T l16_15 = c16_15 * s15;
  Io::put(Q, 286, l16_15);
  Io::put(Lt, 303, c16_15);
  const T l17_15 = c17_15 * s15;
  Io::put(Q, 287, l17_15);
  Io::put(Lt, 321, c17_15);
  // column 16
  const T c16_16 = -(l16_3 * c16_3) - l16_4 * c16_4 - l16_5 * c16_5 - l16_6 * c16_6 - l16_7 * c16_7 - l16_8 * c16_8 - l16_9 * c16_9 - l16_10 * c16_10 - l16_11 * c16_11 - l16_12 * c16_12 - l16_13 * c16_13 - l16_14 * c16_14 - l16_15 * c16_15;
  const T c17_16 = -(l17_3 * c16_3) - l17_4 * c16_4 - l17_5 * c16_5 - l17_6 * c16_6 - l17_7 * c16_7 - l17_8 * c16_8 - l17_9 * c16_9 - l17_10 * c16_10 - l17_11 * c16_11 - l17_12 * c16_12 - l17_13 * c16_13 - l17_14 * c16_14 - l17_15 * c16_15;
  const T s16 = 1.0 / c16_16;
  ok = ok & Io::good(c16_16, s16, false);
  Io::put(inverse_pivot, 16, s16);
  Io::put(Q, 304, c16_16);
  const T l17_16 = c17_16 * s16;
  Io::put(Q, 305, l17_16);
  Io::put(Lt, 322, c17_16);
  // column 17
  const T c17_17 = -(l17_3 * c17_3) - l17_4 * c17_4 - l17_5 * c17_5 - l17_6 * c17_6 - l17_7 * c17_7 - l17_8 * c17_8 - l17_9 * c17_9 - l17_10 * c17_10 - l17_11 * c17_11 - l17_12 * c17_12 - l17_13 * c17_13 - l17_14 * c17_14 - l17_15 * c17_15 - l17_16 * c17_16;
  const T s17 = 1.0 / c17_17;
  ok = ok & Io::good(c17_17, s17, false);
  Io::put(inverse_pivot, 17, s17);
  Io::put(Q, 323, c17_17);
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
  const T w12 = Io::get(v, 12);
  const T w13 = Io::get(v, 13);
  const T w14 = Io::get(v, 14);
  const T w15 = Io::get(v, 15);
  const T w16 = Io::get(v, 16);
  const T w17 = Io::get(v, 17);
  const T w0 = Io::get(v, 0) + Io::get(B, 0) * w12;
  const T w1 = Io::get(v, 1) + Io::get(B, 13) * w13;
  const T w2 = Io::get(v, 2) + Io::get(B, 26) * w14;
  const T w3 = Io::get(v, 3) + Io::get(B, 3) * w12 + Io::get(B, 15) * w13 + Io::get(B, 27) * w14 + Io::get(B, 51) * w16 + Io::get(B, 63) * w17;
  const T w4 = Io::get(v, 4) + Io::get(B, 4) * w12 + Io::get(B, 16) * w13 + Io::get(B, 28) * w14 + Io::get(B, 40) * w15 + Io::get(B, 52) * w16 + Io::get(B, 64) * w17;
  const T w5 = Io::get(v, 5) + Io::get(B, 5) * w12 + Io::get(B, 17) * w13 + Io::get(B, 29) * w14 + Io::get(B, 41) * w15 + Io::get(B, 53) * w16 + Io::get(B, 65) * w17;
  const T w6 = Io::get(v, 6) + Io::get(B, 6) * w12 + Io::get(B, 18) * w13 + Io::get(B, 30) * w14 + Io::get(B, 54) * w16 + Io::get(B, 66) * w17;
  const T w7 = Io::get(v, 7) + Io::get(B, 7) * w12 + Io::get(B, 19) * w13 + Io::get(B, 31) * w14 + Io::get(B, 43) * w15 + Io::get(B, 55) * w16 + Io::get(B, 67) * w17;
  const T w8 = Io::get(v, 8) + Io::get(B, 8) * w12 + Io::get(B, 20) * w13 + Io::get(B, 32) * w14;
  const T w9 = Io::get(v, 9);
  const T w10 = Io::get(v, 10);
  const T w11 = Io::get(v, 11);
  const T y0 = w0;
  const T y1 = w1;
  const T y2 = w2;
  const T y3 = w3 - Io::get(Q, 3) * y0 - Io::get(Q, 21) * y1 - Io::get(Q, 39) * y2;
  const T y4 = w4 - Io::get(Q, 4) * y0 - Io::get(Q, 22) * y1 - Io::get(Q, 40) * y2 - Io::get(Q, 58) * y3;
  const T y5 = w5 - Io::get(Q, 5) * y0 - Io::get(Q, 23) * y1 - Io::get(Q, 41) * y2 - Io::get(Q, 59) * y3 - Io::get(Q, 77) * y4;
  const T y6 = w6 - Io::get(Q, 6) * y0 - Io::get(Q, 24) * y1 - Io::get(Q, 42) * y2 - Io::get(Q, 60) * y3 - Io::get(Q, 78) * y4 - Io::get(Q, 96) * y5;
  const T y7 = w7 - Io::get(Q, 7) * y0 - Io::get(Q, 25) * y1 - Io::get(Q, 43) * y2 - Io::get(Q, 61) * y3 - Io::get(Q, 79) * y4 - Io::get(Q, 97) * y5 - Io::get(Q, 115) * y6;
  const T y8 = w8 - Io::get(Q, 8) * y0 - Io::get(Q, 26) * y1 - Io::get(Q, 44) * y2 - Io::get(Q, 62) * y3 - Io::get(Q, 80) * y4 - Io::get(Q, 98) * y5 - Io::get(Q, 116) * y6 - Io::get(Q, 134) * y7;
  const T y9 = w9 - Io::get(Q, 63) * y3 - Io::get(Q, 81) * y4 - Io::get(Q, 99) * y5 - Io::get(Q, 117) * y6 - Io::get(Q, 135) * y7 - Io::get(Q, 153) * y8;
  const T y10 = w10 - Io::get(Q, 64) * y3 - Io::get(Q, 82) * y4 - Io::get(Q, 100) * y5 - Io::get(Q, 118) * y6 - Io::get(Q, 136) * y7 - Io::get(Q, 154) * y8 - Io::get(Q, 172) * y9;
  const T y11 = w11 - Io::get(Q, 65) * y3 - Io::get(Q, 83) * y4 - Io::get(Q, 101) * y5 - Io::get(Q, 119) * y6 - Io::get(Q, 137) * y7 - Io::get(Q, 155) * y8 - Io::get(Q, 173) * y9 - Io::get(Q, 191) * y10;
  const T y12 = w12 - Io::get(Q, 12) * y0 - Io::get(Q, 66) * y3 - Io::get(Q, 84) * y4 - Io::get(Q, 102) * y5 - Io::get(Q, 120) * y6 - Io::get(Q, 138) * y7 - Io::get(Q, 156) * y8 - Io::get(Q, 174) * y9 - Io::get(Q, 192) * y10 - Io::get(Q, 210) * y11;
  const T y13 = w13 - Io::get(Q, 31) * y1 - Io::get(Q, 67) * y3 - Io::get(Q, 85) * y4 - Io::get(Q, 103) * y5 - Io::get(Q, 121) * y6 - Io::get(Q, 139) * y7 - Io::get(Q, 157) * y8 - Io::get(Q, 175) * y9 - Io::get(Q, 193) * y10 - Io::get(Q, 211) * y11 - Io::get(Q, 229) * y12;
  const T y14 = w14 - Io::get(Q, 50) * y2 - Io::get(Q, 68) * y3 - Io::get(Q, 86) * y4 - Io::get(Q, 104) * y5 - Io::get(Q, 122) * y6 - Io::get(Q, 140) * y7 - Io::get(Q, 158) * y8 - Io::get(Q, 176) * y9 - Io::get(Q, 194) * y10 - Io::get(Q, 212) * y11 - Io::get(Q, 230) * y12 - Io::get(Q, 248) * y13;
  const T y15 = w15 - Io::get(Q, 87) * y4 - Io::get(Q, 105) * y5 - Io::get(Q, 123) * y6 - Io::get(Q, 141) * y7 - Io::get(Q, 159) * y8 - Io::get(Q, 177) * y9 - Io::get(Q, 195) * y10 - Io::get(Q, 213) * y11 - Io::get(Q, 231) * y12 - Io::get(Q, 249) * y13 - Io::get(Q, 267) * y14;
  const T y16 = w16 - Io::get(Q, 70) * y3 - Io::get(Q, 88) * y4 - Io::get(Q, 106) * y5 - Io::get(Q, 124) * y6 - Io::get(Q, 142) * y7 - Io::get(Q, 160) * y8 - Io::get(Q, 178) * y9 - Io::get(Q, 196) * y10 - Io::get(Q, 214) * y11 - Io::get(Q, 232) * y12 - Io::get(Q, 250) * y13 - Io::get(Q, 268) * y14 - Io::get(Q, 286) * y15;
  const T y17 = w17 - Io::get(Q, 71) * y3 - Io::get(Q, 89) * y4 - Io::get(Q, 107) * y5 - Io::get(Q, 125) * y6 - Io::get(Q, 143) * y7 - Io::get(Q, 161) * y8 - Io::get(Q, 179) * y9 - Io::get(Q, 197) * y10 - Io::get(Q, 215) * y11 - Io::get(Q, 233) * y12 - Io::get(Q, 251) * y13 - Io::get(Q, 269) * y14 - Io::get(Q, 287) * y15 - Io::get(Q, 305) * y16;
  const T z17 = y17 * Io::get(inverse_pivot, 17);
  const T z16 = (y16 - Io::get(Lt, 322) * z17) * Io::get(inverse_pivot, 16);
  const T z15 = (y15 - Io::get(Lt, 321) * z17 - Io::get(Lt, 303) * z16) * Io::get(inverse_pivot, 15);
  const T z14 = (y14 - Io::get(Lt, 320) * z17 - Io::get(Lt, 302) * z16 - Io::get(Lt, 284) * z15) * Io::get(inverse_pivot, 14);
  const T z13 = (y13 - Io::get(Lt, 319) * z17 - Io::get(Lt, 301) * z16 - Io::get(Lt, 283) * z15 - Io::get(Lt, 265) * z14) * Io::get(inverse_pivot, 13);
  const T z12 = (y12 - Io::get(Lt, 318) * z17 - Io::get(Lt, 300) * z16 - Io::get(Lt, 282) * z15 - Io::get(Lt, 264) * z14 - Io::get(Lt, 246) * z13) * Io::get(inverse_pivot, 12);
  const T z11 = (y11 - Io::get(Lt, 317) * z17 - Io::get(Lt, 299) * z16 - Io::get(Lt, 281) * z15 - Io::get(Lt, 263) * z14 - Io::get(Lt, 245) * z13 - Io::get(Lt, 227) * z12) * Io::get(inverse_pivot, 11);
  const T z10 = (y10 - Io::get(Lt, 316) * z17 - Io::get(Lt, 298) * z16 - Io::get(Lt, 280) * z15 - Io::get(Lt, 262) * z14 - Io::get(Lt, 244) * z13 - Io::get(Lt, 226) * z12 - Io::get(Lt, 208) * z11) * Io::get(inverse_pivot, 10);
  const T z9 = (y9 - Io::get(Lt, 315) * z17 - Io::get(Lt, 297) * z16 - Io::get(Lt, 279) * z15 - Io::get(Lt, 261) * z14 - Io::get(Lt, 243) * z13 - Io::get(Lt, 225) * z12 - Io::get(Lt, 207) * z11 - Io::get(Lt, 189) * z10) * Io::get(inverse_pivot, 9);
  const T z8 = (y8 - Io::get(Lt, 314) * z17 - Io::get(Lt, 296) * z16 - Io::get(Lt, 278) * z15 - Io::get(Lt, 260) * z14 - Io::get(Lt, 242) * z13 - Io::get(Lt, 224) * z12 - Io::get(Lt, 206) * z11 - Io::get(Lt, 188) * z10 - Io::get(Lt, 170) * z9) * Io::get(inverse_pivot, 8);
  const T z7 = (y7 - Io::get(Lt, 313) * z17 - Io::get(Lt, 295) * z16 - Io::get(Lt, 277) * z15 - Io::get(Lt, 259) * z14 - Io::get(Lt, 241) * z13 - Io::get(Lt, 223) * z12 - Io::get(Lt, 205) * z11 - Io::get(Lt, 187) * z10 - Io::get(Lt, 169) * z9 - Io::get(Lt, 151) * z8) * Io::get(inverse_pivot, 7);
  const T z6 = (y6 - Io::get(Lt, 312) * z17 - Io::get(Lt, 294) * z16 - Io::get(Lt, 276) * z15 - Io::get(Lt, 258) * z14 - Io::get(Lt, 240) * z13 - Io::get(Lt, 222) * z12 - Io::get(Lt, 204) * z11 - Io::get(Lt, 186) * z10 - Io::get(Lt, 168) * z9 - Io::get(Lt, 150) * z8 - Io::get(Lt, 132) * z7) * Io::get(inverse_pivot, 6);
  const T z5 = (y5 - Io::get(Lt, 311) * z17 - Io::get(Lt, 293) * z16 - Io::get(Lt, 275) * z15 - Io::get(Lt, 257) * z14 - Io::get(Lt, 239) * z13 - Io::get(Lt, 221) * z12 - Io::get(Lt, 203) * z11 - Io::get(Lt, 185) * z10 - Io::get(Lt, 167) * z9 - Io::get(Lt, 149) * z8 - Io::get(Lt, 131) * z7 - Io::get(Lt, 113) * z6) * Io::get(inverse_pivot, 5);
  const T z4 = (y4 - Io::get(Lt, 310) * z17 - Io::get(Lt, 292) * z16 - Io::get(Lt, 274) * z15 - Io::get(Lt, 256) * z14 - Io::get(Lt, 238) * z13 - Io::get(Lt, 220) * z12 - Io::get(Lt, 202) * z11 - Io::get(Lt, 184) * z10 - Io::get(Lt, 166) * z9 - Io::get(Lt, 148) * z8 - Io::get(Lt, 130) * z7 - Io::get(Lt, 112) * z6 - Io::get(Lt, 94) * z5) * Io::get(inverse_pivot, 4);
  const T z3 = (y3 - Io::get(Lt, 309) * z17 - Io::get(Lt, 291) * z16 - Io::get(Lt, 255) * z14 - Io::get(Lt, 237) * z13 - Io::get(Lt, 219) * z12 - Io::get(Lt, 201) * z11 - Io::get(Lt, 183) * z10 - Io::get(Lt, 165) * z9 - Io::get(Lt, 147) * z8 - Io::get(Lt, 129) * z7 - Io::get(Lt, 111) * z6 - Io::get(Lt, 93) * z5 - Io::get(Lt, 75) * z4) * Io::get(inverse_pivot, 3);
  const T z2 = (y2 - Io::get(Lt, 254) * z14 - Io::get(Lt, 146) * z8 - Io::get(Lt, 128) * z7 - Io::get(Lt, 110) * z6 - Io::get(Lt, 92) * z5 - Io::get(Lt, 74) * z4 - Io::get(Lt, 56) * z3) * Io::get(inverse_pivot, 2);
  const T z1 = (y1 - Io::get(Lt, 235) * z13 - Io::get(Lt, 145) * z8 - Io::get(Lt, 127) * z7 - Io::get(Lt, 109) * z6 - Io::get(Lt, 91) * z5 - Io::get(Lt, 73) * z4 - Io::get(Lt, 55) * z3) * Io::get(inverse_pivot, 1);
  const T z0 = (y0 - Io::get(Lt, 216) * z12 - Io::get(Lt, 144) * z8 - Io::get(Lt, 126) * z7 - Io::get(Lt, 108) * z6 - Io::get(Lt, 90) * z5 - Io::get(Lt, 72) * z4 - Io::get(Lt, 54) * z3) * Io::get(inverse_pivot, 0);
  Io::put(x, 0, z0);
  Io::put(x, 1, z1);
  Io::put(x, 2, z2);
  Io::put(x, 3, z3);
  Io::put(x, 4, z4);
  Io::put(x, 5, z5);
  Io::put(x, 6, z6);
  Io::put(x, 7, z7);
  Io::put(x, 8, z8);
  Io::put(x, 9, z9);
  Io::put(x, 10, z10);
  Io::put(x, 11, z11);
  Io::put(x, 12, -z12);
  Io::put(x, 13, -z13);
  Io::put(x, 14, -z14);
  Io::put(x, 15, -z15);
  Io::put(x, 16, -z16);
  Io::put(x, 17, -z17);
}

// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < 12 A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),
// and adds B entry plus_entry[p] times x[plus_x[p]].
constexpr int minus_start[] = {0, 6, 13, 20, 31, 43, 55, 65, 73, 83, 92, 100, 108, 115, 122, 129, 132, 137, 142};
constexpr int minus_entry[] = {0, 3, 4, 5, 6, 8, 13, 15, 16, 17, 18, 19, 20, 26, 27, 28, 29, 30, 31, 32,
    36, 37, 38, 39, 40, 41, 42, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56,
    57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76,
    77, 78, 81, 82, 83, 85, 86, 88, 89, 91, 93, 94, 95, 96, 97, 98, 99, 100, 101, 104,
    105, 106, 107, 111, 112, 113, 114, 115, 116, 117, 118, 119, 123, 124, 125, 126, 127, 128, 129, 130,
    135, 136, 137, 138, 139, 140, 141, 143, 0, 3, 4, 5, 6, 7, 8, 13, 15, 16, 17, 18,
    19, 20, 26, 27, 28, 29, 30, 31, 32, 40, 41, 43, 51, 52, 53, 54, 55, 63, 64, 65,
    66, 67};
constexpr int minus_x[] = {0, 3, 4, 5, 6, 8, 1, 3, 4, 5, 6, 7, 8, 2, 3, 4, 5, 6, 7, 8,
    0, 1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 0, 1, 2, 3, 4, 5, 6, 7, 8,
    9, 10, 11, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 0, 1, 2, 3, 4,
    5, 6, 9, 10, 11, 1, 2, 4, 5, 7, 9, 10, 11, 0, 1, 2, 3, 4, 5, 8,
    9, 10, 11, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 4, 5, 6, 7, 8, 9, 10,
    3, 4, 5, 6, 7, 8, 9, 11, 0, 3, 4, 5, 6, 7, 8, 1, 3, 4, 5, 6,
    7, 8, 2, 3, 4, 5, 6, 7, 8, 4, 5, 7, 3, 4, 5, 6, 7, 3, 4, 5,
    6, 7};
constexpr int plus_start[] = {0, 1, 2, 3, 8, 14, 20, 25, 31, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34};
constexpr int plus_entry[] = {0, 13, 26, 3, 15, 27, 51, 63, 4, 16, 28, 40, 52, 64, 5, 17, 29, 41, 53, 65,
    6, 18, 30, 54, 66, 7, 19, 31, 43, 55, 67, 8, 20, 32};
constexpr int plus_x[] = {12, 13, 14, 12, 13, 14, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14, 15, 16, 17,
    12, 13, 14, 16, 17, 12, 13, 14, 15, 16, 17, 12, 13, 14};

// r = v - K x with its sums in long double, for lanes l to l + P - 1 of S interleaved samples (S = 1: one
// sample), P = 1 or 2 lanes side by side (two x87 accumulation chains; an array of long double sums would
// live in memory): each lane's sums in the same order as one sample's.
template <int S, int P>
void residual(const double* A, const double* B, const double* x, const double* v, double* r, int l) noexcept {
  using L = long double;
  (void)B;  // not read by a model without constraints
  for (int i = 0; i < 18; ++i) {
    const double* K = i < 12 ? A : B;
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
  double r[18 * S], correction[18 * S];
  if (S == 1) residual<S, 1>(A, B, x, rhs, r, 0);
  else
    for (int l = 0; l < S; l += 2) residual<S, 2>(A, B, x, rhs, r, l);  // kLanes is even
  solve<T>(Q, Lt, B, inverse_pivot, r, correction);
  for (int i = 0; i < 18 * S; ++i) x[i] += correction[i];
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

}  // namespace hybridyn_3prs_rrp
