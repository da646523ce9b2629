// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 27 operations after CSE (43 written out without sharing), 21 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[0]);
  const double t1 = t0*p[2];
  const double t2 = p[7]*t1;
  const double t3 = p[5]*t2;
  const double t4 = t0*p[7];
  const double t5 = p[15]*t4;
  const double t6 = t3*0.5 + 0.5*t5;
  const double t7 = std::cos(q[1]);
  const double t8 = p[2]*t7;
  const double t9 = t8*p[7];
  const double t10 = t9*p[5];
  const double t11 = p[7]*t7;
  const double t12 = t11*p[15];
  const double t13 = t10*0.5 + t12*0.5;
  const double t14 = std::cos(q[2]);
  const double t15 = t14*p[7];
  const double t16 = p[15]*t15;
  const double t17 = t14*p[2];
  const double t18 = p[7]*t17;
  const double t19 = p[5]*t18;
  const double t20 = 0.5*t19 + t16*0.5;
  out[0] = -t6;
  out[1] = -t13;
  out[2] = -t20;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = p[16];
}

}  // namespace hybridyn_delta
