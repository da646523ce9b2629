// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 35 operations after CSE (41 written out without sharing), 31 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = t0*p[1];
  const double t2 = p[5]*t1;
  const double t3 = p[3]*t2;
  const double t4 = std::sin(q[0]);
  const double t5 = p[1]*t4;
  const double t6 = t5*p[5];
  const double t7 = p[3]*t6;
  const double t8 = std::cos(q[0]);
  const double t9 = std::sin(q[2]);
  const double t10 = t8*t9;
  const double t11 = std::cos(q[2]);
  const double t12 = t11*t4;
  const double t13 = t10 + t12;
  const double t14 = p[2]*t13;
  const double t15 = t5 + t14*0.5;
  const double t16 = p[5]*t15;
  const double t17 = p[4]*t16;
  const double t18 = t7*0.5 + t17;
  const double t19 = t3*0.5 + t18;
  const double t20 = std::cos(q[3]);
  const double t21 = t0*t20;
  const double t22 = std::sin(q[3]);
  const double t23 = std::cos(q[1]);
  const double t24 = t22*t23;
  const double t25 = t21 + t24;
  const double t26 = p[2]*t25;
  const double t27 = t26*0.5 + t1;
  const double t28 = p[5]*t27;
  const double t29 = t28*p[4];
  const double t30 = t19 + t29;
  out[0] = t30;
}

}  // namespace hybridyn_fivebar
