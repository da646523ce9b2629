// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// applied_forces: Generalized forces Q(q, qd, t) of all force elements together (springs -dU/dq - c ldot dl/dq, generalized forces, point forces (dp/dq)^T F, body torques J_w^T tau). out[j]. Reads q, qd, t.
// 97 operations after CSE (579 written out without sharing), 86 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void applied_forces(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::cos(q[0]);
  const double t5 = t3*t4;
  const double t6 = t2 + t5;
  const double t7 = p[2]*t6;
  const double t8 = p[1]*t1;
  const double t9 = t7 + t8;
  const double t10 = t3*t1;
  const double t11 = t4*t0;
  const double t12 = -t11 + t10;
  const double t13 = p[16]*t12;
  const double t14 = p[17]*t6;
  const double t15 = t13 + t14;
  const double t16 = t9*t15;
  const double t17 = p[16]*t6;
  const double t18 = p[17]*t12;
  const double t19 = t17 - t18;
  const double t20 = p[2]*t12;
  const double t21 = t4*p[1];
  const double t22 = t20 - t21;
  const double t23 = t19*t22;
  const double t24 = t16 - t23;
  const double t25 = t*p[15];
  const double t26 = std::sin(t25);
  const double t27 = p[14]*t26;
  const double t28 = t27 + p[13];
  const double t29 = 0.5*t20 - t21;
  const double t30 = t7*0.5 + t8;
  const double t31 = -p[9] + t30;
  const double t32 = t29*t31;
  const double t33 = p[8] + t29;
  const double t34 = t30*t33;
  const double t35 = -2.0*t34 + t32*2.0;
  const double t36 = t31*t31;
  const double t37 = t33*t33;
  const double t38 = t36 + t37;
  const double t39 = 1.0/std::sqrt(t38);
  const double t40 = t35*t39;
  const double t41 = qd[1]*t0;
  const double t42 = t4*t41;
  const double t43 = qd[0]*t1;
  const double t44 = t3*t43;
  const double t45 = -t44 + t42;
  const double t46 = t4*qd[0];
  const double t47 = t46*t0;
  const double t48 = t3*qd[1];
  const double t49 = t1*t48;
  const double t50 = -t49 + t47;
  const double t51 = t45 + t50;
  const double t52 = p[2]*t51;
  const double t53 = p[1]*t46;
  const double t54 = 0.5*t52 + t53;
  const double t55 = t54*t31;
  const double t56 = t43*p[1];
  const double t57 = t1*t41;
  const double t58 = t3*t46;
  const double t59 = t57 + t58;
  const double t60 = t4*t48;
  const double t61 = t43*t0;
  const double t62 = t60 + t61;
  const double t63 = t59 + t62;
  const double t64 = t63*p[2];
  const double t65 = t56 + 0.5*t64;
  const double t66 = t33*t65;
  const double t67 = t55*2.0 + 2.0*t66;
  const double t68 = t67*t39;
  const double t69 = p[12]*t68;
  const double t70 = std::sqrt(t38);
  const double t71 = p[11] - t70;
  const double t72 = t71*p[10];
  const double t73 = -t72 + t69*0.5;
  const double t74 = t40*t73;
  const double t75 = t28 + t74*0.5;
  const double t76 = t24 + t75;
  const double t77 = t7*t33;
  const double t78 = t31*t20;
  const double t79 = t77 - t78;
  const double t80 = t39*t79;
  const double t81 = t80*t73;
  const double t82 = t7*t15;
  const double t83 = t19*t20;
  const double t84 = -t83 + t82;
  const double t85 = -t84 + t81*0.5;
  out[0] = t76;
  out[1] = -t85;
  out[2] = p[18];
}

}  // namespace hybridyn_fourbar_spring
