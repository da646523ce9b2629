// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 19 operations after CSE (35 written out without sharing), 14 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[0]*p[0];
  const double t1 = p[2]*t0;
  const double t2 = p[1]*p[1];
  const double t3 = p[3]*t2;
  const double t4 = std::cos(q[1]);
  const double t5 = p[3]*p[1];
  const double t6 = t4*t5;
  const double t7 = p[3]*p[0];
  const double t8 = t6 + t7;
  const double t9 = p[0]*t8;
  const double t10 = t3*0.33333333333333331 + t9;
  const double t11 = t10 + t1*0.33333333333333331;
  const double t12 = p[0]*t6;
  const double t13 = t3*0.33333333333333331 + 0.5*t12;
  out[0] = t11;
  out[1] = t13;
  out[2] = t13;
  out[3] = t3*0.33333333333333331;
}

}  // namespace hybridyn_pendulum
