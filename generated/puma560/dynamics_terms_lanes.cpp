// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// dynamics_terms_lanes: dynamics_terms for hybridyn::kLanes samples at once, each array interleaved by lane:
// q[i * kLanes + l] is q_i of sample l (qd, out alike); p as for one sample. Lane by lane, through dynamics_terms
// (a model without constraints: its terms share little, and its lane-wise code would double the compile time).
#include "model.hpp"

namespace hybridyn_puma560 {

void dynamics_terms_lanes(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)qdd;
  double ql[6], qdl[6], o[48];
  for (int l = 0; l < hybridyn::kLanes; ++l) {
    for (int i = 0; i < 6; ++i) {
      ql[i] = q[i * hybridyn::kLanes + l];
      qdl[i] = qd[i * hybridyn::kLanes + l];
    }
    dynamics_terms(ql, qdl, nullptr, p, o);
    for (int i = 0; i < 48; ++i) out[i * hybridyn::kLanes + l] = o[i];
  }
}

}  // namespace hybridyn_puma560
