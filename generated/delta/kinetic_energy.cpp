// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 135 operations after CSE (226 written out without sharing), 93 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t31 = t30*p[13];
  const double t32 = qd[2]*p[14];
  const double t33 = t32*qd[2];
  const double t34 = p[2]*qd[2];
  const double t35 = t34*t34;
  const double t36 = p[4]*t35;
  const double t37 = qd[1]*p[14];
  const double t38 = t37*qd[1];
  const double t39 = p[2]*qd[0];
  const double t40 = t39*t39;
  const double t41 = p[4]*t40;
  const double t42 = qd[0]*p[14];
  const double t43 = t42*qd[0];
  const double t44 = 0.041666666666666664*t43 + 0.125*t41;
  const double t45 = p[2]*qd[1];
  const double t46 = t45*t45;
  const double t47 = p[4]*t46;
  const double t48 = t38*0.041666666666666664 + t44 + 0.125*t47;
  const double t49 = t33*0.041666666666666664 + t48 + 0.125*t36;
  const double t50 = qd[5]*qd[5];
  const double t51 = qd[3]*qd[3];
  const double t52 = t19 + t50 + t51;
  const double t53 = p[6]*t52;
  const double t54 = t53*0.5 + t49;
  const double t55 = t23*0.5 - t22;
  const double t56 = t55*t55;
  const double t57 = -t27 + t28*0.5;
  const double t58 = t57*t57;
  const double t59 = t19*0.25 + t56 + t58;
  const double t60 = t59*p[5];
  const double t61 = 0.5*t60 + t54 + 0.041666666666666664*t31;
  const double t62 = std::sin(q[1]);
  const double t63 = t62*qd[1];
  const double t64 = 1.7320508075688772*t63;
  const double t65 = p[2]*t64;
  const double t66 = t65*0.5 + qd[4];
  const double t67 = t65*0.5 - 0.5*t66;
  const double t68 = t67*t67;
  const double t69 = std::cos(q[1]);
  const double t70 = qd[1]*t69;
  const double t71 = p[2]*t70;
  const double t72 = t71 + qd[5];
  const double t73 = t71 - t72*0.5;
  const double t74 = t73*t73;
  const double t75 = p[2]*t63;
  const double t76 = -qd[3] + t75*0.5;
  const double t77 = -t76*0.5 + t75*0.5;
  const double t78 = t77*t77;
  const double t79 = t68 + t74 + t78;
  const double t80 = p[5]*t79;
  const double t81 = t72*t72;
  const double t82 = t76*t76;
  const double t83 = t66*t66;
  const double t84 = t81 + t82 + t83;
  const double t85 = t84*p[13];
  const double t86 = t61 + 0.041666666666666664*t85 + t80*0.5;
  const double t87 = t4*t4;
  const double t88 = t8*t8;
  const double t89 = t14*t14;
  const double t90 = t87 + t88 + t89;
  const double t91 = t90*p[13];
  const double t92 = 0.041666666666666664*t91 + t18*0.5 + t86;
  out[0] = t92;
}

}  // namespace hybridyn_delta
