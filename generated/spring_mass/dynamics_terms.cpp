// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms: mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// Calls of the separate functions: the model has no constraints, so they share little.
#include "model.hpp"

namespace hybridyn_spring_mass {

void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  mass_matrix(q, qd, qdd, p, out);
  velocity_product(q, qd, qdd, p, out + 1);
  gravity(q, qd, qdd, p, out + 2);
}

}  // namespace hybridyn_spring_mass
