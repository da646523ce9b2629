// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 53 operations after CSE (69 written out without sharing), 40 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = qd[3] + qd[1];
  const double t1 = t0*p[8];
  const double t2 = t0*t1;
  const double t3 = p[1]*qd[1];
  const double t4 = t3*t3;
  const double t5 = t4*p[3];
  const double t6 = p[9]*qd[1];
  const double t7 = qd[1]*t6;
  const double t8 = qd[0] + qd[2];
  const double t9 = t8*p[8];
  const double t10 = t9*t8;
  const double t11 = p[1]*qd[0];
  const double t12 = t11*t11;
  const double t13 = t12*p[3];
  const double t14 = p[9]*qd[0];
  const double t15 = t14*qd[0];
  const double t16 = 0.125*t13 + 0.041666666666666664*t15;
  const double t17 = p[2]*t8;
  const double t18 = std::cos(q[2]);
  const double t19 = t18*t11;
  const double t20 = t19 + t17*0.5;
  const double t21 = t20*t20;
  const double t22 = std::sin(q[2]);
  const double t23 = t22*t11;
  const double t24 = t23*t23;
  const double t25 = t21 + t24;
  const double t26 = p[4]*t25;
  const double t27 = 0.5*t26 + t16 + t10*0.041666666666666664;
  const double t28 = 0.041666666666666664*t7 + 0.125*t5 + t27;
  const double t29 = t0*p[2];
  const double t30 = std::cos(q[3]);
  const double t31 = t3*t30;
  const double t32 = t31 + t29*0.5;
  const double t33 = t32*t32;
  const double t34 = std::sin(q[3]);
  const double t35 = t3*t34;
  const double t36 = t35*t35;
  const double t37 = t33 + t36;
  const double t38 = p[4]*t37;
  const double t39 = 0.5*t38 + t28 + 0.041666666666666664*t2;
  out[0] = t39;
}

}  // namespace hybridyn_fivebar
