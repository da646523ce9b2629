// The generated functions of a model with Eigen types: the thin layer every
// algorithm of the runtime stands on. Sizes are checked (std::invalid_argument
// says what was expected and what came), inputs must be finite. The versions
// that write into a caller's buffer do not allocate.
//
// Units: SI. q: coordinates (nq), qd: rates, qdd: accelerations, in the model's
// coordinate order (Model::coordinate_index).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model.hpp"

namespace hybridyn {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using RowMatrixRef = Eigen::Ref<RowMatrix>;

// Gamma(q), nc: zero on the assembled mechanism.
void constraints(const Model& m, ConstVectorRef q, VectorRef out);
// J = dGamma/dq, nc x nq.
void constraint_jacobian(const Model& m, ConstVectorRef q, RowMatrixRef out);
// Jdot qd, nc: d2Gamma/dt2 = J qdd + bias.
void constraint_bias(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);
// M(q), nq x nq, symmetric positive definite.
void mass_matrix(const Model& m, ConstVectorRef q, RowMatrixRef out);
// h(q, qd), nq: Coriolis and centrifugal terms.
void velocity_product(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);
// g(q) = dU/dq, nq.
void gravity(const Model& m, ConstVectorRef q, VectorRef out);
// tau = M qdd + h + g, nq: the generalized forces the motion needs (before
// constraint forces and actuator efforts are separated).
void inverse_dynamics_residual(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd, VectorRef out);
// What one sample of inverse or forward dynamics needs, from one generated
// call each (the temporaries the separate functions share, the joints'
// trigonometry first, evaluated once); out is one vector of the sizes below.
// tau then J: out[0, nq) = tau, out[nq + i*nq + j] = J_ij.
void inverse_dynamics_terms(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd, VectorRef out);
inline int inverse_dynamics_terms_size(const Model& m) { return m.nq() + m.nc() * m.nq(); }
// M (nq x nq, row-major), h (nq), g (nq), J (nc x nq, row-major), Jdot qd
// (nc), one after the other, at these offsets.
void dynamics_terms(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);
struct DynamicsTermsLayout {
  int M, h, g, J, bias, size;
};
inline DynamicsTermsLayout dynamics_terms_layout(const Model& m) {
  const int nq = m.nq(), nc = m.nc();
  return {0, nq * nq, nq * nq + nq, nq * nq + 2 * nq, nq * nq + 2 * nq + nc * nq, nq * nq + 2 * nq + nc * nq + nc};
}
inline int dynamics_terms_size(const Model& m) { return dynamics_terms_layout(m).size; }
// K (J), U (J).
double kinetic_energy(const Model& m, ConstVectorRef q, ConstVectorRef qd);
double potential_energy(const Model& m, ConstVectorRef q);
// Named points in world coordinates, npoints x 3 (m).
void points(const Model& m, ConstVectorRef q, RowMatrixRef out);
// Frame poses, nframes x 12: rotation row-major then origin (world).
void frames(const Model& m, ConstVectorRef q, RowMatrixRef out);
// Derived (passive joint) angles and their rates, nderived (rad, rad/s).
void derived(const Model& m, ConstVectorRef q, VectorRef out);
void derived_rates(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);

// World Jacobians of the model's Jacobian frames, (6 njacobians) x nq: for
// frame k rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of its origin.
void frame_jacobians(const Model& m, ConstVectorRef q, RowMatrixRef out);
// Their acceleration biases Jdot qd, njacobians x 6 (angular, then linear).
void frame_biases(const Model& m, ConstVectorRef q, ConstVectorRef qd, RowMatrixRef out);

// Viscous friction: generalized forces Q_f (nq) and dissipated power 2F >= 0 (W).
void friction_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);
double dissipation_power(const Model& m, ConstVectorRef q, ConstVectorRef qd);
Eigen::VectorXd friction_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd);

// Force elements (the model file's forces:; zero for a model without them).
// t is the time (s) the elements' expressions see. Generalized forces Q (nq) of
// all elements together; the springs' and their dampers' part of them alone;
// the springs' potential energy (J); the power their dampers dissipate (W, >= 0).
void applied_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, double t, VectorRef out);
Eigen::VectorXd applied_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, double t);
void spring_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out);
Eigen::VectorXd spring_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd);
double spring_energy(const Model& m, ConstVectorRef q);
// Throws std::domain_error, "<who>: the force elements' generalized forces
// are not numbers (NaN) on z2 at this state: ...", naming the coordinates and
// the model's force elements, when Q (applied_forces' output) is not finite:
// a spring of zero length, an expression outside its domain, or a state too
// large. For the dynamics, which would otherwise blame the state's size alone.
void check_applied_forces(const Model& m, ConstVectorRef Q, const char* who);
double damping_power(const Model& m, ConstVectorRef q, ConstVectorRef qd);

// The columns idx of a matrix (the block of J for some coordinates).
Eigen::MatrixXd select_columns(const RowMatrix& J, const std::vector<int>& idx);

// Allocating conveniences.
RowMatrix frame_jacobians(const Model& m, ConstVectorRef q);
RowMatrix frame_biases(const Model& m, ConstVectorRef q, ConstVectorRef qd);
Eigen::VectorXd constraints(const Model& m, ConstVectorRef q);
RowMatrix constraint_jacobian(const Model& m, ConstVectorRef q);
Eigen::VectorXd constraint_bias(const Model& m, ConstVectorRef q, ConstVectorRef qd);
RowMatrix mass_matrix(const Model& m, ConstVectorRef q);
Eigen::VectorXd velocity_product(const Model& m, ConstVectorRef q, ConstVectorRef qd);
Eigen::VectorXd gravity(const Model& m, ConstVectorRef q);
Eigen::VectorXd inverse_dynamics_residual(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd);
RowMatrix points(const Model& m, ConstVectorRef q);
RowMatrix frames(const Model& m, ConstVectorRef q);
Eigen::VectorXd derived(const Model& m, ConstVectorRef q);
Eigen::VectorXd derived_rates(const Model& m, ConstVectorRef q, ConstVectorRef qd);

}  // namespace hybridyn
