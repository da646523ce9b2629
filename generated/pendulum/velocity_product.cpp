// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 21 operations after CSE (37 written out without sharing), 18 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void velocity_product(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = qd[0]*qd[0];
  const double t2 = t1*p[0];
  const double t3 = t0*t2;
  const double t4 = p[3]*t3;
  const double t5 = p[1]*t4;
  const double t6 = std::cos(q[1]);
  const double t7 = t4*t6;
  const double t8 = qd[0] + qd[1];
  const double t9 = p[1]*t8;
  const double t10 = t8*t9;
  const double t11 = t2*t6;
  const double t12 = t10*0.5 + t11;
  const double t13 = p[3]*t12;
  const double t14 = t0*t13;
  const double t15 = -t14 + t7;
  const double t16 = p[0]*t15;
  const double t17 = t5*0.5 + t16;
  out[0] = t17;
  out[1] = t5*0.5;
}

}  // namespace hybridyn_pendulum
