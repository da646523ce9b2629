// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.4.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms_lanes: dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,
// what dynamics_terms gives for sample l.
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const hybridyn::Lane q0 = hybridyn::lanes::load(q + 0 * hybridyn::kLanes);
  const hybridyn::Lane q1 = hybridyn::lanes::load(q + 1 * hybridyn::kLanes);
  const hybridyn::Lane qd0 = hybridyn::lanes::load(qd + 0 * hybridyn::kLanes);
  const hybridyn::Lane qd1 = hybridyn::lanes::load(qd + 1 * hybridyn::kLanes);
  hybridyn::Lane t8, t0;
  hybridyn::lanes::sincos(q1, t8, t0);
  const hybridyn::Lane t1 = t0*p[5];
  const hybridyn::Lane t2 = t1 + p[6];
  const hybridyn::Lane t3 = p[0]*t2;
  const hybridyn::Lane t4 = p[7]*0.33333333333333331 + t3;
  const hybridyn::Lane t5 = t4 + p[8]*0.33333333333333331;
  const hybridyn::Lane t6 = p[0]*t1;
  const hybridyn::Lane t7 = p[7]*0.33333333333333331 + 0.5*t6;
  const hybridyn::Lane t9 = qd0*qd0;
  const hybridyn::Lane t10 = t9*p[0];
  const hybridyn::Lane t11 = t8*t10;
  const hybridyn::Lane t12 = p[3]*t11;
  const hybridyn::Lane t13 = p[1]*t12;
  const hybridyn::Lane t14 = t12*t0;
  const hybridyn::Lane t15 = qd0 + qd1;
  const hybridyn::Lane t16 = p[1]*t15;
  const hybridyn::Lane t17 = t15*t16;
  const hybridyn::Lane t18 = t10*t0;
  const hybridyn::Lane t19 = t17*0.5 + t18;
  const hybridyn::Lane t20 = p[3]*t19;
  const hybridyn::Lane t21 = t8*t20;
  const hybridyn::Lane t22 = -t21 + t14;
  const hybridyn::Lane t23 = p[0]*t22;
  const hybridyn::Lane t24 = t13*0.5 + t23;
  const hybridyn::Lane t25 = 0.5*t1 + p[6];
  const hybridyn::Lane t26 = p[9]*0.5 + t25;
  hybridyn::Lane t31, t27;
  hybridyn::lanes::sincos(q0, t31, t27);
  const hybridyn::Lane t28 = t27*p[4];
  const hybridyn::Lane t29 = t26*t28;
  const hybridyn::Lane t30 = t8*p[5];
  const hybridyn::Lane t32 = p[4]*t31;
  const hybridyn::Lane t33 = t30*t32;
  const hybridyn::Lane t34 = -0.5*t33 + t29;
  const hybridyn::Lane t35 = t8*t32;
  const hybridyn::Lane t36 = t28*t0;
  const hybridyn::Lane t37 = t35 - t36;
  const hybridyn::Lane t38 = t37*p[5];
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t5);
  hybridyn::lanes::store(out + 1 * hybridyn::kLanes, t7);
  hybridyn::lanes::store(out + 2 * hybridyn::kLanes, t7);
  hybridyn::lanes::store(out + 3 * hybridyn::kLanes, p[7]*0.33333333333333331);
  hybridyn::lanes::store(out + 4 * hybridyn::kLanes, t24);
  hybridyn::lanes::store(out + 5 * hybridyn::kLanes, t13*0.5);
  hybridyn::lanes::store(out + 6 * hybridyn::kLanes, t34);
  hybridyn::lanes::store(out + 7 * hybridyn::kLanes, -(t38*0.5));
}

}  // namespace hybridyn_pendulum
