// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 72 operations after CSE (347 written out without sharing), 58 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[4]);
  const double t1 = p[1]*p[1];
  const double t2 = p[4]*p[4];
  const double t3 = t1*3.0 + t2;
  const double t4 = p[6]*t3;
  const double t5 = std::cos(q[5]);
  const double t6 = t5*qd[4];
  const double t7 = std::cos(q[4]);
  const double t8 = std::sin(q[5]);
  const double t9 = t7*t8;
  const double t10 = t9*qd[3];
  const double t11 = t6 + t10;
  const double t12 = t4*t11;
  const double t13 = t8*qd[4];
  const double t14 = t5*t7;
  const double t15 = t14*qd[3];
  const double t16 = t13 - t15;
  const double t17 = t12*t16;
  const double t18 = t7*qd[4];
  const double t19 = t18*qd[3];
  const double t20 = p[6]*t1;
  const double t21 = t19*t20;
  const double t22 = t16*t4;
  const double t23 = t11*t22;
  const double t24 = -0.083333333333333329*t23 + t17*0.083333333333333329 - t21*0.5;
  const double t25 = t0*t24;
  const double t26 = t8*qd[5];
  const double t27 = t7*t26;
  const double t28 = t0*qd[4];
  const double t29 = t5*t28;
  const double t30 = t27 + t29;
  const double t31 = t30*qd[3];
  const double t32 = t5*qd[5];
  const double t33 = qd[4]*t32;
  const double t34 = t31 + t33;
  const double t35 = t4*t34;
  const double t36 = t0*qd[3];
  const double t37 = -qd[5] + t36;
  const double t38 = t37*t20;
  const double t39 = t38*t11;
  const double t40 = t37*t12;
  const double t41 = 0.083333333333333329*t40 - t39*0.5 + t35*0.083333333333333329;
  const double t42 = t41*t14;
  const double t43 = t37*t22;
  const double t44 = t38*t16;
  const double t45 = t7*t32;
  const double t46 = t28*t8;
  const double t47 = t45 - t46;
  const double t48 = t47*qd[3];
  const double t49 = t26*qd[4];
  const double t50 = t48 - t49;
  const double t51 = t4*t50;
  const double t52 = -0.083333333333333329*t51 + t43*0.083333333333333329 - t44*0.5;
  const double t53 = t9*t52;
  const double t54 = t25 + t42 + t53;
  const double t55 = t41*t8;
  const double t56 = t5*t52;
  const double t57 = -t56 + t55;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = -t54;
  out[4] = t57;
  out[5] = t24;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
