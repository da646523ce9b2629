// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// transform_amounts: The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// 3 operations after CSE (6 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void transform_amounts(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = 0.0;
  out[1] = p[8]*0.16666666666666666;
  out[2] = q[0];
  out[3] = 2.0943951023931957;
  out[4] = p[8]*0.16666666666666666;
  out[5] = q[1];
  out[6] = 4.1887902047863914;
  out[7] = p[8]*0.16666666666666666;
  out[8] = q[2];
  out[9] = q[3];
  out[10] = q[4];
  out[11] = q[5];
}

}  // namespace hybridyn_delta
