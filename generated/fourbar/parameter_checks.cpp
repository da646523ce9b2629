// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_checks: Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// 12 operations after CSE (18 written out without sharing), 6 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void parameter_checks(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[4]*t0;
  const double t2 = p[2]*p[2];
  const double t3 = t2*p[5];
  const double t4 = p[3]*p[3];
  const double t5 = p[6]*t4;
  out[0] = p[4];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = t1*0.083333333333333329;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = t1*0.083333333333333329;
  out[10] = p[5];
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = 0.083333333333333329*t3;
  out[16] = 0.0;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.083333333333333329*t3;
  out[20] = p[6];
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.083333333333333329*t5;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.083333333333333329*t5;
  out[30] = p[8];
  out[31] = p[8];
  out[32] = p[8];
  out[33] = p[8];
}

}  // namespace hybridyn_fourbar
