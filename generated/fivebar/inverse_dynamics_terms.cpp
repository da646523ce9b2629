// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// 118 operations after CSE (306 written out without sharing), 104 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void inverse_dynamics_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*qdd[0];
  const double t1 = std::cos(q[0]);
  const double t2 = t1*p[5];
  const double t3 = t0*0.5 + t2;
  const double t4 = p[3]*t3;
  const double t5 = p[1]*t4;
  const double t6 = qdd[0]*p[9];
  const double t7 = 0.083333333333333329*t6 + t5*0.5;
  const double t8 = std::cos(q[2]);
  const double t9 = t0 + t2;
  const double t10 = t8*t9;
  const double t11 = qd[0]*qd[0];
  const double t12 = t11*p[1];
  const double t13 = std::sin(q[0]);
  const double t14 = p[5]*t13;
  const double t15 = -t14 + t12;
  const double t16 = std::sin(q[2]);
  const double t17 = t15*t16;
  const double t18 = t10 + t17;
  const double t19 = qdd[2] + qdd[0];
  const double t20 = p[2]*t19;
  const double t21 = t18 + t20*0.5;
  const double t22 = p[4]*t21;
  const double t23 = p[2]*t22;
  const double t24 = t19*p[8];
  const double t25 = 0.083333333333333329*t24 + t23*0.5;
  const double t26 = t8*t22;
  const double t27 = t16*t9;
  const double t28 = t15*t8;
  const double t29 = -t28 + t27;
  const double t30 = qd[0] + qd[2];
  const double t31 = p[2]*t30;
  const double t32 = t31*t30;
  const double t33 = t29 - 0.5*t32;
  const double t34 = p[4]*t33;
  const double t35 = t34*t16;
  const double t36 = t26 + t35;
  const double t37 = t36*p[1];
  const double t38 = t25 + t37;
  const double t39 = t7 + t38;
  const double t40 = qdd[3] + qdd[1];
  const double t41 = t40*p[8];
  const double t42 = p[2]*t40;
  const double t43 = std::cos(q[1]);
  const double t44 = p[5]*t43;
  const double t45 = p[1]*qdd[1];
  const double t46 = t44 + t45;
  const double t47 = std::cos(q[3]);
  const double t48 = t46*t47;
  const double t49 = std::sin(q[1]);
  const double t50 = t49*p[5];
  const double t51 = qd[1]*qd[1];
  const double t52 = p[1]*t51;
  const double t53 = t50 - t52;
  const double t54 = std::sin(q[3]);
  const double t55 = t53*t54;
  const double t56 = t48 - t55;
  const double t57 = t42*0.5 + t56;
  const double t58 = t57*p[4];
  const double t59 = p[2]*t58;
  const double t60 = 0.5*t59 + 0.083333333333333329*t41;
  const double t61 = t47*t58;
  const double t62 = t46*t54;
  const double t63 = t53*t47;
  const double t64 = t62 + t63;
  const double t65 = qd[3] + qd[1];
  const double t66 = t65*p[2];
  const double t67 = t66*t65;
  const double t68 = t64 - t67*0.5;
  const double t69 = p[4]*t68;
  const double t70 = t54*t69;
  const double t71 = t61 + t70;
  const double t72 = p[1]*t71;
  const double t73 = t60 + t72;
  const double t74 = qdd[1]*p[9];
  const double t75 = t44 + t45*0.5;
  const double t76 = t75*p[3];
  const double t77 = p[1]*t76;
  const double t78 = t74*0.083333333333333329 + t77*0.5;
  const double t79 = t73 + t78;
  const double t80 = p[1]*t13;
  const double t81 = t1*t16;
  const double t82 = t8*t13;
  const double t83 = t81 + t82;
  const double t84 = p[2]*t83;
  const double t85 = t80 + t84;
  const double t86 = t49*t47;
  const double t87 = t54*t43;
  const double t88 = t86 + t87;
  const double t89 = p[2]*t88;
  const double t90 = t49*p[1];
  const double t91 = t89 + t90;
  const double t92 = t16*t13;
  const double t93 = t1*t8;
  const double t94 = -t93 + t92;
  const double t95 = p[2]*t94;
  const double t96 = t1*p[1];
  const double t97 = t95 - t96;
  const double t98 = p[1]*t43;
  const double t99 = t47*t43;
  const double t100 = t49*t54;
  const double t101 = t99 - t100;
  const double t102 = p[2]*t101;
  const double t103 = t98 + t102;
  out[0] = t39;
  out[1] = t79;
  out[2] = t25;
  out[3] = t60;
  out[4] = t85;
  out[5] = -t91;
  out[6] = t84;
  out[7] = -t89;
  out[8] = t97;
  out[9] = t103;
  out[10] = t95;
  out[11] = t102;
}

}  // namespace hybridyn_fivebar
