// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 98 operations after CSE (274 written out without sharing), 98 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp_extended {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[9]);
  const double t1 = std::cos(q[5]);
  const double t2 = std::sin(q[3]);
  const double t3 = t1*t2;
  const double t4 = std::sin(q[5]);
  const double t5 = std::sin(q[4]);
  const double t6 = std::cos(q[3]);
  const double t7 = t5*t6;
  const double t8 = t4*t7;
  const double t9 = t3 - t8;
  const double t10 = t0*t9;
  const double t11 = t4*t2;
  const double t12 = t1*t7;
  const double t13 = t11 + t12;
  const double t14 = std::sin(q[9]);
  const double t15 = t13*t14;
  const double t16 = t10 - t15;
  const double t17 = std::sin(q[10]);
  const double t18 = t16*t17;
  const double t19 = std::cos(q[10]);
  const double t20 = std::cos(q[4]);
  const double t21 = t20*t6;
  const double t22 = t19*t21;
  const double t23 = t18 - t22;
  const double t24 = t23*q[11];
  const double t25 = p[5]*t21;
  const double t26 = q[8] + t25;
  const double t27 = t14*t9;
  const double t28 = t0*t13;
  const double t29 = t27 + t28;
  const double t30 = p[6]*t29;
  const double t31 = t26 + t30;
  const double t32 = t24 - t31;
  const double t33 = p[18]*t23;
  const double t34 = t32 + t33;
  const double t35 = p[19]*t34;
  const double t36 = p[17]*t35;
  const double t37 = p[22]*q[2];
  const double t38 = t37 - p[52];
  const double t39 = p[19]*t38;
  const double t40 = t39*p[8];
  const double t41 = std::sin(q[12]);
  const double t42 = p[20]*t41;
  const double t43 = std::cos(q[12]);
  const double t44 = t43*p[22];
  const double t45 = t42 - t44;
  const double t46 = p[11]*t45;
  const double t47 = p[22]*q[0];
  const double t48 = t47 - p[23];
  const double t49 = t46 - t48;
  const double t50 = p[19]*t49;
  const double t51 = p[10]*t50;
  const double t52 = t47 - p[52];
  const double t53 = p[19]*t52;
  const double t54 = p[8]*t53;
  const double t55 = t51 - t54;
  const double t56 = p[22]*q[1];
  const double t57 = t56 - p[52];
  const double t58 = p[19]*t57;
  const double t59 = p[8]*t58;
  const double t60 = t55 - t59;
  const double t61 = std::cos(q[16]);
  const double t62 = t61*p[22];
  const double t63 = std::sin(q[16]);
  const double t64 = p[20]*t63;
  const double t65 = t62 - t64;
  const double t66 = p[11]*t65;
  const double t67 = t56 - p[23];
  const double t68 = t66 + t67;
  const double t69 = p[19]*t68;
  const double t70 = p[10]*t69;
  const double t71 = t60 - t70;
  const double t72 = -t71 + t40;
  const double t73 = t37 - p[23];
  const double t74 = std::sin(q[20]);
  const double t75 = p[20]*t74;
  const double t76 = std::cos(q[20]);
  const double t77 = t76*p[22];
  const double t78 = t75 - t77;
  const double t79 = t78*p[11];
  const double t80 = t73 - t79;
  const double t81 = p[19]*t80;
  const double t82 = p[10]*t81;
  const double t83 = t72 + t82;
  const double t84 = p[19]*q[8];
  const double t85 = p[12]*t84;
  const double t86 = t83 + t85;
  const double t87 = p[46]*t21;
  const double t88 = t26 + t87;
  const double t89 = p[19]*t88;
  const double t90 = p[13]*t89;
  const double t91 = t86 + t90;
  const double t92 = p[16]*t23;
  const double t93 = -t31 + t92;
  const double t94 = t93*p[19];
  const double t95 = t94*p[15];
  const double t96 = t91 - t95;
  const double t97 = t36 - t96;
  out[0] = t97;
}

}  // namespace hybridyn_3prs_rrp_extended
