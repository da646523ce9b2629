// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics: Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// 108 operations after CSE (693 written out without sharing), 99 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void inverse_dynamics(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[4]);
  const double t1 = std::cos(q[3]);
  const double t2 = p[7] + qdd[2];
  const double t3 = t1*t2;
  const double t4 = std::sin(q[3]);
  const double t5 = qdd[0]*t4;
  const double t6 = t3 + t5;
  const double t7 = t0*t6;
  const double t8 = std::sin(q[4]);
  const double t9 = qdd[1]*t8;
  const double t10 = t7 - t9;
  const double t11 = t10*p[6];
  const double t12 = t11*t0;
  const double t13 = std::cos(q[5]);
  const double t14 = t6*t8;
  const double t15 = t0*qdd[1];
  const double t16 = t14 + t15;
  const double t17 = t13*t16;
  const double t18 = qdd[0]*t1;
  const double t19 = t4*t2;
  const double t20 = -t19 + t18;
  const double t21 = std::sin(q[5]);
  const double t22 = t20*t21;
  const double t23 = t17 - t22;
  const double t24 = t23*p[6];
  const double t25 = t13*t24;
  const double t26 = t21*t16;
  const double t27 = t13*t20;
  const double t28 = t26 + t27;
  const double t29 = p[6]*t28;
  const double t30 = t29*t21;
  const double t31 = t25 + t30;
  const double t32 = t31*t8;
  const double t33 = t12 + t32;
  const double t34 = t33*t4;
  const double t35 = t24*t21;
  const double t36 = t13*t29;
  const double t37 = t35 - t36;
  const double t38 = t1*t37;
  const double t39 = -t38 + t34;
  const double t40 = t11*t8;
  const double t41 = t0*t31;
  const double t42 = t40 - t41;
  const double t43 = t37*t4;
  const double t44 = t33*t1;
  const double t45 = t43 + t44;
  const double t46 = t0*qd[3];
  const double t47 = t46*qd[4];
  const double t48 = qdd[3]*t8;
  const double t49 = t47 + t48;
  const double t50 = t49 - qdd[5];
  const double t51 = t50*p[33];
  const double t52 = t13*t46;
  const double t53 = t21*qd[4];
  const double t54 = t52 - t53;
  const double t55 = t46*t21;
  const double t56 = t13*qd[4];
  const double t57 = t55 + t56;
  const double t58 = p[32]*t57;
  const double t59 = t54*t58;
  const double t60 = t54*p[32];
  const double t61 = t60*t57;
  const double t62 = 0.083333333333333329*t59 - 0.083333333333333329*t61;
  const double t63 = t51*0.5 + t62;
  const double t64 = t8*t63;
  const double t65 = t8*qd[3];
  const double t66 = -qd[5] + t65;
  const double t67 = t66*p[33];
  const double t68 = t54*t67;
  const double t69 = t60*t66;
  const double t70 = t68*0.5 - 0.083333333333333329*t69;
  const double t71 = t54*qd[5];
  const double t72 = t65*qd[4];
  const double t73 = t0*qdd[3];
  const double t74 = t72 - t73;
  const double t75 = t74*t21;
  const double t76 = t13*qdd[4];
  const double t77 = t75 - t76;
  const double t78 = t71 - t77;
  const double t79 = p[32]*t78;
  const double t80 = t70 - 0.083333333333333329*t79;
  const double t81 = t80*t21;
  const double t82 = qdd[4]*t21;
  const double t83 = t13*t74;
  const double t84 = t82 + t83;
  const double t85 = qd[5]*t57;
  const double t86 = t84 + t85;
  const double t87 = p[32]*t86;
  const double t88 = t67*t57;
  const double t89 = t58*t66;
  const double t90 = -0.083333333333333329*t89 + t88*0.5;
  const double t91 = 0.083333333333333329*t87 - t90;
  const double t92 = t13*t91;
  const double t93 = t81 + t92;
  const double t94 = t0*t93;
  const double t95 = t64 - t94;
  const double t96 = t21*t91;
  const double t97 = t13*t80;
  const double t98 = t96 - t97;
  out[0] = t39;
  out[1] = -t42;
  out[2] = t45;
  out[3] = t95;
  out[4] = t98;
  out[5] = -t63;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
