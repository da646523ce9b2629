// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 25 operations after CSE (36 written out without sharing), 21 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::cos(q[0]);
  const double t4 = std::cos(q[1]);
  const double t5 = t3*t4;
  const double t6 = -t5 + t2;
  const double t7 = p[2]*t6;
  const double t8 = t3*p[1];
  const double t9 = 0.5*t7 - t8;
  const double t10 = p[7]*t9;
  const double t11 = t10*p[5];
  const double t12 = p[7]*t8;
  const double t13 = p[4]*t12;
  const double t14 = t11 - 0.5*t13;
  const double t15 = p[7]*t7;
  const double t16 = p[5]*t15;
  const double t17 = std::cos(q[2]);
  const double t18 = t17*p[3];
  const double t19 = p[7]*t18;
  const double t20 = p[6]*t19;
  out[0] = -t14;
  out[1] = -(0.5*t16);
  out[2] = t20*0.5;
}

}  // namespace hybridyn_fourbar_spring
