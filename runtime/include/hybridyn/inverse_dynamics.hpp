// Inverse dynamics by Lagrange's equations with multipliers (paper §7, eq. 55
// and its appendix): the generated residual tau = M qdd + h + g must equal the
// actuator efforts on the actuated coordinates plus the constraint forces,
//   tau(q, qd, qdd) - Q_friction - Q_forces = J^T lambda + B u,
// (Q_forces: the model's force elements, forces: in the model file, at the time options.time),
// solved for the multipliers lambda (nc) and the efforts u (nu), for any model:
// - nc + nu = nq (every closed-loop robot with as many motors as mobility, and
//   a fully actuated serial arm with nc = 0): B has no entries on the passive
//   rows, so lambda = J_p^-T tau_p and u = tau_a - J_a^T lambda, one nc x nc
//   factorization of J_p (the block whose singularity is the forward, type II,
//   singularity);
// - otherwise [J^T B] is solved in the least-squares sense (SVD): with more
//   motors than needed (redundant actuation) the efforts of smallest norm |u|
//   among the exact solutions; with fewer motors than mobility the solution is
//   accepted when the residual is at rounding level (the motion is one the
//   passive modes make by themselves) and refused with InconsistentMotionError
//   naming the coordinates otherwise.
// q, qd, qdd are in the model's coordinates: for Euler-angle coordinates the
// angular velocities are the generated frame Jacobians times qd
// (frame_jacobians in generated_terms.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "conditioning.hpp"
#include "generated_terms.hpp"
#include "model.hpp"

namespace hybridyn {

struct InverseDynamicsOptions {
  // Square systems (nc + nu = nq): refuse when kappa_1 of J_p (the larger
  // of its values equilibrated and in the model's units, so that a row or column
  // that vanishes at a singularity is not scaled back up) exceeds this
  // (conditioning.hpp): exact for nc <= 6
  // (small_inverse.hpp), estimated beyond; infinity skips the check
  // (condition is then NaN). Other systems are solved by SVD and judged by
  // their residual, not by this limit.
  double max_condition = kMaxCondition;
  // The model's own viscous friction (its friction: section) acts on the
  // motion unless this is switched off: the efforts then overcome it.
  bool friction = true;
  // The model's force elements (forces:) act likewise unless switched off;
  // time (s) is the t their expressions see.
  bool forces = true;
  double time = 0;
};

struct InverseDynamicsResult {
  Eigen::VectorXd efforts;      // nu, in effort order (N or N m)
  Eigen::VectorXd multipliers;  // nc (N for the length constraints, in the constraints' units)
  // Square systems: kappa_1 of J_p, the larger of its values equilibrated
  // and in the model's units (exact for nc <= 6, else estimated), NaN when
  // not checked; other systems: sigma_max / sigma_rank
  // of [J^T B] (2-norm, from the SVD).
  double condition = 0;
  // With fewer motors than mobility: the passive modes at q (passive_modes below), nq x k; the
  // efforts were determined because the motion is consistent with their dynamics. nq x 0 otherwise.
  Eigen::MatrixXd passive_modes;
};

// The requested motion needs generalized forces that neither the actuators
// nor the constraints can supply (fewer motors than the mechanism's
// mobility, and the motion is not one its passive modes make by themselves).
// what() names the coordinates; residual() is the largest unmatched force.
class InconsistentMotionError : public std::domain_error {
 public:
  InconsistentMotionError(const std::string& what, double residual) : std::domain_error(what), residual_(residual) {}
  double residual() const { return residual_; }

 private:
  double residual_;
};

// The buffers of the square J_p^T lambda = tau_p solve by LU beyond nc = 6, on
// matrices of type Mat and vectors of type Vec (the workspace's, size known
// at run time); nc <= 6 solves on fixed-size matrices on the stack.
template <class Mat, class Vec>
struct SquareSolveBuffers {
  explicit SquareSolveBuffers(int n = Mat::RowsAtCompileTime)
      : Jp(n, n), rp(n), lambda(n), x(n), y(n), z(n), row_scale(n), column_scale(n), residual(n), column_sum(n), lu(n) {}
  Mat Jp;
  Vec rp, lambda, x, y, z;  // x, y, z: scratch of the condition estimate
  Vec row_scale, column_scale, residual;  // equilibration and refinement
  Vec column_sum;                         // of |J_p^T| in the model's units, for kappa_1 there
  Eigen::PartialPivLU<Mat> lu;
};

// Buffers for inverse_dynamics: reused, so a call with the same model
// allocates nothing on the square path (nc + nu = nq, at most
// kMaxConstraints constraints); the general path (redundant or fewer
// actuators, many constraints) allocates its SVD.
struct InverseDynamicsWorkspace {
  explicit InverseDynamicsWorkspace(const Model& m);
  std::vector<int> passive, actuated;  // coordinate indices
  Eigen::VectorXd tau, friction, applied;  // applied: the force elements' Q
  Eigen::VectorXd terms;                   // tau and J as inverse_dynamics_terms writes them
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J;
  bool square;  // nc + nu = nq: lambda from J_p alone (one nc x nc LU)
  SquareSolveBuffers<SmallMatrix, SmallVector> large_square;  // sized for square models with nc > 6 only
};

// q, qd, qdd: a consistent state (constraints, their rates and accelerations
// zero; consistent_motion_residuals says how far a state is from that).
// The model's friction is included unless options.friction is false.
// Throws SingularConfigurationError past the condition threshold,
// std::invalid_argument for wrong sizes or non-finite input and
// std::domain_error when a result is not representable (overflow, NaN).
void inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                      InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                      const InverseDynamicsOptions& options = {});

InverseDynamicsResult inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       const InverseDynamicsOptions& options = {});

// kLanes samples at once (inverse_dynamics_batch): the generated
// inverse_dynamics_terms_lanes and the square solve for nc <= 6 on Lanes
// (lanes.hpp), each lane the single call's result bit for bit. Buffers
// interleaved by lane, made once.
struct InverseDynamicsLanes {
  explicit InverseDynamicsLanes(const Model& m);
  std::vector<double> q, qd, qdd, terms;  // x[i * kLanes + l]
  std::vector<Lane> efforts;              // nu
};

// Sample l: q[l], qd[l], qdd[l] (nq each) in, efforts[l] (nu), multipliers[l]
// (nc) and condition[l] out. Returns the samples done (bit l for sample l);
// the others (not finite, singular, past options.max_condition, a model
// without the square fixed-size solve) are left untouched, for
// inverse_dynamics to compute or to refuse with its message.
unsigned inverse_dynamics_lanes(const Model& m, const double* const (&q)[kLanes], const double* const (&qd)[kLanes],
                                const double* const (&qdd)[kLanes], InverseDynamicsWorkspace& ws,
                                InverseDynamicsLanes& lanes, double* const (&efforts)[kLanes],
                                double* const (&multipliers)[kLanes], double (&condition)[kLanes],
                                const InverseDynamicsOptions& options = {});

// How far (q, qd, qdd) is from a possible motion: max |Gamma| (in the
// constraints' units), max |J qd| and max |J qdd + Jdot qd|.
struct MotionResiduals {
  double position = 0, velocity = 0, acceleration = 0;
};
MotionResiduals consistent_motion_residuals(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& qd,
                                            const Eigen::Ref<const Eigen::VectorXd>& qdd);
// Whether (q, qd, qdd) is a possible motion, held to the tolerances of the
// command line's --state (simulate's initial state and Python's per-sample
// calls too), each relative to the size of what enters it (max norms):
// max |Gamma| <= 1e-9, max |J qd| <= 1e-9 max(1, |J| |qd|),
// max |J qdd + Jdot qd| <= 1e-9 max(1, |J| (|qdd| + |qd|^2)).
// The first residual beyond its tolerance, said in words ("q does not
// satisfy the constraints (max |Gamma| = 0.245, tolerance 1e-09)"), or
// what = None and "". Without qdd only q and qd are checked.
struct MotionInconsistency {
  enum class What { None, Position, Velocity, Acceleration } what = What::None;
  std::string message;
};
// Those tolerances at J = J(q) for qd and qdd (none: |qdd| = 0); consistent_rates
// and consistent_accelerations judge given values by them too.
MotionResiduals motion_tolerances(const RowMatrix& J, const Eigen::Ref<const Eigen::VectorXd>& qd,
                                  const Eigen::Ref<const Eigen::VectorXd>* qdd = nullptr);
MotionInconsistency motion_inconsistency(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd);
MotionInconsistency motion_inconsistency(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd);

// The passive modes at q: the motions the closed mechanism can make with
// every motor still (J v = 0, v_a = 0), one column each, in reduced echelon
// form (each mode has a coordinate of its own with entry 1, where the other
// modes are 0; entries below 1e-12 of the largest are 0). nq x 0 when the
// motors drive every motion.
Eigen::MatrixXd passive_modes(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q);

// "mode 1: ball1_x 1, ball1_y -0.23; mode 2: ..." (entries to 4 digits), or "none".
std::string describe_passive_modes(const Model& m, const Eigen::MatrixXd& modes);

// The solve alone: efforts and multipliers from a residual ws.tau (the
// generalized forces the motion needs, friction removed) and ws.J.
void solve_efforts(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                   const InverseDynamicsOptions& options = {});

}  // namespace hybridyn
