// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// points: Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// 16 operations after CSE (22 written out without sharing), 16 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void points(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[0];
  const double t2 = std::sin(q[1]);
  const double t3 = std::sin(q[0]);
  const double t4 = t2*t3;
  const double t5 = std::cos(q[1]);
  const double t6 = t0*t5;
  const double t7 = -t6 + t4;
  const double t8 = p[1]*t7;
  const double t9 = t1 - t8;
  const double t10 = p[0]*t3;
  const double t11 = t5*t3;
  const double t12 = t2*t0;
  const double t13 = t11 + t12;
  const double t14 = p[1]*t13;
  const double t15 = t10 + t14;
  out[0] = t9;
  out[1] = t15;
  out[2] = 0.0;
}

}  // namespace hybridyn_pendulum
