// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 35 operations after CSE (45 written out without sharing), 26 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = p[1]*qd[0];
  const double t2 = t0*t1;
  const double t3 = t2*t2;
  const double t4 = std::cos(q[1]);
  const double t5 = t1*t4;
  const double t6 = qd[0] + qd[1];
  const double t7 = p[2]*t6;
  const double t8 = t5 + t7*0.5;
  const double t9 = t8*t8;
  const double t10 = t3 + t9;
  const double t11 = t10*p[5];
  const double t12 = p[21]*t6;
  const double t13 = t12*t6;
  const double t14 = p[22]*qd[0];
  const double t15 = t14*qd[0];
  const double t16 = t1*t1;
  const double t17 = t16*p[4];
  const double t18 = 0.041666666666666664*t15 + 0.125*t17;
  const double t19 = 0.041666666666666664*t13 + t18 + 0.5*t11;
  const double t20 = qd[2]*p[23];
  const double t21 = t20*qd[2];
  const double t22 = p[3]*qd[2];
  const double t23 = t22*t22;
  const double t24 = p[6]*t23;
  const double t25 = t19 + 0.125*t24 + t21*0.041666666666666664;
  out[0] = t25;
}

}  // namespace hybridyn_fourbar_spring
