// Generated from fourbar.yaml (sha256 47c61190c739df32adf6acf21f3319a79ba48bb0113e2000b176a67076c3fc30) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived_rates: Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// 61 operations after CSE (257 written out without sharing), 59 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void derived_rates(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::cos(q[1]);
  const double t1 = std::sin(q[0]);
  const double t2 = t0*t1;
  const double t3 = std::sin(q[1]);
  const double t4 = std::cos(q[0]);
  const double t5 = t3*t4;
  const double t6 = t2 + t5;
  const double t7 = std::sin(q[2]);
  const double t8 = t7*qd[2];
  const double t9 = t6*t8;
  const double t10 = std::cos(q[2]);
  const double t11 = qd[1]*t0;
  const double t12 = t4*t11;
  const double t13 = qd[0]*t1;
  const double t14 = t3*t13;
  const double t15 = -t14 + t12;
  const double t16 = t4*qd[0];
  const double t17 = t16*t0;
  const double t18 = t3*qd[1];
  const double t19 = t1*t18;
  const double t20 = -t19 + t17;
  const double t21 = t15 + t20;
  const double t22 = t10*t21;
  const double t23 = t9 - t22;
  const double t24 = t1*t11;
  const double t25 = t3*t16;
  const double t26 = t24 + t25;
  const double t27 = t4*t18;
  const double t28 = t13*t0;
  const double t29 = t27 + t28;
  const double t30 = t26 + t29;
  const double t31 = t30*t7;
  const double t32 = t3*t1;
  const double t33 = t4*t0;
  const double t34 = -t33 + t32;
  const double t35 = t10*qd[2];
  const double t36 = t34*t35;
  const double t37 = t31 + t36;
  const double t38 = -t37 + t23;
  const double t39 = t7*t6;
  const double t40 = t10*t34;
  const double t41 = -t40 + t39;
  const double t42 = t7*t34;
  const double t43 = t10*t6;
  const double t44 = t42 + t43;
  const double t45 = t44*t44;
  const double t46 = t41*t41;
  const double t47 = t45 + t46;
  const double t48 = 1.0/t47;
  const double t49 = t38*t41*t48;
  const double t50 = t34*t8;
  const double t51 = t30*t10;
  const double t52 = -t51 + t50;
  const double t53 = t6*t35;
  const double t54 = t7*t21;
  const double t55 = t53 + t54;
  const double t56 = t52 + t55;
  const double t57 = t44*t56*t48;
  const double t58 = t49 + t57;
  out[0] = t58;
}

}  // namespace hybridyn_fourbar
