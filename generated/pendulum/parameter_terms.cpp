// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 7 operations after CSE (7 written out without sharing), 7 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[3]*p[1];
  const double t1 = p[3]*p[0];
  const double t2 = p[1]*p[1];
  const double t3 = p[3]*t2;
  const double t4 = p[0]*p[0];
  const double t5 = p[2]*t4;
  const double t6 = p[2]*p[0];
  out[0] = t0;
  out[1] = t1;
  out[2] = t3;
  out[3] = t5;
  out[4] = t6;
}

}  // namespace hybridyn_pendulum
