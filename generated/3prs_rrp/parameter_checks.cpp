// Generated from 3prs_rrp.yaml (sha256 f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_checks: Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// 14 operations after CSE (24 written out without sharing), 6 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp {

void parameter_checks(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[4]*p[4];
  const double t1 = p[10]*t0;
  const double t2 = p[2]*p[2];
  const double t3 = t2*p[12];
  const double t4 = p[5]*p[5];
  const double t5 = p[13]*t4;
  out[0] = p[4];
  out[1] = p[4];
  out[2] = p[4];
  out[3] = p[8];
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
  out[12] = 0.0;
  out[13] = p[10];
  out[14] = p[4];
  out[15] = 0.083333333333333329*t1;
  out[16] = p[8];
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = p[10];
  out[27] = p[4];
  out[28] = 0.083333333333333329*t1;
  out[29] = p[8];
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = 0.0;
  out[36] = 0.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = p[10];
  out[40] = p[4];
  out[41] = 0.083333333333333329*t1;
  out[42] = p[12];
  out[43] = t3*0.25;
  out[44] = 0.0;
  out[45] = 0.0;
  out[46] = 0.0;
  out[47] = t3*0.25;
  out[48] = 0.0;
  out[49] = 0.0;
  out[50] = 0.0;
  out[51] = t3*0.5;
  out[52] = p[13];
  out[53] = 0.083333333333333329*t5;
  out[54] = 0.0;
  out[55] = 0.0;
  out[56] = 0.0;
  out[57] = 0.083333333333333329*t5;
  out[58] = 0.0;
  out[59] = 0.0;
  out[60] = 0.0;
  out[61] = 0.0;
  out[62] = p[15];
  out[63] = 0.0;
  out[64] = 0.0;
  out[65] = 0.0;
  out[66] = 0.0;
  out[67] = 0.0;
  out[68] = 0.0;
  out[69] = 0.0;
  out[70] = 0.0;
  out[71] = 0.0;
  out[72] = p[17];
  out[73] = 0.0;
  out[74] = 0.0;
  out[75] = 0.0;
  out[76] = 0.0;
  out[77] = 0.0;
  out[78] = 0.0;
  out[79] = 0.0;
  out[80] = 0.0;
  out[81] = 0.0;
  out[82] = p[20];
  out[83] = p[21];
  out[84] = p[22];
  out[85] = p[22];
  out[86] = p[22];
  out[87] = p[20];
  out[88] = p[21];
  out[89] = p[22];
  out[90] = p[22];
  out[91] = p[22];
  out[92] = p[20];
  out[93] = p[21];
  out[94] = p[22];
  out[95] = p[22];
  out[96] = p[22];
  out[97] = p[23];
  out[98] = p[24];
  out[99] = p[25];
}

}  // namespace hybridyn_3prs_rrp
