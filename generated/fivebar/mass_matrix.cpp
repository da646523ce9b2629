// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 26 operations after CSE (70 written out without sharing), 16 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void mass_matrix(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[2]);
  const double t1 = t0*p[6];
  const double t2 = t1 + p[7];
  const double t3 = p[1]*t2;
  const double t4 = t3 + p[8]*0.33333333333333331;
  const double t5 = p[9]*0.33333333333333331 + t4;
  const double t6 = t1*p[1];
  const double t7 = 0.5*t6 + p[8]*0.33333333333333331;
  const double t8 = std::cos(q[3]);
  const double t9 = p[6]*t8;
  const double t10 = p[7] + t9;
  const double t11 = t10*p[1];
  const double t12 = p[8]*0.33333333333333331 + t11;
  const double t13 = p[9]*0.33333333333333331 + t12;
  const double t14 = p[1]*t9;
  const double t15 = 0.5*t14 + p[8]*0.33333333333333331;
  out[0] = t5;
  out[1] = 0.0;
  out[2] = t7;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = t13;
  out[6] = 0.0;
  out[7] = t15;
  out[8] = t7;
  out[9] = 0.0;
  out[10] = p[8]*0.33333333333333331;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = t15;
  out[14] = 0.0;
  out[15] = p[8]*0.33333333333333331;
}

}  // namespace hybridyn_fivebar
