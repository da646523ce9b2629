// Generated from fourbar_spring.yaml (sha256 8604ec9cc877f123ce1b7c03812d9d67d94624f2149778f25bdac7b2ca383962) by hybridyn-gen 0.1.0. Do not edit: change the model file or the generator and regenerate.
// derived_rates: Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// 0 operations after CSE (0 written out without sharing), 0 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_fourbar_spring {

void derived_rates(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept {
  (void)q;
  (void)qd;
  (void)qdd;
  (void)p;
  (void)out;
}

}  // namespace hybridyn_fourbar_spring
