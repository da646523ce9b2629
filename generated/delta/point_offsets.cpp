// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 6 operations after CSE (8 written out without sharing), 1 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[1]*1.7320508075688772;
  out[0] = p[2];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = t0*0.16666666666666666;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = p[2];
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = -(t0*0.083333333333333329);
  out[10] = p[1]*0.25;
  out[11] = 0.0;
  out[12] = p[2];
  out[13] = 0.0;
  out[14] = 0.0;
  out[15] = -(t0*0.083333333333333329);
  out[16] = -(p[1]*0.25);
  out[17] = 0.0;
}

}  // namespace hybridyn_delta
