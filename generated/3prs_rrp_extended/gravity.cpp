// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 86 operations after CSE (406 written out without sharing), 86 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp_extended {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[5]);
  const double t1 = p[17]*q[11];
  const double t2 = t1 + p[31];
  const double t3 = t2 + p[35];
  const double t4 = std::sin(q[10]);
  const double t5 = t3*t4;
  const double t6 = std::sin(q[9]);
  const double t7 = t5*t6;
  const double t8 = std::cos(q[9]);
  const double t9 = t8*p[40];
  const double t10 = t7 + t9;
  const double t11 = t0*t10;
  const double t12 = std::cos(q[5]);
  const double t13 = t6*p[40];
  const double t14 = t8*t5;
  const double t15 = -t14 + t13;
  const double t16 = t12*t15;
  const double t17 = t11 + t16;
  const double t18 = std::cos(q[3]);
  const double t19 = p[19]*t18;
  const double t20 = t17*t19;
  const double t21 = std::sin(q[3]);
  const double t22 = p[19]*t21;
  const double t23 = std::cos(q[10]);
  const double t24 = t3*t23;
  const double t25 = p[37] + t24;
  const double t26 = p[38] + t25;
  const double t27 = std::cos(q[4]);
  const double t28 = t26*t27;
  const double t29 = std::sin(q[4]);
  const double t30 = t15*t0;
  const double t31 = t12*t10;
  const double t32 = t30 - t31;
  const double t33 = t29*t32;
  const double t34 = -t33 + t28;
  const double t35 = t22*t34;
  const double t36 = -t35 + t20;
  const double t37 = t19*t29;
  const double t38 = t26*t37;
  const double t39 = t27*t19;
  const double t40 = t39*t32;
  const double t41 = t38 + t40;
  const double t42 = t12*t37;
  const double t43 = t22*t0;
  const double t44 = t42 + t43;
  const double t45 = t15*t44;
  const double t46 = t12*t22;
  const double t47 = t37*t0;
  const double t48 = t46 - t47;
  const double t49 = t48*t10;
  const double t50 = t45 - t49;
  const double t51 = t8*t44;
  const double t52 = t6*t48;
  const double t53 = t51 + t52;
  const double t54 = t5*t53;
  const double t55 = t8*t48;
  const double t56 = t6*t44;
  const double t57 = t55 - t56;
  const double t58 = t57*p[40];
  const double t59 = t54 + t58;
  const double t60 = t39*t4;
  const double t61 = t23*t57;
  const double t62 = t60 + t61;
  const double t63 = t3*t62;
  const double t64 = t39*t23;
  const double t65 = t57*t4;
  const double t66 = -t65 + t64;
  const double t67 = p[17]*t66;
  const double t68 = std::cos(q[12]);
  const double t69 = t68*p[47];
  const double t70 = std::sin(q[12]);
  const double t71 = p[48]*t70;
  const double t72 = t69 + t71;
  const double t73 = t72*p[29];
  const double t74 = std::cos(q[16]);
  const double t75 = t74*p[47];
  const double t76 = std::sin(q[16]);
  const double t77 = p[48]*t76;
  const double t78 = t75 + t77;
  const double t79 = t78*p[29];
  const double t80 = std::sin(q[20]);
  const double t81 = p[48]*t80;
  const double t82 = std::cos(q[20]);
  const double t83 = t82*p[47];
  const double t84 = t81 + t83;
  const double t85 = t84*p[29];
  out[0] = -p[49];
  out[1] = -p[49];
  out[2] = -p[49];
  out[3] = -t36;
  out[4] = t41;
  out[5] = t50;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = -p[50];
  out[9] = -t59;
  out[10] = t63;
  out[11] = -t67;
  out[12] = t73;
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = 0.0;
  out[16] = t79;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = t85;
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
}

}  // namespace hybridyn_3prs_rrp_extended
