// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// point_offsets: Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// 57 operations after CSE (68 written out without sharing), 57 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(-p[2]);
  const double t1 = p[0]*t0;
  const double t2 = std::sin(-p[2]);
  const double t3 = t2*p[0];
  const double t4 = 1.0471975511965979 - p[3];
  const double t5 = std::cos(-t4);
  const double t6 = p[1]*t5;
  const double t7 = std::sin(-t4);
  const double t8 = t7*p[1];
  const double t9 = -p[2] + 2.0943951023931957;
  const double t10 = std::cos(t9);
  const double t11 = p[0]*t10;
  const double t12 = std::sin(t9);
  const double t13 = p[0]*t12;
  const double t14 = p[3] + 1.0471975511965979;
  const double t15 = std::cos(t14);
  const double t16 = t15*p[1];
  const double t17 = std::sin(t14);
  const double t18 = p[1]*t17;
  const double t19 = 4.1887902047863914 - p[2];
  const double t20 = std::cos(t19);
  const double t21 = t20*p[0];
  const double t22 = std::sin(t19);
  const double t23 = t22*p[0];
  const double t24 = p[3] + 3.1415926535897931;
  const double t25 = std::cos(t24);
  const double t26 = t25*p[1];
  const double t27 = std::sin(t24);
  const double t28 = t27*p[1];
  const double t29 = std::cos(p[2]);
  const double t30 = p[0]*t29;
  const double t31 = std::sin(p[2]);
  const double t32 = p[0]*t31;
  const double t33 = std::cos(t4);
  const double t34 = t33*p[1];
  const double t35 = std::sin(t4);
  const double t36 = t35*p[1];
  const double t37 = p[2] + 2.0943951023931957;
  const double t38 = std::cos(t37);
  const double t39 = p[0]*t38;
  const double t40 = std::sin(t37);
  const double t41 = t40*p[0];
  const double t42 = 3.1415926535897931 - p[3];
  const double t43 = std::cos(t42);
  const double t44 = p[1]*t43;
  const double t45 = std::sin(t42);
  const double t46 = p[1]*t45;
  const double t47 = 4.1887902047863914 + p[2];
  const double t48 = std::cos(t47);
  const double t49 = p[0]*t48;
  const double t50 = std::sin(t47);
  const double t51 = t50*p[0];
  const double t52 = 5.2359877559829888 - p[3];
  const double t53 = std::cos(t52);
  const double t54 = p[1]*t53;
  const double t55 = std::sin(t52);
  const double t56 = t55*p[1];
  out[0] = t1;
  out[1] = t3;
  out[2] = 0.0;
  out[3] = t6;
  out[4] = t8;
  out[5] = 0.0;
  out[6] = t11;
  out[7] = t13;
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
  out[18] = t30;
  out[19] = t32;
  out[20] = 0.0;
  out[21] = t34;
  out[22] = t36;
  out[23] = 0.0;
  out[24] = t39;
  out[25] = t41;
  out[26] = 0.0;
  out[27] = t44;
  out[28] = t46;
  out[29] = 0.0;
  out[30] = t49;
  out[31] = t51;
  out[32] = 0.0;
  out[33] = t54;
  out[34] = t56;
  out[35] = 0.0;
}

}  // namespace hybridyn_stewart_distances
