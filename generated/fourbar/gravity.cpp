// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 31 operations after CSE (62 written out without sharing), 27 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = p[7]*t1;
  const double t3 = t0*t2;
  const double t4 = std::cos(q[1]);
  const double t5 = std::cos(q[0]);
  const double t6 = t5*p[7];
  const double t7 = t4*t6;
  const double t8 = t3 - t7;
  const double t9 = t8*p[5];
  const double t10 = t9*p[2];
  const double t11 = t9*t4;
  const double t12 = t2*t4;
  const double t13 = t0*t6;
  const double t14 = t12 + t13;
  const double t15 = p[5]*t14;
  const double t16 = t0*t15;
  const double t17 = t11 - t16;
  const double t18 = t17*p[1];
  const double t19 = t10*0.5 + t18;
  const double t20 = p[4]*t6;
  const double t21 = t20*p[1];
  const double t22 = -0.5*t21 + t19;
  const double t23 = std::cos(q[2]);
  const double t24 = t23*p[7];
  const double t25 = p[6]*t24;
  const double t26 = p[3]*t25;
  out[0] = -t22;
  out[1] = -(t10*0.5);
  out[2] = t26*0.5;
}

}  // namespace hybridyn_fourbar
