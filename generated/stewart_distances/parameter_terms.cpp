// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// parameter_terms: The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// 64 operations after CSE (76 written out without sharing), 63 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void parameter_terms(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = 1.0471975511965979 - p[3];
  const double t1 = std::cos(-t0);
  const double t2 = p[1]*t1;
  const double t3 = std::sin(-t0);
  const double t4 = t3*p[1];
  const double t5 = std::cos(-p[2]);
  const double t6 = p[0]*t5;
  const double t7 = std::sin(-p[2]);
  const double t8 = t7*p[0];
  const double t9 = std::sin(t0);
  const double t10 = t9*p[1];
  const double t11 = std::cos(t0);
  const double t12 = t11*p[1];
  const double t13 = std::sin(p[2]);
  const double t14 = p[0]*t13;
  const double t15 = std::cos(p[2]);
  const double t16 = p[0]*t15;
  const double t17 = p[3] + 1.0471975511965979;
  const double t18 = std::sin(t17);
  const double t19 = p[1]*t18;
  const double t20 = std::cos(t17);
  const double t21 = t20*p[1];
  const double t22 = -p[2] + 2.0943951023931957;
  const double t23 = std::sin(t22);
  const double t24 = p[0]*t23;
  const double t25 = std::cos(t22);
  const double t26 = p[0]*t25;
  const double t27 = 3.1415926535897931 - p[3];
  const double t28 = std::sin(t27);
  const double t29 = p[1]*t28;
  const double t30 = std::cos(t27);
  const double t31 = p[1]*t30;
  const double t32 = p[2] + 2.0943951023931957;
  const double t33 = std::cos(t32);
  const double t34 = p[0]*t33;
  const double t35 = std::sin(t32);
  const double t36 = t35*p[0];
  const double t37 = p[3] + 3.1415926535897931;
  const double t38 = std::cos(t37);
  const double t39 = t38*p[1];
  const double t40 = std::sin(t37);
  const double t41 = t40*p[1];
  const double t42 = 4.1887902047863914 - p[2];
  const double t43 = std::sin(t42);
  const double t44 = t43*p[0];
  const double t45 = std::cos(t42);
  const double t46 = t45*p[0];
  const double t47 = 5.2359877559829888 - p[3];
  const double t48 = std::sin(t47);
  const double t49 = t48*p[1];
  const double t50 = std::cos(t47);
  const double t51 = p[1]*t50;
  const double t52 = 4.1887902047863914 + p[2];
  const double t53 = std::sin(t52);
  const double t54 = t53*p[0];
  const double t55 = std::cos(t52);
  const double t56 = p[0]*t55;
  const double t57 = p[1]*p[1];
  const double t58 = p[4]*p[4];
  const double t59 = t57*3.0 + t58;
  const double t60 = p[6]*t59;
  const double t61 = p[6]*t57;
  const double t62 = p[6]*p[7];
  out[0] = t2;
  out[1] = t4;
  out[2] = t6;
  out[3] = t8;
  out[4] = t10;
  out[5] = t12;
  out[6] = t14;
  out[7] = t16;
  out[8] = t19;
  out[9] = t21;
  out[10] = t24;
  out[11] = t26;
  out[12] = t29;
  out[13] = t31;
  out[14] = t34;
  out[15] = t36;
  out[16] = t39;
  out[17] = t41;
  out[18] = t44;
  out[19] = t46;
  out[20] = t49;
  out[21] = t51;
  out[22] = t54;
  out[23] = t56;
  out[24] = t60;
  out[25] = t61;
  out[26] = t62;
}

}  // namespace hybridyn_stewart_distances
