// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// damping_power: Power dissipated by the springs' dampers, sum c ldot^2 >= 0, W. out[0]. Reads q, qd.
// 6 operations after CSE (6 written out without sharing), 6 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_spring_mass {

void damping_power(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = qd[0]*q[0];
  const double t1 = q[0]*q[0];
  const double t2 = 1.0/std::sqrt(t1);
  const double t3 = t0*t2;
  const double t4 = t3*t3;
  const double t5 = p[3]*t4;
  out[0] = t5;
}

}  // namespace hybridyn_spring_mass
