// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 37 operations after CSE (185 written out without sharing), 37 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[5]);
  const double t1 = std::cos(q[3]);
  const double t2 = p[7]*t1;
  const double t3 = std::sin(q[4]);
  const double t4 = t2*t3;
  const double t5 = std::sin(q[5]);
  const double t6 = t4*t5;
  const double t7 = std::sin(q[3]);
  const double t8 = p[7]*t7;
  const double t9 = t0*t8;
  const double t10 = t6 - t9;
  const double t11 = t10*p[6];
  const double t12 = t0*t11;
  const double t13 = t0*t4;
  const double t14 = t8*t5;
  const double t15 = t13 + t14;
  const double t16 = p[6]*t15;
  const double t17 = t16*t5;
  const double t18 = -t17 + t12;
  const double t19 = t18*t1;
  const double t20 = t11*t5;
  const double t21 = t0*t16;
  const double t22 = t20 + t21;
  const double t23 = t3*t22;
  const double t24 = std::cos(q[4]);
  const double t25 = t24*t2;
  const double t26 = p[6]*t25;
  const double t27 = t24*t26;
  const double t28 = t23 + t27;
  const double t29 = t28*t7;
  const double t30 = t19 + t29;
  const double t31 = t3*t26;
  const double t32 = t24*t22;
  const double t33 = t31 - t32;
  const double t34 = t28*t1;
  const double t35 = t18*t7;
  const double t36 = t34 - t35;
  out[0] = t30;
  out[1] = -t33;
  out[2] = t36;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
