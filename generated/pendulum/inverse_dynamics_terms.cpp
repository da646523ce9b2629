// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// inverse_dynamics_terms: inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// Calls of the separate functions: the model has no constraints, so they share little.
#include "model.hpp"

namespace hybridyn_pendulum {

void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  inverse_dynamics(q, qd, qdd, p, out);
}

}  // namespace hybridyn_pendulum
