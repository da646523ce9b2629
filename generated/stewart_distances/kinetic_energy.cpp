// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 53 operations after CSE (116 written out without sharing), 46 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[5]);
  const double t1 = std::sin(q[3]);
  const double t2 = qd[2]*t1;
  const double t3 = std::cos(q[3]);
  const double t4 = qd[0]*t3;
  const double t5 = t2 - t4;
  const double t6 = t0*t5;
  const double t7 = qd[2]*t3;
  const double t8 = qd[0]*t1;
  const double t9 = t7 + t8;
  const double t10 = std::sin(q[4]);
  const double t11 = t9*t10;
  const double t12 = std::cos(q[4]);
  const double t13 = t12*qd[1];
  const double t14 = t11 + t13;
  const double t15 = std::sin(q[5]);
  const double t16 = t14*t15;
  const double t17 = t6 - t16;
  const double t18 = t17*t17;
  const double t19 = t12*t9;
  const double t20 = t10*qd[1];
  const double t21 = t19 - t20;
  const double t22 = t21*t21;
  const double t23 = t0*t14;
  const double t24 = t15*t5;
  const double t25 = t23 + t24;
  const double t26 = t25*t25;
  const double t27 = t18 + t22 + t26;
  const double t28 = p[6]*t27;
  const double t29 = t12*qd[3];
  const double t30 = t29*t15;
  const double t31 = t0*qd[4];
  const double t32 = t30 + t31;
  const double t33 = p[32]*t32;
  const double t34 = t33*t32;
  const double t35 = t0*t29;
  const double t36 = t15*qd[4];
  const double t37 = t35 - t36;
  const double t38 = t37*p[32];
  const double t39 = t38*t37;
  const double t40 = t10*qd[3];
  const double t41 = -qd[5] + t40;
  const double t42 = t41*p[33];
  const double t43 = t42*t41;
  const double t44 = 0.5*t43 + t34*0.083333333333333329 + 0.083333333333333329*t39;
  const double t45 = t28*0.5 + t44*0.5;
  out[0] = t45;
}

}  // namespace hybridyn_stewart_distances
