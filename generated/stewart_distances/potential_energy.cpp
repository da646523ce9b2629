// Generated from stewart_distances.yaml (sha256 0321f1ffaffacc4861c5404db5d818016388daa2a146ab9e34ca4d88788ccb1b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// potential_energy: Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// 2 operations after CSE (2 written out without sharing), 2 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void potential_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const double t0 = p[7]*q[2];
  const double t1 = t0*p[6];
  out[0] = t1;
}

}  // namespace hybridyn_stewart_distances
