// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// 79 operations after CSE (170 written out without sharing), 69 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[4]*t0;
  const double t2 = t1*qdd[0];
  const double t3 = p[1]*qdd[0];
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[7];
  const double t6 = t3*0.5 + t5;
  const double t7 = p[4]*t6;
  const double t8 = t7*p[1];
  const double t9 = 0.083333333333333329*t2 + t8*0.5;
  const double t10 = qdd[1] + qdd[0];
  const double t11 = p[2]*p[2];
  const double t12 = t11*p[5];
  const double t13 = t10*t12;
  const double t14 = t10*p[2];
  const double t15 = std::sin(q[1]);
  const double t16 = qd[0]*qd[0];
  const double t17 = t16*p[1];
  const double t18 = std::sin(q[0]);
  const double t19 = p[7]*t18;
  const double t20 = -t19 + t17;
  const double t21 = t15*t20;
  const double t22 = t3 + t5;
  const double t23 = std::cos(q[1]);
  const double t24 = t22*t23;
  const double t25 = t21 + t24;
  const double t26 = t14*0.5 + t25;
  const double t27 = p[5]*t26;
  const double t28 = p[2]*t27;
  const double t29 = t13*0.083333333333333329 + 0.5*t28;
  const double t30 = qd[0] + qd[1];
  const double t31 = p[2]*t30;
  const double t32 = t30*t31;
  const double t33 = t15*t22;
  const double t34 = t20*t23;
  const double t35 = t33 - t34;
  const double t36 = t32*0.5 - t35;
  const double t37 = p[5]*t36;
  const double t38 = t15*t37;
  const double t39 = t27*t23;
  const double t40 = -t39 + t38;
  const double t41 = p[1]*t40;
  const double t42 = -t41 + t29;
  const double t43 = t9 + t42;
  const double t44 = p[3]*qdd[2];
  const double t45 = std::cos(q[2]);
  const double t46 = t45*p[7];
  const double t47 = t44*0.5 + t46;
  const double t48 = p[6]*t47;
  const double t49 = p[3]*t48;
  const double t50 = p[3]*p[3];
  const double t51 = p[6]*t50;
  const double t52 = qdd[2]*t51;
  const double t53 = 0.083333333333333329*t52 + t49*0.5;
  const double t54 = t23*t18;
  const double t55 = t15*t4;
  const double t56 = t54 + t55;
  const double t57 = p[2]*t56;
  const double t58 = p[1]*t18;
  const double t59 = t57 + t58;
  const double t60 = std::sin(q[2]);
  const double t61 = p[3]*t60;
  const double t62 = t15*t18;
  const double t63 = t4*t23;
  const double t64 = -t63 + t62;
  const double t65 = p[2]*t64;
  const double t66 = t4*p[1];
  const double t67 = t65 - t66;
  const double t68 = t45*p[3];
  out[0] = t43;
  out[1] = t29;
  out[2] = t53;
  out[3] = t59;
  out[4] = t57;
  out[5] = -t61;
  out[6] = t67;
  out[7] = t65;
  out[8] = t68;
}

}  // namespace hybridyn_fourbar
