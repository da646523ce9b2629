// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 142 operations after CSE (226 written out without sharing), 99 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = t0*qd[2];
  const double t2 = 1.7320508075688772*t1;
  const double t3 = p[2]*t2;
  const double t4 = t3*0.5 - qd[4];
  const double t5 = t4*0.5 - t3*0.5;
  const double t6 = t5*t5;
  const double t7 = p[2]*t1;
  const double t8 = -qd[3] + t7*0.5;
  const double t9 = -t7*0.5 + t8*0.5;
  const double t10 = t9*t9;
  const double t11 = std::cos(q[2]);
  const double t12 = t11*qd[2];
  const double t13 = p[2]*t12;
  const double t14 = t13 + qd[5];
  const double t15 = t14*0.5 - t13;
  const double t16 = t15*t15;
  const double t17 = t6 + t10 + t16;
  const double t18 = p[5]*t17;
  const double t19 = qd[4]*qd[4];
  const double t20 = std::sin(q[0]);
  const double t21 = qd[0]*t20;
  const double t22 = t21*p[2];
  const double t23 = qd[3] + t22;
  const double t24 = t23*t23;
  const double t25 = std::cos(q[0]);
  const double t26 = t25*qd[0];
  const double t27 = p[2]*t26;
  const double t28 = t27 + qd[5];
  const double t29 = t28*t28;
  const double t30 = t19 + t24 + t29;
  const double t31 = 1.0/(p[3]*p[3]);
  const double t32 = p[3]*p[3];
  const double t33 = p[5]*t32;
  const double t34 = t31*t33;
  const double t35 = t30*t34;
  const double t36 = p[2]*p[2];
  const double t37 = t36*p[4];
  const double t38 = qd[2]*t37;
  const double t39 = t38*qd[2];
  const double t40 = p[2]*qd[2];
  const double t41 = t40*t40;
  const double t42 = p[4]*t41;
  const double t43 = qd[1]*t37;
  const double t44 = t43*qd[1];
  const double t45 = p[2]*qd[0];
  const double t46 = t45*t45;
  const double t47 = p[4]*t46;
  const double t48 = qd[0]*t37;
  const double t49 = t48*qd[0];
  const double t50 = 0.041666666666666664*t49 + 0.125*t47;
  const double t51 = p[2]*qd[1];
  const double t52 = t51*t51;
  const double t53 = p[4]*t52;
  const double t54 = t44*0.041666666666666664 + t50 + 0.125*t53;
  const double t55 = t39*0.041666666666666664 + t54 + 0.125*t42;
  const double t56 = qd[5]*qd[5];
  const double t57 = qd[3]*qd[3];
  const double t58 = t19 + t56 + t57;
  const double t59 = p[6]*t58;
  const double t60 = t59*0.5 + t55;
  const double t61 = t23*0.5 - t22;
  const double t62 = t61*t61;
  const double t63 = -t27 + t28*0.5;
  const double t64 = t63*t63;
  const double t65 = t19*0.25 + t62 + t64;
  const double t66 = t65*p[5];
  const double t67 = 0.5*t66 + t60 + 0.041666666666666664*t35;
  const double t68 = std::sin(q[1]);
  const double t69 = t68*qd[1];
  const double t70 = 1.7320508075688772*t69;
  const double t71 = p[2]*t70;
  const double t72 = t71*0.5 + qd[4];
  const double t73 = t71*0.5 - 0.5*t72;
  const double t74 = t73*t73;
  const double t75 = std::cos(q[1]);
  const double t76 = qd[1]*t75;
  const double t77 = p[2]*t76;
  const double t78 = t77 + qd[5];
  const double t79 = t77 - t78*0.5;
  const double t80 = t79*t79;
  const double t81 = p[2]*t69;
  const double t82 = -qd[3] + t81*0.5;
  const double t83 = -t82*0.5 + t81*0.5;
  const double t84 = t83*t83;
  const double t85 = t74 + t80 + t84;
  const double t86 = p[5]*t85;
  const double t87 = t78*t78;
  const double t88 = t82*t82;
  const double t89 = t72*t72;
  const double t90 = t87 + t88 + t89;
  const double t91 = t90*t34;
  const double t92 = t67 + 0.041666666666666664*t91 + t86*0.5;
  const double t93 = t4*t4;
  const double t94 = t8*t8;
  const double t95 = t14*t14;
  const double t96 = t93 + t94 + t95;
  const double t97 = t96*t34;
  const double t98 = 0.041666666666666664*t97 + t18*0.5 + t92;
  out[0] = t98;
}

}  // namespace hybridyn_delta
