// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// spring_energy: Potential energy of the springs, sum 1/2 k (l - l0)^2, J. out[0]. Reads q only (qd may be null).
// 28 operations after CSE (34 written out without sharing), 25 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void spring_energy(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::cos(q[0]);
  const double t5 = t3*t4;
  const double t6 = t2 + t5;
  const double t7 = p[2]*t6;
  const double t8 = p[1]*t1;
  const double t9 = t7*0.5 + t8;
  const double t10 = -p[9] + t9;
  const double t11 = t10*t10;
  const double t12 = t3*t1;
  const double t13 = t4*t0;
  const double t14 = -t13 + t12;
  const double t15 = p[2]*t14;
  const double t16 = t4*p[1];
  const double t17 = 0.5*t15 - t16;
  const double t18 = p[8] + t17;
  const double t19 = t18*t18;
  const double t20 = t11 + t19;
  const double t21 = std::sqrt(t20);
  const double t22 = p[11] - t21;
  const double t23 = t22*t22;
  const double t24 = t23*p[10];
  out[0] = t24*0.5;
}

}  // namespace hybridyn_fourbar_spring
