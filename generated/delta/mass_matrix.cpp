// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 88 operations after CSE (184 written out without sharing), 47 temporaries; reads the parameter terms p[np + k].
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
  const double t6 = t2 + t5;
  const double t7 = t6*p[5];
  const double t8 = 0.25*t5 + t2*0.25;
  const double t9 = p[5]*t8;
  const double t10 = t9 + t7*0.083333333333333329 + p[13]*0.33333333333333331;
  const double t11 = p[5]*t4;
  const double t12 = p[5]*t1;
  const double t13 = std::cos(q[1]);
  const double t14 = p[2]*t13;
  const double t15 = t14*t14;
  const double t16 = std::sin(q[1]);
  const double t17 = t16*1.7320508075688772;
  const double t18 = t17*p[2];
  const double t19 = t18*t18;
  const double t20 = t16*p[2];
  const double t21 = t20*t20;
  const double t22 = t15*0.25 + 0.0625*t21 + 0.0625*t19;
  const double t23 = p[5]*t22;
  const double t24 = t19*0.25 + t21*0.25 + t15;
  const double t25 = p[5]*t24;
  const double t26 = t23 + 0.083333333333333329*t25 + p[13]*0.33333333333333331;
  const double t27 = p[5]*t20;
  const double t28 = p[5]*t18;
  const double t29 = t14*p[5];
  const double t30 = std::sin(q[2]);
  const double t31 = p[2]*t30;
  const double t32 = t31*t31;
  const double t33 = t30*1.7320508075688772;
  const double t34 = p[2]*t33;
  const double t35 = t34*t34;
  const double t36 = std::cos(q[2]);
  const double t37 = t36*p[2];
  const double t38 = t37*t37;
  const double t39 = t38*0.25 + 0.0625*t35 + 0.0625*t32;
  const double t40 = p[5]*t39;
  const double t41 = t38 + t32*0.25 + t35*0.25;
  const double t42 = p[5]*t41;
  const double t43 = t40 + 0.083333333333333329*t42 + p[13]*0.33333333333333331;
  const double t44 = p[5]*t31;
  const double t45 = p[5]*t34;
  const double t46 = p[5]*t37;
  out[0] = t10;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = -(t11*0.16666666666666666);
  out[4] = 0.0;
  out[5] = -(t12*0.16666666666666666);
  out[6] = 0.0;
  out[7] = t26;
  out[8] = 0.0;
  out[9] = 0.083333333333333329*t27;
  out[10] = -(0.083333333333333329*t28);
  out[11] = -(t29*0.16666666666666666);
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = t43;
  out[15] = 0.083333333333333329*t44;
  out[16] = 0.083333333333333329*t45;
  out[17] = -(t46*0.16666666666666666);
  out[18] = -(t11*0.16666666666666666);
  out[19] = 0.083333333333333329*t27;
  out[20] = 0.083333333333333329*t44;
  out[21] = p[14];
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = -(0.083333333333333329*t28);
  out[26] = 0.083333333333333329*t45;
  out[27] = 0.0;
  out[28] = p[14];
  out[29] = 0.0;
  out[30] = -(t12*0.16666666666666666);
  out[31] = -(t29*0.16666666666666666);
  out[32] = -(t46*0.16666666666666666);
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = p[14];
}

}  // namespace hybridyn_delta
