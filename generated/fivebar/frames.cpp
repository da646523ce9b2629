// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frames: Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// 30 operations after CSE (78 written out without sharing), 26 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void frames(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = std::sin(q[0]);
  const double t2 = std::sin(q[2]);
  const double t3 = t2*t1;
  const double t4 = std::cos(q[2]);
  const double t5 = t0*t4;
  const double t6 = -t5 + t3;
  const double t7 = t0*t2;
  const double t8 = t4*t1;
  const double t9 = t7 + t8;
  const double t10 = t0*p[1];
  const double t11 = p[0]*0.5 - t10;
  const double t12 = p[1]*t1;
  const double t13 = std::cos(q[1]);
  const double t14 = std::sin(q[1]);
  const double t15 = std::cos(q[3]);
  const double t16 = t15*t13;
  const double t17 = std::sin(q[3]);
  const double t18 = t14*t17;
  const double t19 = t16 - t18;
  const double t20 = t14*t15;
  const double t21 = t17*t13;
  const double t22 = t20 + t21;
  const double t23 = p[1]*t13;
  const double t24 = t23 + p[0]*0.5;
  const double t25 = t14*p[1];
  out[0] = t0;
  out[1] = -t1;
  out[2] = 0.0;
  out[3] = t1;
  out[4] = t0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 1.0;
  out[9] = -(p[0]*0.5);
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = -t6;
  out[13] = -t9;
  out[14] = 0.0;
  out[15] = t9;
  out[16] = -t6;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 1.0;
  out[21] = -t11;
  out[22] = t12;
  out[23] = 0.0;
  out[24] = t13;
  out[25] = -t14;
  out[26] = 0.0;
  out[27] = t14;
  out[28] = t13;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 1.0;
  out[33] = p[0]*0.5;
  out[34] = 0.0;
  out[35] = 0.0;
  out[36] = t19;
  out[37] = -t22;
  out[38] = 0.0;
  out[39] = t22;
  out[40] = t19;
  out[41] = 0.0;
  out[42] = 0.0;
  out[43] = 0.0;
  out[44] = 1.0;
  out[45] = t24;
  out[46] = t25;
  out[47] = 0.0;
}

}  // namespace hybridyn_fivebar
