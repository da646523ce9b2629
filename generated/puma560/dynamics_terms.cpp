// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms: mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// Calls of the separate functions: the model has no constraints, so they share little.
#include "model.hpp"

namespace hybridyn_puma560 {

void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  mass_matrix(q, qd, qdd, p, out);
  velocity_product(q, qd, qdd, p, out + 36);
  gravity(q, qd, qdd, p, out + 42);
}

}  // namespace hybridyn_puma560
