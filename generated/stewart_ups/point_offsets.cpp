// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 29 operations after CSE (36 written out without sharing), 29 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_ups {

void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = 1.0471975511965979 - p[3];
  const double t1 = std::cos(-t0);
  const double t2 = p[1]*t1;
  const double t3 = std::sin(-t0);
  const double t4 = t3*p[1];
  const double t5 = p[3] + 1.0471975511965979;
  const double t6 = std::cos(t5);
  const double t7 = t6*p[1];
  const double t8 = std::sin(t5);
  const double t9 = p[1]*t8;
  const double t10 = p[3] + 3.1415926535897931;
  const double t11 = std::cos(t10);
  const double t12 = t11*p[1];
  const double t13 = std::sin(t10);
  const double t14 = t13*p[1];
  const double t15 = std::cos(t0);
  const double t16 = t15*p[1];
  const double t17 = std::sin(t0);
  const double t18 = t17*p[1];
  const double t19 = 3.1415926535897931 - p[3];
  const double t20 = std::cos(t19);
  const double t21 = p[1]*t20;
  const double t22 = std::sin(t19);
  const double t23 = p[1]*t22;
  const double t24 = 5.2359877559829888 - p[3];
  const double t25 = std::cos(t24);
  const double t26 = p[1]*t25;
  const double t27 = std::sin(t24);
  const double t28 = t27*p[1];
  out[0] = t2;
  out[1] = t4;
  out[2] = 0.0;
  out[3] = t7;
  out[4] = t9;
  out[5] = 0.0;
  out[6] = t12;
  out[7] = t14;
  out[8] = 0.0;
  out[9] = t16;
  out[10] = t18;
  out[11] = 0.0;
  out[12] = t21;
  out[13] = t23;
  out[14] = 0.0;
  out[15] = t26;
  out[16] = t28;
  out[17] = 0.0;
  out[18] = 0.0;
  out[19] = 0.0;
  out[20] = 0.0;
  out[21] = 0.0;
  out[22] = 0.0;
  out[23] = 0.0;
  out[24] = 0.0;
  out[25] = 0.0;
  out[26] = 0.0;
  out[27] = 0.0;
  out[28] = 0.0;
  out[29] = 0.0;
  out[30] = 0.0;
  out[31] = 0.0;
  out[32] = 0.0;
  out[33] = 0.0;
  out[34] = 0.0;
  out[35] = 0.0;
  out[36] = 0.0;
  out[37] = 0.0;
  out[38] = 0.0;
  out[39] = 0.0;
  out[40] = 0.0;
  out[41] = 0.0;
  out[42] = 0.0;
  out[43] = 0.0;
  out[44] = 0.0;
  out[45] = 0.0;
  out[46] = 0.0;
  out[47] = 0.0;
  out[48] = 0.0;
  out[49] = 0.0;
  out[50] = 0.0;
  out[51] = 0.0;
  out[52] = 0.0;
  out[53] = 0.0;
}

}  // namespace hybridyn_stewart_ups
