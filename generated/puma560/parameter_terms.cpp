// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 58 operations after CSE (93 written out without sharing), 53 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[10]*p[17];
  const double t1 = p[15]*p[7];
  const double t2 = p[10] + p[9];
  const double t3 = t2 + p[8];
  const double t4 = p[7] + t3;
  const double t5 = p[2]*t4;
  const double t6 = p[13]*p[6];
  const double t7 = p[6] + t4;
  const double t8 = p[0]*t7;
  const double t9 = p[16]*p[8];
  const double t10 = p[4]*t3;
  const double t11 = p[14]*p[7];
  const double t12 = p[3]*t3;
  const double t13 = p[1]*t4;
  const double t14 = p[17]*p[17];
  const double t15 = t14*p[10];
  const double t16 = p[34] + t15;
  const double t17 = p[33] + t15;
  const double t18 = p[35] + p[31];
  const double t19 = p[15]*p[15];
  const double t20 = p[14]*p[14];
  const double t21 = t19 + t20;
  const double t22 = t21 - t20;
  const double t23 = t22*p[7];
  const double t24 = p[25] + t23;
  const double t25 = p[16]*p[16];
  const double t26 = t25*p[8];
  const double t27 = t26 + p[27];
  const double t28 = t26 + p[28];
  const double t29 = t21*p[7];
  const double t30 = p[24] + t29;
  const double t31 = p[11]*p[11];
  const double t32 = p[12]*p[12];
  const double t33 = p[13]*p[13];
  const double t34 = t31 + t32 + t33;
  const double t35 = -t32 + t34;
  const double t36 = t35*p[6];
  const double t37 = t36 + p[22];
  const double t38 = p[12]*p[11]*p[6];
  const double t39 = t34 - t31;
  const double t40 = p[6]*t39;
  const double t41 = p[21] + t40;
  const double t42 = p[14]*p[15]*p[7];
  const double t43 = p[13]*p[11]*p[6];
  const double t44 = p[11]*p[6];
  const double t45 = p[12]*p[6];
  const double t46 = p[12]*p[13]*p[6];
  const double t47 = -t19 + t21;
  const double t48 = p[7]*t47;
  const double t49 = t48 + p[26];
  const double t50 = t34 - t33;
  const double t51 = p[6]*t50;
  const double t52 = p[23] + t51;
  out[0] = t0;
  out[1] = t1;
  out[2] = t5;
  out[3] = t6;
  out[4] = t8;
  out[5] = t9;
  out[6] = t10;
  out[7] = t11;
  out[8] = t12;
  out[9] = t13;
  out[10] = t16;
  out[11] = t17;
  out[12] = t18;
  out[13] = t24;
  out[14] = t27;
  out[15] = t28;
  out[16] = t30;
  out[17] = t37;
  out[18] = t38;
  out[19] = t41;
  out[20] = t42;
  out[21] = t43;
  out[22] = t44;
  out[23] = t45;
  out[24] = t46;
  out[25] = t49;
  out[26] = t52;
}

}  // namespace hybridyn_puma560
