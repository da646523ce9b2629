// Generated from delta.yaml (sha256 33de4c99dc59cc769dbcf73356800038c5d8b03fac011c101d20a5b574b98c22) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// constraint_jacobian: Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// 82 operations after CSE (182 written out without sharing), 60 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_delta {

void constraint_jacobian(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = p[2]*t0;
  const double t2 = t1 + q[5];
  const double t3 = std::cos(q[0]);
  const double t4 = t3*p[2];
  const double t5 = t2*t4;
  const double t6 = p[8]*0.16666666666666666 + t4;
  const double t7 = p[9]*0.16666666666666666 + q[3];
  const double t8 = t6 - t7;
  const double t9 = t8*t1;
  const double t10 = -2.0*t9 + 2.0*t5;
  const double t11 = t10*p[11];
  const double t12 = t8*p[11];
  const double t13 = p[11]*q[4];
  const double t14 = p[11]*t2;
  const double t15 = std::cos(q[1]);
  const double t16 = p[2]*t15;
  const double t17 = std::sin(q[1]);
  const double t18 = t17*p[2];
  const double t19 = t18 + q[5];
  const double t20 = t16*t19;
  const double t21 = p[9]*0.083333333333333329 - q[3];
  const double t22 = 0.083333333333333329*p[8] + t16*0.5;
  const double t23 = -t22 + t21;
  const double t24 = t18*t23;
  const double t25 = p[1]*0.25 + q[4];
  const double t26 = 1.7320508075688772*t15;
  const double t27 = p[2]*t26;
  const double t28 = 0.083333333333333329*p[12] + t27*0.5;
  const double t29 = t25 - t28;
  const double t30 = t17*1.7320508075688772;
  const double t31 = t30*p[2];
  const double t32 = t29*t31;
  const double t33 = t20*2.0 + t24 + t32;
  const double t34 = t33*p[11];
  const double t35 = p[11]*t23;
  const double t36 = p[11]*t29;
  const double t37 = p[11]*t19;
  const double t38 = std::sin(q[2]);
  const double t39 = p[2]*t38;
  const double t40 = std::cos(q[2]);
  const double t41 = t40*p[2];
  const double t42 = t41*0.5 + 0.083333333333333329*p[8];
  const double t43 = t42 - t21;
  const double t44 = t39*t43;
  const double t45 = t40*1.7320508075688772;
  const double t46 = p[2]*t45;
  const double t47 = 0.083333333333333329*p[12] + t46*0.5;
  const double t48 = p[1]*0.25 - q[4];
  const double t49 = t47 - t48;
  const double t50 = t38*1.7320508075688772;
  const double t51 = p[2]*t50;
  const double t52 = t49*t51;
  const double t53 = t39 + q[5];
  const double t54 = t53*t41;
  const double t55 = t44 + t52 - 2.0*t54;
  const double t56 = t55*p[11];
  const double t57 = t43*p[11];
  const double t58 = t49*p[11];
  const double t59 = t53*p[11];
  out[0] = 0.5*t11;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = -t12;
  out[4] = t13;
  out[5] = t14;
  out[6] = 0.0;
  out[7] = 0.5*t34;
  out[8] = 0.0;
  out[9] = -t35;
  out[10] = t36;
  out[11] = t37;
  out[12] = 0.0;
  out[13] = 0.0;
  out[14] = -(0.5*t56);
  out[15] = t57;
  out[16] = t58;
  out[17] = t59;
}

}  // namespace hybridyn_delta
