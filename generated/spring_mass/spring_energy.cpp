// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// spring_energy: Potential energy of the springs, sum 1/2 k (l - l0)^2, J. out[0]. Reads q only (qd may be null).
// 6 operations after CSE (6 written out without sharing), 5 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_spring_mass {

void spring_energy(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = q[0]*q[0];
  const double t1 = std::sqrt(t0);
  const double t2 = t1 - p[2];
  const double t3 = t2*t2;
  const double t4 = t3*p[1];
  out[0] = t4*0.5;
}

}  // namespace hybridyn_spring_mass
