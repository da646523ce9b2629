// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// frame_biases: Acceleration biases Jdot qd of the Jacobian frames, nj x 6: angular then linear, world. Reads q, qd.
// 0 operations after CSE (0 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void frame_biases(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.0;
}

}  // namespace hybridyn_delta
