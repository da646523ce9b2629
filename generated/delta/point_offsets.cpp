// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 5 operations after CSE (8 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void point_offsets(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[2];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = p[9]*0.16666666666666666;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = p[2];
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = -(p[9]*0.083333333333333329);
  out[10] = p[1]*0.25;
  out[11] = 0.0;
  out[12] = p[2];
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = -(p[9]*0.083333333333333329);
  out[16] = -(p[1]*0.25);
  out[17] = 0.0;
}

}  // namespace hybridyn_delta
