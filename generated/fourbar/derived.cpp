// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived: Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// 19 operations after CSE (39 written out without sharing), 19 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void derived(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t15 = t0*t12;
  const double t16 = t9*t7;
  const double t17 = -t16 + t15;
  const double t18 = std::atan2(-t14, t17);
  out[0] = t18;
}

}  // namespace hybridyn_fourbar
