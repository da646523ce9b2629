// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// points: Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// 38 operations after CSE (52 written out without sharing), 25 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void points(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[2];
  const double t2 = p[8]*0.16666666666666666 + t1;
  const double t3 = std::sin(q[0]);
  const double t4 = p[2]*t3;
  const double t5 = p[9]*0.16666666666666666 + q[3];
  const double t6 = std::cos(q[1]);
  const double t7 = p[2]*t6;
  const double t8 = 0.083333333333333329*p[8] + t7*0.5;
  const double t9 = 1.7320508075688772*t6;
  const double t10 = p[2]*t9;
  const double t11 = 0.083333333333333329*p[12] + t10*0.5;
  const double t12 = std::sin(q[1]);
  const double t13 = t12*p[2];
  const double t14 = p[9]*0.083333333333333329 - q[3];
  const double t15 = p[1]*0.25 + q[4];
  const double t16 = std::cos(q[2]);
  const double t17 = t16*p[2];
  const double t18 = t17*0.5 + 0.083333333333333329*p[8];
  const double t19 = t16*1.7320508075688772;
  const double t20 = p[2]*t19;
  const double t21 = 0.083333333333333329*p[12] + t20*0.5;
  const double t22 = std::sin(q[2]);
  const double t23 = p[2]*t22;
  const double t24 = p[1]*0.25 - q[4];
  out[0] = t2;
  out[1] = 0.0;
  out[2] = -t4;
  out[3] = t5;
  out[4] = q[4];
  out[5] = q[5];
  out[6] = -t8;
  out[7] = t11;
  out[8] = -t13;
  out[9] = -t14;
  out[10] = t15;
  out[11] = q[5];
  out[12] = -t18;
  out[13] = -t21;
  out[14] = -t23;
  out[15] = -t14;
  out[16] = -t24;
  out[17] = q[5];
}

}  // namespace hybridyn_delta
