// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 45 operations after CSE (149 written out without sharing), 45 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = std::cos(q[4]);
  const double t2 = t1*p[37];
  const double t3 = t2 + p[42];
  const double t4 = p[43] + t3;
  const double t5 = p[44] - t4;
  const double t6 = t0*t5;
  const double t7 = std::cos(q[2]);
  const double t8 = std::sin(q[4]);
  const double t9 = t8*p[37];
  const double t10 = std::cos(q[3]);
  const double t11 = t9*t10;
  const double t12 = t11 + p[45];
  const double t13 = t7*t12;
  const double t14 = -t13 + t6;
  const double t15 = -t14 + p[46];
  const double t16 = p[59] + t15;
  const double t17 = std::cos(q[1]);
  const double t18 = p[36]*t17;
  const double t19 = t16*t18;
  const double t20 = t0*t12;
  const double t21 = t7*t5;
  const double t22 = t20 + t21;
  const double t23 = p[60] + t22;
  const double t24 = std::sin(q[1]);
  const double t25 = t24*p[36];
  const double t26 = t23*t25;
  const double t27 = t19 - t26;
  const double t28 = t7*t18;
  const double t29 = t0*t25;
  const double t30 = t28 - t29;
  const double t31 = t30*t12;
  const double t32 = t0*t18;
  const double t33 = t7*t25;
  const double t34 = t32 + t33;
  const double t35 = t34*t5;
  const double t36 = -t35 + t31;
  const double t37 = std::sin(q[3]);
  const double t38 = t34*t37;
  const double t39 = t9*t38;
  const double t40 = t30*t8;
  const double t41 = t10*t34;
  const double t42 = t1*t41;
  const double t43 = t40 + t42;
  const double t44 = t43*p[37];
  out[0] = 0.0;
  out[1] = -t27;
  out[2] = -t36;
  out[3] = t39;
  out[4] = -t44;
  out[5] = 0.0;
}

}  // namespace hybridyn_puma560
