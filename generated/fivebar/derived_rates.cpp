// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived_rates: Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// 85 operations after CSE (421 written out without sharing), 83 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void derived_rates(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[3]);
  const double t1 = std::cos(q[1]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::sin(q[3]);
  const double t5 = t3*t4;
  const double t6 = t2 - t5;
  const double t7 = std::cos(q[0]);
  const double t8 = std::sin(q[2]);
  const double t9 = t7*t8;
  const double t10 = std::cos(q[2]);
  const double t11 = std::sin(q[0]);
  const double t12 = t10*t11;
  const double t13 = t9 + t12;
  const double t14 = t6*t13;
  const double t15 = t8*t11;
  const double t16 = t7*t10;
  const double t17 = -t16 + t15;
  const double t18 = t3*t0;
  const double t19 = t4*t1;
  const double t20 = t18 + t19;
  const double t21 = t17*t20;
  const double t22 = t14 + t21;
  const double t23 = qd[3]*t4;
  const double t24 = t3*t23;
  const double t25 = qd[1]*t1;
  const double t26 = t0*t25;
  const double t27 = t24 - t26;
  const double t28 = t3*qd[1];
  const double t29 = t4*t28;
  const double t30 = qd[3]*t0;
  const double t31 = t1*t30;
  const double t32 = -t31 + t29;
  const double t33 = t27 + t32;
  const double t34 = t33*t13;
  const double t35 = t7*qd[0];
  const double t36 = t10*t35;
  const double t37 = t8*qd[2];
  const double t38 = t37*t11;
  const double t39 = -t38 + t36;
  const double t40 = t10*qd[2];
  const double t41 = t7*t40;
  const double t42 = qd[0]*t11;
  const double t43 = t42*t8;
  const double t44 = t41 - t43;
  const double t45 = t39 + t44;
  const double t46 = t45*t20;
  const double t47 = -t46 + t34;
  const double t48 = t4*t25;
  const double t49 = t3*t30;
  const double t50 = t48 + t49;
  const double t51 = t0*t28;
  const double t52 = t23*t1;
  const double t53 = t51 + t52;
  const double t54 = t50 + t53;
  const double t55 = t17*t54;
  const double t56 = t8*t35;
  const double t57 = t40*t11;
  const double t58 = t56 + t57;
  const double t59 = t42*t10;
  const double t60 = t7*t37;
  const double t61 = t59 + t60;
  const double t62 = t58 + t61;
  const double t63 = t62*t6;
  const double t64 = -t63 + t55;
  const double t65 = t47 - t64;
  const double t66 = t6*t17;
  const double t67 = t13*t20;
  const double t68 = -t67 + t66;
  const double t69 = t68*t68;
  const double t70 = t22*t22;
  const double t71 = t69 + t70;
  const double t72 = 1.0/t71;
  const double t73 = t22*t65*t72;
  const double t74 = t45*t6;
  const double t75 = t54*t13;
  const double t76 = -t75 + t74;
  const double t77 = t62*t20;
  const double t78 = t33*t17;
  const double t79 = -t78 + t77;
  const double t80 = t76 + t79;
  const double t81 = t68*t72*t80;
  const double t82 = -t81 + t73;
  out[0] = -t82;
}

}  // namespace hybridyn_fivebar
