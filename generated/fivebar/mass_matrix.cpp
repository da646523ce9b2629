// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 32 operations after CSE (70 written out without sharing), 22 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[3]*t0;
  const double t2 = std::cos(q[2]);
  const double t3 = p[4]*p[2];
  const double t4 = t2*t3;
  const double t5 = p[4]*p[1];
  const double t6 = t4 + t5;
  const double t7 = p[1]*t6;
  const double t8 = p[2]*p[2];
  const double t9 = t8*p[4];
  const double t10 = t7 + t9*0.33333333333333331;
  const double t11 = t1*0.33333333333333331 + t10;
  const double t12 = t4*p[1];
  const double t13 = 0.5*t12 + t9*0.33333333333333331;
  const double t14 = std::cos(q[3]);
  const double t15 = t3*t14;
  const double t16 = t5 + t15;
  const double t17 = t16*p[1];
  const double t18 = t9*0.33333333333333331 + t17;
  const double t19 = t1*0.33333333333333331 + t18;
  const double t20 = p[1]*t15;
  const double t21 = 0.5*t20 + t9*0.33333333333333331;
  out[0] = t11;
  out[1] = 0.0;
  out[2] = t13;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = t19;
  out[6] = 0.0;
  out[7] = t21;
  out[8] = t13;
  out[9] = 0.0;
  out[10] = t9*0.33333333333333331;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = t21;
  out[14] = 0.0;
  out[15] = t9*0.33333333333333331;
}

}  // namespace hybridyn_fivebar
