// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 45 operations after CSE (64 written out without sharing), 37 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = p[4]*p[2];
  const double t2 = t0*t1;
  const double t3 = std::sin(q[0]);
  const double t4 = p[5]*t3;
  const double t5 = t2*t4;
  const double t6 = std::cos(q[0]);
  const double t7 = t6*p[5];
  const double t8 = std::cos(q[2]);
  const double t9 = t8*t1;
  const double t10 = p[4]*p[1];
  const double t11 = t9*0.5 + t10;
  const double t12 = p[3]*p[1];
  const double t13 = t11 + 0.5*t12;
  const double t14 = t7*t13;
  const double t15 = -t14 + t5*0.5;
  const double t16 = std::cos(q[1]);
  const double t17 = p[5]*t16;
  const double t18 = std::cos(q[3]);
  const double t19 = t1*t18;
  const double t20 = t10 + t19*0.5;
  const double t21 = 0.5*t12 + t20;
  const double t22 = t17*t21;
  const double t23 = std::sin(q[3]);
  const double t24 = t1*t23;
  const double t25 = std::sin(q[1]);
  const double t26 = t25*p[5];
  const double t27 = t24*t26;
  const double t28 = t22 - 0.5*t27;
  const double t29 = t8*t7;
  const double t30 = t0*t4;
  const double t31 = t29 - t30;
  const double t32 = t1*t31;
  const double t33 = t17*t18;
  const double t34 = t26*t23;
  const double t35 = t33 - t34;
  const double t36 = t35*t1;
  out[0] = -t15;
  out[1] = t28;
  out[2] = t32*0.5;
  out[3] = t36*0.5;
}

}  // namespace hybridyn_fivebar
