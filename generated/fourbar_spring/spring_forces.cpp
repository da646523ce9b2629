// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// spring_forces: The springs' and their dampers' part of applied_forces, -(k (l - l0) + c ldot) dl/dq, N or N m. out[j]. Reads q, qd (t unused).
// 76 operations after CSE (460 written out without sharing), 65 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void spring_forces(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::cos(q[0]);
  const double t4 = std::cos(q[1]);
  const double t5 = t3*t4;
  const double t6 = -t5 + t2;
  const double t7 = p[2]*t6;
  const double t8 = t3*p[1];
  const double t9 = 0.5*t7 - t8;
  const double t10 = t4*t1;
  const double t11 = t0*t3;
  const double t12 = t10 + t11;
  const double t13 = p[2]*t12;
  const double t14 = p[1]*t1;
  const double t15 = t13*0.5 + t14;
  const double t16 = -p[9] + t15;
  const double t17 = t9*t16;
  const double t18 = p[8] + t9;
  const double t19 = t15*t18;
  const double t20 = -2.0*t19 + t17*2.0;
  const double t21 = t16*t16;
  const double t22 = t18*t18;
  const double t23 = t21 + t22;
  const double t24 = 1.0/std::sqrt(t23);
  const double t25 = t20*t24;
  const double t26 = qd[1]*t4;
  const double t27 = t3*t26;
  const double t28 = qd[0]*t1;
  const double t29 = t0*t28;
  const double t30 = -t29 + t27;
  const double t31 = t3*qd[0];
  const double t32 = t31*t4;
  const double t33 = t0*qd[1];
  const double t34 = t1*t33;
  const double t35 = -t34 + t32;
  const double t36 = t30 + t35;
  const double t37 = p[2]*t36;
  const double t38 = p[1]*t31;
  const double t39 = 0.5*t37 + t38;
  const double t40 = t39*t16;
  const double t41 = t28*p[1];
  const double t42 = t1*t26;
  const double t43 = t0*t31;
  const double t44 = t42 + t43;
  const double t45 = t3*t33;
  const double t46 = t28*t4;
  const double t47 = t45 + t46;
  const double t48 = t44 + t47;
  const double t49 = t48*p[2];
  const double t50 = t41 + 0.5*t49;
  const double t51 = t18*t50;
  const double t52 = t40*2.0 + 2.0*t51;
  const double t53 = t52*t24;
  const double t54 = p[12]*t53;
  const double t55 = std::sqrt(t23);
  const double t56 = p[11] - t55;
  const double t57 = t56*p[10];
  const double t58 = -t57 + t54*0.5;
  const double t59 = t25*t58;
  const double t60 = t13*t18;
  const double t61 = t16*t7;
  const double t62 = t60 - t61;
  const double t63 = t24*t62;
  const double t64 = t63*t58;
  out[0] = t59*0.5;
  out[1] = -(t64*0.5);
  out[2] = 0.0;
}

}  // namespace hybridyn_fourbar_spring
