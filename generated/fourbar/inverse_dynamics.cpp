// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics: Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// 58 operations after CSE (128 written out without sharing), 48 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void inverse_dynamics(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[12]*qdd[0];
  const double t1 = p[1]*qdd[0];
  const double t2 = std::cos(q[0]);
  const double t3 = t2*p[7];
  const double t4 = t1*0.5 + t3;
  const double t5 = p[4]*t4;
  const double t6 = t5*p[1];
  const double t7 = 0.083333333333333329*t0 + t6*0.5;
  const double t8 = qdd[1] + qdd[0];
  const double t9 = t8*p[11];
  const double t10 = t8*p[2];
  const double t11 = std::sin(q[1]);
  const double t12 = qd[0]*qd[0];
  const double t13 = t12*p[1];
  const double t14 = std::sin(q[0]);
  const double t15 = p[7]*t14;
  const double t16 = -t15 + t13;
  const double t17 = t11*t16;
  const double t18 = t1 + t3;
  const double t19 = std::cos(q[1]);
  const double t20 = t18*t19;
  const double t21 = t17 + t20;
  const double t22 = t10*0.5 + t21;
  const double t23 = p[5]*t22;
  const double t24 = p[2]*t23;
  const double t25 = t9*0.083333333333333329 + 0.5*t24;
  const double t26 = qd[0] + qd[1];
  const double t27 = p[2]*t26;
  const double t28 = t26*t27;
  const double t29 = t11*t18;
  const double t30 = t16*t19;
  const double t31 = t29 - t30;
  const double t32 = t28*0.5 - t31;
  const double t33 = p[5]*t32;
  const double t34 = t11*t33;
  const double t35 = t23*t19;
  const double t36 = -t35 + t34;
  const double t37 = p[1]*t36;
  const double t38 = -t37 + t25;
  const double t39 = t7 + t38;
  const double t40 = p[3]*qdd[2];
  const double t41 = std::cos(q[2]);
  const double t42 = t41*p[7];
  const double t43 = t40*0.5 + t42;
  const double t44 = p[6]*t43;
  const double t45 = p[3]*t44;
  const double t46 = qdd[2]*p[13];
  const double t47 = 0.083333333333333329*t46 + t45*0.5;
  out[0] = t39;
  out[1] = t25;
  out[2] = t47;
}

}  // namespace hybridyn_fourbar
