#include "hybridyn/inverse_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/small_inverse.hpp"

namespace hybridyn {

// Loops up to this many constraints solve J_p on fixed-size stack matrices.
constexpr int kLargestFixedSquareSolve = 6;

InverseDynamicsWorkspace::InverseDynamicsWorkspace(const Model& m)
    : tau(m.nq()), friction(m.nq()), applied(m.nq()), terms(inverse_dynamics_terms_size(m)), J(m.nc(), m.nq()),
      square(m.nc() + m.nu() == m.nq() && m.nc() <= kMaxConstraints),
      large_square(square && m.nc() > kLargestFixedSquareSolve ? m.nc() : 0) {
  std::vector<bool> act(m.nq(), false);
  for (int i = 0; i < m.nu(); ++i) {
    act[m.generated().actuated_coordinates[i]] = true;
    actuated.push_back(m.generated().actuated_coordinates[i]);
  }
  for (int i = 0; i < m.nq(); ++i)
    if (!act[i]) passive.push_back(i);
}

namespace {
// "overflowed" for an infinity, "is not a number" for a NaN: they have different causes.
void check_finite(const Eigen::VectorXd& v, const char* what, const char* cause) {
  if (v.allFinite()) return;
  const bool nan = v.hasNaN();
  throw std::domain_error(std::string("inverse dynamics: ") + what + (nan ? " are not numbers (NaN)" : " overflowed") +
                          "; " + cause);
}
}  // namespace

void inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                      InverseDynamicsWorkspace& ws, InverseDynamicsResult& out, const InverseDynamicsOptions& o) {
  // tau and J from one generated call (they share the joints' trigonometry).
  inverse_dynamics_terms(m, q, qd, qdd, ws.terms);
  ws.tau = ws.terms.head(m.nq());
  ws.J = Eigen::Map<const RowMatrix>(ws.terms.data() + m.nq(), m.nc(), m.nq());
  if (o.friction && m.has_friction()) {
    friction_forces(m, q, qd, ws.friction);
    ws.tau -= ws.friction;
  }
  if (o.forces && m.has_forces()) {
    applied_forces(m, q, qd, o.time, ws.applied);
    ws.tau -= ws.applied;
  }
  // Finite but huge inputs (1e308) can overflow: say so rather than return inf.
  check_finite(ws.tau, "the generalized forces", "the state's values are too large for double precision");
  solve_efforts(m, ws, out, o);
  check_finite(out.efforts, "the efforts", "the state's values are too large for double precision");
  check_finite(out.multipliers, "the multipliers", "the state's values are too large for double precision");
}

namespace {
using ConstRef = Eigen::Ref<const Eigen::VectorXd>;
// Of consistent_motion_residuals at J = J(q); the acceleration only with qdd.
MotionResiduals residuals_with(const Model& m, const RowMatrix& J, const ConstRef& q, const ConstRef& qd,
                               const ConstRef* qdd) {
  MotionResiduals r;
  r.position = constraints(m, q).cwiseAbs().maxCoeff();
  r.velocity = (J * qd).cwiseAbs().maxCoeff();
  if (qdd) r.acceleration = (J * *qdd + constraint_bias(m, q, qd)).cwiseAbs().maxCoeff();
  return r;
}
double max_abs(const ConstRef& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

MotionInconsistency inconsistency(const Model& m, const ConstRef& q, const ConstRef& qd, const ConstRef* qdd) {
  MotionInconsistency r;
  if (m.nc() == 0) return r;
  const RowMatrix J = constraint_jacobian(m, q);  // once, for the residuals and the tolerances
  const MotionResiduals res = residuals_with(m, J, q, qd, qdd);
  const double Jn = J.cwiseAbs().maxCoeff(), v = max_abs(qd), a = qdd ? max_abs(*qdd) : 0.0;
  MotionResiduals tol;
  tol.position = 1e-9;
  tol.velocity = 1e-9 * std::max(1.0, Jn * v);
  tol.acceleration = 1e-9 * std::max(1.0, Jn * a + Jn * v * v);
  char b[160];
  using W = MotionInconsistency::What;
  if (!(res.position <= tol.position)) {
    std::snprintf(b, sizeof b, "q does not satisfy the constraints (max |Gamma| = %.3g, tolerance %.3g)", res.position,
                  tol.position);
    r.what = W::Position;
  } else if (!(res.velocity <= tol.velocity)) {
    std::snprintf(b, sizeof b, "qd violates the velocity constraints (max |J qd| = %.3g, tolerance %.3g)", res.velocity,
                  tol.velocity);
    r.what = W::Velocity;
  } else if (qdd && !(res.acceleration <= tol.acceleration)) {
    std::snprintf(b, sizeof b,
                  "qdd violates the acceleration constraints (max |J qdd + Jdot qd| = %.3g, tolerance %.3g)",
                  res.acceleration, tol.acceleration);
    r.what = W::Acceleration;
  }
  if (r.what != W::None) r.message = b;
  return r;
}
}  // namespace

MotionResiduals consistent_motion_residuals(const Model& m, const ConstRef& q, const ConstRef& qd,
                                            const ConstRef& qdd) {
  if (m.nc() == 0) return {};
  return residuals_with(m, constraint_jacobian(m, q), q, qd, &qdd);
}

MotionInconsistency motion_inconsistency(const Model& m, const ConstRef& q, const ConstRef& qd) {
  return inconsistency(m, q, qd, nullptr);
}

MotionInconsistency motion_inconsistency(const Model& m, const ConstRef& q, const ConstRef& qd, const ConstRef& qdd) {
  return inconsistency(m, q, qd, &qdd);
}

namespace {

// A^T = [J; B^T] (nc + nu) x nq, the constraint rows and one unit row per motor.
Eigen::MatrixXd constraints_and_motors(const Model& m, const RowMatrix& J) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m.nc() + m.nu(), m.nq());
  A.topRows(m.nc()) = J;
  for (int a = 0; a < m.nu(); ++a) A(m.nc() + a, m.generated().actuated_coordinates[a]) = 1.0;
  return A;
}

// SVD rank of [J^T B]: the singular values above this share of the largest
// (at least 1: J's rows and the motor columns are of order one).
int svd_rank(const Eigen::VectorXd& sv) {
  const double smax = sv.size() ? sv[0] : 0.0;
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i)
    if (sv[i] > 1e-12 * std::max(1.0, smax)) ++rank;
  return rank;
}

// Reduced echelon form of the columns of a basis N (nq x k), with full
// pivoting: the same modes whatever basis the SVD returned, each named by
// its own coordinate.
Eigen::MatrixXd echelon(Eigen::MatrixXd N) {
  Eigen::MatrixXd T = N.transpose();  // one mode per row
  const int k = static_cast<int>(T.rows()), n = static_cast<int>(T.cols());
  std::vector<bool> used(n, false);
  for (int r = 0; r < k; ++r) {
    int pr = r, pc = -1;
    double best = -1;
    for (int i = r; i < k; ++i)
      for (int c = 0; c < n; ++c)
        if (!used[c] && std::fabs(T(i, c)) > best) best = std::fabs(T(i, c)), pr = i, pc = c;
    T.row(r).swap(T.row(pr));
    used[pc] = true;
    T.row(r) /= T(r, pc);
    for (int i = 0; i < k; ++i)
      if (i != r) T.row(i) -= T(i, pc) * T.row(r);
  }
  const double big = k ? T.cwiseAbs().maxCoeff() : 0.0;
  for (int i = 0; i < k; ++i)
    for (int c = 0; c < n; ++c)
      if (std::fabs(T(i, c)) < 1e-12 * big) T(i, c) = 0;
  return T.transpose();
}

}  // namespace

Eigen::MatrixXd passive_modes(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const RowMatrix J = m.nc() ? constraint_jacobian(m, q) : RowMatrix(0, m.nq());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(constraints_and_motors(m, J).transpose(), Eigen::ComputeFullU);
  const int rank = svd_rank(svd.singularValues());
  return echelon(svd.matrixU().rightCols(m.nq() - rank));
}

std::string describe_passive_modes(const Model& m, const Eigen::MatrixXd& modes) {
  if (modes.cols() == 0) return "none";
  std::ostringstream os;
  os.precision(4);
  for (Eigen::Index k = 0; k < modes.cols(); ++k) {
    os << (k ? "; " : "") << "mode " << k + 1 << ":";
    bool first = true;
    for (Eigen::Index i = 0; i < modes.rows(); ++i)
      if (modes(i, k) != 0) {
        os << (first ? " " : ", ") << m.generated().coordinate_names[i] << " " << modes(i, k);
        first = false;
      }
  }
  return os.str();
}

namespace {

// [J^T B] [lambda; u] = tau when the system is not square: least squares
// (SVD), accepted when the residual is at rounding level; among the exact
// solutions the one with the smallest efforts |u| (redundant actuation).
void solve_efforts_general(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                           const InverseDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc(), nu = m.nu();
  const Eigen::MatrixXd A = constraints_and_motors(m, ws.J).transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const int rank = svd_rank(sv);
  out.condition = rank ? sv[0] / sv[rank - 1] : 1.0;
  // The left null space of [J^T B]: the motions no constraint force or effort acts on.
  out.passive_modes = echelon(svd.matrixU().rightCols(nq - rank));
  Eigen::VectorXd xs = svd.solve(ws.tau);
  // Redundant actuation: move along the null space of A to the smallest |u|.
  if (rank < nc + nu && nu > 0) {
    const Eigen::MatrixXd N = svd.matrixV().rightCols(nc + nu - rank);
    const Eigen::MatrixXd SN = N.bottomRows(nu);
    const Eigen::VectorXd zeta = SN.completeOrthogonalDecomposition().solve(-xs.tail(nu));
    xs += N * zeta;
  }
  const Eigen::VectorXd residual = ws.tau - A * xs;
  const double scale = std::max({1.0, ws.tau.cwiseAbs().maxCoeff(), (A.cwiseAbs() * xs.cwiseAbs()).maxCoeff()});
  const double res = residual.cwiseAbs().maxCoeff();
  if (!(res <= 1e-9 * scale)) {
    // The generalized forces the actuators and the constraints cannot supply:
    // the requested motion is not one the passive modes would make themselves.
    std::ostringstream os;
    os.precision(3);
    os << "inverse dynamics: the motion is not consistent with the dynamics of the passive modes (" << nc + nu
       << " constraint forces and efforts for " << nq << " coordinates): residual " << res << " (tolerance "
       << 1e-9 * scale << "); largest on";
    std::vector<int> order(nq);
    for (int i = 0; i < nq; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(residual[a]) > std::fabs(residual[b]); });
    for (int k = 0; k < std::min(nq, 3); ++k)
      if (std::fabs(residual[order[k]]) > 1e-9 * scale)
        os << (k ? ", " : " ") << m.generated().coordinate_names[order[k]] << " (" << residual[order[k]] << ")";
    os << "; the passive modes (motions with every motor still): " << describe_passive_modes(m, out.passive_modes);
    throw InconsistentMotionError(os.str(), res);
  }
  (void)o;
  out.multipliers = xs.head(nc);
  out.efforts = xs.tail(nu);
}

}  // namespace

namespace {

// J_p^T lambda = tau_p, equilibrated by exact powers of two (rows: the
// passive coordinates, m or rad; columns: the constraints, in their units):
// s.Jp and s.rp are the scaled system, s.column_scale brings lambda back.
// N: nc where it is fixed at compile time (the loops unroll), else 0.
template <int N, class S>
void equilibrate_passive_block(const Model& m, const InverseDynamicsWorkspace& ws, S& s) {
  const int nc = N > 0 ? N : m.nc();
  for (int k = 0; k < nc; ++k) {
    const int c = ws.passive[k];
    double big = 0;
    for (int i = 0; i < nc; ++i) {
      s.Jp(k, i) = ws.J(i, c);  // J_p^T, unscaled
      big = std::max(big, std::fabs(s.Jp(k, i)));
    }
    s.row_scale[k] = inverse_power_of_two(big);
    s.rp[k] = s.row_scale[k] * ws.tau[c];
  }
  for (int i = 0; i < nc; ++i) {
    double big = 0;
    for (int k = 0; k < nc; ++k) big = std::max(big, std::fabs(s.row_scale[k] * s.Jp(k, i)));
    s.column_scale[i] = inverse_power_of_two(big);
  }
  for (int k = 0; k < nc; ++k)
    for (int i = 0; i < nc; ++i) s.Jp(k, i) = s.row_scale[k] * s.Jp(k, i) * s.column_scale[i];
}

[[noreturn]] void refuse_singular(double condition, double limit, const char* measure) {
  std::ostringstream os;
  os << "inverse dynamics: singular configuration, the condition number (" << measure
     << ") of the block J_p of the constraint Jacobian for the passive coordinates (equilibrated) is " << condition
     << " (limit " << limit << "); the efforts would be meaningless";
  throw SingularConfigurationError(os.str(), condition);
}

// lambda (scaled) to the result: the multipliers, and the efforts
// u = tau_a - J_a^T lambda.
template <class V>
void store_multipliers_and_efforts(const Model& m, const InverseDynamicsWorkspace& ws, const V& lambda,
                                   InverseDynamicsResult& out) {
  const int nc = m.nc(), nu = m.nu();
  if (out.multipliers.size() != nc) out.multipliers.resize(nc);
  if (out.efforts.size() != nu) out.efforts.resize(nu);
  // J_p regular: no passive mode (nq x 0 holds no storage: nothing allocated).
  if (out.passive_modes.rows() != m.nq() || out.passive_modes.cols() != 0) out.passive_modes.resize(m.nq(), 0);
  out.multipliers = lambda;
  for (int a = 0; a < nu; ++a) {
    const int c = ws.actuated[a];
    double e = ws.tau[c];
    for (int i = 0; i < nc; ++i) e -= ws.J(i, c) * lambda[i];
    out.efforts[a] = e;
  }
}

// Any size: LU with the kappa_1 estimate and one step of mixed-precision refinement.
template <class S>
void solve_square(const Model& m, InverseDynamicsWorkspace& ws, S& s, InverseDynamicsResult& out,
                  const InverseDynamicsOptions& o) {
  equilibrate_passive_block<0>(m, ws, s);
  s.lu.compute(s.Jp);
  // An infinite limit skips the estimate: for callers that know their motion stays regular.
  out.condition = std::isinf(o.max_condition) ? std::numeric_limits<double>::quiet_NaN()
                                               : condition_estimate(s.lu, s.Jp, s.x, s.y, s.z);
  if (!std::isinf(o.max_condition) && !(out.condition <= o.max_condition))
    refuse_singular(out.condition, o.max_condition, "kappa_1 estimate");
  s.lambda = s.lu.solve(s.rp);
  extended_residual(s.Jp, s.lambda, s.rp, s.residual);
  s.lambda += s.lu.solve(s.residual);
  s.lambda.array() *= s.column_scale.array();
  store_multipliers_and_efforts(m, ws, s.lambda, out);
}

// Fixed size N <= 6, on the stack: the explicit inverse X of the equilibrated
// J_p^T (small_inverse.hpp says why), the exact kappa_1 = |J_p|_1 |X|_1, then
// lambda = X r_p and one step of mixed-precision refinement.
template <int N>
void solve_square_fixed(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                        const InverseDynamicsOptions& o) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  struct {
    Mat Jp, X;
    Vec rp, lambda, row_scale, column_scale, residual;
  } s;
  equilibrate_passive_block<N>(m, ws, s);
  const bool regular = small_inverse<N>(s.Jp, s.X);
  if (std::isinf(o.max_condition)) {
    out.condition = std::numeric_limits<double>::quiet_NaN();
    // Not checked, but an exactly singular J_p (a zero pivot) has no solution to give.
    if (!regular) refuse_singular(std::numeric_limits<double>::infinity(), o.max_condition, "kappa_1");
  } else {
    // regular: J_p and X finite, so the product is finite or an overflow's inf.
    out.condition = regular ? norm_1(s.Jp) * norm_1(s.X) : std::numeric_limits<double>::infinity();
    if (!(out.condition <= o.max_condition)) refuse_singular(out.condition, o.max_condition, "kappa_1");
  }
  s.lambda.noalias() = s.X * s.rp;
  extended_residual(s.Jp, s.lambda, s.rp, s.residual);
  s.lambda.noalias() += s.X * s.residual;
  s.lambda.array() *= s.column_scale.array();
  store_multipliers_and_efforts(m, ws, s.lambda, out);
}

}  // namespace

void solve_efforts(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                   const InverseDynamicsOptions& o) {
  if (!ws.square) return solve_efforts_general(m, ws, out, o);
  // Fixed sizes for the small loops robots have (the 3PRS-RRP's J_p is 6 x 6):
  // the same algorithm, unrolled by the compiler.
  switch (m.nc()) {
    case 1: return solve_square_fixed<1>(m, ws, out, o);
    case 2: return solve_square_fixed<2>(m, ws, out, o);
    case 3: return solve_square_fixed<3>(m, ws, out, o);
    case 4: return solve_square_fixed<4>(m, ws, out, o);
    case 5: return solve_square_fixed<5>(m, ws, out, o);
    case 6: return solve_square_fixed<6>(m, ws, out, o);
    default: break;
  }
  static_assert(kLargestFixedSquareSolve == 6, "one case per fixed size above");
  solve_square(m, ws, ws.large_square, out, o);
}

InverseDynamicsResult inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd, const InverseDynamicsOptions& o) {
  InverseDynamicsWorkspace ws(m);
  InverseDynamicsResult r;
  inverse_dynamics(m, q, qd, qdd, ws, r, o);
  return r;
}

}  // namespace hybridyn
