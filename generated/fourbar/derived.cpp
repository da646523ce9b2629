// Generated from fourbar.yaml (sha256 595d2852b125ce3cb6e2078928b068c024cb9c177c7e002922b2051b73c049f9) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// derived: Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// 0 operations after CSE (0 written out without sharing), 0 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar {

void derived(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  (void)out;
}

}  // namespace hybridyn_fourbar
