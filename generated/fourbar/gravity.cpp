// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// gravity: Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// 29 operations after CSE (37 written out without sharing), 24 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[4]*p[1];
  const double t1 = p[5]*p[1];
  const double t2 = p[5]*p[2];
  const double t3 = std::cos(q[1]);
  const double t4 = t2*t3;
  const double t5 = t1 + 0.5*t4;
  const double t6 = t5 + t0*0.5;
  const double t7 = std::cos(q[0]);
  const double t8 = t7*p[7];
  const double t9 = t6*t8;
  const double t10 = std::sin(q[1]);
  const double t11 = t10*t2;
  const double t12 = std::sin(q[0]);
  const double t13 = p[7]*t12;
  const double t14 = t11*t13;
  const double t15 = -0.5*t14 + t9;
  const double t16 = t10*t13;
  const double t17 = t3*t8;
  const double t18 = t16 - t17;
  const double t19 = t18*t2;
  const double t20 = std::cos(q[2]);
  const double t21 = t20*p[7];
  const double t22 = p[3]*p[6];
  const double t23 = t21*t22;
  out[0] = t15;
  out[1] = -(t19*0.5);
  out[2] = t23*0.5;
}

}  // namespace hybridyn_fourbar
