// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 133 operations after CSE (358 written out without sharing), 91 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = qd[0]*t0;
  const double t2 = t1*qd[0];
  const double t3 = t2*p[2];
  const double t4 = 1.0/(p[3]*p[3]);
  const double t5 = p[3]*p[3];
  const double t6 = p[5]*t5;
  const double t7 = t4*t6;
  const double t8 = t3*t7;
  const double t9 = std::cos(q[0]);
  const double t10 = t9*p[2];
  const double t11 = t8*t10;
  const double t12 = t9*qd[0];
  const double t13 = qd[0]*t12;
  const double t14 = t13*p[2];
  const double t15 = t14*t7;
  const double t16 = p[2]*t0;
  const double t17 = t15*t16;
  const double t18 = 0.083333333333333329*t11 - 0.083333333333333329*t17;
  const double t19 = p[5]*t3;
  const double t20 = t19*t10;
  const double t21 = p[5]*t14;
  const double t22 = t16*t21;
  const double t23 = -t22*0.25 + t20*0.25;
  const double t24 = t18 + t23;
  const double t25 = std::cos(q[1]);
  const double t26 = qd[1]*t25;
  const double t27 = qd[1]*t26;
  const double t28 = 1.7320508075688772*t27;
  const double t29 = t28*p[2];
  const double t30 = t29*p[5];
  const double t31 = std::sin(q[1]);
  const double t32 = t31*1.7320508075688772;
  const double t33 = t32*p[2];
  const double t34 = t30*t33;
  const double t35 = t31*p[2];
  const double t36 = p[2]*t27;
  const double t37 = p[5]*t36;
  const double t38 = t35*t37;
  const double t39 = p[2]*t25;
  const double t40 = t31*qd[1];
  const double t41 = qd[1]*t40;
  const double t42 = p[2]*t41;
  const double t43 = p[5]*t42;
  const double t44 = t39*t43;
  const double t45 = 0.0625*t38 + t34*0.0625 - t44*0.25;
  const double t46 = t42*t7;
  const double t47 = t46*t39;
  const double t48 = t36*t7;
  const double t49 = t35*t48;
  const double t50 = t29*t7;
  const double t51 = t50*t33;
  const double t52 = -0.020833333333333332*t49 - 0.020833333333333332*t51 + t47*0.083333333333333329;
  const double t53 = t45 - t52;
  const double t54 = std::sin(q[2]);
  const double t55 = t54*qd[2];
  const double t56 = qd[2]*t55;
  const double t57 = p[2]*t56;
  const double t58 = p[5]*t57;
  const double t59 = std::cos(q[2]);
  const double t60 = t59*p[2];
  const double t61 = t58*t60;
  const double t62 = p[2]*t54;
  const double t63 = t59*qd[2];
  const double t64 = qd[2]*t63;
  const double t65 = p[2]*t64;
  const double t66 = p[5]*t65;
  const double t67 = t62*t66;
  const double t68 = 1.7320508075688772*t64;
  const double t69 = t68*p[2];
  const double t70 = p[5]*t69;
  const double t71 = t54*1.7320508075688772;
  const double t72 = p[2]*t71;
  const double t73 = t70*t72;
  const double t74 = t61*0.25 - 0.0625*t67 - 0.0625*t73;
  const double t75 = t7*t57;
  const double t76 = t60*t75;
  const double t77 = t69*t7;
  const double t78 = t77*t72;
  const double t79 = t7*t65;
  const double t80 = t79*t62;
  const double t81 = -t78*0.020833333333333332 - 0.020833333333333332*t80 + 0.083333333333333329*t76;
  const double t82 = t74 + t81;
  const double t83 = -t21*0.25 + 0.083333333333333329*t15;
  const double t84 = -0.041666666666666664*t48 + t83 + 0.125*t37;
  const double t85 = t79*0.041666666666666664 - 0.125*t66 - t84;
  const double t86 = t50*0.041666666666666664 - 0.125*t30;
  const double t87 = -0.125*t70 + t77*0.041666666666666664 - t86;
  const double t88 = 0.083333333333333329*t8 - t19*0.25;
  const double t89 = -t43*0.25 + t88 + t46*0.083333333333333329;
  const double t90 = -t89 - 0.083333333333333329*t75 + t58*0.25;
  out[0] = -t24;
  out[1] = t53;
  out[2] = -t82;
  out[3] = -t85;
  out[4] = -t87;
  out[5] = t90;
}

}  // namespace hybridyn_delta
