// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// points: Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// 36 operations after CSE (48 written out without sharing), 34 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void points(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::cos(q[0]);
  const double t4 = std::cos(q[2]);
  const double t5 = t3*t4;
  const double t6 = -t5 + t2;
  const double t7 = p[2]*t6;
  const double t8 = t3*p[1];
  const double t9 = p[0]*0.5 - t8;
  const double t10 = t7 + t9;
  const double t11 = p[1]*t1;
  const double t12 = t3*t0;
  const double t13 = t4*t1;
  const double t14 = t12 + t13;
  const double t15 = p[2]*t14;
  const double t16 = t11 + t15;
  const double t17 = std::cos(q[1]);
  const double t18 = p[1]*t17;
  const double t19 = t18 + p[0]*0.5;
  const double t20 = std::cos(q[3]);
  const double t21 = t20*t17;
  const double t22 = std::sin(q[1]);
  const double t23 = std::sin(q[3]);
  const double t24 = t22*t23;
  const double t25 = t21 - t24;
  const double t26 = p[2]*t25;
  const double t27 = t19 + t26;
  const double t28 = t22*t20;
  const double t29 = t23*t17;
  const double t30 = t28 + t29;
  const double t31 = p[2]*t30;
  const double t32 = t22*p[1];
  const double t33 = t31 + t32;
  out[0] = -t10;
  out[1] = t16;
  out[2] = 0.0;
  out[3] = t27;
  out[4] = t33;
  out[5] = 0.0;
}

}  // namespace hybridyn_fivebar
