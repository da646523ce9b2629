// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics: Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// 88 operations after CSE (392 written out without sharing), 74 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[6]*qdd[0];
  const double t1 = p[6]*qdd[1];
  const double t2 = p[6]*p[7];
  const double t3 = p[6]*qdd[2];
  const double t4 = t2 + t3;
  const double t5 = std::cos(q[5]);
  const double t6 = std::cos(q[4]);
  const double t7 = t5*t6;
  const double t8 = std::sin(q[4]);
  const double t9 = t8*qd[3];
  const double t10 = -qd[5] + t9;
  const double t11 = p[1]*p[1];
  const double t12 = p[6]*t11;
  const double t13 = t10*t12;
  const double t14 = t5*qd[4];
  const double t15 = std::sin(q[5]);
  const double t16 = t6*t15;
  const double t17 = t16*qd[3];
  const double t18 = t14 + t17;
  const double t19 = t13*t18;
  const double t20 = p[4]*p[4];
  const double t21 = t11*3.0 + t20;
  const double t22 = p[6]*t21;
  const double t23 = t22*t18;
  const double t24 = t10*t23;
  const double t25 = t7*qdd[3];
  const double t26 = t15*qd[5];
  const double t27 = t6*t26;
  const double t28 = t8*qd[4];
  const double t29 = t5*t28;
  const double t30 = t27 + t29;
  const double t31 = t30*qd[3];
  const double t32 = -t31 + t25;
  const double t33 = qdd[4]*t15;
  const double t34 = t5*qd[5];
  const double t35 = qd[4]*t34;
  const double t36 = t33 + t35;
  const double t37 = -t36 + t32;
  const double t38 = t22*t37;
  const double t39 = t19*0.5 + 0.083333333333333329*t38 - 0.083333333333333329*t24;
  const double t40 = t7*t39;
  const double t41 = t15*qd[4];
  const double t42 = t7*qd[3];
  const double t43 = t41 - t42;
  const double t44 = t23*t43;
  const double t45 = t6*qd[4];
  const double t46 = t45*qd[3];
  const double t47 = qdd[3]*t8;
  const double t48 = t46 + t47;
  const double t49 = -t48 + qdd[5];
  const double t50 = t49*t12;
  const double t51 = t43*t22;
  const double t52 = t18*t51;
  const double t53 = -0.083333333333333329*t52 + t44*0.083333333333333329 + t50*0.5;
  const double t54 = t53*t8;
  const double t55 = t5*qdd[4];
  const double t56 = t26*qd[4];
  const double t57 = t55 - t56;
  const double t58 = t16*qdd[3];
  const double t59 = t6*t34;
  const double t60 = t28*t15;
  const double t61 = t59 - t60;
  const double t62 = t61*qd[3];
  const double t63 = t58 + t62;
  const double t64 = t57 + t63;
  const double t65 = t64*t22;
  const double t66 = t10*t51;
  const double t67 = t13*t43;
  const double t68 = t65*0.083333333333333329 + t67*0.5 - t66*0.083333333333333329;
  const double t69 = t16*t68;
  const double t70 = t40 - t54 + t69;
  const double t71 = t15*t39;
  const double t72 = t5*t68;
  const double t73 = -t72 + t71;
  out[0] = t0;
  out[1] = t1;
  out[2] = t4;
  out[3] = t70;
  out[4] = -t73;
  out[5] = t53;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
