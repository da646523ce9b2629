// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// 51 operations after CSE (115 written out without sharing), 44 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[0]*p[0];
  const double t1 = p[2]*t0;
  const double t2 = qdd[0]*t1;
  const double t3 = p[0]*qdd[0];
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[4];
  const double t6 = t3*0.5 + t5;
  const double t7 = p[2]*t6;
  const double t8 = p[0]*t7;
  const double t9 = t2*0.083333333333333329 + 0.5*t8;
  const double t10 = qdd[1] + qdd[0];
  const double t11 = p[1]*p[1];
  const double t12 = p[3]*t11;
  const double t13 = t10*t12;
  const double t14 = std::sin(q[1]);
  const double t15 = qd[0]*qd[0];
  const double t16 = t15*p[0];
  const double t17 = std::sin(q[0]);
  const double t18 = p[4]*t17;
  const double t19 = -t18 + t16;
  const double t20 = t14*t19;
  const double t21 = t3 + t5;
  const double t22 = std::cos(q[1]);
  const double t23 = t21*t22;
  const double t24 = t20 + t23;
  const double t25 = t10*p[1];
  const double t26 = 0.5*t25 + t24;
  const double t27 = t26*p[3];
  const double t28 = p[1]*t27;
  const double t29 = 0.5*t28 + 0.083333333333333329*t13;
  const double t30 = t27*t22;
  const double t31 = t14*t21;
  const double t32 = t22*t19;
  const double t33 = t31 - t32;
  const double t34 = qd[0] + qd[1];
  const double t35 = p[1]*t34;
  const double t36 = t34*t35;
  const double t37 = t33 - t36*0.5;
  const double t38 = p[3]*t37;
  const double t39 = t14*t38;
  const double t40 = t30 + t39;
  const double t41 = p[0]*t40;
  const double t42 = t29 + t41;
  const double t43 = t9 + t42;
  out[0] = t43;
  out[1] = t29;
}

}  // namespace hybridyn_pendulum
