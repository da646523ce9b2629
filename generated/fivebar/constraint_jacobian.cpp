// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_jacobian: Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// 32 operations after CSE (76 written out without sharing), 32 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void constraint_jacobian(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = p[1]*t0;
  const double t2 = std::cos(q[0]);
  const double t3 = std::sin(q[2]);
  const double t4 = t2*t3;
  const double t5 = std::cos(q[2]);
  const double t6 = t5*t0;
  const double t7 = t4 + t6;
  const double t8 = p[2]*t7;
  const double t9 = t1 + t8;
  const double t10 = std::sin(q[1]);
  const double t11 = std::cos(q[3]);
  const double t12 = t10*t11;
  const double t13 = std::sin(q[3]);
  const double t14 = std::cos(q[1]);
  const double t15 = t13*t14;
  const double t16 = t12 + t15;
  const double t17 = p[2]*t16;
  const double t18 = t10*p[1];
  const double t19 = t17 + t18;
  const double t20 = t3*t0;
  const double t21 = t2*t5;
  const double t22 = -t21 + t20;
  const double t23 = p[2]*t22;
  const double t24 = t2*p[1];
  const double t25 = t23 - t24;
  const double t26 = p[1]*t14;
  const double t27 = t11*t14;
  const double t28 = t10*t13;
  const double t29 = t27 - t28;
  const double t30 = p[2]*t29;
  const double t31 = t26 + t30;
  out[0] = t9;
  out[1] = -t19;
  out[2] = t8;
  out[3] = -t17;
  out[4] = t25;
  out[5] = t31;
  out[6] = t23;
  out[7] = t30;
}

}  // namespace hybridyn_fivebar
