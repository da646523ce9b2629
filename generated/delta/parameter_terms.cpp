// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 22 operations after CSE (26 written out without sharing), 16 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[0]*1.7320508075688772;
  const double t1 = p[1]*1.7320508075688772;
  const double t2 = p[3]*p[3];
  const double t3 = 1.0/p[3];
  const double t4 = 1.7320508075688772*t0;
  const double t5 = p[2]*p[2];
  const double t6 = t5*p[4];
  const double t7 = p[5]*0.33333333333333331 + p[6];
  const double t8 = p[5]*0.33333333333333331 + t7;
  const double t9 = p[5]*0.33333333333333331 + t8;
  const double t10 = p[4]*p[2];
  const double t11 = p[5]*p[7];
  const double t12 = p[6]*p[7];
  const double t13 = t12 + t11*0.5;
  const double t14 = t13 + t11*0.5;
  const double t15 = t14 + t11*0.5;
  out[0] = t0;
  out[1] = t1;
  out[2] = t2;
  out[3] = t3;
  out[4] = t4;
  out[5] = t6;
  out[6] = t9;
  out[7] = t10;
  out[8] = t15;
  out[9] = t11;
}

}  // namespace hybridyn_delta
