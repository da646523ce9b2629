// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frames: Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// 23 operations after CSE (40 written out without sharing), 10 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void frames(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = std::sin(q[0]);
  const double t2 = std::cos(q[1]);
  const double t3 = std::sin(q[1]);
  const double t4 = 1.7320508075688772*t2;
  const double t5 = t3*1.7320508075688772;
  const double t6 = std::cos(q[2]);
  const double t7 = std::sin(q[2]);
  const double t8 = t6*1.7320508075688772;
  const double t9 = t7*1.7320508075688772;
  out[0] = t0;
  out[1] = 0.0;
  out[2] = t1;
  out[3] = 0.0;
  out[4] = 1.0;
  out[5] = 0.0;
  out[6] = -t1;
  out[7] = 0.0;
  out[8] = t0;
  out[9] = p[8]*0.16666666666666666;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = -(0.5*t2);
  out[13] = -0.8660254037844386;
  out[14] = -(t3*0.5);
  out[15] = t4*0.5;
  out[16] = -0.5;
  out[17] = t5*0.5;
  out[18] = -t3;
  out[19] = 0.0;
  out[20] = t2;
  out[21] = -(0.083333333333333329*p[8]);
  out[22] = 0.083333333333333329*p[12];
  out[23] = 0.0;
  out[24] = -(t6*0.5);
  out[25] = 0.8660254037844386;
  out[26] = -(t7*0.5);
  out[27] = -(0.5*t8);
  out[28] = -0.5;
  out[29] = -(0.5*t9);
  out[30] = -t7;
  out[31] = 0.0;
  out[32] = t6;
  out[33] = -(0.083333333333333329*p[8]);
  out[34] = -(0.083333333333333329*p[12]);
  out[35] = 0.0;
  out[36] = 1.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = 0.0;
  out[40] = 1.0;
  out[41] = 0.0;
  out[42] = 0.0;
  out[43] = 0.0;
  out[44] = 1.0;
  out[45] = q[3];
  out[46] = q[4];
  out[47] = q[5];
}

}  // namespace hybridyn_delta
