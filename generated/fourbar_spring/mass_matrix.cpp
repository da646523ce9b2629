// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 67 operations after CSE (187 written out without sharing), 51 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::cos(q[0]);
  const double t5 = t3*t4;
  const double t6 = t2 + t5;
  const double t7 = p[2]*t6;
  const double t8 = p[1]*t1;
  const double t9 = t7*0.5 + t8;
  const double t10 = t9*t9;
  const double t11 = t3*t1;
  const double t12 = t4*t0;
  const double t13 = -t12 + t11;
  const double t14 = p[2]*t13;
  const double t15 = t4*p[1];
  const double t16 = 0.5*t14 - t15;
  const double t17 = t16*t16;
  const double t18 = t10 + t17;
  const double t19 = t18*p[5];
  const double t20 = p[2]*p[2];
  const double t21 = t20*p[5];
  const double t22 = p[1]*p[1];
  const double t23 = p[4]*t22;
  const double t24 = t8*t8;
  const double t25 = t15*t15;
  const double t26 = t25*0.25 + t24*0.25;
  const double t27 = p[4]*t26;
  const double t28 = t23*0.083333333333333329 + t27;
  const double t29 = t19 + t28 + 0.083333333333333329*t21;
  const double t30 = t16*t14;
  const double t31 = t7*t9;
  const double t32 = t30*0.5 + t31*0.5;
  const double t33 = p[5]*t32;
  const double t34 = t33 + 0.083333333333333329*t21;
  const double t35 = t14*t14;
  const double t36 = t7*t7;
  const double t37 = t35*0.25 + t36*0.25;
  const double t38 = t37*p[5];
  const double t39 = t38 + 0.083333333333333329*t21;
  const double t40 = p[3]*p[3];
  const double t41 = p[6]*t40;
  const double t42 = std::sin(q[2]);
  const double t43 = p[3]*t42;
  const double t44 = t43*t43;
  const double t45 = std::cos(q[2]);
  const double t46 = t45*p[3];
  const double t47 = t46*t46;
  const double t48 = t47*0.25 + t44*0.25;
  const double t49 = t48*p[6];
  const double t50 = 0.083333333333333329*t41 + t49;
  out[0] = t29;
  out[1] = t34;
  out[2] = 0.0;
  out[3] = t34;
  out[4] = t39;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = t50;
}

}  // namespace hybridyn_fourbar_spring
