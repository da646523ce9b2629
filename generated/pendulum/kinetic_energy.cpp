// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 26 operations after CSE (34 written out without sharing), 20 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = p[0]*qd[0];
  const double t2 = t0*t1;
  const double t3 = t2*t2;
  const double t4 = qd[0] + qd[1];
  const double t5 = p[1]*t4;
  const double t6 = std::cos(q[1]);
  const double t7 = t6*t1;
  const double t8 = 0.5*t5 + t7;
  const double t9 = t8*t8;
  const double t10 = t3 + t9;
  const double t11 = p[3]*t10;
  const double t12 = p[8]*qd[0];
  const double t13 = qd[0]*t12;
  const double t14 = t1*t1;
  const double t15 = t14*p[2];
  const double t16 = 0.125*t15 + 0.041666666666666664*t13;
  const double t17 = t4*p[7];
  const double t18 = t17*t4;
  const double t19 = t16 + t11*0.5 + 0.041666666666666664*t18;
  out[0] = t19;
}

}  // namespace hybridyn_pendulum
