// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 4 operations after CSE (6 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp_extended {

void point_offsets(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[3];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = p[2];
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = p[3];
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = -(p[2]*0.5);
  out[10] = 0.5*p[24];
  out[11] = 0.0;
  out[12] = p[3];
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = -(p[2]*0.5);
  out[16] = -(0.5*p[24]);
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 0.0;
}

}  // namespace hybridyn_3prs_rrp_extended
