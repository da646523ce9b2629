// Forward dynamics of the constrained system: the KKT system
//   [ M  -J^T ] [ qdd    ]   [ B u + Q_f + Q_e - h - g  ]
//   [ J   0   ] [ lambda ] = [ -Jdot qd - stabilization ]
// equilibrated (coordinates by about 1/sqrt(M_ii), constraint rows by their norms),
// solved by a structured factorization (the constraint rows added to the
// coordinate rows, which makes the leading block positive definite also where
// M is singular, then an LDL^T factorization of the symmetric
// quasi-definite matrix; forward_dynamics.cpp says why the solution is the
// same) or, where that breaks down or when asked, by partial-pivot LU, either
// with one step of mixed-precision iterative refinement: the accelerations are
// as accurate as the configuration allows even when the inertias span many
// orders of magnitude (see the test
// Dynamics.ForwardDynamicsIsAccurateAgainstAnExtendedPrecisionSolve); then
// integrated by an adaptive, error-controlled Runge-Kutta (Cash-Karp 5(4),
// Boost.Odeint), with constraint stabilisation by Baumgarte's method or by
// projection onto the position and velocity constraint manifolds after each
// step. Q_f: viscous friction; Q_e(q, qd, t): the model's force elements
// (forces: in the model file). Reports constraint drift, energy, input and
// dissipated work.
// Coordinates, rates and efforts are the model's own (for Euler-angle
// coordinates, the rates are Euler-angle rates: the angular velocity of a frame
// is its generated frame Jacobian times qd, frame_jacobians in
// generated_terms.hpp; declare the frame in the model's outputs.jacobians).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <vector>

#include "conditioning.hpp"
#include "lanes.hpp"
#include "model.hpp"

namespace hybridyn {

enum class Stabilization { None, Baumgarte, Projection };

// How the KKT system is factorized. Structured (the default) falls back to Lu
// on a breakdown; Lu is the general reference (tests and benchmarks compare).
enum class KktSolver { Structured, Lu };

struct ForwardDynamicsOptions {
  Stabilization stabilization = Stabilization::Projection;
  // Baumgarte: Gamma'' + 2 omega Gamma' + omega^2 Gamma = 0 (critically damped).
  double baumgarte_omega = 20.0;  // 1/s
  double absolute_tolerance = 1e-10, relative_tolerance = 1e-10;  // integrator error control
  double output_step = 0.01;      // s between recorded samples
  double max_step = 0.01;         // s
  // simulate: the most integrator steps (tried) that the error control makes
  // shorter than 1e-4 of max_step. Past it SimulationError names the time
  // reached and the step size: a
  // state or efforts far beyond the model's scale (efforts of 1e12, rates of
  // 1e8) would otherwise take millions of tiny steps, silently, for minutes.
  long long max_steps = 500000;
  // Refuse the KKT solve beyond this kappa_1 estimate (conditioning.hpp;
  // SingularConfigurationError); infinity skips the estimate. The
  // structured solve runs the estimate only where an upper bound of kappa_1
  // from its factors exceeds the limit (the refusals are the same). Any
  // finite limit also refuses a constraint row of J that is rounding noise
  // (below 2^-46 of the largest row of J D: a type II singularity where a
  // constraint no longer sees the coordinates); infinity skips that too.
  double max_condition = kMaxCondition;
  KktSolver kkt_solver = KktSolver::Structured;
  double start_time = 0;          // s: the time of the initial state; efforts, samples and errors see t from here
  // s: the time t the force elements see in one forward_dynamics call;
  // simulate sets it to the simulation's time (start_time + elapsed).
  double time = 0;
  // simulate: integrate from an initial state outside the tolerances of a
  // possible motion (motion_inconsistency) instead of refusing it, e.g. to go
  // on from the last sample of a run without stabilization, which has drifted.
  bool allow_inconsistent_start = false;
};

// simulate refuses a span of more recorded samples (t_end / output_step) or
// more steps at max_step (t_end / max_step) than these: it could not be held
// in memory, or would take days (1e11 steps of a few microseconds).
constexpr double kMaxSimulationSamples = 1e7, kMaxSimulationSteps = 1e11;

// The integration cannot go on (the step size fell below 1e-12 s, the steps
// passed max_steps, or the state could not be brought back onto the
// constraints); what() says which and when.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Actuator efforts u (nu, effort order) at time t and state (q, qd).
using EffortFunction = std::function<void(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& u)>;

struct SimulationSample {
  double t = 0;
  Eigen::VectorXd q, qd;
  double kinetic = 0, potential = 0;  // J
  double input_work = 0;              // integral of u . qd_actuated (J)
  double dissipated_work = 0;         // integral of the friction power (J)
  double spring_energy = 0;           // the force elements' springs, 1/2 k (l - l0)^2 (J)
  double force_work = 0;              // integral of Q_e . qd, the work of all force elements (J)
  double damping_work = 0;            // integral of the springs' damping power (J), part of -force_work
  double position_drift = 0;          // max |Gamma_i| (m)
  double velocity_drift = 0;          // max |(J qd)_i| (m/s)
};

struct SimulationResult {
  std::vector<SimulationSample> samples;
  long long accepted_steps = 0, rejected_steps = 0;
};

// Buffers for one KKT solve; reused, so repeated calls allocate nothing.
struct ForwardDynamicsWorkspace {
  explicit ForwardDynamicsWorkspace(const Model& m);
  Eigen::VectorXd terms;  // M, h, g, J, Jdot qd as dynamics_terms writes them (M and J are read there)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> B;  // J equilibrated
  Eigen::VectorXd h, g, bias, gamma, Jqd, friction, applied, rhs, x, cx, cy, cz;  // cx, cy, cz: scratch of the condition estimate
  Eigen::VectorXd scale, residual;  // equilibration of the KKT system, the loops' refinement residual (not the written code's)
  Eigen::VectorXd inverse_pivot, solve_scratch;  // of the structured factorization
  Eigen::MatrixXd A;                // M equilibrated
  Eigen::MatrixXd Q, Lt;            // the structured factorization (lower triangle), its rows
  Eigen::MatrixXd K;                // the equilibrated KKT matrix, for the LU
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  // sized once: compute() on the same size reuses its storage
  KktSolver solved_by = KktSolver::Structured;  // the factorization the last call used
  // The conditioning in the last call: an upper bound of kappa_1 of the
  // equilibrated K from the factors of the solve that was used (NaN when the
  // limit is infinite), and whether it exceeded the limit, so that the
  // kappa_1 estimate ran (which refuses above the limit).
  double condition_bound = std::nan("");
  bool condition_estimated = false;
};

// One right-hand side: accelerations qdd (nq) and multipliers lambda (nc).
void forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& u,
                      ForwardDynamicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> qdd, Eigen::Ref<Eigen::VectorXd> lambda,
                      const ForwardDynamicsOptions& options = {});

// kLanes samples of forward_dynamics at once, for the batches: the generated
// dynamics_terms_lanes, then the equilibration, the structured
// factorization, the solution, its refinement step and the condition bound
// on kLanes samples at a time (Lane, lanes.hpp), each lane the single call's
// operations in the same order, bit for bit; the friction and force elements
// sample by sample (their own generated functions). The buffers, made for
// one model, interleave the samples by lane (entry i of sample l at
// i * kLanes + l).
struct ForwardDynamicsLanes {
  explicit ForwardDynamicsLanes(const Model& m);
  std::vector<double> q, qd, terms;  // dynamics_terms_lanes' input and output
  std::vector<Lane> M, J, h, g, bias, friction, applied;  // as in the workspace
  std::vector<Lane> A, B, scale, rhs, Q, Lt, inverse_pivot, solve_scratch, x, cx, cy, cz, residual;
};

// Sample l: q[l], qd[l] (nq each) and u[l] (nu) in, qdd[l] (nq) and
// lambda[l] (nc) out. Returns the samples done (bit l for sample l); the
// others are left untouched, for forward_dynamics to compute or to refuse
// with its message: a value that is not finite, a structured factorization
// that breaks down (the single call falls back to the LU), a condition bound
// that does not prove options.max_condition (the single call estimates),
// results that are not finite, options other than the structured solve
// without Baumgarte stabilization, buffers made for another model.
unsigned forward_dynamics_lanes(const Model& m, const double* const (&q)[kLanes], const double* const (&qd)[kLanes],
                                const double* const (&u)[kLanes], ForwardDynamicsWorkspace& ws,
                                ForwardDynamicsLanes& lanes, double* const (&qdd)[kLanes],
                                double* const (&lambda)[kLanes], const ForwardDynamicsOptions& options = {});

struct ForwardDynamicsResult {
  Eigen::VectorXd qdd;          // nq
  Eigen::VectorXd multipliers;  // nc
};
// The same, allocating its workspace and result (for a call now and then; a
// loop keeps a ForwardDynamicsWorkspace).
ForwardDynamicsResult forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& u,
                                       const ForwardDynamicsOptions& options = {});

// Projects (q, qd) onto Gamma = 0 and J qd = 0 (minimum-norm corrections,
// Gauss-Newton to max |Gamma| <= 1e-14 or 20 iterations). Throws
// SimulationError with the residual when max |Gamma| is still above 1e-10.
void project_onto_constraints(const Model& m, Eigen::VectorXd& q, Eigen::VectorXd& qd);

// Integrates from a consistent state (q0, qd0) at options.start_time for a
// duration t_end (s); sample times are absolute (start_time + elapsed).
// Refuses (std::invalid_argument, with the residual) a q0 or qd0 outside the
// tolerances of motion_inconsistency, unless allow_inconsistent_start:
// assemble and consistent_rates give a consistent one.
// Throws SingularConfigurationError if the motion reaches a singular
// configuration and SimulationError when the integration cannot go on, both
// with the time.
SimulationResult simulate(const Model& m, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, double t_end,
                          const EffortFunction& efforts, const ForwardDynamicsOptions& options = {});

}  // namespace hybridyn
