// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived: Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_stewart_distances {

void derived(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  (void)out;
}

}  // namespace hybridyn_stewart_distances
