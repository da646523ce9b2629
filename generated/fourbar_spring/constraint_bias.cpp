// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_bias: Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// 54 operations after CSE (116 written out without sharing), 54 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void constraint_bias(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[2]);
  const double t1 = t0*qd[2];
  const double t2 = qd[2]*t1;
  const double t3 = p[3]*t2;
  const double t4 = std::cos(q[0]);
  const double t5 = t4*qd[0];
  const double t6 = qd[0]*t5;
  const double t7 = std::cos(q[1]);
  const double t8 = t6*t7;
  const double t9 = std::sin(q[0]);
  const double t10 = qd[0]*t9;
  const double t11 = std::sin(q[1]);
  const double t12 = t11*qd[1];
  const double t13 = t10*t12;
  const double t14 = t8 - t13;
  const double t15 = qd[1]*t7;
  const double t16 = qd[1]*t15;
  const double t17 = t4*t16;
  const double t18 = -t13 + t17;
  const double t19 = t14 + t18;
  const double t20 = t5*t15;
  const double t21 = qd[1]*t12;
  const double t22 = t21*t9;
  const double t23 = t20 - t22;
  const double t24 = t10*qd[0];
  const double t25 = t11*t24;
  const double t26 = t20 - t25;
  const double t27 = t23 + t26;
  const double t28 = t19 + t27;
  const double t29 = p[2]*t28;
  const double t30 = t6*p[1];
  const double t31 = t29 + t30;
  const double t32 = t3 - t31;
  const double t33 = t24*p[1];
  const double t34 = t10*t15;
  const double t35 = t11*t6;
  const double t36 = t34 + t35;
  const double t37 = t4*t21;
  const double t38 = t37 + t34;
  const double t39 = t36 + t38;
  const double t40 = t5*t12;
  const double t41 = t24*t7;
  const double t42 = t40 + t41;
  const double t43 = t16*t9;
  const double t44 = t40 + t43;
  const double t45 = t42 + t44;
  const double t46 = t39 + t45;
  const double t47 = p[2]*t46;
  const double t48 = t33 + t47;
  const double t49 = std::sin(q[2]);
  const double t50 = t49*qd[2];
  const double t51 = qd[2]*t50;
  const double t52 = p[3]*t51;
  const double t53 = -t52 + t48;
  out[0] = -t32;
  out[1] = t53;
}

}  // namespace hybridyn_fourbar_spring
