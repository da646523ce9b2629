// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived: Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// 27 operations after CSE (63 written out without sharing), 27 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void derived(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[3]);
  const double t1 = std::cos(q[1]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::sin(q[3]);
  const double t5 = t3*t4;
  const double t6 = t2 - t5;
  const double t7 = std::sin(q[2]);
  const double t8 = std::sin(q[0]);
  const double t9 = t7*t8;
  const double t10 = std::cos(q[0]);
  const double t11 = std::cos(q[2]);
  const double t12 = t10*t11;
  const double t13 = -t12 + t9;
  const double t14 = t6*t13;
  const double t15 = t10*t7;
  const double t16 = t11*t8;
  const double t17 = t15 + t16;
  const double t18 = t3*t0;
  const double t19 = t4*t1;
  const double t20 = t18 + t19;
  const double t21 = t17*t20;
  const double t22 = -t21 + t14;
  const double t23 = t6*t17;
  const double t24 = t13*t20;
  const double t25 = t23 + t24;
  const double t26 = std::atan2(-t25, -t22);
  out[0] = t26;
}

}  // namespace hybridyn_fivebar
