// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms: mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// 58 operations after CSE (104 written out without sharing), 46 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[0]*p[0];
  const double t1 = p[2]*t0;
  const double t2 = p[1]*p[1];
  const double t3 = p[3]*t2;
  const double t4 = std::cos(q[1]);
  const double t5 = p[3]*p[1];
  const double t6 = t4*t5;
  const double t7 = p[3]*p[0];
  const double t8 = t6 + t7;
  const double t9 = p[0]*t8;
  const double t10 = t3*0.33333333333333331 + t9;
  const double t11 = t10 + t1*0.33333333333333331;
  const double t12 = p[0]*t6;
  const double t13 = t3*0.33333333333333331 + 0.5*t12;
  const double t14 = std::sin(q[1]);
  const double t15 = qd[0]*qd[0];
  const double t16 = t15*p[0];
  const double t17 = t14*t16;
  const double t18 = p[3]*t17;
  const double t19 = p[1]*t18;
  const double t20 = t18*t4;
  const double t21 = qd[0] + qd[1];
  const double t22 = p[1]*t21;
  const double t23 = t21*t22;
  const double t24 = t16*t4;
  const double t25 = t23*0.5 + t24;
  const double t26 = p[3]*t25;
  const double t27 = t14*t26;
  const double t28 = -t27 + t20;
  const double t29 = p[0]*t28;
  const double t30 = t19*0.5 + t29;
  const double t31 = 0.5*t6 + t7;
  const double t32 = p[2]*p[0];
  const double t33 = t32*0.5 + t31;
  const double t34 = std::cos(q[0]);
  const double t35 = t34*p[4];
  const double t36 = t33*t35;
  const double t37 = t14*t5;
  const double t38 = std::sin(q[0]);
  const double t39 = p[4]*t38;
  const double t40 = t37*t39;
  const double t41 = -0.5*t40 + t36;
  const double t42 = t14*t39;
  const double t43 = t35*t4;
  const double t44 = t42 - t43;
  const double t45 = t44*t5;
  out[0] = t11;
  out[1] = t13;
  out[2] = t13;
  out[3] = t3*0.33333333333333331;
  out[4] = t30;
  out[5] = t19*0.5;
  out[6] = t41;
  out[7] = -(t45*0.5);
}

}  // namespace hybridyn_pendulum
