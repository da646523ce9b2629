// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 74 operations after CSE (116 written out without sharing), 74 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[16]);
  const double t1 = std::cos(q[15]);
  const double t2 = t0*t1;
  const double t3 = p[9]*t2;
  const double t4 = t3*p[12];
  const double t5 = t4*p[10];
  const double t6 = std::cos(q[12]);
  const double t7 = std::cos(q[13]);
  const double t8 = t6*t7;
  const double t9 = t8*q[14];
  const double t10 = t8*p[9];
  const double t11 = t9 - t10;
  const double t12 = p[12]*t11;
  const double t13 = t12*p[11];
  const double t14 = std::cos(q[6]);
  const double t15 = std::cos(q[7]);
  const double t16 = t14*t15;
  const double t17 = p[9]*t16;
  const double t18 = t16*q[8];
  const double t19 = t17 - t18;
  const double t20 = t19*p[12];
  const double t21 = p[11]*t20;
  const double t22 = p[12]*q[2];
  const double t23 = p[4]*t22;
  const double t24 = p[12]*t17;
  const double t25 = p[10]*t24;
  const double t26 = t23 + t25;
  const double t27 = -t26 + t21;
  const double t28 = std::cos(q[9]);
  const double t29 = std::cos(q[10]);
  const double t30 = t28*t29;
  const double t31 = p[9]*t30;
  const double t32 = p[12]*t31;
  const double t33 = t32*p[10];
  const double t34 = -t33 + t27;
  const double t35 = q[11]*t30;
  const double t36 = -t31 + t35;
  const double t37 = p[12]*t36;
  const double t38 = p[11]*t37;
  const double t39 = t34 - t38;
  const double t40 = p[12]*t10;
  const double t41 = p[10]*t40;
  const double t42 = -t41 + t39;
  const double t43 = t13 - t42;
  const double t44 = t5 + t43;
  const double t45 = t2*q[17];
  const double t46 = t3 - t45;
  const double t47 = p[12]*t46;
  const double t48 = p[11]*t47;
  const double t49 = t44 - t48;
  const double t50 = std::cos(q[18]);
  const double t51 = std::cos(q[19]);
  const double t52 = t50*t51;
  const double t53 = p[9]*t52;
  const double t54 = p[12]*t53;
  const double t55 = p[10]*t54;
  const double t56 = t49 + t55;
  const double t57 = t52*q[20];
  const double t58 = t57 - t53;
  const double t59 = p[12]*t58;
  const double t60 = p[11]*t59;
  const double t61 = t56 + t60;
  const double t62 = std::cos(q[21]);
  const double t63 = std::cos(q[22]);
  const double t64 = t62*t63;
  const double t65 = p[9]*t64;
  const double t66 = p[12]*t65;
  const double t67 = t66*p[10];
  const double t68 = t61 + t67;
  const double t69 = q[23]*t64;
  const double t70 = -t69 + t65;
  const double t71 = t70*p[12];
  const double t72 = t71*p[11];
  const double t73 = t68 - t72;
  out[0] = t73;
}

}  // namespace hybridyn_stewart_ups
