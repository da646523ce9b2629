// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 50 operations after CSE (83 written out without sharing), 49 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[10]*p[17];
  const double t1 = p[10] + p[9];
  const double t2 = t1 + p[8];
  const double t3 = p[3]*t2;
  const double t4 = p[16]*p[8];
  const double t5 = p[4]*t2;
  const double t6 = p[14]*p[7];
  const double t7 = p[17]*p[17];
  const double t8 = t7*p[10];
  const double t9 = p[34] + t8;
  const double t10 = p[33] + t8;
  const double t11 = p[35] + p[31];
  const double t12 = p[15]*p[7];
  const double t13 = p[7] + t2;
  const double t14 = p[2]*t13;
  const double t15 = p[16]*p[16];
  const double t16 = t15*p[8];
  const double t17 = p[15]*p[15];
  const double t18 = p[14]*p[14];
  const double t19 = t17 + t18;
  const double t20 = t19*p[7];
  const double t21 = t19 - t18;
  const double t22 = t21*p[7];
  const double t23 = p[12]*p[11];
  const double t24 = t23*p[6];
  const double t25 = p[13]*p[6];
  const double t26 = p[6] + t13;
  const double t27 = p[0]*t26;
  const double t28 = p[1]*t13;
  const double t29 = p[11]*p[11];
  const double t30 = p[12]*p[12];
  const double t31 = p[13]*p[13];
  const double t32 = t29 + t30 + t31;
  const double t33 = -t30 + t32;
  const double t34 = t33*p[6];
  const double t35 = t32 - t29;
  const double t36 = p[6]*t35;
  const double t37 = p[14]*p[15];
  const double t38 = p[7]*t37;
  const double t39 = p[13]*p[11];
  const double t40 = p[6]*t39;
  const double t41 = p[11]*p[6];
  const double t42 = p[12]*p[6];
  const double t43 = p[12]*p[13];
  const double t44 = t43*p[6];
  const double t45 = -t17 + t19;
  const double t46 = p[7]*t45;
  const double t47 = t32 - t31;
  const double t48 = p[6]*t47;
  out[0] = t0;
  out[1] = t3;
  out[2] = t4;
  out[3] = t5;
  out[4] = t6;
  out[5] = t9;
  out[6] = t10;
  out[7] = t11;
  out[8] = t12;
  out[9] = t14;
  out[10] = t16;
  out[11] = t20;
  out[12] = t22;
  out[13] = t24;
  out[14] = t25;
  out[15] = t27;
  out[16] = t28;
  out[17] = t34;
  out[18] = t36;
  out[19] = t38;
  out[20] = t40;
  out[21] = t41;
  out[22] = t42;
  out[23] = t44;
  out[24] = t46;
  out[25] = t48;
}

}  // namespace hybridyn_puma560
