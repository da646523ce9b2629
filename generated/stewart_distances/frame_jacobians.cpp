// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frame_jacobians: World Jacobians of the model's Jacobian frames, (nj*6) x nq, row-major: rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of the origin, of frame k, in world. Reads q only (qd, qdd may be null).
// 48 operations after CSE (142 written out without sharing), 45 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void frame_jacobians(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[4]);
  const double t1 = std::sin(q[5]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[4]);
  const double t4 = std::sin(q[3]);
  const double t5 = t3*t4;
  const double t6 = t5*t1;
  const double t7 = std::cos(q[5]);
  const double t8 = std::cos(q[3]);
  const double t9 = t7*t8;
  const double t10 = t6 + t9;
  const double t11 = t2*t10;
  const double t12 = t0*t4;
  const double t13 = t12*t3;
  const double t14 = t7*t0;
  const double t15 = t1*t8;
  const double t16 = t7*t5;
  const double t17 = t15 - t16;
  const double t18 = t14*t17;
  const double t19 = t11 - t18 - t13;
  const double t20 = t17*t1;
  const double t21 = t7*t10;
  const double t22 = t20 + t21;
  const double t23 = t14*t14;
  const double t24 = t3*t3;
  const double t25 = t2*t2;
  const double t26 = t23 + t24 + t25;
  const double t27 = t14*t1;
  const double t28 = t7*t2;
  const double t29 = -t28 + t27;
  const double t30 = t0*t8;
  const double t31 = t3*t30;
  const double t32 = t7*t4;
  const double t33 = t3*t8;
  const double t34 = t1*t33;
  const double t35 = t32 - t34;
  const double t36 = t2*t35;
  const double t37 = t1*t4;
  const double t38 = t7*t33;
  const double t39 = t37 + t38;
  const double t40 = t14*t39;
  const double t41 = t31 - t40 + t36;
  const double t42 = t7*t35;
  const double t43 = t39*t1;
  const double t44 = t42 + t43;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t19;
  out[4] = t22;
  out[5] = t12;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = t26;
  out[16] = -t29;
  out[17] = -t3;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = -t41;
  out[28] = -t44;
  out[29] = t30;
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = 0.0;
  out[36] = 1.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = 0.0;
  out[40] = 0.0;
  out[41] = 0.0;
  out[42] = 0.0;
  out[43] = 0.0;
  out[44] = 0.0;
  out[45] = 0.0;
  out[46] = 0.0;
  out[47] = 0.0;
  out[48] = 0.0;
  out[49] = 1.0;
  out[50] = 0.0;
  out[51] = 0.0;
  out[52] = 0.0;
  out[53] = 0.0;
  out[54] = 0.0;
  out[55] = 0.0;
  out[56] = 0.0;
  out[57] = 0.0;
  out[58] = 0.0;
  out[59] = 0.0;
  out[60] = 0.0;
  out[61] = 0.0;
  out[62] = 1.0;
  out[63] = 0.0;
  out[64] = 0.0;
  out[65] = 0.0;
  out[66] = 0.0;
  out[67] = 0.0;
  out[68] = 0.0;
  out[69] = 0.0;
  out[70] = 0.0;
  out[71] = 0.0;
}

}  // namespace hybridyn_stewart_distances
