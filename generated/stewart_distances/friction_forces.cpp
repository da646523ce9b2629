// Generated from stewart_distances.yaml (sha256 0321f1ffaffacc4861c5404db5d818016388daa2a146ab9e34ca4d88788ccb1b) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// friction_forces: Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.
// 0 operations after CSE (0 written out without sharing), 0 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void friction_forces(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  out[0] = 0.0;
  out[1] = 0.0;
  out[2] = 0.0;
  out[3] = 0.0;
  out[4] = 0.0;
  out[5] = 0.0;
  out[6] = 0.0;
  out[7] = 0.0;
  out[8] = 0.0;
  out[9] = 0.0;
  out[10] = 0.0;
  out[11] = 0.0;
}

}  // namespace hybridyn_stewart_distances
