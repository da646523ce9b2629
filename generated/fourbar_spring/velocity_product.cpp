// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 95 operations after CSE (307 written out without sharing), 85 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = qd[0]*t0;
  const double t2 = t1*qd[0];
  const double t3 = t2*p[1];
  const double t4 = p[4]*t3;
  const double t5 = std::cos(q[0]);
  const double t6 = t5*p[1];
  const double t7 = t4*t6;
  const double t8 = t5*qd[0];
  const double t9 = qd[0]*t8;
  const double t10 = t9*p[1];
  const double t11 = p[4]*t10;
  const double t12 = p[1]*t0;
  const double t13 = t11*t12;
  const double t14 = t7*0.25 - t13*0.25;
  const double t15 = std::sin(q[1]);
  const double t16 = t15*t0;
  const double t17 = std::cos(q[1]);
  const double t18 = t5*t17;
  const double t19 = -t18 + t16;
  const double t20 = p[2]*t19;
  const double t21 = 0.5*t20 - t6;
  const double t22 = qd[1]*t17;
  const double t23 = t1*t22;
  const double t24 = t15*t9;
  const double t25 = t23 + t24;
  const double t26 = t15*qd[1];
  const double t27 = qd[1]*t26;
  const double t28 = t5*t27;
  const double t29 = t28 + t23;
  const double t30 = t25 + t29;
  const double t31 = t8*t26;
  const double t32 = t2*t17;
  const double t33 = t31 + t32;
  const double t34 = qd[1]*t22;
  const double t35 = t34*t0;
  const double t36 = t31 + t35;
  const double t37 = t33 + t36;
  const double t38 = t30 + t37;
  const double t39 = p[2]*t38;
  const double t40 = t3 + t39*0.5;
  const double t41 = p[5]*t40;
  const double t42 = t21*t41;
  const double t43 = t17*t0;
  const double t44 = t15*t5;
  const double t45 = t43 + t44;
  const double t46 = p[2]*t45;
  const double t47 = t46*0.5 + t12;
  const double t48 = t9*t17;
  const double t49 = t1*t26;
  const double t50 = t48 - t49;
  const double t51 = t5*t34;
  const double t52 = -t49 + t51;
  const double t53 = t50 + t52;
  const double t54 = t8*t22;
  const double t55 = t27*t0;
  const double t56 = t54 - t55;
  const double t57 = t15*t2;
  const double t58 = t54 - t57;
  const double t59 = t56 + t58;
  const double t60 = t53 + t59;
  const double t61 = p[2]*t60;
  const double t62 = t10 + t61*0.5;
  const double t63 = t62*p[5];
  const double t64 = t47*t63;
  const double t65 = t42 + t64;
  const double t66 = t14 - t65;
  const double t67 = t46*t63;
  const double t68 = t20*t41;
  const double t69 = t68*0.5 + t67*0.5;
  const double t70 = std::sin(q[2]);
  const double t71 = t70*qd[2];
  const double t72 = qd[2]*t71;
  const double t73 = p[3]*t72;
  const double t74 = p[6]*t73;
  const double t75 = std::cos(q[2]);
  const double t76 = t75*p[3];
  const double t77 = t74*t76;
  const double t78 = p[3]*t70;
  const double t79 = t75*qd[2];
  const double t80 = qd[2]*t79;
  const double t81 = p[3]*t80;
  const double t82 = p[6]*t81;
  const double t83 = t78*t82;
  const double t84 = -0.25*t83 + t77*0.25;
  out[0] = -t66;
  out[1] = t69;
  out[2] = -t84;
}

}  // namespace hybridyn_fourbar_spring
