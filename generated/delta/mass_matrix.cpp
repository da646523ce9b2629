// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 123 operations after CSE (426 written out without sharing), 72 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[2];
  const double t2 = t1*t1;
  const double t3 = std::sin(q[0]);
  const double t4 = p[2]*t3;
  const double t5 = t4*t4;
  const double t6 = 0.25*t5 + t2*0.25;
  const double t7 = p[5]*t6;
  const double t8 = t2 + t5;
  const double t9 = 1.0/(p[3]*p[3]);
  const double t10 = p[3]*p[3];
  const double t11 = p[5]*t10;
  const double t12 = t9*t11;
  const double t13 = t8*t12;
  const double t14 = p[2]*p[2];
  const double t15 = t14*p[4];
  const double t16 = t7 + 0.083333333333333329*t13 + t15*0.33333333333333331;
  const double t17 = t4*t12;
  const double t18 = p[5]*t4;
  const double t19 = 0.083333333333333329*t17 - t18*0.25;
  const double t20 = t1*t12;
  const double t21 = p[5]*t1;
  const double t22 = -t21*0.25 + 0.083333333333333329*t20;
  const double t23 = std::cos(q[1]);
  const double t24 = p[2]*t23;
  const double t25 = t24*t24;
  const double t26 = std::sin(q[1]);
  const double t27 = t26*1.7320508075688772;
  const double t28 = t27*p[2];
  const double t29 = t28*t28;
  const double t30 = t26*p[2];
  const double t31 = t30*t30;
  const double t32 = t29*0.25 + t31*0.25 + t25;
  const double t33 = t32*t12;
  const double t34 = t25*0.25 + 0.0625*t31 + 0.0625*t29;
  const double t35 = p[5]*t34;
  const double t36 = t35 + t33*0.083333333333333329 + t15*0.33333333333333331;
  const double t37 = t30*t12;
  const double t38 = p[5]*t30;
  const double t39 = t37*0.041666666666666664 - 0.125*t38;
  const double t40 = t12*t28;
  const double t41 = p[5]*t28;
  const double t42 = -0.125*t41 + 0.041666666666666664*t40;
  const double t43 = t24*t12;
  const double t44 = t24*p[5];
  const double t45 = 0.083333333333333329*t43 - 0.25*t44;
  const double t46 = std::sin(q[2]);
  const double t47 = p[2]*t46;
  const double t48 = t47*t47;
  const double t49 = t46*1.7320508075688772;
  const double t50 = p[2]*t49;
  const double t51 = t50*t50;
  const double t52 = std::cos(q[2]);
  const double t53 = t52*p[2];
  const double t54 = t53*t53;
  const double t55 = t54*0.25 + 0.0625*t51 + 0.0625*t48;
  const double t56 = p[5]*t55;
  const double t57 = t54 + t48*0.25 + t51*0.25;
  const double t58 = t12*t57;
  const double t59 = t56 + 0.083333333333333329*t58 + t15*0.33333333333333331;
  const double t60 = p[5]*t47;
  const double t61 = t47*t12;
  const double t62 = -0.041666666666666664*t61 + 0.125*t60;
  const double t63 = p[5]*t50;
  const double t64 = t50*t12;
  const double t65 = 0.125*t63 - 0.041666666666666664*t64;
  const double t66 = p[5]*t53;
  const double t67 = t53*t12;
  const double t68 = t66*0.25 - 0.083333333333333329*t67;
  const double t69 = p[6] + p[5]*0.25 + 0.083333333333333329*t12;
  const double t70 = p[5]*0.25 + 0.083333333333333329*t12 + t69;
  const double t71 = t70 + p[5]*0.25 + 0.083333333333333329*t12;
  out[0] = t16;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t19;
  out[4] = 0.0;
  out[5] = t22;
  out[6] = 0.0;
  out[7] = t36;
  out[8] = 0.0;
  out[9] = -t39;
  out[10] = t42;
  out[11] = t45;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = t59;
  out[15] = t62;
  out[16] = t65;
  out[17] = -t68;
  out[18] = t19;
  out[19] = -t39;
  out[20] = t62;
  out[21] = t71;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = t42;
  out[26] = t65;
  out[27] = 0.0;
  out[28] = t71;
  out[29] = 0.0;
  out[30] = t22;
  out[31] = t45;
  out[32] = -t68;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = t71;
}

}  // namespace hybridyn_delta
