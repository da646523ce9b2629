// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// damping_power: Power dissipated by the springs' dampers, sum c ldot^2 >= 0, W. out[0]. Reads q, qd.
// 59 operations after CSE (115 written out without sharing), 52 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void damping_power(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = std::cos(q[1]);
  const double t2 = qd[1]*t1;
  const double t3 = t0*t2;
  const double t4 = std::sin(q[1]);
  const double t5 = std::sin(q[0]);
  const double t6 = qd[0]*t5;
  const double t7 = t4*t6;
  const double t8 = -t7 + t3;
  const double t9 = t0*qd[0];
  const double t10 = t9*t1;
  const double t11 = t4*qd[1];
  const double t12 = t5*t11;
  const double t13 = -t12 + t10;
  const double t14 = t8 + t13;
  const double t15 = p[2]*t14;
  const double t16 = p[1]*t9;
  const double t17 = 0.5*t15 + t16;
  const double t18 = t1*t5;
  const double t19 = t4*t0;
  const double t20 = t18 + t19;
  const double t21 = p[2]*t20;
  const double t22 = p[1]*t5;
  const double t23 = t21*0.5 + t22;
  const double t24 = -p[9] + t23;
  const double t25 = t17*t24;
  const double t26 = t4*t5;
  const double t27 = t0*t1;
  const double t28 = -t27 + t26;
  const double t29 = p[2]*t28;
  const double t30 = t0*p[1];
  const double t31 = 0.5*t29 - t30;
  const double t32 = p[8] + t31;
  const double t33 = t6*p[1];
  const double t34 = t5*t2;
  const double t35 = t4*t9;
  const double t36 = t34 + t35;
  const double t37 = t0*t11;
  const double t38 = t6*t1;
  const double t39 = t37 + t38;
  const double t40 = t36 + t39;
  const double t41 = t40*p[2];
  const double t42 = t33 + 0.5*t41;
  const double t43 = t32*t42;
  const double t44 = t25*2.0 + 2.0*t43;
  const double t45 = t24*t24;
  const double t46 = t32*t32;
  const double t47 = t45 + t46;
  const double t48 = 1.0/std::sqrt(t47);
  const double t49 = t44*t48;
  const double t50 = t49*t49;
  const double t51 = p[12]*t50;
  out[0] = t51*0.25;
}

}  // namespace hybridyn_fourbar_spring
