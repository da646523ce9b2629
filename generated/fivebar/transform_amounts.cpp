// Generated from fivebar.yaml (sha256 c79e2cc712d1160b414657907e01370abbe345d80a6eac70d44b9de10e9abc50) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// transform_amounts: The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// 2 operations after CSE (2 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fivebar {

void transform_amounts(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = -(p[0]*0.5);
  out[1] = q[0];
  out[2] = 0.0;
  out[3] = p[1];
  out[4] = q[2];
  out[5] = 0.0;
  out[6] = p[0]*0.5;
  out[7] = q[1];
  out[8] = 0.0;
  out[9] = p[1];
  out[10] = q[3];
  out[11] = 0.0;
}

}  // namespace hybridyn_fivebar
