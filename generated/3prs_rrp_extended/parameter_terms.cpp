// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 47 operations after CSE (86 written out without sharing), 45 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp_extended {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = -p[0] + 1.5707963267948966;
  const double t1 = std::sin(t0);
  const double t2 = std::cos(t0);
  const double t3 = p[3]*t2;
  const double t4 = p[3]*t1;
  const double t5 = p[2]*1.7320508075688772;
  const double t6 = 1.7320508075688772*t2;
  const double t7 = 1.7320508075688772*t1;
  const double t8 = p[1]*1.7320508075688772;
  const double t9 = p[3]*t6;
  const double t10 = p[10]*p[11];
  const double t11 = p[17] + p[15];
  const double t12 = t11*p[6];
  const double t13 = p[6]*t12;
  const double t14 = p[18]*p[17];
  const double t15 = p[18]*p[18];
  const double t16 = t15*p[17];
  const double t17 = p[16]*p[16];
  const double t18 = t17*p[15];
  const double t19 = p[2]*p[2];
  const double t20 = t19*p[12];
  const double t21 = p[16]*p[15];
  const double t22 = p[5]*t12;
  const double t23 = p[14] - p[5];
  const double t24 = t23*p[13];
  const double t25 = p[13] + t11;
  const double t26 = p[5]*t25;
  const double t27 = t23*t23;
  const double t28 = t27*p[13];
  const double t29 = p[5]*p[5];
  const double t30 = p[13]*t29;
  const double t31 = t28 + 0.083333333333333329*t30;
  const double t32 = p[17]*p[6];
  const double t33 = p[10] + p[8];
  const double t34 = p[12] + t25;
  const double t35 = p[11]*p[11];
  const double t36 = p[10]*t35;
  const double t37 = p[4]*p[4];
  const double t38 = p[10]*t37;
  const double t39 = t36 + 0.083333333333333329*t38;
  const double t40 = p[19]*t1;
  const double t41 = p[19]*t2;
  const double t42 = t41*t33;
  const double t43 = p[19]*t34;
  const double t44 = p[9]*t1;
  out[0] = t1;
  out[1] = t3;
  out[2] = t2;
  out[3] = t4;
  out[4] = t5;
  out[5] = t6;
  out[6] = t7;
  out[7] = t8;
  out[8] = t9;
  out[9] = t10;
  out[10] = t13;
  out[11] = t14;
  out[12] = t16;
  out[13] = t18;
  out[14] = t20;
  out[15] = t21;
  out[16] = t22;
  out[17] = t24;
  out[18] = t26;
  out[19] = t31;
  out[20] = t12;
  out[21] = t32;
  out[22] = t33;
  out[23] = t34;
  out[24] = t39;
  out[25] = t30;
  out[26] = t23;
  out[27] = t40;
  out[28] = t41;
  out[29] = t42;
  out[30] = t43;
  out[31] = t38;
  out[32] = t44;
  out[33] = t0;
}

}  // namespace hybridyn_3prs_rrp_extended
