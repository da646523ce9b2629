// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 40 operations after CSE (66 written out without sharing), 32 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[4]*p[4];
  const double t2 = t0*3.0 + t1;
  const double t3 = p[6]*t2;
  const double t4 = std::cos(q[5]);
  const double t5 = t4*qd[4];
  const double t6 = std::cos(q[4]);
  const double t7 = std::sin(q[5]);
  const double t8 = t6*t7;
  const double t9 = t8*qd[3];
  const double t10 = t5 + t9;
  const double t11 = t3*t10;
  const double t12 = t11*t10;
  const double t13 = std::sin(q[4]);
  const double t14 = t13*qd[3];
  const double t15 = -qd[5] + t14;
  const double t16 = p[6]*t0;
  const double t17 = t15*t16;
  const double t18 = t17*t15;
  const double t19 = t7*qd[4];
  const double t20 = t4*t6;
  const double t21 = t20*qd[3];
  const double t22 = t19 - t21;
  const double t23 = t22*t3;
  const double t24 = t22*t23;
  const double t25 = 0.5*t18 + 0.083333333333333329*t12 + 0.083333333333333329*t24;
  const double t26 = qd[0]*qd[0];
  const double t27 = qd[1]*qd[1];
  const double t28 = qd[2]*qd[2];
  const double t29 = t26 + t27 + t28;
  const double t30 = p[6]*t29;
  const double t31 = t25*0.5 + t30*0.5;
  out[0] = t31;
}

}  // namespace hybridyn_stewart_distances
