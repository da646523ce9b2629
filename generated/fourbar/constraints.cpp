// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraints: Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// 23 operations after CSE (29 written out without sharing), 23 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void constraints(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::cos(q[0]);
  const double t4 = std::cos(q[1]);
  const double t5 = t3*t4;
  const double t6 = -t5 + t2;
  const double t7 = p[2]*t6;
  const double t8 = t3*p[1];
  const double t9 = t7 - t8;
  const double t10 = std::cos(q[2]);
  const double t11 = t10*p[3];
  const double t12 = p[0] + t11;
  const double t13 = t9 + t12;
  const double t14 = t4*t1;
  const double t15 = t0*t3;
  const double t16 = t14 + t15;
  const double t17 = p[2]*t16;
  const double t18 = p[1]*t1;
  const double t19 = t17 + t18;
  const double t20 = std::sin(q[2]);
  const double t21 = p[3]*t20;
  const double t22 = t19 - t21;
  out[0] = t13;
  out[1] = -t22;
}

}  // namespace hybridyn_fourbar
