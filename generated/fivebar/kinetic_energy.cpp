// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 57 operations after CSE (69 written out without sharing), 44 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = qd[3] + qd[1];
  const double t1 = p[2]*p[2];
  const double t2 = t1*p[4];
  const double t3 = t0*t2;
  const double t4 = t0*t3;
  const double t5 = p[1]*qd[1];
  const double t6 = t5*t5;
  const double t7 = t6*p[3];
  const double t8 = p[1]*p[1];
  const double t9 = p[3]*t8;
  const double t10 = t9*qd[1];
  const double t11 = qd[1]*t10;
  const double t12 = qd[0] + qd[2];
  const double t13 = t12*t2;
  const double t14 = t13*t12;
  const double t15 = p[1]*qd[0];
  const double t16 = t15*t15;
  const double t17 = t16*p[3];
  const double t18 = t9*qd[0];
  const double t19 = t18*qd[0];
  const double t20 = 0.125*t17 + 0.041666666666666664*t19;
  const double t21 = p[2]*t12;
  const double t22 = std::cos(q[2]);
  const double t23 = t22*t15;
  const double t24 = t23 + t21*0.5;
  const double t25 = t24*t24;
  const double t26 = std::sin(q[2]);
  const double t27 = t26*t15;
  const double t28 = t27*t27;
  const double t29 = t25 + t28;
  const double t30 = p[4]*t29;
  const double t31 = 0.5*t30 + t20 + t14*0.041666666666666664;
  const double t32 = 0.041666666666666664*t11 + 0.125*t7 + t31;
  const double t33 = t0*p[2];
  const double t34 = std::cos(q[3]);
  const double t35 = t5*t34;
  const double t36 = t35 + t33*0.5;
  const double t37 = t36*t36;
  const double t38 = std::sin(q[3]);
  const double t39 = t5*t38;
  const double t40 = t39*t39;
  const double t41 = t37 + t40;
  const double t42 = p[4]*t41;
  const double t43 = 0.5*t42 + t32 + 0.041666666666666664*t4;
  out[0] = t43;
}

}  // namespace hybridyn_fivebar
