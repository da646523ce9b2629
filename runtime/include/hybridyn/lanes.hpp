// Element-wise arithmetic on hybridyn::Lane, the generated code's lane type
// (kLanes doubles, hybridyn_generated_model.hpp), for the batches' lane-wise
// solves. Comparisons of Lanes give a LaneMask (all bits set where true),
// and `mask ? a : b` selects lane by lane (GCC's and Clang's vector
// extension). The functions below are overloaded for double too, so that one
// template serves a sample and kLanes samples alike.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "hybridyn/conditioning.hpp"
#include "hybridyn_generated_model.hpp"

namespace hybridyn {
// Width-dependent (kLanes): in the generated header's inline namespace for this width.
inline namespace HYBRIDYN_LANE_NAMESPACE {

typedef std::int64_t LaneMask __attribute__((vector_size(kLanes * sizeof(double))));
static_assert(sizeof(LaneMask) == sizeof(Lane), "a mask per lane");

inline LaneMask lane_mask(bool v) {
  LaneMask m;
  for (int l = 0; l < kLanes; ++l) m[l] = v ? -1 : 0;
  return m;
}
// Bit l set where lane l of m is.
inline unsigned lane_bits(LaneMask m) {
  unsigned b = 0;
  for (int l = 0; l < kLanes; ++l) b |= (m[l] != 0 ? 1u : 0u) << l;
  return b;
}
inline constexpr unsigned kAllLanes = (1u << kLanes) - 1;
// The same for one sample's condition (bit 0), so that a template serves both.
inline unsigned lane_bits(bool v) { return v ? 1u : 0u; }

// |x|: the sign bit cleared, as std::fabs does.
inline double lane_abs(double x) { return std::fabs(x); }
inline Lane lane_abs(Lane x) {
  LaneMask bits;
  std::memcpy(&bits, &x, sizeof x);
  LaneMask magnitude;
  for (int l = 0; l < kLanes; ++l) magnitude[l] = INT64_MAX;
  bits &= magnitude;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}
// Finite: neither NaN (x == x) nor infinite, by quiet comparisons (no
// FE_INVALID for an infinity or a NaN, as std::isfinite).
inline bool lane_finite(double x) { return std::isfinite(x); }
inline LaneMask lane_finite(Lane x) {
  return (x == x) & (lane_abs(x) != std::numeric_limits<double>::infinity());
}

// std::max(a, b), lane by lane (b where a < b, else a: a NaN b is dropped).
inline double lane_max(double a, double b) { return std::max(a, b); }
inline Lane lane_max(Lane a, Lane b) { return a < b ? b : a; }
// std::min(a, b), lane by lane (b where b < a, else a).
inline double lane_min(double a, double b) { return std::min(a, b); }
inline Lane lane_min(Lane a, Lane b) { return b < a ? b : a; }
// max_keeping_nan (conditioning.hpp), lane by lane.
inline double lane_max_keeping_nan(double a, double b) { return max_keeping_nan(a, b); }
inline Lane lane_max_keeping_nan(Lane a, Lane b) { return ((a != a) | (b <= a)) ? a : b; }
// std::sqrt and inverse_power_of_two (conditioning.hpp), lane by lane.
inline double lane_sqrt(double x) { return std::sqrt(x); }
inline Lane lane_sqrt(Lane x) {
  for (int l = 0; l < kLanes; ++l) x[l] = std::sqrt(x[l]);
  return x;
}
inline double lane_inverse_power_of_two(double x) { return inverse_power_of_two(x); }
// The power of two whose biased exponent is exponent(b), b the biased
// exponent of x (with the sign bit above it), lane by lane and without
// branches, where keep is set; 1 elsewhere. On unsigned lanes: logical shifts.
template <class Exponent>
inline Lane lane_power_of_two_from_exponent(Lane x, LaneMask keep, Exponent exponent) {
  typedef std::uint64_t Bits __attribute__((vector_size(sizeof(Lane))));
  Bits bits;
  std::memcpy(&bits, &x, sizeof x);
  bits = exponent(bits >> 52) << 52;
  Lane power;
  std::memcpy(&power, &bits, sizeof power);
  return keep ? power : lanes::broadcast(1.0);
}
// inverse_power_of_two is 2^(1023 - E) = 1 / 2^E for v = 1.f 2^(E - 1023)
// with DBL_MIN <= v < 2^1023 (biased exponent E in 1 .. 2045), 1 otherwise:
// biased exponent 2046 - E, no division.
inline Lane lane_inverse_power_of_two(Lane x) {
  const LaneMask scaled = (x >= std::numeric_limits<double>::min()) & (x < 0x1p1023);  // false for a NaN
  return lane_power_of_two_from_exponent(x, scaled, [](auto b) { return 2046 - b; });  // the sign bit is 0 where scaled
}
// inverse_sqrt_power_of_two (conditioning.hpp): 1 where the value is not
// normal, finite and positive.
inline double lane_inverse_sqrt_power_of_two(double x) { return inverse_sqrt_power_of_two(x); }
inline Lane lane_inverse_sqrt_power_of_two(Lane x) {
  const LaneMask normal = (x >= std::numeric_limits<double>::min()) & (x < std::numeric_limits<double>::infinity());
  return lane_power_of_two_from_exponent(x, normal, [](auto b) { return 1535 - ((b + 1) >> 1); });
}
// Lane l of x (l = 0 for a double), read and written.
inline double lane_get(double x, int) { return x; }
inline double lane_get(const Lane& x, int l) { return x[l]; }
inline void lane_set(double& x, int, double v) { x = v; }
inline void lane_set(Lane& x, int l, double v) { x[l] = v; }

// n values of each of kLanes samples (rows[l][i]) into the lane-wise
// layout the generated functions read, out[i * kLanes + l].
inline void interleave(const double* const (&rows)[kLanes], int n, double* out) {
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < kLanes; ++l) out[i * kLanes + l] = rows[l][i];
}

// The samples l whose n values x[l][0 .. n - 1] are all finite (bit l). On
// the bits and without branches, so that the compiler vectorizes the loop
// (a comparison per value with an early exit took most of
// inverse_dynamics_lanes' own time): the biased exponent plus one reaches
// 0x800 only for an infinity or a NaN, whose exponent bits are all set.
inline unsigned finite_lanes(const double* const (&x)[kLanes], int n) {
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l) {
    std::uint64_t special = 0;
    for (int i = 0; i < n; ++i) {
      std::uint64_t b;
      std::memcpy(&b, x[l] + i, sizeof b);
      special |= ((b >> 52 & 0x7ff) + 1) & 0x800;
    }
    bits |= (special == 0 ? 1u : 0u) << l;
  }
  return bits;
}

template <class T>
inline constexpr int lane_count = 1;
template <>
inline constexpr int lane_count<Lane> = kLanes;

}  // inline namespace HYBRIDYN_LANE_NAMESPACE
}  // namespace hybridyn
