// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraints: Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// 70 operations after CSE (90 written out without sharing), 51 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void constraints(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = p[2]*t0;
  const double t2 = t1 + q[5];
  const double t3 = t2*t2;
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[2];
  const double t6 = p[8]*0.16666666666666666 + t5;
  const double t7 = p[9]*0.16666666666666666 + q[3];
  const double t8 = t6 - t7;
  const double t9 = t8*t8;
  const double t10 = q[4]*q[4];
  const double t11 = t3 + t9 + t10;
  const double t12 = -t11 + p[10];
  const double t13 = t12*p[11];
  const double t14 = std::sin(q[1]);
  const double t15 = t14*p[2];
  const double t16 = t15 + q[5];
  const double t17 = t16*t16;
  const double t18 = p[1]*0.25 + q[4];
  const double t19 = std::cos(q[1]);
  const double t20 = 1.7320508075688772*t19;
  const double t21 = p[2]*t20;
  const double t22 = 0.083333333333333329*p[12] + t21*0.5;
  const double t23 = t18 - t22;
  const double t24 = t23*t23;
  const double t25 = p[9]*0.083333333333333329 - q[3];
  const double t26 = p[2]*t19;
  const double t27 = 0.083333333333333329*p[8] + t26*0.5;
  const double t28 = -t27 + t25;
  const double t29 = t28*t28;
  const double t30 = t17 + t24 + t29;
  const double t31 = -p[10] + t30;
  const double t32 = p[11]*t31;
  const double t33 = std::cos(q[2]);
  const double t34 = t33*1.7320508075688772;
  const double t35 = p[2]*t34;
  const double t36 = 0.083333333333333329*p[12] + t35*0.5;
  const double t37 = p[1]*0.25 - q[4];
  const double t38 = t36 - t37;
  const double t39 = t38*t38;
  const double t40 = t33*p[2];
  const double t41 = t40*0.5 + 0.083333333333333329*p[8];
  const double t42 = t41 - t25;
  const double t43 = t42*t42;
  const double t44 = std::sin(q[2]);
  const double t45 = p[2]*t44;
  const double t46 = t45 + q[5];
  const double t47 = t46*t46;
  const double t48 = t39 + t43 + t47;
  const double t49 = -p[10] + t48;
  const double t50 = t49*p[11];
  out[0] = -(t13*0.5);
  out[1] = t32*0.5;
  out[2] = 0.5*t50;
}

}  // namespace hybridyn_delta
