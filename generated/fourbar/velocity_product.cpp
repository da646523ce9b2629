// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// velocity_product: Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// 21 operations after CSE (37 written out without sharing), 18 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void velocity_product(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[1]);
  const double t1 = qd[0] + qd[1];
  const double t2 = p[2]*t1;
  const double t3 = t1*t2;
  const double t4 = qd[0]*qd[0];
  const double t5 = t4*p[1];
  const double t6 = std::cos(q[1]);
  const double t7 = t5*t6;
  const double t8 = t3*0.5 + t7;
  const double t9 = t8*p[5];
  const double t10 = t0*t9;
  const double t11 = t0*t5;
  const double t12 = p[5]*t11;
  const double t13 = t6*t12;
  const double t14 = t10 - t13;
  const double t15 = t14*p[1];
  const double t16 = p[2]*t12;
  const double t17 = -0.5*t16 + t15;
  out[0] = -t17;
  out[1] = 0.5*t16;
  out[2] = 0.0;
}

}  // namespace hybridyn_fourbar
