// Generated from 3prs_rrp.yaml (sha256 f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 97 operations after CSE (338 written out without sharing), 91 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp {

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
  const double t24 = p[16]*t23;
  const double t25 = p[5]*t21;
  const double t26 = q[8] + t25;
  const double t27 = t14*t9;
  const double t28 = t0*t13;
  const double t29 = t27 + t28;
  const double t30 = p[6]*t29;
  const double t31 = t26 + t30;
  const double t32 = -t31 + t24;
  const double t33 = t32*p[19];
  const double t34 = t33*p[15];
  const double t35 = p[61]*t21;
  const double t36 = t26 + t35;
  const double t37 = p[19]*t36;
  const double t38 = p[13]*t37;
  const double t39 = p[26]*q[2];
  const double t40 = t39 - p[67];
  const double t41 = p[19]*t40;
  const double t42 = t41*p[8];
  const double t43 = t13*p[32];
  const double t44 = p[2]*t9;
  const double t45 = 0.5*t43 + 0.5*t44 + q[8];
  const double t46 = p[26]*q[1];
  const double t47 = t46 - p[27];
  const double t48 = -t47 + t45;
  const double t49 = t48*p[36];
  const double t50 = t49 + t47;
  const double t51 = p[19]*t50;
  const double t52 = p[10]*t51;
  const double t53 = p[26]*q[0];
  const double t54 = t53 - p[27];
  const double t55 = t44 - q[8];
  const double t56 = t54 + t55;
  const double t57 = p[36]*t56;
  const double t58 = -t57 + t54;
  const double t59 = p[19]*t58;
  const double t60 = p[10]*t59;
  const double t61 = t53 - p[67];
  const double t62 = p[19]*t61;
  const double t63 = p[8]*t62;
  const double t64 = t60 + t63;
  const double t65 = t46 - p[67];
  const double t66 = p[19]*t65;
  const double t67 = p[8]*t66;
  const double t68 = t64 + t67;
  const double t69 = t52 + t68;
  const double t70 = t42 + t69;
  const double t71 = t39 - p[27];
  const double t72 = 0.5*t43 - q[8] - 0.5*t44;
  const double t73 = t72 + t71;
  const double t74 = p[36]*t73;
  const double t75 = -t74 + t71;
  const double t76 = p[19]*t75;
  const double t77 = p[10]*t76;
  const double t78 = t70 + t77;
  const double t79 = p[19]*q[8];
  const double t80 = p[12]*t79;
  const double t81 = t78 + t80;
  const double t82 = t38 + t81;
  const double t83 = -t82 + t34;
  const double t84 = t23*q[11];
  const double t85 = t84 - t31;
  const double t86 = p[18]*t23;
  const double t87 = t85 + t86;
  const double t88 = p[19]*t87;
  const double t89 = p[17]*t88;
  const double t90 = t83 + t89;
  out[0] = t90;
}

}  // namespace hybridyn_3prs_rrp
