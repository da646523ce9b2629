// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 128 operations after CSE (358 written out without sharing), 87 temporaries; reads the parameter terms p[np + k].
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
  const double t4 = t3*p[13];
  const double t5 = std::cos(q[0]);
  const double t6 = t5*p[2];
  const double t7 = t4*t6;
  const double t8 = t5*qd[0];
  const double t9 = qd[0]*t8;
  const double t10 = t9*p[2];
  const double t11 = t10*p[13];
  const double t12 = p[2]*t0;
  const double t13 = t11*t12;
  const double t14 = 0.083333333333333329*t7 - 0.083333333333333329*t13;
  const double t15 = p[5]*t3;
  const double t16 = t15*t6;
  const double t17 = p[5]*t10;
  const double t18 = t12*t17;
  const double t19 = -t18*0.25 + t16*0.25;
  const double t20 = t14 + t19;
  const double t21 = std::cos(q[1]);
  const double t22 = qd[1]*t21;
  const double t23 = qd[1]*t22;
  const double t24 = 1.7320508075688772*t23;
  const double t25 = t24*p[2];
  const double t26 = t25*p[5];
  const double t27 = std::sin(q[1]);
  const double t28 = t27*1.7320508075688772;
  const double t29 = t28*p[2];
  const double t30 = t26*t29;
  const double t31 = t27*p[2];
  const double t32 = p[2]*t23;
  const double t33 = p[5]*t32;
  const double t34 = t31*t33;
  const double t35 = p[2]*t21;
  const double t36 = t27*qd[1];
  const double t37 = qd[1]*t36;
  const double t38 = p[2]*t37;
  const double t39 = p[5]*t38;
  const double t40 = t35*t39;
  const double t41 = 0.0625*t34 + t30*0.0625 - t40*0.25;
  const double t42 = t38*p[13];
  const double t43 = t42*t35;
  const double t44 = t32*p[13];
  const double t45 = t31*t44;
  const double t46 = t25*p[13];
  const double t47 = t46*t29;
  const double t48 = -0.020833333333333332*t45 - 0.020833333333333332*t47 + t43*0.083333333333333329;
  const double t49 = t41 - t48;
  const double t50 = std::sin(q[2]);
  const double t51 = t50*qd[2];
  const double t52 = qd[2]*t51;
  const double t53 = p[2]*t52;
  const double t54 = p[5]*t53;
  const double t55 = std::cos(q[2]);
  const double t56 = t55*p[2];
  const double t57 = t54*t56;
  const double t58 = p[2]*t50;
  const double t59 = t55*qd[2];
  const double t60 = qd[2]*t59;
  const double t61 = p[2]*t60;
  const double t62 = p[5]*t61;
  const double t63 = t58*t62;
  const double t64 = 1.7320508075688772*t60;
  const double t65 = t64*p[2];
  const double t66 = p[5]*t65;
  const double t67 = t50*1.7320508075688772;
  const double t68 = p[2]*t67;
  const double t69 = t66*t68;
  const double t70 = t57*0.25 - 0.0625*t63 - 0.0625*t69;
  const double t71 = p[13]*t53;
  const double t72 = t56*t71;
  const double t73 = t65*p[13];
  const double t74 = t73*t68;
  const double t75 = p[13]*t61;
  const double t76 = t75*t58;
  const double t77 = -t74*0.020833333333333332 - 0.020833333333333332*t76 + 0.083333333333333329*t72;
  const double t78 = t70 + t77;
  const double t79 = -t17*0.25 + 0.083333333333333329*t11;
  const double t80 = -0.041666666666666664*t44 + t79 + 0.125*t33;
  const double t81 = t75*0.041666666666666664 - 0.125*t62 - t80;
  const double t82 = t46*0.041666666666666664 - 0.125*t26;
  const double t83 = -0.125*t66 + t73*0.041666666666666664 - t82;
  const double t84 = 0.083333333333333329*t4 - t15*0.25;
  const double t85 = -t39*0.25 + t84 + t42*0.083333333333333329;
  const double t86 = -t85 - 0.083333333333333329*t71 + t54*0.25;
  out[0] = -t20;
  out[1] = t49;
  out[2] = -t78;
  out[3] = -t81;
  out[4] = -t83;
  out[5] = t86;
}

}  // namespace hybridyn_delta
