// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// derived: Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries; reads the parameter terms p[np + k].
#include "model.hpp"

#include <cmath>

namespace hybridyn_3prs_rrp_extended {

void derived(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  (void)out;
}

}  // namespace hybridyn_3prs_rrp_extended
