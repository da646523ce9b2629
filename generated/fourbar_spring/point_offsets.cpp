// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 1 operations after CSE (1 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void point_offsets(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[2];
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = p[3];
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = p[2]*0.5;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = p[8];
  out[10] = p[9];
  out[11] = 0.0;
}

}  // namespace hybridyn_fourbar_spring
