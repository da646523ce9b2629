// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// transform_amounts: The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_puma560 {

void transform_amounts(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = q[0];
  out[3] = 0.0;
  out[4] = -1.5707963267948966;
  out[5] = 0.0;
  out[6] = q[1];
  out[7] = p[0];
  out[8] = 0.0;
  out[9] = p[1];
  out[10] = q[2];
  out[11] = p[2];
  out[12] = 1.5707963267948966;
  out[13] = p[3];
  out[14] = q[3];
  out[15] = p[4];
  out[16] = -1.5707963267948966;
  out[17] = 0.0;
  out[18] = q[4];
  out[19] = 0.0;
  out[20] = 1.5707963267948966;
  out[21] = 0.0;
  out[22] = q[5];
  out[23] = 0.0;
}

}  // namespace hybridyn_puma560
