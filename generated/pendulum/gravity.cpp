// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 26 operations after CSE (57 written out without sharing), 23 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = p[4]*t1;
  const double t3 = t0*t2;
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[4];
  const double t6 = std::cos(q[1]);
  const double t7 = t5*t6;
  const double t8 = t3 - t7;
  const double t9 = p[3]*t8;
  const double t10 = p[1]*t9;
  const double t11 = t9*t6;
  const double t12 = t6*t2;
  const double t13 = t0*t5;
  const double t14 = t12 + t13;
  const double t15 = p[3]*t14;
  const double t16 = t0*t15;
  const double t17 = -t16 + t11;
  const double t18 = t17*p[0];
  const double t19 = t10*0.5 + t18;
  const double t20 = p[2]*t5;
  const double t21 = t20*p[0];
  const double t22 = -t21*0.5 + t19;
  out[0] = -t22;
  out[1] = -(t10*0.5);
}

}  // namespace hybridyn_pendulum
