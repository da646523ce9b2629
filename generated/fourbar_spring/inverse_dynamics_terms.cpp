// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// 73 operations after CSE (170 written out without sharing), 63 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void inverse_dynamics_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[22]*qdd[0];
  const double t1 = p[1]*qdd[0];
  const double t2 = std::cos(q[0]);
  const double t3 = t2*p[7];
  const double t4 = t1*0.5 + t3;
  const double t5 = p[4]*t4;
  const double t6 = t5*p[1];
  const double t7 = 0.083333333333333329*t0 + t6*0.5;
  const double t8 = qdd[1] + qdd[0];
  const double t9 = t8*p[21];
  const double t10 = t8*p[2];
  const double t11 = std::sin(q[1]);
  const double t12 = qd[0]*qd[0];
  const double t13 = t12*p[1];
  const double t14 = std::sin(q[0]);
  const double t15 = p[7]*t14;
  const double t16 = -t15 + t13;
  const double t17 = t11*t16;
  const double t18 = t1 + t3;
  const double t19 = std::cos(q[1]);
  const double t20 = t18*t19;
  const double t21 = t17 + t20;
  const double t22 = t10*0.5 + t21;
  const double t23 = p[5]*t22;
  const double t24 = p[2]*t23;
  const double t25 = t9*0.083333333333333329 + 0.5*t24;
  const double t26 = qd[0] + qd[1];
  const double t27 = p[2]*t26;
  const double t28 = t26*t27;
  const double t29 = t11*t18;
  const double t30 = t16*t19;
  const double t31 = t29 - t30;
  const double t32 = t28*0.5 - t31;
  const double t33 = p[5]*t32;
  const double t34 = t11*t33;
  const double t35 = t23*t19;
  const double t36 = -t35 + t34;
  const double t37 = p[1]*t36;
  const double t38 = -t37 + t25;
  const double t39 = t7 + t38;
  const double t40 = p[3]*qdd[2];
  const double t41 = std::cos(q[2]);
  const double t42 = t41*p[7];
  const double t43 = t40*0.5 + t42;
  const double t44 = p[6]*t43;
  const double t45 = p[3]*t44;
  const double t46 = qdd[2]*p[23];
  const double t47 = 0.083333333333333329*t46 + t45*0.5;
  const double t48 = t19*t14;
  const double t49 = t11*t2;
  const double t50 = t48 + t49;
  const double t51 = p[2]*t50;
  const double t52 = p[1]*t14;
  const double t53 = t51 + t52;
  const double t54 = std::sin(q[2]);
  const double t55 = p[3]*t54;
  const double t56 = t11*t14;
  const double t57 = t2*t19;
  const double t58 = -t57 + t56;
  const double t59 = p[2]*t58;
  const double t60 = t2*p[1];
  const double t61 = t59 - t60;
  const double t62 = t41*p[3];
  out[0] = t39;
  out[1] = t25;
  out[2] = t47;
  out[3] = t53;
  out[4] = t51;
  out[5] = -t55;
  out[6] = t61;
  out[7] = t59;
  out[8] = t62;
}

}  // namespace hybridyn_fourbar_spring
