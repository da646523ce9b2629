// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_checks: Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// 12 operations after CSE (24 written out without sharing), 4 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void parameter_checks(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*p[1];
  const double t1 = p[3]*t0;
  const double t2 = p[2]*p[2];
  const double t3 = t2*p[4];
  out[0] = p[3];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.083333333333333329*t1;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.083333333333333329*t1;
  out[10] = p[4];
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = 0.083333333333333329*t3;
  out[16] = 0.0;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.083333333333333329*t3;
  out[20] = p[3];
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.083333333333333329*t1;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.083333333333333329*t1;
  out[30] = p[4];
  out[31] = 0.0;
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = 0.083333333333333329*t3;
  out[36] = 0.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = 0.083333333333333329*t3;
}

}  // namespace hybridyn_fivebar
