// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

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
}

}  // namespace hybridyn_fourbar
