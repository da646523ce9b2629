// Generated from 3prs_rrp.yaml (sha256 f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraints: Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// 128 operations after CSE (359 written out without sharing), 88 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp {

void constraints(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[26]*q[0];
  const double t1 = t0 - p[27];
  const double t2 = std::cos(q[5]);
  const double t3 = std::sin(q[3]);
  const double t4 = t2*t3;
  const double t5 = std::sin(q[5]);
  const double t6 = std::sin(q[4]);
  const double t7 = std::cos(q[3]);
  const double t8 = t6*t7;
  const double t9 = t5*t8;
  const double t10 = t4 - t9;
  const double t11 = p[2]*t10;
  const double t12 = t11 - q[8];
  const double t13 = t1 + t12;
  const double t14 = t13*t13;
  const double t15 = std::cos(q[4]);
  const double t16 = t15*t5;
  const double t17 = p[2]*t16;
  const double t18 = q[7] + t17;
  const double t19 = t18*t18;
  const double t20 = p[28]*q[0];
  const double t21 = p[1] - t20;
  const double t22 = t21 - p[29];
  const double t23 = t6*t3;
  const double t24 = t23*t5;
  const double t25 = t2*t7;
  const double t26 = t24 + t25;
  const double t27 = p[2]*t26;
  const double t28 = t27 + q[6];
  const double t29 = t22 - t28;
  const double t30 = t29*t29;
  const double t31 = t14 + t19 + t30;
  const double t32 = -p[30] + t31;
  const double t33 = t32*p[31];
  const double t34 = t2*t15;
  const double t35 = t34*p[32];
  const double t36 = t35*0.5 + q[7] - 0.5*t17;
  const double t37 = p[33]*q[1];
  const double t38 = p[34]*0.5 - t37*0.5;
  const double t39 = p[35]*0.5 - t38;
  const double t40 = t36 + t39;
  const double t41 = t40*t40;
  const double t42 = t5*t7;
  const double t43 = t2*t23;
  const double t44 = t42 - t43;
  const double t45 = t44*p[32];
  const double t46 = -q[6] + t45*0.5 + t27*0.5;
  const double t47 = p[28]*q[1];
  const double t48 = t47*0.5 - p[1]*0.5;
  const double t49 = t48 + p[29]*0.5;
  const double t50 = t46 + t49;
  const double t51 = t50*t50;
  const double t52 = t5*t3;
  const double t53 = t2*t8;
  const double t54 = t52 + t53;
  const double t55 = t54*p[32];
  const double t56 = 0.5*t55 + 0.5*t11 + q[8];
  const double t57 = p[26]*q[1];
  const double t58 = t57 - p[27];
  const double t59 = -t58 + t56;
  const double t60 = t59*t59;
  const double t61 = t41 + t51 + t60;
  const double t62 = -p[30] + t61;
  const double t63 = p[31]*t62;
  const double t64 = p[28]*q[2];
  const double t65 = p[1]*0.5 - 0.5*t64;
  const double t66 = t65 - p[29]*0.5;
  const double t67 = -t45*0.5 - q[6] + t27*0.5;
  const double t68 = t66 - t67;
  const double t69 = t68*t68;
  const double t70 = 0.5*t55 - q[8] - 0.5*t11;
  const double t71 = p[26]*q[2];
  const double t72 = t71 - p[27];
  const double t73 = t70 + t72;
  const double t74 = t73*t73;
  const double t75 = t35*0.5 + 0.5*t17 - q[7];
  const double t76 = p[33]*q[2];
  const double t77 = p[34]*0.5 - t76*0.5;
  const double t78 = t77 - p[35]*0.5;
  const double t79 = t75 - t78;
  const double t80 = t79*t79;
  const double t81 = t69 + t74 + t80;
  const double t82 = -p[30] + t81;
  const double t83 = t82*p[31];
  const double t84 = 1.7320508075688772*t46;
  const double t85 = -t84*0.5 + t36*0.5;
  const double t86 = t67*1.7320508075688772;
  const double t87 = -t75*0.5 + t86*0.5;
  out[0] = t33*0.5;
  out[1] = t63*0.5;
  out[2] = t83*0.5;
  out[3] = t18;
  out[4] = -t85;
  out[5] = -t87;
}

}  // namespace hybridyn_3prs_rrp
