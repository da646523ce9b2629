// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 63 operations after CSE (345 written out without sharing), 53 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[4]);
  const double t1 = std::cos(q[5]);
  const double t2 = std::cos(q[4]);
  const double t3 = t2*qd[3];
  const double t4 = t1*t3;
  const double t5 = std::sin(q[5]);
  const double t6 = t5*qd[4];
  const double t7 = t4 - t6;
  const double t8 = p[1]*p[1];
  const double t9 = p[4]*p[4];
  const double t10 = t8*3.0 + t9;
  const double t11 = p[6]*t10;
  const double t12 = t3*t5;
  const double t13 = t1*qd[4];
  const double t14 = t12 + t13;
  const double t15 = t11*t14;
  const double t16 = t7*t15;
  const double t17 = t7*t11;
  const double t18 = t17*t14;
  const double t19 = 0.083333333333333329*t16 - 0.083333333333333329*t18;
  const double t20 = t3*qd[4];
  const double t21 = p[6]*t8;
  const double t22 = t20*t21;
  const double t23 = 0.5*t22 + t19;
  const double t24 = t0*t23;
  const double t25 = t0*qd[3];
  const double t26 = t25*qd[4];
  const double t27 = t1*t26;
  const double t28 = qd[5]*t14;
  const double t29 = t27 + t28;
  const double t30 = t11*t29;
  const double t31 = -qd[5] + t25;
  const double t32 = t31*t21;
  const double t33 = t32*t14;
  const double t34 = t15*t31;
  const double t35 = -0.083333333333333329*t34 + t33*0.5;
  const double t36 = 0.083333333333333329*t30 - t35;
  const double t37 = t1*t36;
  const double t38 = t7*t32;
  const double t39 = t17*t31;
  const double t40 = t38*0.5 - 0.083333333333333329*t39;
  const double t41 = t26*t5;
  const double t42 = t7*qd[5];
  const double t43 = t41 - t42;
  const double t44 = t43*t11;
  const double t45 = t40 + 0.083333333333333329*t44;
  const double t46 = t5*t45;
  const double t47 = t37 + t46;
  const double t48 = t2*t47;
  const double t49 = t24 - t48;
  const double t50 = t1*t45;
  const double t51 = t36*t5;
  const double t52 = t50 - t51;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t49;
  out[4] = -t52;
  out[5] = -t23;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
