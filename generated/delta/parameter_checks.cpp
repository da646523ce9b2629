// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_checks: Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// 13 operations after CSE (27 written out without sharing), 4 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void parameter_checks(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[2]*p[2];
  const double t1 = t0*p[4];
  const double t2 = p[3]*p[3];
  const double t3 = p[5]*t2;
  out[0] = p[3];
  out[1] = p[3];
  out[2] = p[3];
  out[3] = p[4];
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.083333333333333329*t1;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = 0.083333333333333329*t1;
  out[13] = p[5];
  out[14] = p[3];
  out[15] = 0.083333333333333329*t3;
  out[16] = p[4];
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.083333333333333329*t1;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.083333333333333329*t1;
  out[26] = p[5];
  out[27] = p[3];
  out[28] = 0.083333333333333329*t3;
  out[29] = p[4];
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.083333333333333329*t1;
  out[35] = 0.0;
  out[36] = 0.0;
  out[37] = 0.0;
  out[38] = 0.083333333333333329*t1;
  out[39] = p[5];
  out[40] = p[3];
  out[41] = 0.083333333333333329*t3;
  out[42] = p[6];
  out[43] = 0.0;
  out[44] = 0.0;
  out[45] = 0.0;
  out[46] = 0.0;
  out[47] = 0.0;
  out[48] = 0.0;
  out[49] = 0.0;
  out[50] = 0.0;
  out[51] = 0.0;
}

}  // namespace hybridyn_delta
