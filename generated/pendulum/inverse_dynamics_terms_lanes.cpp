// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.2.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms_lanes: inverse_dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,
// what inverse_dynamics_terms gives for sample l.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void inverse_dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const hybridyn::Lane q0 = hybridyn::lanes::load(q + 0 * hybridyn::kLanes);
  const hybridyn::Lane q1 = hybridyn::lanes::load(q + 1 * hybridyn::kLanes);
  const hybridyn::Lane qd0 = hybridyn::lanes::load(qd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qd1 = hybridyn::lanes::load(qd + 1 * hybridyn::kLanes);
  const hybridyn::Lane qdd0 = hybridyn::lanes::load(qdd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qdd1 = hybridyn::lanes::load(qdd + 1 * hybridyn::kLanes);
  const double t0 = p[0]*p[0];
  const double t1 = p[2]*t0;
  const hybridyn::Lane t2 = qdd0*t1;
  const hybridyn::Lane t3 = p[0]*qdd0;
  hybridyn::Lane t17, t4;
  hybridyn::lanes::sincos(q0, t17, t4);
  const hybridyn::Lane t5 = t4*p[4];
  const hybridyn::Lane t6 = t3*0.5 + t5;
  const hybridyn::Lane t7 = p[2]*t6;
  const hybridyn::Lane t8 = p[0]*t7;
  const hybridyn::Lane t9 = t2*0.083333333333333329 + 0.5*t8;
  const hybridyn::Lane t10 = qdd1 + qdd0;
  const double t11 = p[1]*p[1];
  const double t12 = p[3]*t11;
  const hybridyn::Lane t13 = t10*t12;
  hybridyn::Lane t14, t22;
  hybridyn::lanes::sincos(q1, t14, t22);
  const hybridyn::Lane t15 = qd0*qd0;
  const hybridyn::Lane t16 = t15*p[0];
  const hybridyn::Lane t18 = p[4]*t17;
  const hybridyn::Lane t19 = -t18 + t16;
  const hybridyn::Lane t20 = t14*t19;
  const hybridyn::Lane t21 = t3 + t5;
  const hybridyn::Lane t23 = t21*t22;
  const hybridyn::Lane t24 = t20 + t23;
  const hybridyn::Lane t25 = t10*p[1];
  const hybridyn::Lane t26 = 0.5*t25 + t24;
  const hybridyn::Lane t27 = t26*p[3];
  const hybridyn::Lane t28 = p[1]*t27;
  const hybridyn::Lane t29 = 0.5*t28 + 0.083333333333333329*t13;
  const hybridyn::Lane t30 = t27*t22;
  const hybridyn::Lane t31 = t14*t21;
  const hybridyn::Lane t32 = t22*t19;
  const hybridyn::Lane t33 = t31 - t32;
  const hybridyn::Lane t34 = qd0 + qd1;
  const hybridyn::Lane t35 = p[1]*t34;
  const hybridyn::Lane t36 = t34*t35;
  const hybridyn::Lane t37 = t33 - t36*0.5;
  const hybridyn::Lane t38 = p[3]*t37;
  const hybridyn::Lane t39 = t14*t38;
  const hybridyn::Lane t40 = t30 + t39;
  const hybridyn::Lane t41 = p[0]*t40;
  const hybridyn::Lane t42 = t29 + t41;
  const hybridyn::Lane t43 = t9 + t42;
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t43);
  hybridyn::lanes::store(out + 1 * hybridyn::kLanes, t29);
}

}  // namespace hybridyn_pendulum
