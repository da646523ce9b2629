// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// transform_amounts: The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// 28 operations after CSE (32 written out without sharing), 28 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void transform_amounts(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(-p[2]);
  const double t1 = p[0]*t0;
  const double t2 = std::sin(-p[2]);
  const double t3 = t2*p[0];
  const double t4 = -p[2] + 2.0943951023931957;
  const double t5 = std::cos(t4);
  const double t6 = p[0]*t5;
  const double t7 = std::sin(t4);
  const double t8 = p[0]*t7;
  const double t9 = 4.1887902047863914 - p[2];
  const double t10 = std::cos(t9);
  const double t11 = t10*p[0];
  const double t12 = std::sin(t9);
  const double t13 = t12*p[0];
  const double t14 = std::cos(p[2]);
  const double t15 = p[0]*t14;
  const double t16 = std::sin(p[2]);
  const double t17 = p[0]*t16;
  const double t18 = p[2] + 2.0943951023931957;
  const double t19 = std::cos(t18);
  const double t20 = p[0]*t19;
  const double t21 = std::sin(t18);
  const double t22 = t21*p[0];
  const double t23 = 4.1887902047863914 + p[2];
  const double t24 = std::cos(t23);
  const double t25 = p[0]*t24;
  const double t26 = std::sin(t23);
  const double t27 = t26*p[0];
  out[0] = t1;
  out[1] = t3;
  out[2] = t6;
  out[3] = t8;
  out[4] = t11;
  out[5] = t13;
  out[6] = t15;
  out[7] = t17;
  out[8] = t20;
  out[9] = t22;
  out[10] = t25;
  out[11] = t27;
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
