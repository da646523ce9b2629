#include "hybridyn/forward_dynamics.hpp"

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"

namespace hybridyn {

ForwardDynamicsWorkspace::ForwardDynamicsWorkspace(const Model& m)
    : M(m.nq(), m.nq()), J(m.nc(), m.nq()), h(m.nq()), g(m.nq()), bias(m.nc()), gamma(m.nc()), Jqd(m.nc()),
      friction(m.nq()), applied(m.nq()), rhs(m.nq() + m.nc()), x(m.nq() + m.nc()), cx(m.nq() + m.nc()),
      cy(m.nq() + m.nc()), cz(m.nq() + m.nc()), scale(m.nq() + m.nc()), residual(m.nq() + m.nc()),
      K(m.nq() + m.nc(), m.nq() + m.nc()), lu(m.nq() + m.nc()) {}

void forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& u,
                      ForwardDynamicsWorkspace& ws, Eigen::Ref<Eigen::VectorXd> qdd, Eigen::Ref<Eigen::VectorXd> lambda,
                      const ForwardDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc();
  if (u.size() != m.nu())
    throw std::invalid_argument("forward_dynamics: " + std::to_string(u.size()) + " efforts, expected " +
                                std::to_string(m.nu()));
  mass_matrix(m, q, ws.M);
  constraint_jacobian(m, q, ws.J);
  velocity_product(m, q, qd, ws.h);
  gravity(m, q, ws.g);
  constraint_bias(m, q, qd, ws.bias);
  if (m.has_friction()) friction_forces(m, q, qd, ws.friction);
  else ws.friction.setZero();
  if (m.has_forces()) applied_forces(m, q, qd, o.time, ws.applied);
  else ws.applied.setZero();
  ws.rhs.head(nq) = ws.friction + ws.applied - ws.h - ws.g;
  for (int i = 0; i < m.nu(); ++i) ws.rhs[m.generated().actuated_coordinates[i]] += u[i];
  ws.rhs.tail(nc) = -ws.bias;
  if (o.stabilization == Stabilization::Baumgarte) {
    constraints(m, q, ws.gamma);
    const double w = o.baumgarte_omega;
    ws.Jqd.noalias() = ws.J * qd;
    ws.rhs.tail(nc) -= 2 * w * ws.Jqd + w * w * ws.gamma;
  }
  // Equilibrate before factorizing: inertias of one robot span many orders
  // of magnitude (1e-6 kg m^2 for a light arm link, 26 kg for a platform),
  // and an unscaled partial-pivot LU then loses up to 1e-5 of the light
  // coordinates' accelerations. Coordinates are scaled symmetrically by
  // 1/sqrt(M_ii) (unit diagonal of the scaled M; a coordinate without inertia
  // keeps scale 1), constraint rows by 1/|row of J D| (each rounded to a power of two):
  //   [D M D  -(S J D)^T] [D^-1 qdd  ]   [D f]
  //   [S J D   0        ] [S^-1 lambda] = [S b]
  // The condition estimate is then of the scaled matrix (a property of the
  // configuration, not of the units).
  for (int i = 0; i < nq; ++i) ws.scale[i] = inverse_power_of_two(std::sqrt(std::max(ws.M(i, i), 0.0)));
  for (int r = 0; r < nc; ++r) {
    double norm2 = 0;
    for (int j = 0; j < nq; ++j) norm2 += ws.J(r, j) * ws.J(r, j) * ws.scale[j] * ws.scale[j];
    ws.scale[nq + r] = inverse_power_of_two(std::sqrt(norm2));
  }
  for (int j = 0; j < nq; ++j) {
    for (int i = 0; i < nq; ++i) ws.K(i, j) = ws.scale[i] * ws.M(i, j) * ws.scale[j];
    for (int r = 0; r < nc; ++r) {
      const double v = ws.scale[nq + r] * ws.J(r, j) * ws.scale[j];
      ws.K(nq + r, j) = v;
      ws.K(j, nq + r) = -v;
    }
  }
  ws.K.bottomRightCorner(nc, nc).setZero();
  ws.rhs.array() *= ws.scale.array();
  ws.lu.compute(ws.K);
  // An infinite limit skips the estimate (about 1 us of the 18 x 18 solve's time).
  const double cond = std::isinf(o.max_condition) ? 0.0 : condition_estimate(ws.lu, ws.K, ws.cx, ws.cy, ws.cz);
  if (!(cond <= o.max_condition)) {
    std::ostringstream os;
    os << "forward dynamics: the KKT matrix is singular (condition number of the equilibrated matrix, kappa_1 "
          "estimate, " << cond << ", limit " << o.max_condition << "): a singular configuration, or a coordinate "
          "without inertia";
    throw SingularConfigurationError(os.str(), cond);
  }
  ws.x = ws.lu.solve(ws.rhs);
  extended_residual(ws.K, ws.x, ws.rhs, ws.residual);  // one step of mixed-precision refinement
  ws.cx = ws.lu.solve(ws.residual);  // into a workspace vector: no temporary
  ws.x += ws.cx;
  ws.x.array() *= ws.scale.array();
  if (!ws.x.allFinite())
    throw std::domain_error(std::string("forward dynamics: the accelerations ") +
                            (ws.x.hasNaN() ? "are not numbers (NaN)" : "overflowed") +
                            "; the state's or efforts' values are too large for double precision");
  qdd = ws.x.head(nq);
  lambda = ws.x.tail(nc);
}

ForwardDynamicsResult forward_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& u, const ForwardDynamicsOptions& o) {
  ForwardDynamicsWorkspace ws(m);
  ForwardDynamicsResult r;
  r.qdd.resize(m.nq());
  r.multipliers.resize(m.nc());
  forward_dynamics(m, q, qd, u, ws, r.qdd, r.multipliers, o);
  return r;
}

void project_onto_constraints(const Model& m, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
  if (m.nc() == 0) return;
  double residual = 0;
  for (int it = 0;; ++it) {
    Eigen::VectorXd G = constraints(m, q);
    residual = G.cwiseAbs().maxCoeff();
    if (!(residual > 1e-14) || it == 20) break;
    q -= constraint_jacobian(m, q).completeOrthogonalDecomposition().solve(G);
  }
  if (!(residual <= 1e-10)) {
    std::ostringstream os;
    os << "projection onto the constraints did not converge: max |Gamma| = " << residual
       << " after 20 Gauss-Newton iterations (the state drifted too far from the constraints)";
    throw SimulationError(os.str());
  }
  RowMatrix J = constraint_jacobian(m, q);
  qd -= J.completeOrthogonalDecomposition().solve(J * qd);
}

SimulationResult simulate(const Model& m, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, double t_end,
                          const EffortFunction& efforts, const ForwardDynamicsOptions& o) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  const int nq = m.nq(), nu = m.nu();
  if (q0.size() != nq || qd0.size() != nq) throw std::invalid_argument("simulate: the state must have nq entries");
  if (!q0.allFinite() || !qd0.allFinite()) throw std::invalid_argument("simulate: the initial state is not finite");
  if (!(t_end >= 0) || !std::isfinite(t_end)) throw std::invalid_argument("simulate: t_end must be finite and >= 0");
  if (!(o.output_step > 0) || !(o.max_step > 0)) throw std::invalid_argument("simulate: steps must be > 0");
  ForwardDynamicsWorkspace ws(m);
  Eigen::VectorXd q(nq), qd(nq), qdd(nq), lambda(m.nc()), u(nu);
  // State: q, qd, input work, dissipated work.
  const double t0 = o.start_time;
  if (!std::isfinite(t0)) throw std::invalid_argument("simulate: the start time must be finite");
  ForwardDynamicsOptions at = o;  // at.time: the simulation's time
  auto system = [&](const State& x, State& dx, double t) {
    q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
    qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
    u.setZero();
    efforts(t0 + t, q, qd, u);
    try {
      at.time = t0 + t;
      forward_dynamics(m, q, qd, u, ws, qdd, lambda, at);
    } catch (const SingularConfigurationError& e) {
      std::ostringstream os;
      os << e.what() << ", at t = " << t0 + t << " s";
      throw SingularConfigurationError(os.str(), e.condition());
    }
    for (int i = 0; i < nq; ++i) {
      dx[i] = qd[i];
      dx[nq + i] = qdd[i];
    }
    double p_in = 0;
    for (int i = 0; i < nu; ++i) p_in += u[i] * qd[m.generated().actuated_coordinates[i]];
    dx[2 * nq] = p_in;
    // Dissipated power 2F = -Q_f . qd, from the friction forces forward_dynamics just evaluated.
    dx[2 * nq + 1] = -ws.friction.dot(qd);
    // The force elements' work and their dampers' part of it.
    dx[2 * nq + 2] = ws.applied.dot(qd);
    dx[2 * nq + 3] = m.has_forces() ? damping_power(m, q, qd) : 0.0;
  };
  State x(2 * nq + 4, 0.0);
  for (int i = 0; i < nq; ++i) {
    x[i] = q0[i];
    x[nq + i] = qd0[i];
  }
  SimulationResult r;
  auto record = [&](double t) {
    SimulationSample s;
    s.t = t0 + t;
    s.q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
    s.qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
    s.kinetic = kinetic_energy(m, s.q, s.qd);
    s.potential = potential_energy(m, s.q);
    s.input_work = x[2 * nq];
    s.dissipated_work = x[2 * nq + 1];
    s.spring_energy = spring_energy(m, s.q);
    s.force_work = x[2 * nq + 2];
    s.damping_work = x[2 * nq + 3];
    if (m.nc() > 0) {  // no constraints, no drift
      s.position_drift = constraints(m, s.q).cwiseAbs().maxCoeff();
      s.velocity_drift = (constraint_jacobian(m, s.q) * s.qd).cwiseAbs().maxCoeff();
    }
    r.samples.push_back(s);
  };
  auto stepper = odeint::make_controlled(o.absolute_tolerance, o.relative_tolerance, odeint::runge_kutta_cash_karp54<State>());
  double t = 0, dt = std::min(o.max_step, 1e-3);
  record(t);
  int next = 1;
  while (t < t_end - 1e-12) {
    const double t_out = std::min(t_end, next * o.output_step);
    dt = std::min({dt, o.max_step, t_out - t});
    if (stepper.try_step(system, x, t, dt) == odeint::success) {
      ++r.accepted_steps;
      if (o.stabilization == Stabilization::Projection) {
        q = Eigen::Map<const Eigen::VectorXd>(x.data(), nq);
        qd = Eigen::Map<const Eigen::VectorXd>(x.data() + nq, nq);
        try {
          project_onto_constraints(m, q, qd);
        } catch (const SimulationError& e) {
          std::ostringstream os;
          os << "simulate: at t = " << t0 + t << " s: " << e.what();
          throw SimulationError(os.str());
        }
        for (int i = 0; i < nq; ++i) {
          x[i] = q[i];
          x[nq + i] = qd[i];
        }
      }
      if (t >= t_out - 1e-12) {
        record(t);
        ++next;
      }
    } else {
      ++r.rejected_steps;
      if (dt < 1e-12) {
        std::ostringstream os;
        os << "simulate: the step size fell below 1e-12 s at t = " << t0 + t
           << " s: the error tolerances (absolute " << o.absolute_tolerance << ", relative " << o.relative_tolerance
           << ") cannot be met; the motion is too stiff or the efforts jump";
        throw SimulationError(os.str());
      }
    }
  }
  return r;
}

}  // namespace hybridyn
