// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// friction_forces: Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.
// 38 operations after CSE (1551 written out without sharing), 37 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void friction_forces(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = std::sin(q[1]);
  const double t2 = std::sin(q[0]);
  const double t3 = t1*t2;
  const double t4 = std::cos(q[0]);
  const double t5 = std::cos(q[1]);
  const double t6 = t4*t5;
  const double t7 = -t6 + t3;
  const double t8 = t0*t7;
  const double t9 = std::cos(q[2]);
  const double t10 = t5*t2;
  const double t11 = t1*t4;
  const double t12 = t10 + t11;
  const double t13 = t9*t12;
  const double t14 = t8 + t13;
  const double t15 = t14*t14;
  const double t16 = t0*t12;
  const double t17 = t9*t7;
  const double t18 = -t17 + t16;
  const double t19 = t18*t18;
  const double t20 = t15 + t19;
  const double t21 = 1.0/t20;
  const double t22 = t15*t21;
  const double t23 = t19*t21;
  const double t24 = t22 + t23;
  const double t25 = t24*qd[1];
  const double t26 = t24*qd[0];
  const double t27 = t24*qd[2];
  const double t28 = t25 - t27 + t26;
  const double t29 = t28*p[8];
  const double t30 = t24*t29;
  const double t31 = p[8]*qd[0];
  const double t32 = t30 + t31;
  const double t33 = p[8]*qd[1];
  const double t34 = t30 + t33;
  const double t35 = p[8]*qd[2];
  const double t36 = -t35 + t30;
  out[0] = -t32;
  out[1] = -t34;
  out[2] = t36;
}

}  // namespace hybridyn_fourbar
