// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraints: Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// 38 operations after CSE (50 written out without sharing), 36 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void constraints(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = p[1]*t0;
  const double t2 = t1 + p[0]*0.5;
  const double t3 = std::cos(q[3]);
  const double t4 = t3*t0;
  const double t5 = std::sin(q[1]);
  const double t6 = std::sin(q[3]);
  const double t7 = t5*t6;
  const double t8 = t4 - t7;
  const double t9 = p[2]*t8;
  const double t10 = t2 + t9;
  const double t11 = std::sin(q[2]);
  const double t12 = std::sin(q[0]);
  const double t13 = t11*t12;
  const double t14 = std::cos(q[0]);
  const double t15 = std::cos(q[2]);
  const double t16 = t14*t15;
  const double t17 = -t16 + t13;
  const double t18 = p[2]*t17;
  const double t19 = t14*p[1];
  const double t20 = p[0]*0.5 - t19;
  const double t21 = t18 + t20;
  const double t22 = t10 + t21;
  const double t23 = t5*t3;
  const double t24 = t6*t0;
  const double t25 = t23 + t24;
  const double t26 = p[2]*t25;
  const double t27 = t5*p[1];
  const double t28 = t26 + t27;
  const double t29 = p[1]*t12;
  const double t30 = t14*t11;
  const double t31 = t15*t12;
  const double t32 = t30 + t31;
  const double t33 = p[2]*t32;
  const double t34 = t29 + t33;
  const double t35 = t28 - t34;
  out[0] = t22;
  out[1] = t35;
}

}  // namespace hybridyn_fivebar
