// small_inverse_rows (small_inverse.hpp) for kLanes matrices at once, one per
// lane of hybridyn::Lane (lanes.hpp): the batches' inverse dynamics inverts
// kLanes J_p of the same size together.
//
// Each lane is small_inverse_rows of that lane's matrix bit for bit: the same
// pivot rows (the first largest |entry| of the column, chosen lane by lane),
// the same operations in the same order (the build does not contract them
// into FMAs), and the same refusal. Where the lanes choose different pivot
// rows the exchange is done by selects lane by lane (a blend in AVX, three
// operations in SSE2); where all lanes choose the same row, as along a
// trajectory, the rows are exchanged whole. Test
// Conditioning.SmallInverseLanesAreTheOneMatrixInverseBitForBit.
#pragma once

#include <limits>
#include <utility>

#include "hybridyn/lanes.hpp"
#include "hybridyn/small_inverse.hpp"

namespace hybridyn {

// X = A^-1 lane by lane. Returns the lanes inverted (bit l); a lane whose
// matrix is singular to working precision, or holds a NaN or an infinity,
// is not, and its lane of X is all NaN (small_inverse_rows' refusal).
template <int N>
unsigned small_inverse_lanes(const Lane (&A)[N][N], Lane (&X)[N][N]) {
  static_assert(N >= 1 && N <= 16, "small_inverse is for small fixed sizes");
  Lane r[N][N];    // r[k]: the row now in position k, becoming that of (P A)^-1
  Lane row_of[N];  // row_of[k]: the row of A now in position k (small integers, exact as doubles)
  const Lane one = lanes::broadcast(1.0);
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    row_of[i] = lanes::broadcast(i);
#pragma GCC unroll 16
    for (int j = 0; j < N; ++j) r[i][j] = A[i][j];
  }
  LaneMask regular = lane_mask(true);
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) {
    Lane best = lane_abs(r[k][k]), p = lanes::broadcast(k);
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      const Lane v = lane_abs(r[i][k]);
      const LaneMask larger = v > best;
      p = larger ? lanes::broadcast(i) : p;
      best = larger ? v : best;
    }
    regular &= (best > 0) & lane_finite(best);  // false for a NaN
#pragma GCC unroll 16
    for (int i = k + 1; i < N; ++i) {
      const LaneMask here = p == lanes::broadcast(i);
      const unsigned lanes_here = lane_bits(here);
      if (!lanes_here) continue;
      if (lanes_here == kAllLanes) {
        std::swap(r[k], r[i]);
        std::swap(row_of[k], row_of[i]);
        continue;
      }
#pragma GCC unroll 16
      for (int j = 0; j < N; ++j) {
        const Lane t = r[k][j];
        r[k][j] = here ? r[i][j] : t;
        r[i][j] = here ? t : r[i][j];
      }
      const Lane t = row_of[k];
      row_of[k] = here ? row_of[i] : t;
      row_of[i] = here ? t : row_of[i];
    }
    // A lane already refused divides by 1: no division by zero (FE_DIVBYZERO)
    // for it. Its elimination goes on, and may raise FE_INVALID or
    // FE_OVERFLOW where small_inverse_rows would have stopped; its values
    // are not used.
    const Lane inv = one / (regular ? r[k][k] : one);
    r[k][k] = one;  // column k now holds the inverse's column: e_k before this step
#pragma GCC unroll 16
    for (int j = 0; j < N; ++j) r[k][j] = r[k][j] * inv;
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      if (i == k) continue;
      const Lane f = r[i][k];
      r[i][k] = lanes::broadcast(0.0);
#pragma GCC unroll 16
      for (int j = 0; j < N; ++j) r[i][j] = r[i][j] - f * r[k][j];
    }
  }
  // A^-1 = (P A)^-1 P: column k of (P A)^-1 is column row_of[k] of A^-1.
  // Where every lane has the same permutation (as along a trajectory) whole
  // lanes are moved, else lane by lane.
  LaneMask finite = regular;
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i)
#pragma GCC unroll 16
    for (int k = 0; k < N; ++k) finite &= lane_finite(r[i][k]);
  bool same = true;
#pragma GCC unroll 16
  for (int k = 0; k < N; ++k) same = same && lane_bits(row_of[k] == lanes::broadcast(row_of[k][0])) == kAllLanes;
  if (same) {
#pragma GCC unroll 16
    for (int k = 0; k < N; ++k) {
      const int c = static_cast<int>(row_of[k][0]);
#pragma GCC unroll 16
      for (int i = 0; i < N; ++i) X[i][c] = r[i][k];
    }
  } else {
    for (int l = 0; l < kLanes; ++l)
      for (int i = 0; i < N; ++i)
        for (int k = 0; k < N; ++k) X[i][static_cast<int>(row_of[k][l])][l] = r[i][k][l];
  }
  const unsigned done = lane_bits(finite);
  for (int l = 0; l < kLanes; ++l)
    if (!(done >> l & 1))
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) X[i][j][l] = std::numeric_limits<double>::quiet_NaN();
  return done;
}

}  // namespace hybridyn
