// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// points: Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// 21 operations after CSE (27 written out without sharing), 21 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void points(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t10 = t4*t1;
  const double t11 = t0*t3;
  const double t12 = t10 + t11;
  const double t13 = p[2]*t12;
  const double t14 = p[1]*t1;
  const double t15 = t13 + t14;
  const double t16 = std::cos(q[2]);
  const double t17 = t16*p[3];
  const double t18 = p[0] + t17;
  const double t19 = std::sin(q[2]);
  const double t20 = p[3]*t19;
  out[0] = -t9;
  out[1] = t15;
  out[2] = 0.0;
  out[3] = t18;
  out[4] = t20;
  out[5] = 0.0;
}

}  // namespace hybridyn_fourbar
