// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 90 operations after CSE (151 written out without sharing), 90 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[11]*q[8];
  const double t1 = -p[40] + t0;
  const double t2 = t1 + p[47];
  const double t3 = std::cos(q[7]);
  const double t4 = t2*t3;
  const double t5 = std::sin(q[6]);
  const double t6 = p[12]*t5;
  const double t7 = t4*t6;
  const double t8 = std::cos(q[6]);
  const double t9 = t8*p[12];
  const double t10 = std::sin(q[7]);
  const double t11 = t9*t10;
  const double t12 = t2*t11;
  const double t13 = t3*t9;
  const double t14 = p[11]*t13;
  const double t15 = std::cos(q[10]);
  const double t16 = p[11]*q[11];
  const double t17 = t16 - p[40];
  const double t18 = t17 + p[47];
  const double t19 = t15*t18;
  const double t20 = std::sin(q[9]);
  const double t21 = p[12]*t20;
  const double t22 = t19*t21;
  const double t23 = std::cos(q[9]);
  const double t24 = t23*p[12];
  const double t25 = std::sin(q[10]);
  const double t26 = t24*t25;
  const double t27 = t26*t18;
  const double t28 = t24*t15;
  const double t29 = t28*p[11];
  const double t30 = std::sin(q[12]);
  const double t31 = p[12]*t30;
  const double t32 = p[11]*q[14];
  const double t33 = -p[40] + t32;
  const double t34 = t33 + p[47];
  const double t35 = std::cos(q[13]);
  const double t36 = t34*t35;
  const double t37 = t31*t36;
  const double t38 = std::cos(q[12]);
  const double t39 = p[12]*t38;
  const double t40 = std::sin(q[13]);
  const double t41 = t39*t40;
  const double t42 = t34*t41;
  const double t43 = t35*t39;
  const double t44 = p[11]*t43;
  const double t45 = p[11]*q[17];
  const double t46 = t45 - p[40];
  const double t47 = p[47] + t46;
  const double t48 = std::cos(q[16]);
  const double t49 = t47*t48;
  const double t50 = std::sin(q[15]);
  const double t51 = p[12]*t50;
  const double t52 = t49*t51;
  const double t53 = std::cos(q[15]);
  const double t54 = p[12]*t53;
  const double t55 = std::sin(q[16]);
  const double t56 = t54*t55;
  const double t57 = t56*t47;
  const double t58 = t54*t48;
  const double t59 = p[11]*t58;
  const double t60 = std::sin(q[18]);
  const double t61 = p[12]*t60;
  const double t62 = p[11]*q[20];
  const double t63 = -p[40] + t62;
  const double t64 = t63 + p[47];
  const double t65 = std::cos(q[19]);
  const double t66 = t64*t65;
  const double t67 = t61*t66;
  const double t68 = std::sin(q[19]);
  const double t69 = std::cos(q[18]);
  const double t70 = t69*p[12];
  const double t71 = t68*t70;
  const double t72 = t71*t64;
  const double t73 = t70*t65;
  const double t74 = p[11]*t73;
  const double t75 = p[11]*q[23];
  const double t76 = t75 - p[40];
  const double t77 = t76 + p[47];
  const double t78 = std::cos(q[22]);
  const double t79 = t77*t78;
  const double t80 = std::sin(q[21]);
  const double t81 = t80*p[12];
  const double t82 = t79*t81;
  const double t83 = std::sin(q[22]);
  const double t84 = std::cos(q[21]);
  const double t85 = t84*p[12];
  const double t86 = t83*t85;
  const double t87 = t86*t77;
  const double t88 = t85*t78;
  const double t89 = p[11]*t88;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = p[48];
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = -t7;
  out[7] = -t12;
  out[8] = t14;
  out[9] = -t22;
  out[10] = -t27;
  out[11] = t29;
  out[12] = -t37;
  out[13] = -t42;
  out[14] = t44;
  out[15] = -t52;
  out[16] = -t57;
  out[17] = t59;
  out[18] = -t67;
  out[19] = -t72;
  out[20] = t74;
  out[21] = -t82;
  out[22] = -t87;
  out[23] = t89;
}

}  // namespace hybridyn_stewart_ups
