// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_bias: Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// 90 operations after CSE (214 written out without sharing), 90 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void constraint_bias(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*qd[0];
  const double t2 = qd[0]*t1;
  const double t3 = t2*p[1];
  const double t4 = std::sin(q[0]);
  const double t5 = qd[0]*t4;
  const double t6 = std::sin(q[2]);
  const double t7 = t6*qd[2];
  const double t8 = t5*t7;
  const double t9 = std::cos(q[2]);
  const double t10 = t9*qd[2];
  const double t11 = qd[2]*t10;
  const double t12 = t0*t11;
  const double t13 = t8 - t12;
  const double t14 = t2*t9;
  const double t15 = t8 - t14;
  const double t16 = t13 + t15;
  const double t17 = t5*qd[0];
  const double t18 = t17*t6;
  const double t19 = t10*t1;
  const double t20 = t18 - t19;
  const double t21 = qd[2]*t7;
  const double t22 = t21*t4;
  const double t23 = t22 - t19;
  const double t24 = t20 + t23;
  const double t25 = t16 + t24;
  const double t26 = p[2]*t25;
  const double t27 = t3 - t26;
  const double t28 = std::cos(q[1]);
  const double t29 = qd[1]*t28;
  const double t30 = std::cos(q[3]);
  const double t31 = qd[3]*t30;
  const double t32 = t29*t31;
  const double t33 = std::sin(q[1]);
  const double t34 = t33*qd[1];
  const double t35 = qd[1]*t34;
  const double t36 = std::sin(q[3]);
  const double t37 = t35*t36;
  const double t38 = t32 - t37;
  const double t39 = qd[3]*t36;
  const double t40 = qd[3]*t39;
  const double t41 = t33*t40;
  const double t42 = t32 - t41;
  const double t43 = t38 + t42;
  const double t44 = t39*t34;
  const double t45 = qd[3]*t31;
  const double t46 = t45*t28;
  const double t47 = t44 - t46;
  const double t48 = qd[1]*t29;
  const double t49 = t30*t48;
  const double t50 = t44 - t49;
  const double t51 = t47 + t50;
  const double t52 = t43 - t51;
  const double t53 = t52*p[2];
  const double t54 = p[1]*t48;
  const double t55 = t53 + t54;
  const double t56 = t27 - t55;
  const double t57 = p[1]*t35;
  const double t58 = t33*t45;
  const double t59 = t39*t29;
  const double t60 = t58 + t59;
  const double t61 = t35*t30;
  const double t62 = t59 + t61;
  const double t63 = t60 + t62;
  const double t64 = t31*t34;
  const double t65 = t40*t28;
  const double t66 = t64 + t65;
  const double t67 = t48*t36;
  const double t68 = t67 + t64;
  const double t69 = t66 + t68;
  const double t70 = t63 + t69;
  const double t71 = p[2]*t70;
  const double t72 = t57 + t71;
  const double t73 = t17*p[1];
  const double t74 = t5*t10;
  const double t75 = t0*t21;
  const double t76 = t74 + t75;
  const double t77 = t2*t6;
  const double t78 = t77 + t74;
  const double t79 = t76 + t78;
  const double t80 = t17*t9;
  const double t81 = t1*t7;
  const double t82 = t80 + t81;
  const double t83 = t11*t4;
  const double t84 = t81 + t83;
  const double t85 = t82 + t84;
  const double t86 = t79 + t85;
  const double t87 = p[2]*t86;
  const double t88 = t73 + t87;
  const double t89 = -t88 + t72;
  out[0] = t56;
  out[1] = -t89;
}

}  // namespace hybridyn_fivebar
