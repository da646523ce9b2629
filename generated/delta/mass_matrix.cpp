// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 104 operations after CSE (426 written out without sharing), 63 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void mass_matrix(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t9 = t8*p[13];
  const double t10 = t7 + 0.083333333333333329*t9 + p[14]*0.33333333333333331;
  const double t11 = t4*p[13];
  const double t12 = p[5]*t4;
  const double t13 = 0.083333333333333329*t11 - t12*0.25;
  const double t14 = t1*p[13];
  const double t15 = p[5]*t1;
  const double t16 = -t15*0.25 + 0.083333333333333329*t14;
  const double t17 = std::cos(q[1]);
  const double t18 = p[2]*t17;
  const double t19 = t18*t18;
  const double t20 = std::sin(q[1]);
  const double t21 = t20*1.7320508075688772;
  const double t22 = t21*p[2];
  const double t23 = t22*t22;
  const double t24 = t20*p[2];
  const double t25 = t24*t24;
  const double t26 = t23*0.25 + t25*0.25 + t19;
  const double t27 = t26*p[13];
  const double t28 = t19*0.25 + 0.0625*t25 + 0.0625*t23;
  const double t29 = p[5]*t28;
  const double t30 = t29 + t27*0.083333333333333329 + p[14]*0.33333333333333331;
  const double t31 = t24*p[13];
  const double t32 = p[5]*t24;
  const double t33 = t31*0.041666666666666664 - 0.125*t32;
  const double t34 = p[13]*t22;
  const double t35 = p[5]*t22;
  const double t36 = -0.125*t35 + 0.041666666666666664*t34;
  const double t37 = t18*p[13];
  const double t38 = t18*p[5];
  const double t39 = 0.083333333333333329*t37 - 0.25*t38;
  const double t40 = std::sin(q[2]);
  const double t41 = p[2]*t40;
  const double t42 = t41*t41;
  const double t43 = t40*1.7320508075688772;
  const double t44 = p[2]*t43;
  const double t45 = t44*t44;
  const double t46 = std::cos(q[2]);
  const double t47 = t46*p[2];
  const double t48 = t47*t47;
  const double t49 = t48*0.25 + 0.0625*t45 + 0.0625*t42;
  const double t50 = p[5]*t49;
  const double t51 = t48 + t42*0.25 + t45*0.25;
  const double t52 = p[13]*t51;
  const double t53 = t50 + 0.083333333333333329*t52 + p[14]*0.33333333333333331;
  const double t54 = p[5]*t41;
  const double t55 = t41*p[13];
  const double t56 = -0.041666666666666664*t55 + 0.125*t54;
  const double t57 = p[5]*t44;
  const double t58 = t44*p[13];
  const double t59 = 0.125*t57 - 0.041666666666666664*t58;
  const double t60 = p[5]*t47;
  const double t61 = t47*p[13];
  const double t62 = t60*0.25 - 0.083333333333333329*t61;
  out[0] = t10;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t13;
  out[4] = 0.0;
  out[5] = t16;
  out[6] = 0.0;
  out[7] = t30;
  out[8] = 0.0;
  out[9] = -t33;
  out[10] = t36;
  out[11] = t39;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = t53;
  out[15] = t56;
  out[16] = t59;
  out[17] = -t62;
  out[18] = t13;
  out[19] = -t33;
  out[20] = t56;
  out[21] = p[15];
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = t36;
  out[26] = t59;
  out[27] = 0.0;
  out[28] = p[15];
  out[29] = 0.0;
  out[30] = t16;
  out[31] = t39;
  out[32] = -t62;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = p[15];
}

}  // namespace hybridyn_delta
