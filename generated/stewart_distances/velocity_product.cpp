// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 57 operations after CSE (345 written out without sharing), 48 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void velocity_product(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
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
  const double t8 = t3*t5;
  const double t9 = t1*qd[4];
  const double t10 = t8 + t9;
  const double t11 = p[32]*t10;
  const double t12 = t7*t11;
  const double t13 = t7*p[32];
  const double t14 = t13*t10;
  const double t15 = 0.083333333333333329*t12 - 0.083333333333333329*t14;
  const double t16 = t3*qd[4];
  const double t17 = t16*p[33];
  const double t18 = 0.5*t17 + t15;
  const double t19 = t0*t18;
  const double t20 = t0*qd[3];
  const double t21 = t20*qd[4];
  const double t22 = t1*t21;
  const double t23 = qd[5]*t10;
  const double t24 = t22 + t23;
  const double t25 = p[32]*t24;
  const double t26 = -qd[5] + t20;
  const double t27 = t26*p[33];
  const double t28 = t27*t10;
  const double t29 = t11*t26;
  const double t30 = -0.083333333333333329*t29 + t28*0.5;
  const double t31 = 0.083333333333333329*t25 - t30;
  const double t32 = t1*t31;
  const double t33 = t7*t27;
  const double t34 = t13*t26;
  const double t35 = t33*0.5 - 0.083333333333333329*t34;
  const double t36 = t21*t5;
  const double t37 = t7*qd[5];
  const double t38 = t36 - t37;
  const double t39 = t38*p[32];
  const double t40 = t35 + 0.083333333333333329*t39;
  const double t41 = t5*t40;
  const double t42 = t32 + t41;
  const double t43 = t2*t42;
  const double t44 = t19 - t43;
  const double t45 = t1*t40;
  const double t46 = t31*t5;
  const double t47 = t45 - t46;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t44;
  out[4] = -t47;
  out[5] = -t18;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
