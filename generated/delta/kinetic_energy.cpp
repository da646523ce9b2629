// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 135 operations after CSE (211 written out without sharing), 93 temporaries; reads the parameter terms p[np + k].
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
  const double t19 = t4*t4;
  const double t20 = t8*t8;
  const double t21 = t14*t14;
  const double t22 = t19 + t20 + t21;
  const double t23 = p[5]*t22;
  const double t24 = qd[2]*p[13];
  const double t25 = t24*qd[2];
  const double t26 = p[2]*qd[2];
  const double t27 = t26*t26;
  const double t28 = p[4]*t27;
  const double t29 = qd[1]*p[13];
  const double t30 = t29*qd[1];
  const double t31 = p[2]*qd[0];
  const double t32 = t31*t31;
  const double t33 = p[4]*t32;
  const double t34 = qd[0]*p[13];
  const double t35 = t34*qd[0];
  const double t36 = 0.041666666666666664*t35 + 0.125*t33;
  const double t37 = p[2]*qd[1];
  const double t38 = t37*t37;
  const double t39 = p[4]*t38;
  const double t40 = t30*0.041666666666666664 + t36 + 0.125*t39;
  const double t41 = t25*0.041666666666666664 + t40 + 0.125*t28;
  const double t42 = qd[4]*qd[4];
  const double t43 = qd[5]*qd[5];
  const double t44 = qd[3]*qd[3];
  const double t45 = t42 + t43 + t44;
  const double t46 = p[6]*t45;
  const double t47 = t46*0.5 + t41;
  const double t48 = std::sin(q[0]);
  const double t49 = qd[0]*t48;
  const double t50 = t49*p[2];
  const double t51 = qd[3] + t50;
  const double t52 = t51*t51;
  const double t53 = std::cos(q[0]);
  const double t54 = t53*qd[0];
  const double t55 = p[2]*t54;
  const double t56 = t55 + qd[5];
  const double t57 = t56*t56;
  const double t58 = t42 + t52 + t57;
  const double t59 = p[5]*t58;
  const double t60 = t51*0.5 - t50;
  const double t61 = t60*t60;
  const double t62 = -t55 + t56*0.5;
  const double t63 = t62*t62;
  const double t64 = t42*0.25 + t61 + t63;
  const double t65 = t64*p[5];
  const double t66 = 0.5*t65 + t47 + 0.041666666666666664*t59;
  const double t67 = std::cos(q[1]);
  const double t68 = qd[1]*t67;
  const double t69 = p[2]*t68;
  const double t70 = t69 + qd[5];
  const double t71 = t70*t70;
  const double t72 = std::sin(q[1]);
  const double t73 = t72*qd[1];
  const double t74 = p[2]*t73;
  const double t75 = -qd[3] + t74*0.5;
  const double t76 = t75*t75;
  const double t77 = 1.7320508075688772*t73;
  const double t78 = p[2]*t77;
  const double t79 = t78*0.5 + qd[4];
  const double t80 = t79*t79;
  const double t81 = t71 + t76 + t80;
  const double t82 = t81*p[5];
  const double t83 = t78*0.5 - 0.5*t79;
  const double t84 = t83*t83;
  const double t85 = t69 - t70*0.5;
  const double t86 = t85*t85;
  const double t87 = -t75*0.5 + t74*0.5;
  const double t88 = t87*t87;
  const double t89 = t84 + t86 + t88;
  const double t90 = p[5]*t89;
  const double t91 = t66 + t82*0.041666666666666664 + t90*0.5;
  const double t92 = 0.041666666666666664*t23 + t18*0.5 + t91;
  out[0] = t92;
}

}  // namespace hybridyn_delta
