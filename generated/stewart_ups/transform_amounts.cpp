// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// transform_amounts: The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// 0 operations after CSE (32 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void transform_amounts(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = p[13];
  out[1] = p[16];
  out[2] = p[21];
  out[3] = p[24];
  out[4] = p[31];
  out[5] = p[32];
  out[6] = p[19];
  out[7] = p[20];
  out[8] = p[27];
  out[9] = p[28];
  out[10] = p[33];
  out[11] = p[36];
  out[12] = q[6];
  out[13] = q[7];
  out[14] = q[8];
  out[15] = q[9];
  out[16] = q[10];
  out[17] = q[11];
  out[18] = q[12];
  out[19] = q[13];
  out[20] = q[14];
  out[21] = q[15];
  out[22] = q[16];
  out[23] = q[17];
  out[24] = q[18];
  out[25] = q[19];
  out[26] = q[20];
  out[27] = q[21];
  out[28] = q[22];
  out[29] = q[23];
  out[30] = q[0];
  out[31] = q[1];
  out[32] = q[2];
  out[33] = q[3];
  out[34] = q[4];
  out[35] = q[5];
}

}  // namespace hybridyn_stewart_ups
