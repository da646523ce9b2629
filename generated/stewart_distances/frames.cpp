// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frames: Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// 24 operations after CSE (49 written out without sharing), 24 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void frames(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[4]);
  const double t1 = std::sin(q[3]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[5]);
  const double t4 = t2*t3;
  const double t5 = std::cos(q[5]);
  const double t6 = std::cos(q[3]);
  const double t7 = t5*t6;
  const double t8 = t4 + t7;
  const double t9 = t3*t6;
  const double t10 = t5*t2;
  const double t11 = t9 - t10;
  const double t12 = std::cos(q[4]);
  const double t13 = t12*t1;
  const double t14 = t12*t3;
  const double t15 = t5*t12;
  const double t16 = t5*t1;
  const double t17 = t0*t6;
  const double t18 = t3*t17;
  const double t19 = t16 - t18;
  const double t20 = t3*t1;
  const double t21 = t5*t17;
  const double t22 = t20 + t21;
  const double t23 = t12*t6;
  out[0] = t8;
  out[1] = -t11;
  out[2] = t13;
  out[3] = t14;
  out[4] = t15;
  out[5] = -t0;
  out[6] = -t19;
  out[7] = t22;
  out[8] = t23;
  out[9] = q[0];
  out[10] = q[1];
  out[11] = q[2];
}

}  // namespace hybridyn_stewart_distances
