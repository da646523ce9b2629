#include "hybridyn/assembly.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"

namespace hybridyn {

CoordinateRoles coordinate_roles(const Model& m) {
  const GeneratedModel& g = m.generated();
  CoordinateRoles r;
  std::vector<bool> act(g.nq, false);
  for (int i = 0; i < g.nu; ++i) {
    act[g.actuated_coordinates[i]] = true;
    r.actuated.push_back(g.actuated_coordinates[i]);
  }
  for (int i = 0; i < g.nq; ++i) {
    if (g.loop_coordinates[i]) (act[i] ? r.loop_actuated : r.loop_passive).push_back(i);
    else if (!act[i]) r.free_passive.push_back(i);
  }
  return r;
}

namespace {
// 2 pi as kTwoPi1 + kTwoPi2 + kTwoPi3 (Cody and Waite; the sum is 2 pi to
// 3e-31): the first two of 21 significant bits, so that k times them is
// exact in double for k up to 2^31 turns. The double's 2 pi alone is 2.4e-16
// short of 2 pi: a remainder by it shifts an angle of k turns by k * 2.4e-16
// (4e-8 rad at 1e9 rad, and the loops no longer closed where the actuated
// angle was given that large).
constexpr double kTwoPi1 = 0x1.921fbp+2, kTwoPi2 = 0x1.5110bp-20, kTwoPi3 = 0x1.18469898cc517p-42;
}  // namespace

double wrap_angle(double x) {
  if (std::fabs(x) <= M_PI) return x;
  const double k = std::nearbyint(x / (2 * M_PI));
  if (!(std::fabs(k) <= 0x1p31)) return std::remainder(x, 2 * M_PI);  // beyond kLargestAngle: no angle anyway
  // x - k kTwoPi1 is exact (the two within a factor of 2), and so are the
  // products and the second subtraction: the result is x's residue to about
  // an ulp of pi (4e-16 rad; a residue near 0 to 1e-20 rad).
  return ((x - k * kTwoPi1) - k * kTwoPi2) - k * kTwoPi3;
}

void wrap_angles_in_place(const Model& m, Eigen::Ref<Eigen::VectorXd> q) {
  for (int i = 0; i < m.nq(); ++i)
    if (m.generated().coordinate_is_angle[i]) q[i] = wrap_angle(q[i]);
}

void keep_whole_turns(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& near, Eigen::Ref<Eigen::VectorXd> q) {
  for (int i = 0; i < m.nq(); ++i)
    if (m.generated().coordinate_is_angle[i]) {
      const double k = std::round((near[i] - q[i]) / (2 * M_PI));
      q[i] = ((q[i] + k * kTwoPi3) + k * kTwoPi2) + k * kTwoPi1;  // small to large
    }
}

Eigen::VectorXd wrap_angles(const Model& m, Eigen::VectorXd q) {
  wrap_angles_in_place(m, q);
  return q;
}

std::string coordinate_listing(const Model& m, const std::vector<int>& idx, const Eigen::VectorXd& q) {
  std::ostringstream os;
  os.precision(9);
  for (std::size_t i = 0; i < idx.size(); ++i)
    os << (i ? ", " : "") << m.generated().coordinate_names[idx[i]] << " = " << q[idx[i]];
  return os.str();
}

namespace {

// Solves J_p x = b for the loop-passive entries (least squares, minimum norm
// when J_p is not square or not regular).
// relative_threshold: pivots of the rank-revealing factorization at most this
// share of the largest count as zero (0: Eigen's default, rounding level).
Eigen::VectorXd solve_passive(const CoordinateRoles& roles, const RowMatrix& J, const Eigen::VectorXd& b,
                              const char* what, double relative_threshold = 0) {
  const Eigen::MatrixXd Jp = select_columns(J, roles.loop_passive);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  if (relative_threshold > 0) cod.setThreshold(relative_threshold);
  cod.compute(Jp);
  if (cod.rank() < std::min<Eigen::Index>(Jp.rows(), Jp.cols()))
    throw KinematicsError(std::string(what) + ": the constraint Jacobian's block of the passive loop coordinates has "
                          "rank " + std::to_string(cod.rank()) + " of " +
                          std::to_string(std::min<Eigen::Index>(Jp.rows(), Jp.cols())) +
                          ": a singular configuration (forward, type II)");
  return cod.solve(b);
}

}  // namespace

AssemblyWorkspace::AssemblyWorkspace(const Model& m)
    : roles(coordinate_roles(m)),
      square(static_cast<int>(roles.loop_passive.size()) == m.nc()),
      G(m.nc()),
      J(m.nc(), m.nq()) {
  if (square && m.nc() <= kMaxConstraints) {
    Jp.resize(m.nc(), m.nc());
    dq.resize(m.nc());
    lu = Eigen::PartialPivLU<SmallMatrix>(m.nc());
  }
}

namespace {
// An angle is taken modulo 2 pi; beyond kLargestAngle (2^30 rad) the double
// holding it is spaced 2.4e-7 rad or more apart, and what is left of it after
// the reduction no longer means the angle that was meant (1e300 rad came out
// as some angle).
bool angle_too_large(const Model& m, const CoordinateRoles& roles, double value, int i) {
  return m.generated().coordinate_is_angle[roles.actuated[i]] && !(std::fabs(value) <= kLargestAngle);
}

// The sizes and values assemble and assemble_from accept; std::invalid_argument naming the first problem.
void check_assembly_input(const Model& m, const CoordinateRoles& roles, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                          const Eigen::Ref<const Eigen::VectorXd>& seed, const char* name) {
  if (actuated.size() != m.nu())
    throw std::invalid_argument(std::string(name) + ": " + std::to_string(actuated.size()) +
                                " actuated values, expected " + std::to_string(m.nu()));
  if (seed.size() != m.nq())
    throw std::invalid_argument(std::string(name) + ": the seed has " + std::to_string(seed.size()) +
                                " entries, expected " + std::to_string(m.nq()));
  for (int i = 0; i < m.nu(); ++i) {
    if (!std::isfinite(actuated[i]))
      throw std::invalid_argument(std::string(name) + ": " + m.generated().effort_names[i] + "'s coordinate " +
                                  m.generated().coordinate_names[roles.actuated[i]] + " is not finite");
    if (angle_too_large(m, roles, actuated[i], i)) {
      std::ostringstream os;
      os << name << ": " << m.generated().effort_names[i] << "'s coordinate "
         << m.generated().coordinate_names[roles.actuated[i]] << " = " << actuated[i]
         << " rad is too large for an angle (beyond 2^30 = 1.07e9 rad a double is spaced 2.4e-7 rad or more apart); "
            "expected the angle within a few turns";
      throw std::invalid_argument(os.str());
    }
  }
  if (!seed.allFinite()) throw std::invalid_argument(std::string(name) + ": the seed is not finite");
}
}  // namespace

void assemble(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
              const Eigen::Ref<const Eigen::VectorXd>& seed, AssemblyWorkspace& ws, AssemblyResult& r,
              const AssemblyOptions& o) {
  const CoordinateRoles& roles = ws.roles;
  const char* name = o.name;
  check_assembly_input(m, roles, actuated, seed, name);
  r.q = seed;
  for (int i = 0; i < m.nu(); ++i) r.q[roles.actuated[i]] = actuated[i];
  r.iterations = 0;
  r.residual = 0;
  if (m.nc() == 0) return wrap_angles_in_place(m, r.q);
  const int n = static_cast<int>(roles.loop_passive.size());
  const bool small = ws.square && m.nc() <= kMaxConstraints;
  Eigen::VectorXd step;  // the least-squares path only
  for (r.iterations = 0;; ++r.iterations) {
    constraints(m, r.q, ws.G);
    r.residual = ws.G.cwiseAbs().maxCoeff();
    if (!std::isfinite(r.residual)) break;
    if (r.residual <= o.tolerance) return wrap_angles_in_place(m, r.q);
    if (r.iterations == o.max_iterations) break;
    constraint_jacobian(m, r.q, ws.J);
    double* dq = nullptr;
    if (small) {
      for (int k = 0; k < n; ++k) ws.Jp.col(k) = ws.J.col(roles.loop_passive[k]);
      ws.lu.compute(ws.Jp);
      const double cond = condition_for_limit(ws.lu, ws.Jp, o.max_condition, ws.x, ws.y, ws.z);
      if (!(cond <= o.max_condition)) {
        std::ostringstream os;
        os << name << ": the constraint Jacobian's block of the passive loop coordinates is singular (condition "
              "number " << cond << ", limit " << o.max_condition << ") at iteration " << r.iterations << " ("
           << coordinate_listing(m, roles.loop_passive, r.q) << "): a forward (type II) singularity";
        // At iteration 0 that is the starting guess, not a pose: the seed's
        // passive coordinates with the new actuated values.
        if (r.iterations == 0)
          os << " of the starting guess (the seed's passive coordinates with these actuated values, not yet a pose); "
                "a seed with other passive coordinates may assemble (--seed; Python seed=), e.g. a pose assembled "
                "at nearby actuated values";
        else
          os << " on the way from the seed: near a singular pose, or at the edge of the workspace";
        throw KinematicsError(os.str());
      }
      ws.dq = ws.lu.solve(ws.G);
      dq = ws.dq.data();
    } else {
      step = solve_passive(roles, ws.J, ws.G, name);
      dq = step.data();
    }
    double big = 0;
    for (int k = 0; k < n; ++k) big = std::max(big, std::abs(dq[k]));
    const double scale = big > o.max_step ? o.max_step / big : 1.0;  // far from a solution a full step can jump branches
    for (int k = 0; k < n; ++k) r.q[roles.loop_passive[k]] -= scale * dq[k];
  }
  std::ostringstream os;
  os << name << " did not converge in " << o.max_iterations << " iterations (max |Gamma| = " << r.residual << ") for "
     << coordinate_listing(m, roles.actuated, r.q)
     << ": the actuated values may be out of reach, or the seed far from an assembly mode";
  throw KinematicsError(os.str());
}

AssemblyResult assemble(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                        const Eigen::Ref<const Eigen::VectorXd>& seed, const AssemblyOptions& o) {
  AssemblyWorkspace ws(m);
  AssemblyResult r;
  assemble(m, actuated, seed, ws, r, o);
  return r;
}

int follow_steps(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& way) {
  if (way.size() != m.nu())
    throw std::invalid_argument("follow_steps: " + std::to_string(way.size()) + " values, expected " +
                                std::to_string(m.nu()) + " (the actuated coordinates)");
  double span = 0;  // in steps of kFollowStep
  for (int i = 0; i < m.nu(); ++i) {
    const bool angle = m.generated().coordinate_is_angle[m.generated().actuated_coordinates[i]];
    span = std::max(span, std::fabs(way[i]) / (angle ? kFollowStep : kFollowStep * m.length_scale()));
  }
  return static_cast<int>(std::min<double>(kMaxFollowSteps, std::max(1.0, std::ceil(span))));
}

FollowedAssembly assemble_from(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                               const Eigen::Ref<const Eigen::VectorXd>& start, const AssemblyOptions& o) {
  FollowedAssembly r;
  AssemblyWorkspace ws(m);
  const CoordinateRoles& roles = ws.roles;
  check_assembly_input(m, roles, actuated, start, o.name);
  // No loops, or no motor (nothing to move): the one solve is the pose.
  if (m.nc() == 0 || m.nu() == 0) {
    r.steps = 1;
    assemble(m, actuated, start, ws, r.pose, o);
    return r;
  }
  // The way there: an angle the short way round (the pose is periodic in
  // it: whole turns lead back to the same pose).
  Eigen::VectorXd from(m.nu()), way(m.nu());
  for (int i = 0; i < m.nu(); ++i) {
    from[i] = start[roles.actuated[i]];
    way[i] = actuated[i] - from[i];
    if (m.generated().coordinate_is_angle[roles.actuated[i]]) way[i] = std::remainder(way[i], 2 * M_PI);
  }
  const int n = follow_steps(m, way);
  Eigen::VectorXd q = start, a(m.nu());
  try {
    for (int k = 1; k <= n; ++k) {
      a = k == n ? Eigen::VectorXd(actuated) : Eigen::VectorXd(from + way * (double(k) / n));
      assemble(m, a, q, ws, r.pose, o);
      q = r.pose.q;
      r.steps = k;
    }
    return r;
  } catch (const KinematicsError& e) {
    std::ostringstream os;
    os << "step " << r.steps + 1 << " of " << n << ": " << e.what();  // the message names the step's values
    r.why = os.str();
  }
  r.followed = false;
  r.steps = 1;
  try {
    assemble(m, actuated, start, ws, r.pose, o);
  } catch (const KinematicsError& e) {
    throw KinematicsError(std::string(e.what()) + " (one solve from the start pose, after following the actuated "
                          "values from it had stopped at " + r.why + ")");
  }
  return r;
}

namespace {
// The loop-passive entries of x that solve J x = -bias, the others as given.
// Where J_p is singular (a forward, type II, singularity) they are not
// determined by the others: given values that already satisfy the equations
// (within the tolerance given: motion_tolerances') are kept, as at rest at such a pose.
Eigen::VectorXd solve_loop_passive(const Model& m, const RowMatrix& J, const Eigen::Ref<const Eigen::VectorXd>& given,
                                   const Eigen::VectorXd& bias, const char* what, const char* name, double tolerance) {
  const CoordinateRoles roles = coordinate_roles(m);
  Eigen::VectorXd x = given;
  for (int i : roles.loop_passive) x[i] = 0;
  Eigen::VectorXd passive;
  try {
    // Near singular counts as singular, as inverse dynamics' limit has it
    // (kappa 1e10): a pose 1e-11 from a type II singularity gave passive
    // rates of order one along the motion the motors do not determine.
    passive = solve_passive(roles, J, -(J * x) - bias, what, 1.0 / kMaxCondition);
  } catch (const KinematicsError& e) {
    const double residual = (J * given + bias).cwiseAbs().maxCoeff();
    if (residual <= tolerance) return Eigen::VectorXd(given);
    std::ostringstream os;
    os << e.what() << "; the given " << name << " do not satisfy the constraints either (max residual " << residual
       << ", tolerance " << tolerance << ")";
    throw KinematicsError(os.str());
  }
  for (std::size_t k = 0; k < roles.loop_passive.size(); ++k) x[roles.loop_passive[k]] = passive[k];
  return x;
}
}  // namespace

namespace {
// q on the constraints (motion_tolerances' 1e-9): rates and accelerations of
// a pose that is not assembled mean nothing.
void require_assembled(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, const char* what) {
  const double residual = constraints(m, q).cwiseAbs().maxCoeff();
  if (!(residual <= 1e-9)) {
    std::ostringstream os;
    os << what << ": q does not satisfy the constraints (max |Gamma| = " << residual
       << ", tolerance 1e-09); assemble it first";
    throw KinematicsError(os.str());
  }
}
}  // namespace

Eigen::VectorXd consistent_rates(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_given) {
  if (m.nc() == 0) return qd_given;
  require_assembled(m, q, "consistent rates");
  const RowMatrix J = constraint_jacobian(m, q);
  return solve_loop_passive(m, J, qd_given, Eigen::VectorXd::Zero(m.nc()), "consistent rates", "rates",
                            motion_tolerances(J, qd_given).velocity);
}

Eigen::VectorXd consistent_accelerations(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_given) {
  if (m.nc() == 0) return qdd_given;
  require_assembled(m, q, "consistent accelerations");
  const RowMatrix J = constraint_jacobian(m, q);
  // The accelerations of a motion: qd must be one (consistent_rates gives it).
  const double velocity = (J * qd).cwiseAbs().maxCoeff(), tolerance = motion_tolerances(J, qd).velocity;
  if (!(velocity <= tolerance)) {
    std::ostringstream os;
    os << "consistent accelerations: qd violates the velocity constraints (max |J qd| = " << velocity
       << ", tolerance " << tolerance << "); make it consistent first (consistent_rates)";
    throw KinematicsError(os.str());
  }
  return solve_loop_passive(m, J, qdd_given, constraint_bias(m, q, qd), "consistent accelerations", "accelerations",
                            motion_tolerances(J, qd, &qdd_given).acceleration);
}

}  // namespace hybridyn
