// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms_lanes: inverse_dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,
// what inverse_dynamics_terms gives for sample l.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void inverse_dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const hybridyn::Lane q0 = hybridyn::lanes::load(q + 0 * hybridyn::kLanes);
  const hybridyn::Lane q1 = hybridyn::lanes::load(q + 1 * hybridyn::kLanes);
  const hybridyn::Lane q2 = hybridyn::lanes::load(q + 2 * hybridyn::kLanes);
  const hybridyn::Lane q3 = hybridyn::lanes::load(q + 3 * hybridyn::kLanes);
  const hybridyn::Lane qd0 = hybridyn::lanes::load(qd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qd1 = hybridyn::lanes::load(qd + 1 * hybridyn::kLanes);
  const hybridyn::Lane qd2 = hybridyn::lanes::load(qd + 2 * hybridyn::kLanes);
  const hybridyn::Lane qd3 = hybridyn::lanes::load(qd + 3 * hybridyn::kLanes);
  const hybridyn::Lane qdd0 = hybridyn::lanes::load(qdd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qdd1 = hybridyn::lanes::load(qdd + 1 * hybridyn::kLanes);
  const hybridyn::Lane qdd2 = hybridyn::lanes::load(qdd + 2 * hybridyn::kLanes);
  const hybridyn::Lane qdd3 = hybridyn::lanes::load(qdd + 3 * hybridyn::kLanes);
  const hybridyn::Lane t0 = p[1]*qdd0;
  hybridyn::Lane t13, t1;
  hybridyn::lanes::sincos(q0, t13, t1);
  const hybridyn::Lane t2 = t1*p[5];
  const hybridyn::Lane t3 = t0*0.5 + t2;
  const hybridyn::Lane t4 = p[3]*t3;
  const hybridyn::Lane t5 = p[1]*t4;
  const hybridyn::Lane t6 = qdd0*p[9];
  const hybridyn::Lane t7 = 0.083333333333333329*t6 + t5*0.5;
  hybridyn::Lane t16, t8;
  hybridyn::lanes::sincos(q2, t16, t8);
  const hybridyn::Lane t9 = t0 + t2;
  const hybridyn::Lane t10 = t8*t9;
  const hybridyn::Lane t11 = qd0*qd0;
  const hybridyn::Lane t12 = t11*p[1];
  const hybridyn::Lane t14 = p[5]*t13;
  const hybridyn::Lane t15 = -t14 + t12;
  const hybridyn::Lane t17 = t15*t16;
  const hybridyn::Lane t18 = t10 + t17;
  const hybridyn::Lane t19 = qdd2 + qdd0;
  const hybridyn::Lane t20 = p[2]*t19;
  const hybridyn::Lane t21 = t18 + t20*0.5;
  const hybridyn::Lane t22 = p[4]*t21;
  const hybridyn::Lane t23 = p[2]*t22;
  const hybridyn::Lane t24 = t19*p[8];
  const hybridyn::Lane t25 = 0.083333333333333329*t24 + t23*0.5;
  const hybridyn::Lane t26 = t8*t22;
  const hybridyn::Lane t27 = t16*t9;
  const hybridyn::Lane t28 = t15*t8;
  const hybridyn::Lane t29 = -t28 + t27;
  const hybridyn::Lane t30 = qd0 + qd2;
  const hybridyn::Lane t31 = p[2]*t30;
  const hybridyn::Lane t32 = t31*t30;
  const hybridyn::Lane t33 = t29 - 0.5*t32;
  const hybridyn::Lane t34 = p[4]*t33;
  const hybridyn::Lane t35 = t34*t16;
  const hybridyn::Lane t36 = t26 + t35;
  const hybridyn::Lane t37 = t36*p[1];
  const hybridyn::Lane t38 = t25 + t37;
  const hybridyn::Lane t39 = t7 + t38;
  const hybridyn::Lane t40 = qdd3 + qdd1;
  const hybridyn::Lane t41 = t40*p[8];
  const hybridyn::Lane t42 = p[2]*t40;
  hybridyn::Lane t49, t43;
  hybridyn::lanes::sincos(q1, t49, t43);
  const hybridyn::Lane t44 = p[5]*t43;
  const hybridyn::Lane t45 = p[1]*qdd1;
  const hybridyn::Lane t46 = t44 + t45;
  hybridyn::Lane t54, t47;
  hybridyn::lanes::sincos(q3, t54, t47);
  const hybridyn::Lane t48 = t46*t47;
  const hybridyn::Lane t50 = t49*p[5];
  const hybridyn::Lane t51 = qd1*qd1;
  const hybridyn::Lane t52 = p[1]*t51;
  const hybridyn::Lane t53 = t50 - t52;
  const hybridyn::Lane t55 = t53*t54;
  const hybridyn::Lane t56 = t48 - t55;
  const hybridyn::Lane t57 = t42*0.5 + t56;
  const hybridyn::Lane t58 = t57*p[4];
  const hybridyn::Lane t59 = p[2]*t58;
  const hybridyn::Lane t60 = 0.5*t59 + 0.083333333333333329*t41;
  const hybridyn::Lane t61 = t47*t58;
  const hybridyn::Lane t62 = t46*t54;
  const hybridyn::Lane t63 = t53*t47;
  const hybridyn::Lane t64 = t62 + t63;
  const hybridyn::Lane t65 = qd3 + qd1;
  const hybridyn::Lane t66 = t65*p[2];
  const hybridyn::Lane t67 = t66*t65;
  const hybridyn::Lane t68 = t64 - t67*0.5;
  const hybridyn::Lane t69 = p[4]*t68;
  const hybridyn::Lane t70 = t54*t69;
  const hybridyn::Lane t71 = t61 + t70;
  const hybridyn::Lane t72 = p[1]*t71;
  const hybridyn::Lane t73 = t60 + t72;
  const hybridyn::Lane t74 = qdd1*p[9];
  const hybridyn::Lane t75 = t44 + t45*0.5;
  const hybridyn::Lane t76 = t75*p[3];
  const hybridyn::Lane t77 = p[1]*t76;
  const hybridyn::Lane t78 = t74*0.083333333333333329 + t77*0.5;
  const hybridyn::Lane t79 = t73 + t78;
  const hybridyn::Lane t80 = p[1]*t13;
  const hybridyn::Lane t81 = t1*t16;
  const hybridyn::Lane t82 = t8*t13;
  const hybridyn::Lane t83 = t81 + t82;
  const hybridyn::Lane t84 = p[2]*t83;
  const hybridyn::Lane t85 = t80 + t84;
  const hybridyn::Lane t86 = t49*t47;
  const hybridyn::Lane t87 = t54*t43;
  const hybridyn::Lane t88 = t86 + t87;
  const hybridyn::Lane t89 = p[2]*t88;
  const hybridyn::Lane t90 = t49*p[1];
  const hybridyn::Lane t91 = t89 + t90;
  const hybridyn::Lane t92 = t16*t13;
  const hybridyn::Lane t93 = t1*t8;
  const hybridyn::Lane t94 = -t93 + t92;
  const hybridyn::Lane t95 = p[2]*t94;
  const hybridyn::Lane t96 = t1*p[1];
  const hybridyn::Lane t97 = t95 - t96;
  const hybridyn::Lane t98 = p[1]*t43;
  const hybridyn::Lane t99 = t47*t43;
  const hybridyn::Lane t100 = t49*t54;
  const hybridyn::Lane t101 = t99 - t100;
  const hybridyn::Lane t102 = p[2]*t101;
  const hybridyn::Lane t103 = t98 + t102;
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t39);
  hybridyn::lanes::store(out + 1 * hybridyn::kLanes, t79);
  hybridyn::lanes::store(out + 2 * hybridyn::kLanes, t25);
  hybridyn::lanes::store(out + 3 * hybridyn::kLanes, t60);
  hybridyn::lanes::store(out + 4 * hybridyn::kLanes, t85);
  hybridyn::lanes::store(out + 5 * hybridyn::kLanes, -t91);
  hybridyn::lanes::store(out + 6 * hybridyn::kLanes, t84);
  hybridyn::lanes::store(out + 7 * hybridyn::kLanes, -t89);
  hybridyn::lanes::store(out + 8 * hybridyn::kLanes, t97);
  hybridyn::lanes::store(out + 9 * hybridyn::kLanes, t103);
  hybridyn::lanes::store(out + 10 * hybridyn::kLanes, t95);
  hybridyn::lanes::store(out + 11 * hybridyn::kLanes, t102);
}

}  // namespace hybridyn_fivebar
