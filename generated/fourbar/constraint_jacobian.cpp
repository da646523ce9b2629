// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_jacobian: Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// 20 operations after CSE (42 written out without sharing), 20 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void constraint_jacobian(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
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
  const double t9 = t7 + t8;
  const double t10 = std::sin(q[2]);
  const double t11 = p[3]*t10;
  const double t12 = t3*t1;
  const double t13 = t4*t0;
  const double t14 = -t13 + t12;
  const double t15 = p[2]*t14;
  const double t16 = t4*p[1];
  const double t17 = t15 - t16;
  const double t18 = std::cos(q[2]);
  const double t19 = t18*p[3];
  out[0] = t9;
  out[1] = t7;
  out[2] = -t11;
  out[3] = t17;
  out[4] = t15;
  out[5] = t19;
}

}  // namespace hybridyn_fourbar
