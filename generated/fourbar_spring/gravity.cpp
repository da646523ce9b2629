// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 25 operations after CSE (37 written out without sharing), 20 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void gravity(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = p[19]*t0;
  const double t2 = p[20] + 0.5*t1;
  const double t3 = t2 + p[24]*0.5;
  const double t4 = std::cos(q[0]);
  const double t5 = t4*p[7];
  const double t6 = t3*t5;
  const double t7 = std::sin(q[1]);
  const double t8 = t7*p[19];
  const double t9 = std::sin(q[0]);
  const double t10 = p[7]*t9;
  const double t11 = t8*t10;
  const double t12 = -0.5*t11 + t6;
  const double t13 = t7*t10;
  const double t14 = t0*t5;
  const double t15 = t13 - t14;
  const double t16 = t15*p[19];
  const double t17 = std::cos(q[2]);
  const double t18 = t17*p[7];
  const double t19 = t18*p[25];
  out[0] = t12;
  out[1] = -(t16*0.5);
  out[2] = t19*0.5;
}

}  // namespace hybridyn_fourbar_spring
