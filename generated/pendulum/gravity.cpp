// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 21 operations after CSE (32 written out without sharing), 17 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = t0*p[5];
  const double t2 = 0.5*t1 + p[6];
  const double t3 = p[9]*0.5 + t2;
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[4];
  const double t6 = t3*t5;
  const double t7 = std::sin(q[1]);
  const double t8 = t7*p[5];
  const double t9 = std::sin(q[0]);
  const double t10 = p[4]*t9;
  const double t11 = t8*t10;
  const double t12 = -0.5*t11 + t6;
  const double t13 = t7*t10;
  const double t14 = t5*t0;
  const double t15 = t13 - t14;
  const double t16 = t15*p[5];
  out[0] = t12;
  out[1] = -(t16*0.5);
}

}  // namespace hybridyn_pendulum
