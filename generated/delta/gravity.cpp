// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 36 operations after CSE (43 written out without sharing), 27 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[2];
  const double t2 = p[7]*t1;
  const double t3 = p[5]*t2;
  const double t4 = p[4]*p[2];
  const double t5 = t0*p[7];
  const double t6 = t4*t5;
  const double t7 = t3*0.5 + 0.5*t6;
  const double t8 = std::cos(q[1]);
  const double t9 = p[2]*t8;
  const double t10 = t9*p[7];
  const double t11 = t10*p[5];
  const double t12 = p[7]*t8;
  const double t13 = t12*t4;
  const double t14 = t11*0.5 + t13*0.5;
  const double t15 = std::cos(q[2]);
  const double t16 = t15*p[7];
  const double t17 = t4*t16;
  const double t18 = t15*p[2];
  const double t19 = p[7]*t18;
  const double t20 = p[5]*t19;
  const double t21 = 0.5*t20 + t17*0.5;
  const double t22 = p[5]*p[7];
  const double t23 = p[6]*p[7];
  const double t24 = t23 + t22*0.5;
  const double t25 = t24 + t22*0.5;
  const double t26 = t25 + t22*0.5;
  out[0] = -t7;
  out[1] = -t14;
  out[2] = -t21;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = t26;
}

}  // namespace hybridyn_delta
