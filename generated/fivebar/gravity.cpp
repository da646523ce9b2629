// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 52 operations after CSE (114 written out without sharing), 46 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[5];
  const double t2 = p[3]*t1;
  const double t3 = t2*p[1];
  const double t4 = std::cos(q[2]);
  const double t5 = t4*t1;
  const double t6 = std::sin(q[2]);
  const double t7 = std::sin(q[0]);
  const double t8 = p[5]*t7;
  const double t9 = t6*t8;
  const double t10 = t5 - t9;
  const double t11 = p[4]*t10;
  const double t12 = t4*t11;
  const double t13 = t6*t1;
  const double t14 = t4*t8;
  const double t15 = t13 + t14;
  const double t16 = t15*p[4];
  const double t17 = t6*t16;
  const double t18 = t12 + t17;
  const double t19 = p[1]*t18;
  const double t20 = p[2]*t11;
  const double t21 = t19 + t20*0.5;
  const double t22 = 0.5*t3 + t21;
  const double t23 = std::cos(q[1]);
  const double t24 = p[5]*t23;
  const double t25 = std::cos(q[3]);
  const double t26 = t24*t25;
  const double t27 = std::sin(q[1]);
  const double t28 = t27*p[5];
  const double t29 = std::sin(q[3]);
  const double t30 = t28*t29;
  const double t31 = t26 - t30;
  const double t32 = t31*p[4];
  const double t33 = p[2]*t32;
  const double t34 = t32*t25;
  const double t35 = t28*t25;
  const double t36 = t24*t29;
  const double t37 = t35 + t36;
  const double t38 = p[4]*t37;
  const double t39 = t38*t29;
  const double t40 = t34 + t39;
  const double t41 = p[1]*t40;
  const double t42 = t41 + t33*0.5;
  const double t43 = p[3]*t24;
  const double t44 = p[1]*t43;
  const double t45 = t42 + 0.5*t44;
  out[0] = t22;
  out[1] = t45;
  out[2] = t20*0.5;
  out[3] = t33*0.5;
}

}  // namespace hybridyn_fivebar
