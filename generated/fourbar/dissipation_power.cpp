// Generated from fourbar.yaml (sha256 5491ccc9f0bae48dd98c4015ad6e021d499875089886cf8c9487d864fdfacc38) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// dissipation_power: Power dissipated by friction, 2 F = -Q_f . qd >= 0 (W). out[0]. Reads q, qd.
// 41 operations after CSE (783 written out without sharing), 40 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void dissipation_power(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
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
  const double t30 = t28*t29;
  const double t31 = p[8]*qd[0];
  const double t32 = t31*qd[0];
  const double t33 = p[8]*qd[1];
  const double t34 = t33*qd[1];
  const double t35 = t32 + t34;
  const double t36 = p[8]*qd[2];
  const double t37 = t36*qd[2];
  const double t38 = t35 + t37;
  const double t39 = t30 + t38;
  out[0] = t39;
}

}  // namespace hybridyn_fourbar
