// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics: Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// 140 operations after CSE (440 written out without sharing), 119 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[4]*t0;
  const double t2 = t1*qdd[0];
  const double t3 = std::sin(q[1]);
  const double t4 = std::sin(q[0]);
  const double t5 = t3*t4;
  const double t6 = std::cos(q[0]);
  const double t7 = std::cos(q[1]);
  const double t8 = t6*t7;
  const double t9 = -t8 + t5;
  const double t10 = p[2]*t9;
  const double t11 = t6*p[1];
  const double t12 = 0.5*t10 - t11;
  const double t13 = p[7]*t12;
  const double t14 = t13*p[5];
  const double t15 = p[7]*t11;
  const double t16 = p[4]*t15;
  const double t17 = t14 - 0.5*t16;
  const double t18 = p[1]*t4;
  const double t19 = t6*qd[0];
  const double t20 = qd[0]*t19;
  const double t21 = qdd[0]*t4;
  const double t22 = t20 + t21;
  const double t23 = p[1]*t22;
  const double t24 = t23*p[4];
  const double t25 = t18*t24;
  const double t26 = qd[0]*t4;
  const double t27 = t26*qd[0];
  const double t28 = t6*qdd[0];
  const double t29 = t27 - t28;
  const double t30 = p[1]*t29;
  const double t31 = p[4]*t30;
  const double t32 = t31*t11;
  const double t33 = -t32*0.25 + t25*0.25;
  const double t34 = 0.083333333333333329*t2 + t33 - t17;
  const double t35 = qdd[1] + qdd[0];
  const double t36 = p[2]*p[2];
  const double t37 = t36*p[5];
  const double t38 = t35*t37;
  const double t39 = t7*t4;
  const double t40 = t3*t6;
  const double t41 = t39 + t40;
  const double t42 = p[2]*t41;
  const double t43 = t42*0.5 + t18;
  const double t44 = t3*qd[1];
  const double t45 = t26*t44;
  const double t46 = t22*t7;
  const double t47 = t45 - t46;
  const double t48 = t3*qdd[1];
  const double t49 = qd[1]*t7;
  const double t50 = qd[1]*t49;
  const double t51 = t48 + t50;
  const double t52 = t51*t6;
  const double t53 = t45 - t52;
  const double t54 = t47 + t53;
  const double t55 = t19*t49;
  const double t56 = t3*t29;
  const double t57 = t55 - t56;
  const double t58 = qd[1]*t44;
  const double t59 = qdd[1]*t7;
  const double t60 = -t59 + t58;
  const double t61 = t60*t4;
  const double t62 = -t61 + t55;
  const double t63 = t57 + t62;
  const double t64 = t54 - t63;
  const double t65 = p[2]*t64;
  const double t66 = t23 - t65*0.5;
  const double t67 = p[5]*t66;
  const double t68 = t43*t67;
  const double t69 = t19*t44;
  const double t70 = t51*t4;
  const double t71 = t69 + t70;
  const double t72 = t29*t7;
  const double t73 = t72 + t69;
  const double t74 = t71 + t73;
  const double t75 = t26*t49;
  const double t76 = t3*t22;
  const double t77 = t75 + t76;
  const double t78 = t6*t60;
  const double t79 = t75 + t78;
  const double t80 = t77 + t79;
  const double t81 = t74 + t80;
  const double t82 = p[2]*t81;
  const double t83 = t82*0.5 + t30;
  const double t84 = t83*p[5];
  const double t85 = t84*t12;
  const double t86 = t68 + t85;
  const double t87 = t34 + t38*0.083333333333333329 + t86;
  const double t88 = t84*t10;
  const double t89 = t42*t67;
  const double t90 = 0.5*t89 + 0.5*t88;
  const double t91 = p[7]*t10;
  const double t92 = p[5]*t91;
  const double t93 = t38*0.083333333333333329 - 0.5*t92 + t90;
  const double t94 = std::cos(q[2]);
  const double t95 = t94*p[3];
  const double t96 = p[7]*t95;
  const double t97 = p[6]*t96;
  const double t98 = t94*qdd[2];
  const double t99 = std::sin(q[2]);
  const double t100 = t99*qd[2];
  const double t101 = qd[2]*t100;
  const double t102 = t98 - t101;
  const double t103 = p[3]*t102;
  const double t104 = p[6]*t103;
  const double t105 = t95*t104;
  const double t106 = t94*qd[2];
  const double t107 = qd[2]*t106;
  const double t108 = t99*qdd[2];
  const double t109 = t107 + t108;
  const double t110 = t109*p[3];
  const double t111 = t110*p[6];
  const double t112 = p[3]*t99;
  const double t113 = t111*t112;
  const double t114 = t113*0.25 + t105*0.25;
  const double t115 = p[3]*p[3];
  const double t116 = p[6]*t115;
  const double t117 = qdd[2]*t116;
  const double t118 = t114 + 0.083333333333333329*t117 + t97*0.5;
  out[0] = t87;
  out[1] = t93;
  out[2] = t118;
}

}  // namespace hybridyn_fourbar_spring
