// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 42 operations after CSE (74 written out without sharing), 36 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void velocity_product(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = qd[0]*qd[0];
  const double t2 = t1*p[1];
  const double t3 = t0*t2;
  const double t4 = p[4]*t3;
  const double t5 = t4*p[2];
  const double t6 = std::cos(q[2]);
  const double t7 = t4*t6;
  const double t8 = t6*t2;
  const double t9 = qd[0] + qd[2];
  const double t10 = p[2]*t9;
  const double t11 = t10*t9;
  const double t12 = 0.5*t11 + t8;
  const double t13 = p[4]*t12;
  const double t14 = t0*t13;
  const double t15 = t7 - t14;
  const double t16 = p[1]*t15;
  const double t17 = t16 + t5*0.5;
  const double t18 = qd[3] + qd[1];
  const double t19 = t18*p[2];
  const double t20 = t19*t18;
  const double t21 = qd[1]*qd[1];
  const double t22 = p[1]*t21;
  const double t23 = std::cos(q[3]);
  const double t24 = t22*t23;
  const double t25 = t20*0.5 + t24;
  const double t26 = p[4]*t25;
  const double t27 = std::sin(q[3]);
  const double t28 = t26*t27;
  const double t29 = t22*t27;
  const double t30 = p[4]*t29;
  const double t31 = t23*t30;
  const double t32 = -t31 + t28;
  const double t33 = t32*p[1];
  const double t34 = p[2]*t30;
  const double t35 = t33 - t34*0.5;
  out[0] = t17;
  out[1] = -t35;
  out[2] = t5*0.5;
  out[3] = t34*0.5;
}

}  // namespace hybridyn_fivebar
