// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 13 operations after CSE (35 written out without sharing), 8 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void mass_matrix(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = t0*p[5];
  const double t2 = t1 + p[6];
  const double t3 = p[0]*t2;
  const double t4 = p[7]*0.33333333333333331 + t3;
  const double t5 = t4 + p[8]*0.33333333333333331;
  const double t6 = p[0]*t1;
  const double t7 = p[7]*0.33333333333333331 + 0.5*t6;
  out[0] = t5;
  out[1] = t7;
  out[2] = t7;
  out[3] = p[7]*0.33333333333333331;
}

}  // namespace hybridyn_pendulum
