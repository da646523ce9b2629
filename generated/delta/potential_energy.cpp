// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 38 operations after CSE (50 written out without sharing), 32 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[2]);
  const double t1 = p[2]*t0;
  const double t2 = p[7]*t1;
  const double t3 = p[4]*t2;
  const double t4 = std::sin(q[1]);
  const double t5 = t4*p[2];
  const double t6 = t5 + q[5];
  const double t7 = t5 - 0.5*t6;
  const double t8 = p[7]*t7;
  const double t9 = p[5]*t8;
  const double t10 = std::sin(q[0]);
  const double t11 = p[2]*t10;
  const double t12 = t11 + q[5];
  const double t13 = -0.5*t12 + t11;
  const double t14 = t13*p[7];
  const double t15 = p[5]*t14;
  const double t16 = p[7]*t11;
  const double t17 = t16*p[4];
  const double t18 = t15 + t17*0.5;
  const double t19 = t5*p[7];
  const double t20 = p[4]*t19;
  const double t21 = t18 + 0.5*t20;
  const double t22 = t9 + t21;
  const double t23 = t3*0.5 + t22;
  const double t24 = t1 + q[5];
  const double t25 = -t1 + t24*0.5;
  const double t26 = t25*p[7];
  const double t27 = p[5]*t26;
  const double t28 = -t27 + t23;
  const double t29 = p[7]*q[5];
  const double t30 = p[6]*t29;
  const double t31 = -t30 + t28;
  out[0] = -t31;
}

}  // namespace hybridyn_delta
