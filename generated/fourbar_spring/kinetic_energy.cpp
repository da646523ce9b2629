// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 76 operations after CSE (103 written out without sharing), 62 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[3]*p[3];
  const double t1 = p[6]*t0;
  const double t2 = qd[2]*t1;
  const double t3 = t2*qd[2];
  const double t4 = std::sin(q[0]);
  const double t5 = qd[0]*t4;
  const double t6 = t5*p[1];
  const double t7 = t6*t6;
  const double t8 = std::cos(q[0]);
  const double t9 = t8*qd[0];
  const double t10 = p[1]*t9;
  const double t11 = t10*t10;
  const double t12 = t7*0.25 + 0.25*t11;
  const double t13 = p[4]*t12;
  const double t14 = p[1]*p[1];
  const double t15 = p[4]*t14;
  const double t16 = t15*qd[0];
  const double t17 = t16*qd[0];
  const double t18 = 0.041666666666666664*t17 + t13*0.5;
  const double t19 = p[2]*p[2];
  const double t20 = t19*p[5];
  const double t21 = qd[0] + qd[1];
  const double t22 = t20*t21;
  const double t23 = t22*t21;
  const double t24 = std::cos(q[1]);
  const double t25 = qd[1]*t24;
  const double t26 = t8*t25;
  const double t27 = std::sin(q[1]);
  const double t28 = t27*t5;
  const double t29 = -t28 + t26;
  const double t30 = t9*t24;
  const double t31 = t27*qd[1];
  const double t32 = t4*t31;
  const double t33 = -t32 + t30;
  const double t34 = t29 + t33;
  const double t35 = p[2]*t34;
  const double t36 = 0.5*t35 + t10;
  const double t37 = t36*t36;
  const double t38 = t4*t25;
  const double t39 = t27*t9;
  const double t40 = t38 + t39;
  const double t41 = t8*t31;
  const double t42 = t5*t24;
  const double t43 = t41 + t42;
  const double t44 = t40 + t43;
  const double t45 = t44*p[2];
  const double t46 = t6 + 0.5*t45;
  const double t47 = t46*t46;
  const double t48 = t37 + t47;
  const double t49 = t48*p[5];
  const double t50 = 0.041666666666666664*t23 + t18 + 0.5*t49;
  const double t51 = std::sin(q[2]);
  const double t52 = t51*qd[2];
  const double t53 = p[3]*t52;
  const double t54 = t53*t53;
  const double t55 = std::cos(q[2]);
  const double t56 = t55*qd[2];
  const double t57 = p[3]*t56;
  const double t58 = t57*t57;
  const double t59 = t58*0.25 + t54*0.25;
  const double t60 = t59*p[6];
  const double t61 = t50 + t60*0.5 + t3*0.041666666666666664;
  out[0] = t61;
}

}  // namespace hybridyn_fourbar_spring
