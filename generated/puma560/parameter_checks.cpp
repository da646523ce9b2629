// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_checks: Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void parameter_checks(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[5];
  out[1] = p[18];
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = p[19];
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = p[20];
  out[10] = p[6];
  out[11] = p[21];
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = p[22];
  out[16] = 0.0;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = p[23];
  out[20] = p[7];
  out[21] = p[24];
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = p[25];
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = p[26];
  out[30] = p[8];
  out[31] = p[27];
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = p[28];
  out[36] = 0.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = p[29];
  out[40] = p[9];
  out[41] = p[30];
  out[42] = 0.0;
  out[43] = 0.0;
  out[44] = 0.0;
  out[45] = p[31];
  out[46] = 0.0;
  out[47] = 0.0;
  out[48] = 0.0;
  out[49] = p[32];
  out[50] = p[10];
  out[51] = p[33];
  out[52] = 0.0;
  out[53] = 0.0;
  out[54] = 0.0;
  out[55] = p[34];
  out[56] = 0.0;
  out[57] = 0.0;
  out[58] = 0.0;
  out[59] = p[35];
}

}  // namespace hybridyn_puma560
