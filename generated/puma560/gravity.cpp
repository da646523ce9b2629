// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 56 operations after CSE (149 written out without sharing), 56 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[11]*p[6];
  const double t1 = p[10] + p[9];
  const double t2 = t1 + p[8];
  const double t3 = p[7] + t2;
  const double t4 = p[1]*t3;
  const double t5 = std::sin(q[2]);
  const double t6 = p[14]*p[7];
  const double t7 = p[4]*t2;
  const double t8 = std::cos(q[4]);
  const double t9 = p[10]*p[17];
  const double t10 = t8*t9;
  const double t11 = p[16]*p[8];
  const double t12 = t10 + t11;
  const double t13 = t7 + t12;
  const double t14 = t6 - t13;
  const double t15 = t5*t14;
  const double t16 = std::cos(q[2]);
  const double t17 = std::sin(q[4]);
  const double t18 = t17*t9;
  const double t19 = std::cos(q[3]);
  const double t20 = t18*t19;
  const double t21 = p[3]*t2;
  const double t22 = t20 + t21;
  const double t23 = t16*t22;
  const double t24 = -t23 + t15;
  const double t25 = -t24 + t4;
  const double t26 = t0 + t25;
  const double t27 = std::cos(q[1]);
  const double t28 = p[36]*t27;
  const double t29 = t26*t28;
  const double t30 = p[12]*p[6];
  const double t31 = t5*t22;
  const double t32 = t16*t14;
  const double t33 = t31 + t32;
  const double t34 = t30 + t33;
  const double t35 = std::sin(q[1]);
  const double t36 = t35*p[36];
  const double t37 = t34*t36;
  const double t38 = t29 - t37;
  const double t39 = t16*t28;
  const double t40 = t5*t36;
  const double t41 = t39 - t40;
  const double t42 = t41*t22;
  const double t43 = t5*t28;
  const double t44 = t16*t36;
  const double t45 = t43 + t44;
  const double t46 = t45*t14;
  const double t47 = -t46 + t42;
  const double t48 = std::sin(q[3]);
  const double t49 = t45*t48;
  const double t50 = t18*t49;
  const double t51 = t41*t17;
  const double t52 = t19*t45;
  const double t53 = t8*t52;
  const double t54 = t51 + t53;
  const double t55 = t54*t9;
  out[0] = 0.0;
  out[1] = -t38;
  out[2] = -t47;
  out[3] = t50;
  out[4] = -t55;
  out[5] = 0.0;
}

}  // namespace hybridyn_puma560
