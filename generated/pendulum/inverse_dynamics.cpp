// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics: Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// 47 operations after CSE (115 written out without sharing), 40 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void inverse_dynamics(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = qdd[0]*p[8];
  const double t1 = p[0]*qdd[0];
  const double t2 = std::cos(q[0]);
  const double t3 = t2*p[4];
  const double t4 = t1*0.5 + t3;
  const double t5 = p[2]*t4;
  const double t6 = p[0]*t5;
  const double t7 = t0*0.083333333333333329 + 0.5*t6;
  const double t8 = qdd[1] + qdd[0];
  const double t9 = t8*p[7];
  const double t10 = std::sin(q[1]);
  const double t11 = qd[0]*qd[0];
  const double t12 = t11*p[0];
  const double t13 = std::sin(q[0]);
  const double t14 = p[4]*t13;
  const double t15 = -t14 + t12;
  const double t16 = t10*t15;
  const double t17 = t1 + t3;
  const double t18 = std::cos(q[1]);
  const double t19 = t17*t18;
  const double t20 = t16 + t19;
  const double t21 = t8*p[1];
  const double t22 = 0.5*t21 + t20;
  const double t23 = t22*p[3];
  const double t24 = p[1]*t23;
  const double t25 = 0.5*t24 + 0.083333333333333329*t9;
  const double t26 = t23*t18;
  const double t27 = t10*t17;
  const double t28 = t18*t15;
  const double t29 = t27 - t28;
  const double t30 = qd[0] + qd[1];
  const double t31 = p[1]*t30;
  const double t32 = t30*t31;
  const double t33 = t29 - t32*0.5;
  const double t34 = p[3]*t33;
  const double t35 = t10*t34;
  const double t36 = t26 + t35;
  const double t37 = p[0]*t36;
  const double t38 = t25 + t37;
  const double t39 = t7 + t38;
  out[0] = t39;
  out[1] = t25;
}

}  // namespace hybridyn_pendulum
