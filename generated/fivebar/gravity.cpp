// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 42 operations after CSE (64 written out without sharing), 34 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = t0*p[6];
  const double t2 = std::sin(q[0]);
  const double t3 = p[5]*t2;
  const double t4 = t1*t3;
  const double t5 = std::cos(q[0]);
  const double t6 = t5*p[5];
  const double t7 = std::cos(q[2]);
  const double t8 = t7*p[6];
  const double t9 = t8*0.5 + p[7];
  const double t10 = t9 + 0.5*p[10];
  const double t11 = t6*t10;
  const double t12 = -t11 + t4*0.5;
  const double t13 = std::cos(q[1]);
  const double t14 = p[5]*t13;
  const double t15 = std::cos(q[3]);
  const double t16 = p[6]*t15;
  const double t17 = p[7] + t16*0.5;
  const double t18 = 0.5*p[10] + t17;
  const double t19 = t14*t18;
  const double t20 = std::sin(q[3]);
  const double t21 = p[6]*t20;
  const double t22 = std::sin(q[1]);
  const double t23 = t22*p[5];
  const double t24 = t21*t23;
  const double t25 = t19 - 0.5*t24;
  const double t26 = t7*t6;
  const double t27 = t0*t3;
  const double t28 = t26 - t27;
  const double t29 = p[6]*t28;
  const double t30 = t14*t15;
  const double t31 = t23*t20;
  const double t32 = t30 - t31;
  const double t33 = t32*p[6];
  out[0] = -t12;
  out[1] = t25;
  out[2] = t29*0.5;
  out[3] = t33*0.5;
}

}  // namespace hybridyn_fivebar
