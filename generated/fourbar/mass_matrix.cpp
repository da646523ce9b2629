// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// mass_matrix: Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// 14 operations after CSE (38 written out without sharing), 8 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void mass_matrix(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = p[9]*t0;
  const double t2 = p[10] + t1;
  const double t3 = t2*p[1];
  const double t4 = t3 + p[11]*0.33333333333333331;
  const double t5 = t4 + p[12]*0.33333333333333331;
  const double t6 = p[1]*t1;
  const double t7 = t6*0.5 + p[11]*0.33333333333333331;
  out[0] = t5;
  out[1] = t7;
  out[2] = 0.0;
  out[3] = t7;
  out[4] = p[11]*0.33333333333333331;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = p[13]*0.33333333333333331;
}

}  // namespace hybridyn_fourbar
