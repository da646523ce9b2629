// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 0 operations after CSE (68 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void point_offsets(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[10];
  out[1] = p[11];
  out[2] = 0.0;
  out[3] = p[8];
  out[4] = p[9];
  out[5] = 0.0;
  out[6] = p[19];
  out[7] = p[18];
  out[8] = 0.0;
  out[9] = p[17];
  out[10] = p[16];
  out[11] = 0.0;
  out[12] = p[27];
  out[13] = p[26];
  out[14] = 0.0;
  out[15] = p[24];
  out[16] = p[25];
  out[17] = 0.0;
  out[18] = p[15];
  out[19] = p[14];
  out[20] = 0.0;
  out[21] = p[13];
  out[22] = p[12];
  out[23] = 0.0;
  out[24] = p[22];
  out[25] = p[23];
  out[26] = 0.0;
  out[27] = p[21];
  out[28] = p[20];
  out[29] = 0.0;
  out[30] = p[31];
  out[31] = p[30];
  out[32] = 0.0;
  out[33] = p[29];
  out[34] = p[28];
  out[35] = 0.0;
}

}  // namespace hybridyn_stewart_distances
