// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 17 operations after CSE (20 written out without sharing), 15 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_pendulum {

void potential_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = std::sin(q[0]);
  const double t1 = p[0]*t0;
  const double t2 = std::cos(q[1]);
  const double t3 = t2*t0;
  const double t4 = std::sin(q[1]);
  const double t5 = std::cos(q[0]);
  const double t6 = t4*t5;
  const double t7 = t3 + t6;
  const double t8 = p[1]*t7;
  const double t9 = 0.5*t8 + t1;
  const double t10 = p[4]*t9;
  const double t11 = t10*p[3];
  const double t12 = p[4]*t1;
  const double t13 = p[2]*t12;
  const double t14 = t11 + t13*0.5;
  out[0] = t14;
}

}  // namespace hybridyn_pendulum
