// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// Calls of the separate functions: the model has no constraints, so they share little.
#include "model.hpp"

namespace hybridyn_puma560 {

void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  inverse_dynamics(q, qd, qdd, p, out);
}

}  // namespace hybridyn_puma560
