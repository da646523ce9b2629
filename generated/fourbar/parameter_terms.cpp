// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 10 operations after CSE (10 written out without sharing), 10 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[5]*p[2];
  const double t1 = p[5]*p[1];
  const double t2 = p[2]*p[2];
  const double t3 = t2*p[5];
  const double t4 = p[1]*p[1];
  const double t5 = p[4]*t4;
  const double t6 = p[3]*p[3];
  const double t7 = p[6]*t6;
  const double t8 = p[4]*p[1];
  const double t9 = p[3]*p[6];
  out[0] = t0;
  out[1] = t1;
  out[2] = t3;
  out[3] = t5;
  out[4] = t7;
  out[5] = t8;
  out[6] = t9;
}

}  // namespace hybridyn_fourbar
