// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 23 operations after CSE (26 written out without sharing), 20 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = p[1]*t0;
  const double t2 = t1*p[7];
  const double t3 = t2*p[4];
  const double t4 = std::cos(q[1]);
  const double t5 = t4*t0;
  const double t6 = std::sin(q[1]);
  const double t7 = std::cos(q[0]);
  const double t8 = t6*t7;
  const double t9 = t5 + t8;
  const double t10 = p[2]*t9;
  const double t11 = t10*0.5 + t1;
  const double t12 = t11*p[7];
  const double t13 = p[5]*t12;
  const double t14 = t3*0.5 + t13;
  const double t15 = std::sin(q[2]);
  const double t16 = p[3]*t15;
  const double t17 = p[7]*t16;
  const double t18 = t17*p[6];
  const double t19 = t14 + 0.5*t18;
  out[0] = t19;
}

}  // namespace hybridyn_fourbar_spring
