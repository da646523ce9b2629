// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// spring_forces: The springs' and their dampers' part of applied_forces, -(k (l - l0) + c ldot) dl/dq, N or N m. out[j]. Reads q, qd (t unused).
// 11 operations after CSE (14 written out without sharing), 11 temporaries.
#include "model.hpp"

#include <cmath>

namespace hybridyn_spring_mass {

void spring_forces(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, double* __restrict out) noexcept {
  (void)q;
  (void)qd;
  (void)t;
  (void)p;
  const double t0 = q[0]*q[0];
  const double t1 = 1.0/std::sqrt(t0);
  const double t2 = t1*q[0];
  const double t3 = qd[0]*q[0];
  const double t4 = t3*t1;
  const double t5 = p[3]*t4;
  const double t6 = std::sqrt(t0);
  const double t7 = t6 - p[2];
  const double t8 = p[1]*t7;
  const double t9 = t5 + t8;
  const double t10 = t2*t9;
  out[0] = -t10;
}

}  // namespace hybridyn_spring_mass
