// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 24 operations after CSE (32 written out without sharing), 20 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = p[3]*p[1];
  const double t2 = t0*t1;
  const double t3 = p[3]*p[0];
  const double t4 = 0.5*t2 + t3;
  const double t5 = p[2]*p[0];
  const double t6 = t5*0.5 + t4;
  const double t7 = std::cos(q[0]);
  const double t8 = t7*p[4];
  const double t9 = t6*t8;
  const double t10 = std::sin(q[1]);
  const double t11 = t10*t1;
  const double t12 = std::sin(q[0]);
  const double t13 = p[4]*t12;
  const double t14 = t11*t13;
  const double t15 = -0.5*t14 + t9;
  const double t16 = t10*t13;
  const double t17 = t8*t0;
  const double t18 = t16 - t17;
  const double t19 = t18*t1;
  out[0] = t15;
  out[1] = -(t19*0.5);
}

}  // namespace hybridyn_pendulum
