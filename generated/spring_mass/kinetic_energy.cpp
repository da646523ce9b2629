// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kinetic_energy: Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// 3 operations after CSE (3 written out without sharing), 2 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_spring_mass {

void kinetic_energy(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = qd[0]*qd[0];
  const double t1 = t0*p[0];
  out[0] = t1*0.5;
}

}  // namespace hybridyn_spring_mass
