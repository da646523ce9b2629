// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 90 operations after CSE (127 written out without sharing), 81 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(-p[2]);
  const double t1 = p[0]*t0;
  const double t2 = 1.0471975511965979 - p[3];
  const double t3 = std::cos(-t2);
  const double t4 = p[1]*t3;
  const double t5 = std::sin(-t2);
  const double t6 = t5*p[1];
  const double t7 = std::sin(-p[2]);
  const double t8 = t7*p[0];
  const double t9 = std::sin(t2);
  const double t10 = t9*p[1];
  const double t11 = std::cos(t2);
  const double t12 = t11*p[1];
  const double t13 = std::cos(p[2]);
  const double t14 = p[0]*t13;
  const double t15 = std::sin(p[2]);
  const double t16 = p[0]*t15;
  const double t17 = -p[2] + 2.0943951023931957;
  const double t18 = std::cos(t17);
  const double t19 = p[0]*t18;
  const double t20 = p[3] + 1.0471975511965979;
  const double t21 = std::cos(t20);
  const double t22 = t21*p[1];
  const double t23 = std::sin(t20);
  const double t24 = p[1]*t23;
  const double t25 = std::sin(t17);
  const double t26 = p[0]*t25;
  const double t27 = 3.1415926535897931 - p[3];
  const double t28 = std::sin(t27);
  const double t29 = p[1]*t28;
  const double t30 = std::cos(t27);
  const double t31 = p[1]*t30;
  const double t32 = p[2] + 2.0943951023931957;
  const double t33 = std::cos(t32);
  const double t34 = p[0]*t33;
  const double t35 = std::sin(t32);
  const double t36 = t35*p[0];
  const double t37 = p[3] + 3.1415926535897931;
  const double t38 = std::cos(t37);
  const double t39 = t38*p[1];
  const double t40 = std::sin(t37);
  const double t41 = t40*p[1];
  const double t42 = 4.1887902047863914 - p[2];
  const double t43 = std::cos(t42);
  const double t44 = t43*p[0];
  const double t45 = std::sin(t42);
  const double t46 = t45*p[0];
  const double t47 = 4.1887902047863914 + p[2];
  const double t48 = std::cos(t47);
  const double t49 = p[0]*t48;
  const double t50 = 5.2359877559829888 - p[3];
  const double t51 = std::sin(t50);
  const double t52 = t51*p[1];
  const double t53 = std::cos(t50);
  const double t54 = p[1]*t53;
  const double t55 = std::sin(t47);
  const double t56 = t55*p[0];
  const double t57 = p[5]*p[5];
  const double t58 = p[1]*p[1];
  const double t59 = t57 + t58*3.0;
  const double t60 = t59*p[4];
  const double t61 = p[4]*t58;
  const double t62 = p[7]*p[7];
  const double t63 = t62*p[11];
  const double t64 = p[6]*p[6];
  const double t65 = t62 + t64;
  const double t66 = p[10]*t65;
  const double t67 = t63*0.5 + 0.5*t66;
  const double t68 = p[11]*p[9];
  const double t69 = p[8]*p[8];
  const double t70 = t69 + t62*3.0;
  const double t71 = p[11]*t70;
  const double t72 = p[9]*p[9];
  const double t73 = p[11]*t72;
  const double t74 = 0.083333333333333329*t71 + t73;
  const double t75 = t69 + t64*3.0 + t62*3.0;
  const double t76 = p[10]*t75;
  const double t77 = p[10]*t72;
  const double t78 = t77 + 0.083333333333333329*t76;
  const double t79 = p[10]*p[9];
  const double t80 = p[12]*p[4];
  out[0] = t1;
  out[1] = t4;
  out[2] = t6;
  out[3] = t8;
  out[4] = t10;
  out[5] = t12;
  out[6] = t14;
  out[7] = t16;
  out[8] = t19;
  out[9] = t22;
  out[10] = t24;
  out[11] = t26;
  out[12] = t29;
  out[13] = t31;
  out[14] = t34;
  out[15] = t36;
  out[16] = t39;
  out[17] = t41;
  out[18] = t44;
  out[19] = t46;
  out[20] = t49;
  out[21] = t52;
  out[22] = t54;
  out[23] = t56;
  out[24] = t60;
  out[25] = t61;
  out[26] = t67;
  out[27] = t68;
  out[28] = t74;
  out[29] = t78;
  out[30] = t76;
  out[31] = t66;
  out[32] = t71;
  out[33] = t63;
  out[34] = t79;
  out[35] = t80;
}

}  // namespace hybridyn_stewart_ups
