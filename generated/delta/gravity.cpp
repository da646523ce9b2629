// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 38 operations after CSE (43 written out without sharing), 29 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[7];
  const double t2 = p[4]*t1;
  const double t3 = t2*p[2];
  const double t4 = t0*p[2];
  const double t5 = p[7]*t4;
  const double t6 = p[5]*t5;
  const double t7 = t6*0.5 + t3*0.5;
  const double t8 = std::cos(q[1]);
  const double t9 = p[2]*t8;
  const double t10 = t9*p[7];
  const double t11 = t10*p[5];
  const double t12 = p[7]*t8;
  const double t13 = t12*p[4];
  const double t14 = p[2]*t13;
  const double t15 = t11*0.5 + 0.5*t14;
  const double t16 = std::cos(q[2]);
  const double t17 = t16*p[2];
  const double t18 = p[7]*t17;
  const double t19 = p[5]*t18;
  const double t20 = t16*p[7];
  const double t21 = p[4]*t20;
  const double t22 = p[2]*t21;
  const double t23 = 0.5*t19 + 0.5*t22;
  const double t24 = p[5]*p[7];
  const double t25 = p[6]*p[7];
  const double t26 = t25 + t24*0.5;
  const double t27 = t26 + t24*0.5;
  const double t28 = t27 + t24*0.5;
  out[0] = -t7;
  out[1] = -t15;
  out[2] = -t23;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = t28;
}

}  // namespace hybridyn_delta
