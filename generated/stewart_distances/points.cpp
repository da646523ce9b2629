// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// points: Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// 94 operations after CSE (464 written out without sharing), 76 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void points(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t9 = t8*p[8];
  const double t10 = t3*t6;
  const double t11 = t5*t2;
  const double t12 = t10 - t11;
  const double t13 = t12*p[9];
  const double t14 = t9 - t13 + q[0];
  const double t15 = std::cos(q[4]);
  const double t16 = t15*t3;
  const double t17 = t16*p[8];
  const double t18 = t5*t15;
  const double t19 = t18*p[9];
  const double t20 = t17 + q[1] + t19;
  const double t21 = t5*t1;
  const double t22 = t0*t6;
  const double t23 = t3*t22;
  const double t24 = t21 - t23;
  const double t25 = t24*p[8];
  const double t26 = t3*t1;
  const double t27 = t5*t22;
  const double t28 = t26 + t27;
  const double t29 = t28*p[9];
  const double t30 = -q[2] - t29 + t25;
  const double t31 = p[17]*t8;
  const double t32 = t12*p[16];
  const double t33 = t31 + q[0] - t32;
  const double t34 = t18*p[16];
  const double t35 = t16*p[17];
  const double t36 = t34 + t35 + q[1];
  const double t37 = p[17]*t24;
  const double t38 = t28*p[16];
  const double t39 = -q[2] - t38 + t37;
  const double t40 = t8*p[24];
  const double t41 = t12*p[25];
  const double t42 = t40 + q[0] - t41;
  const double t43 = t18*p[25];
  const double t44 = t16*p[24];
  const double t45 = t43 + t44 + q[1];
  const double t46 = t24*p[24];
  const double t47 = t28*p[25];
  const double t48 = -q[2] + t46 - t47;
  const double t49 = t12*p[12];
  const double t50 = t8*p[13];
  const double t51 = -t50 + t49 - q[0];
  const double t52 = t18*p[12];
  const double t53 = t16*p[13];
  const double t54 = t52 + q[1] + t53;
  const double t55 = t24*p[13];
  const double t56 = t28*p[12];
  const double t57 = -q[2] + t55 - t56;
  const double t58 = t12*p[20];
  const double t59 = t8*p[21];
  const double t60 = -t59 + t58 - q[0];
  const double t61 = t18*p[20];
  const double t62 = t16*p[21];
  const double t63 = t61 + t62 + q[1];
  const double t64 = t24*p[21];
  const double t65 = t28*p[20];
  const double t66 = -q[2] + t64 - t65;
  const double t67 = t12*p[28];
  const double t68 = p[29]*t8;
  const double t69 = t67 - q[0] - t68;
  const double t70 = t18*p[28];
  const double t71 = t16*p[29];
  const double t72 = q[1] + t70 + t71;
  const double t73 = t28*p[28];
  const double t74 = p[29]*t24;
  const double t75 = t73 - t74 + q[2];
  out[0] = p[10];
  out[1] = p[11];
  out[2] = 0.0;
  out[3] = t14;
  out[4] = t20;
  out[5] = -t30;
  out[6] = p[19];
  out[7] = p[18];
  out[8] = 0.0;
  out[9] = t33;
  out[10] = t36;
  out[11] = -t39;
  out[12] = p[27];
  out[13] = p[26];
  out[14] = 0.0;
  out[15] = t42;
  out[16] = t45;
  out[17] = -t48;
  out[18] = p[15];
  out[19] = p[14];
  out[20] = 0.0;
  out[21] = -t51;
  out[22] = t54;
  out[23] = -t57;
  out[24] = p[22];
  out[25] = p[23];
  out[26] = 0.0;
  out[27] = -t60;
  out[28] = t63;
  out[29] = -t66;
  out[30] = p[31];
  out[31] = p[30];
  out[32] = 0.0;
  out[33] = -t69;
  out[34] = t72;
  out[35] = t75;
}

}  // namespace hybridyn_stewart_distances
