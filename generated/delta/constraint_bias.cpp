// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_bias: Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// 140 operations after CSE (185 written out without sharing), 104 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void constraint_bias(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = qd[4]*qd[4];
  const double t1 = std::cos(q[0]);
  const double t2 = t1*p[2];
  const double t3 = p[8]*0.16666666666666666 + t2;
  const double t4 = p[9]*0.16666666666666666 + q[3];
  const double t5 = t3 - t4;
  const double t6 = t1*qd[0];
  const double t7 = qd[0]*t6;
  const double t8 = t7*p[2];
  const double t9 = t5*t8;
  const double t10 = std::sin(q[0]);
  const double t11 = qd[0]*t10;
  const double t12 = t11*p[2];
  const double t13 = qd[3] + t12;
  const double t14 = t13*t13;
  const double t15 = t9 - t14;
  const double t16 = t11*qd[0];
  const double t17 = t16*p[2];
  const double t18 = p[2]*t10;
  const double t19 = t18 + q[5];
  const double t20 = t17*t19;
  const double t21 = p[2]*t6;
  const double t22 = t21 + qd[5];
  const double t23 = t22*t22;
  const double t24 = -t23 + t20;
  const double t25 = 2.0*t0 - 2.0*t24 - 2.0*t15;
  const double t26 = p[11]*t25;
  const double t27 = std::sin(q[1]);
  const double t28 = t27*qd[1];
  const double t29 = p[2]*t28;
  const double t30 = -qd[3] + t29*0.5;
  const double t31 = t30*t30;
  const double t32 = p[9]*0.083333333333333329 - q[3];
  const double t33 = std::cos(q[1]);
  const double t34 = p[2]*t33;
  const double t35 = 0.083333333333333329*p[8] + t34*0.5;
  const double t36 = -t35 + t32;
  const double t37 = qd[1]*t33;
  const double t38 = qd[1]*t37;
  const double t39 = p[2]*t38;
  const double t40 = t36*t39;
  const double t41 = 0.5*t40 + t31;
  const double t42 = qd[1]*t28;
  const double t43 = p[2]*t42;
  const double t44 = t27*p[2];
  const double t45 = t44 + q[5];
  const double t46 = t43*t45;
  const double t47 = p[2]*t37;
  const double t48 = t47 + qd[5];
  const double t49 = t48*t48;
  const double t50 = t46 - t49;
  const double t51 = 1.7320508075688772*t38;
  const double t52 = t51*p[2];
  const double t53 = p[1]*0.25 + q[4];
  const double t54 = 1.7320508075688772*t33;
  const double t55 = p[2]*t54;
  const double t56 = 0.083333333333333329*p[12] + t55*0.5;
  const double t57 = t53 - t56;
  const double t58 = t52*t57;
  const double t59 = 1.7320508075688772*t28;
  const double t60 = p[2]*t59;
  const double t61 = t60*0.5 + qd[4];
  const double t62 = t61*t61;
  const double t63 = t58*0.5 + t62;
  const double t64 = -2.0*t50 + t41*2.0 + 2.0*t63;
  const double t65 = p[11]*t64;
  const double t66 = std::sin(q[2]);
  const double t67 = t66*qd[2];
  const double t68 = 1.7320508075688772*t67;
  const double t69 = p[2]*t68;
  const double t70 = t69*0.5 - qd[4];
  const double t71 = t70*t70;
  const double t72 = std::cos(q[2]);
  const double t73 = t72*qd[2];
  const double t74 = qd[2]*t73;
  const double t75 = 1.7320508075688772*t74;
  const double t76 = t75*p[2];
  const double t77 = t72*1.7320508075688772;
  const double t78 = p[2]*t77;
  const double t79 = 0.083333333333333329*p[12] + t78*0.5;
  const double t80 = p[1]*0.25 - q[4];
  const double t81 = t79 - t80;
  const double t82 = t76*t81;
  const double t83 = -t82*0.5 + t71;
  const double t84 = p[2]*t67;
  const double t85 = -qd[3] + t84*0.5;
  const double t86 = t85*t85;
  const double t87 = t72*p[2];
  const double t88 = t87*0.5 + 0.083333333333333329*p[8];
  const double t89 = t88 - t32;
  const double t90 = p[2]*t74;
  const double t91 = t89*t90;
  const double t92 = t86 - t91*0.5;
  const double t93 = p[2]*t73;
  const double t94 = t93 + qd[5];
  const double t95 = t94*t94;
  const double t96 = p[2]*t66;
  const double t97 = t96 + q[5];
  const double t98 = qd[2]*t67;
  const double t99 = p[2]*t98;
  const double t100 = t97*t99;
  const double t101 = t95 - t100;
  const double t102 = 2.0*t101 + 2.0*t92 + t83*2.0;
  const double t103 = t102*p[11];
  out[0] = t26*0.5;
  out[1] = t65*0.5;
  out[2] = 0.5*t103;
}

}  // namespace hybridyn_delta
