// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 93 operations after CSE (151 written out without sharing), 93 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[12]*p[4];
  const double t1 = p[11]*q[8];
  const double t2 = p[11]*p[9];
  const double t3 = -t2 + t1;
  const double t4 = p[10]*p[9];
  const double t5 = t3 + t4;
  const double t6 = std::cos(q[7]);
  const double t7 = t5*t6;
  const double t8 = std::sin(q[6]);
  const double t9 = p[12]*t8;
  const double t10 = t7*t9;
  const double t11 = std::cos(q[6]);
  const double t12 = t11*p[12];
  const double t13 = std::sin(q[7]);
  const double t14 = t12*t13;
  const double t15 = t5*t14;
  const double t16 = t6*t12;
  const double t17 = p[11]*t16;
  const double t18 = std::cos(q[10]);
  const double t19 = p[11]*q[11];
  const double t20 = t19 - t2;
  const double t21 = t20 + t4;
  const double t22 = t18*t21;
  const double t23 = std::sin(q[9]);
  const double t24 = p[12]*t23;
  const double t25 = t22*t24;
  const double t26 = std::cos(q[9]);
  const double t27 = t26*p[12];
  const double t28 = std::sin(q[10]);
  const double t29 = t27*t28;
  const double t30 = t29*t21;
  const double t31 = t27*t18;
  const double t32 = t31*p[11];
  const double t33 = std::sin(q[12]);
  const double t34 = p[12]*t33;
  const double t35 = p[11]*q[14];
  const double t36 = -t2 + t35;
  const double t37 = t36 + t4;
  const double t38 = std::cos(q[13]);
  const double t39 = t37*t38;
  const double t40 = t34*t39;
  const double t41 = std::cos(q[12]);
  const double t42 = p[12]*t41;
  const double t43 = std::sin(q[13]);
  const double t44 = t42*t43;
  const double t45 = t37*t44;
  const double t46 = t38*t42;
  const double t47 = p[11]*t46;
  const double t48 = p[11]*q[17];
  const double t49 = t48 - t2;
  const double t50 = t4 + t49;
  const double t51 = std::cos(q[16]);
  const double t52 = t50*t51;
  const double t53 = std::sin(q[15]);
  const double t54 = p[12]*t53;
  const double t55 = t52*t54;
  const double t56 = std::cos(q[15]);
  const double t57 = p[12]*t56;
  const double t58 = std::sin(q[16]);
  const double t59 = t57*t58;
  const double t60 = t59*t50;
  const double t61 = t57*t51;
  const double t62 = p[11]*t61;
  const double t63 = std::sin(q[18]);
  const double t64 = p[12]*t63;
  const double t65 = p[11]*q[20];
  const double t66 = -t2 + t65;
  const double t67 = t66 + t4;
  const double t68 = std::cos(q[19]);
  const double t69 = t67*t68;
  const double t70 = t64*t69;
  const double t71 = std::sin(q[19]);
  const double t72 = std::cos(q[18]);
  const double t73 = t72*p[12];
  const double t74 = t71*t73;
  const double t75 = t74*t67;
  const double t76 = t73*t68;
  const double t77 = p[11]*t76;
  const double t78 = p[11]*q[23];
  const double t79 = t78 - t2;
  const double t80 = t79 + t4;
  const double t81 = std::cos(q[22]);
  const double t82 = t80*t81;
  const double t83 = std::sin(q[21]);
  const double t84 = t83*p[12];
  const double t85 = t82*t84;
  const double t86 = std::sin(q[22]);
  const double t87 = std::cos(q[21]);
  const double t88 = t87*p[12];
  const double t89 = t86*t88;
  const double t90 = t89*t80;
  const double t91 = t88*t81;
  const double t92 = p[11]*t91;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = t0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = -t10;
  out[7] = -t15;
  out[8] = t17;
  out[9] = -t25;
  out[10] = -t30;
  out[11] = t32;
  out[12] = -t40;
  out[13] = -t45;
  out[14] = t47;
  out[15] = -t55;
  out[16] = -t60;
  out[17] = t62;
  out[18] = -t70;
  out[19] = -t75;
  out[20] = t77;
  out[21] = -t85;
  out[22] = -t90;
  out[23] = t92;
}

}  // namespace hybridyn_stewart_ups
