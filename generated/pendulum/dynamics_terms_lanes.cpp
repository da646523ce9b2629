// Generated from pendulum.yaml (sha256 6c255c67a3cd56b8731515a45238819623ba1fe18cedac8e76197d80716ac461) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms_lanes: dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, out alike); p as for one sample. Lane by lane, through dynamics_terms
// (a model without constraints: its terms share little, and its lane-wise code would double the compile time).
#include "model.hpp"

namespace hybridyn_pendulum {

void dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)qdd;
  double ql[2], qdl[2], o[8];
  for (int l = 0; l < hybridyn::kLanes; ++l) {
    for (int i = 0; i < 2; ++i) {
      ql[i] = q[i * hybridyn::kLanes + l];
      qdl[i] = qd[i * hybridyn::kLanes + l];
    }
    dynamics_terms(ql, qdl, nullptr, p, o);
    for (int i = 0; i < 8; ++i) out[i * hybridyn::kLanes + l] = o[i];
  }
}

}  // namespace hybridyn_pendulum
