// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frames: Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// 14 operations after CSE (40 written out without sharing), 14 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void frames(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = std::sin(q[0]);
  const double t2 = std::sin(q[1]);
  const double t3 = t2*t1;
  const double t4 = std::cos(q[1]);
  const double t5 = t0*t4;
  const double t6 = -t5 + t3;
  const double t7 = t4*t1;
  const double t8 = t2*t0;
  const double t9 = t7 + t8;
  const double t10 = t0*p[1];
  const double t11 = p[1]*t1;
  const double t12 = std::cos(q[2]);
  const double t13 = std::sin(q[2]);
  out[0] = t0;
  out[1] = -t1;
  out[2] = 0.0;
  out[3] = t1;
  out[4] = t0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 1.0;
  out[9] = 0.0;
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
  out[21] = t10;
  out[22] = t11;
  out[23] = 0.0;
  out[24] = t12;
  out[25] = -t13;
  out[26] = 0.0;
  out[27] = t13;
  out[28] = t12;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 1.0;
  out[33] = p[0];
  out[34] = 0.0;
  out[35] = 0.0;
}

}  // namespace hybridyn_fourbar
