// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 96 operations after CSE (220 written out without sharing), 68 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void velocity_product(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = qd[0]*t0;
  const double t2 = t1*qd[0];
  const double t3 = t2*p[2];
  const double t4 = p[5]*t3;
  const double t5 = std::cos(q[0]);
  const double t6 = t5*p[2];
  const double t7 = t4*t6;
  const double t8 = p[2]*t0;
  const double t9 = t5*qd[0];
  const double t10 = qd[0]*t9;
  const double t11 = t10*p[2];
  const double t12 = p[5]*t11;
  const double t13 = t8*t12;
  const double t14 = t7*0.083333333333333329 - 0.083333333333333329*t13;
  const double t15 = -t13*0.25 + t7*0.25;
  const double t16 = t14 + t15;
  const double t17 = std::cos(q[1]);
  const double t18 = qd[1]*t17;
  const double t19 = qd[1]*t18;
  const double t20 = 1.7320508075688772*t19;
  const double t21 = t20*p[2];
  const double t22 = t21*p[5];
  const double t23 = std::sin(q[1]);
  const double t24 = t23*1.7320508075688772;
  const double t25 = t24*p[2];
  const double t26 = t22*t25;
  const double t27 = t23*p[2];
  const double t28 = p[2]*t19;
  const double t29 = p[5]*t28;
  const double t30 = t27*t29;
  const double t31 = p[2]*t17;
  const double t32 = t23*qd[1];
  const double t33 = qd[1]*t32;
  const double t34 = p[2]*t33;
  const double t35 = p[5]*t34;
  const double t36 = t31*t35;
  const double t37 = t26*0.020833333333333332 + t30*0.020833333333333332 - 0.083333333333333329*t36;
  const double t38 = 0.0625*t30 + t26*0.0625 - t36*0.25;
  const double t39 = t37 + t38;
  const double t40 = std::sin(q[2]);
  const double t41 = t40*qd[2];
  const double t42 = qd[2]*t41;
  const double t43 = p[2]*t42;
  const double t44 = p[5]*t43;
  const double t45 = std::cos(q[2]);
  const double t46 = t45*p[2];
  const double t47 = t44*t46;
  const double t48 = p[2]*t40;
  const double t49 = t45*qd[2];
  const double t50 = qd[2]*t49;
  const double t51 = p[2]*t50;
  const double t52 = p[5]*t51;
  const double t53 = t48*t52;
  const double t54 = 1.7320508075688772*t50;
  const double t55 = t54*p[2];
  const double t56 = p[5]*t55;
  const double t57 = t40*1.7320508075688772;
  const double t58 = p[2]*t57;
  const double t59 = t56*t58;
  const double t60 = -t53*0.020833333333333332 - 0.020833333333333332*t59 + t47*0.083333333333333329;
  const double t61 = t47*0.25 - 0.0625*t53 - 0.0625*t59;
  const double t62 = t60 + t61;
  const double t63 = t12*0.16666666666666666 - 0.083333333333333329*t29;
  const double t64 = 0.083333333333333329*t52 - t63;
  const double t65 = 0.083333333333333329*t56 - 0.083333333333333329*t22;
  const double t66 = t4*0.16666666666666666 + t35*0.16666666666666666;
  const double t67 = t44*0.16666666666666666 + t66;
  out[0] = -t16;
  out[1] = t39;
  out[2] = -t62;
  out[3] = t64;
  out[4] = t65;
  out[5] = t67;
}

}  // namespace hybridyn_delta
