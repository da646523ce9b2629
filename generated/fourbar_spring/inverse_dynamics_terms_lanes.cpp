// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms_lanes: inverse_dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,
// what inverse_dynamics_terms gives for sample l.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void inverse_dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const hybridyn::Lane q0 = hybridyn::lanes::load(q + 0 * hybridyn::kLanes);
  const hybridyn::Lane q1 = hybridyn::lanes::load(q + 1 * hybridyn::kLanes);
  const hybridyn::Lane q2 = hybridyn::lanes::load(q + 2 * hybridyn::kLanes);
  const hybridyn::Lane qd0 = hybridyn::lanes::load(qd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qd1 = hybridyn::lanes::load(qd + 1 * hybridyn::kLanes);
  const hybridyn::Lane qdd0 = hybridyn::lanes::load(qdd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qdd1 = hybridyn::lanes::load(qdd + 1 * hybridyn::kLanes);
  const hybridyn::Lane qdd2 = hybridyn::lanes::load(qdd + 2 * hybridyn::kLanes);
  const hybridyn::Lane t0 = p[22]*qdd0;
  const hybridyn::Lane t1 = p[1]*qdd0;
  hybridyn::Lane t14, t2;
  hybridyn::lanes::sincos(q0, t14, t2);
  const hybridyn::Lane t3 = t2*p[7];
  const hybridyn::Lane t4 = t1*0.5 + t3;
  const hybridyn::Lane t5 = p[4]*t4;
  const hybridyn::Lane t6 = t5*p[1];
  const hybridyn::Lane t7 = 0.083333333333333329*t0 + t6*0.5;
  const hybridyn::Lane t8 = qdd1 + qdd0;
  const hybridyn::Lane t9 = t8*p[21];
  const hybridyn::Lane t10 = t8*p[2];
  hybridyn::Lane t11, t19;
  hybridyn::lanes::sincos(q1, t11, t19);
  const hybridyn::Lane t12 = qd0*qd0;
  const hybridyn::Lane t13 = t12*p[1];
  const hybridyn::Lane t15 = p[7]*t14;
  const hybridyn::Lane t16 = -t15 + t13;
  const hybridyn::Lane t17 = t11*t16;
  const hybridyn::Lane t18 = t1 + t3;
  const hybridyn::Lane t20 = t18*t19;
  const hybridyn::Lane t21 = t17 + t20;
  const hybridyn::Lane t22 = t10*0.5 + t21;
  const hybridyn::Lane t23 = p[5]*t22;
  const hybridyn::Lane t24 = p[2]*t23;
  const hybridyn::Lane t25 = t9*0.083333333333333329 + 0.5*t24;
  const hybridyn::Lane t26 = qd0 + qd1;
  const hybridyn::Lane t27 = p[2]*t26;
  const hybridyn::Lane t28 = t26*t27;
  const hybridyn::Lane t29 = t11*t18;
  const hybridyn::Lane t30 = t16*t19;
  const hybridyn::Lane t31 = t29 - t30;
  const hybridyn::Lane t32 = t28*0.5 - t31;
  const hybridyn::Lane t33 = p[5]*t32;
  const hybridyn::Lane t34 = t11*t33;
  const hybridyn::Lane t35 = t23*t19;
  const hybridyn::Lane t36 = -t35 + t34;
  const hybridyn::Lane t37 = p[1]*t36;
  const hybridyn::Lane t38 = -t37 + t25;
  const hybridyn::Lane t39 = t7 + t38;
  const hybridyn::Lane t40 = p[3]*qdd2;
  hybridyn::Lane t54, t41;
  hybridyn::lanes::sincos(q2, t54, t41);
  const hybridyn::Lane t42 = t41*p[7];
  const hybridyn::Lane t43 = t40*0.5 + t42;
  const hybridyn::Lane t44 = p[6]*t43;
  const hybridyn::Lane t45 = p[3]*t44;
  const hybridyn::Lane t46 = qdd2*p[23];
  const hybridyn::Lane t47 = 0.083333333333333329*t46 + t45*0.5;
  const hybridyn::Lane t48 = t19*t14;
  const hybridyn::Lane t49 = t11*t2;
  const hybridyn::Lane t50 = t48 + t49;
  const hybridyn::Lane t51 = p[2]*t50;
  const hybridyn::Lane t52 = p[1]*t14;
  const hybridyn::Lane t53 = t51 + t52;
  const hybridyn::Lane t55 = p[3]*t54;
  const hybridyn::Lane t56 = t11*t14;
  const hybridyn::Lane t57 = t2*t19;
  const hybridyn::Lane t58 = -t57 + t56;
  const hybridyn::Lane t59 = p[2]*t58;
  const hybridyn::Lane t60 = t2*p[1];
  const hybridyn::Lane t61 = t59 - t60;
  const hybridyn::Lane t62 = t41*p[3];
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t39);
  hybridyn::lanes::store(out + 1 * hybridyn::kLanes, t25);
  hybridyn::lanes::store(out + 2 * hybridyn::kLanes, t47);
  hybridyn::lanes::store(out + 3 * hybridyn::kLanes, t53);
  hybridyn::lanes::store(out + 4 * hybridyn::kLanes, t51);
  hybridyn::lanes::store(out + 5 * hybridyn::kLanes, -t55);
  hybridyn::lanes::store(out + 6 * hybridyn::kLanes, t61);
  hybridyn::lanes::store(out + 7 * hybridyn::kLanes, t59);
  hybridyn::lanes::store(out + 8 * hybridyn::kLanes, t62);
}

}  // namespace hybridyn_fourbar_spring
