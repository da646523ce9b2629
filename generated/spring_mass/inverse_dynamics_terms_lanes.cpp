// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms_lanes: inverse_dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,
// what inverse_dynamics_terms gives for sample l.
#include "model.hpp"

#include <cmath>

namespace hybridyn_spring_mass {

void inverse_dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  const hybridyn::Lane qdd0 = hybridyn::lanes::load(qdd + 0 * hybridyn::kLanes);
  const hybridyn::Lane t0 = p[0]*qdd0;
  hybridyn::lanes::store(out + 0 * hybridyn::kLanes, t0);
}

}  // namespace hybridyn_spring_mass
