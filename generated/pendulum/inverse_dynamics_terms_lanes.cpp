// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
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
  const hybridyn::Lane t0 = qdd0*p[8];
  const hybridyn::Lane t1 = p[0]*qdd0;
  hybridyn::Lane t13, t2;
  hybridyn::lanes::sincos(q0, t13, t2);
  const hybridyn::Lane t3 = t2*p[4];
  const hybridyn::Lane t4 = t1*0.5 + t3;
  const hybridyn::Lane t5 = p[2]*t4;
  const hybridyn::Lane t6 = p[0]*t5;
  const hybridyn::Lane t7 = t0*0.083333333333333329 + 0.5*t6;
  const hybridyn::Lane t8 = qdd1 + qdd0;
  const hybridyn::Lane t9 = t8*p[7];
  hybridyn::Lane t10, t18;
  hybridyn::lanes::sincos(q1, t10, t18);
  const hybridyn::Lane t11 = qd0*qd0;
  const hybridyn::Lane t12 = t11*p[0];
  const hybridyn::Lane t14 = p[4]*t13;
  const hybridyn::Lane t15 = -t14 + t12;
  const hybridyn::Lane t16 = t10*t15;
  const hybridyn::Lane t17 = t1 + t3;
  const hybridyn::Lane t19 = t17*t18;
  const hybridyn::Lane t20 = t16 + t19;
  const hybridyn::Lane t21 = t8*p[1];
  const hybridyn::Lane t22 = 0.5*t21 + t20;
  const hybridyn::Lane t23 = t22*p[3];
  const hybridyn::Lane t24 = p[1]*t23;
  const hybridyn::Lane t25 = 0.5*t24 + 0.083333333333333329*t9;
  const hybridyn::Lane t26 = t23*t18;
  const hybridyn::Lane t27 = t10*t17;
  const hybridyn::Lane t28 = t18*t15;
  const hybridyn::Lane t29 = t27 - t28;
  const hybridyn::Lane t30 = qd0 + qd1;
  const hybridyn::Lane t31 = p[1]*t30;
  const hybridyn::Lane t32 = t30*t31;
  const hybridyn::Lane t33 = t29 - t32*0.5;
  const hybridyn::Lane t34 = p[3]*t33;
  const hybridyn::Lane t35 = t10*t34;
  const hybridyn::Lane t36 = t26 + t35;
  const hybridyn::Lane t37 = p[0]*t36;
  const hybridyn::Lane t38 = t25 + t37;
  const hybridyn::Lane t39 = t7 + t38;
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t39);
  hybridyn::lanes::store(out + 1 * hybridyn::kLanes, t25);
}

}  // namespace hybridyn_pendulum
