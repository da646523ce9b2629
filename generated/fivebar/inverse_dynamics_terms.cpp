// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// 122 operations after CSE (306 written out without sharing), 108 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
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
  const double t6 = p[1]*p[1];
  const double t7 = p[3]*t6;
  const double t8 = qdd[0]*t7;
  const double t9 = 0.083333333333333329*t8 + t5*0.5;
  const double t10 = std::cos(q[2]);
  const double t11 = t0 + t2;
  const double t12 = t10*t11;
  const double t13 = qd[0]*qd[0];
  const double t14 = t13*p[1];
  const double t15 = std::sin(q[0]);
  const double t16 = p[5]*t15;
  const double t17 = -t16 + t14;
  const double t18 = std::sin(q[2]);
  const double t19 = t17*t18;
  const double t20 = t12 + t19;
  const double t21 = qdd[2] + qdd[0];
  const double t22 = p[2]*t21;
  const double t23 = t20 + t22*0.5;
  const double t24 = p[4]*t23;
  const double t25 = p[2]*t24;
  const double t26 = p[2]*p[2];
  const double t27 = t26*p[4];
  const double t28 = t21*t27;
  const double t29 = 0.083333333333333329*t28 + t25*0.5;
  const double t30 = t10*t24;
  const double t31 = t18*t11;
  const double t32 = t17*t10;
  const double t33 = -t32 + t31;
  const double t34 = qd[0] + qd[2];
  const double t35 = p[2]*t34;
  const double t36 = t35*t34;
  const double t37 = t33 - 0.5*t36;
  const double t38 = p[4]*t37;
  const double t39 = t38*t18;
  const double t40 = t30 + t39;
  const double t41 = t40*p[1];
  const double t42 = t29 + t41;
  const double t43 = t9 + t42;
  const double t44 = qdd[3] + qdd[1];
  const double t45 = t44*t27;
  const double t46 = p[2]*t44;
  const double t47 = std::cos(q[1]);
  const double t48 = p[5]*t47;
  const double t49 = p[1]*qdd[1];
  const double t50 = t48 + t49;
  const double t51 = std::cos(q[3]);
  const double t52 = t50*t51;
  const double t53 = std::sin(q[1]);
  const double t54 = t53*p[5];
  const double t55 = qd[1]*qd[1];
  const double t56 = p[1]*t55;
  const double t57 = t54 - t56;
  const double t58 = std::sin(q[3]);
  const double t59 = t57*t58;
  const double t60 = t52 - t59;
  const double t61 = t46*0.5 + t60;
  const double t62 = t61*p[4];
  const double t63 = p[2]*t62;
  const double t64 = 0.5*t63 + 0.083333333333333329*t45;
  const double t65 = t51*t62;
  const double t66 = t50*t58;
  const double t67 = t57*t51;
  const double t68 = t66 + t67;
  const double t69 = qd[3] + qd[1];
  const double t70 = t69*p[2];
  const double t71 = t70*t69;
  const double t72 = t68 - t71*0.5;
  const double t73 = p[4]*t72;
  const double t74 = t58*t73;
  const double t75 = t65 + t74;
  const double t76 = p[1]*t75;
  const double t77 = t64 + t76;
  const double t78 = qdd[1]*t7;
  const double t79 = t48 + t49*0.5;
  const double t80 = t79*p[3];
  const double t81 = p[1]*t80;
  const double t82 = t78*0.083333333333333329 + t81*0.5;
  const double t83 = t77 + t82;
  const double t84 = p[1]*t15;
  const double t85 = t1*t18;
  const double t86 = t10*t15;
  const double t87 = t85 + t86;
  const double t88 = p[2]*t87;
  const double t89 = t84 + t88;
  const double t90 = t53*t51;
  const double t91 = t58*t47;
  const double t92 = t90 + t91;
  const double t93 = p[2]*t92;
  const double t94 = t53*p[1];
  const double t95 = t93 + t94;
  const double t96 = t18*t15;
  const double t97 = t1*t10;
  const double t98 = -t97 + t96;
  const double t99 = p[2]*t98;
  const double t100 = t1*p[1];
  const double t101 = t99 - t100;
  const double t102 = p[1]*t47;
  const double t103 = t51*t47;
  const double t104 = t53*t58;
  const double t105 = t103 - t104;
  const double t106 = p[2]*t105;
  const double t107 = t102 + t106;
  out[0] = t43;
  out[1] = t83;
  out[2] = t29;
  out[3] = t64;
  out[4] = t89;
  out[5] = -t95;
  out[6] = t88;
  out[7] = -t93;
  out[8] = t101;
  out[9] = t107;
  out[10] = t99;
  out[11] = t106;
}

}  // namespace hybridyn_fivebar
