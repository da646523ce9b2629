// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 22 operations after CSE (38 written out without sharing), 16 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[4]*t0;
  const double t2 = p[2]*p[2];
  const double t3 = t2*p[5];
  const double t4 = p[5]*p[1];
  const double t5 = p[5]*p[2];
  const double t6 = std::cos(q[1]);
  const double t7 = t5*t6;
  const double t8 = t4 + t7;
  const double t9 = t8*p[1];
  const double t10 = t9 + t3*0.33333333333333331;
  const double t11 = t10 + t1*0.33333333333333331;
  const double t12 = p[1]*t7;
  const double t13 = t12*0.5 + t3*0.33333333333333331;
  const double t14 = p[3]*p[3];
  const double t15 = p[6]*t14;
  out[0] = t11;
  out[1] = t13;
  out[2] = 0.0;
  out[3] = t13;
  out[4] = t3*0.33333333333333331;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = t15*0.33333333333333331;
}

}  // namespace hybridyn_fourbar_spring
