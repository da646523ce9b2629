// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 45 operations after CSE (122 written out without sharing), 45 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = std::cos(q[1]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::cos(q[2]);
  const double t5 = t3*t4;
  const double t6 = t2 + t5;
  const double t7 = p[3]*t6;
  const double t8 = t3*p[1];
  const double t9 = t7 + t8;
  const double t10 = t4*t1;
  const double t11 = t3*t0;
  const double t12 = t10 - t11;
  const double t13 = t12*p[4];
  const double t14 = -t13 + t9;
  const double t15 = p[36]*t14;
  const double t16 = p[9]*t15;
  const double t17 = t12*p[16];
  const double t18 = -t17 + t14;
  const double t19 = p[36]*t18;
  const double t20 = p[8]*t19;
  const double t21 = p[12]*t1;
  const double t22 = t3*p[11];
  const double t23 = t21 + t22;
  const double t24 = p[36]*t23;
  const double t25 = p[6]*t24;
  const double t26 = t12*p[14];
  const double t27 = t26 + t8;
  const double t28 = p[36]*t27;
  const double t29 = t28*p[7];
  const double t30 = t25 + t29;
  const double t31 = t20 + t30;
  const double t32 = t16 + t31;
  const double t33 = std::cos(q[3]);
  const double t34 = t33*t6;
  const double t35 = std::sin(q[4]);
  const double t36 = t34*t35;
  const double t37 = std::cos(q[4]);
  const double t38 = t37*t12;
  const double t39 = t36 - t38;
  const double t40 = p[17]*t39;
  const double t41 = t14 + t40;
  const double t42 = p[36]*t41;
  const double t43 = t42*p[10];
  const double t44 = t32 + t43;
  out[0] = -t44;
}

}  // namespace hybridyn_puma560
