#include "hybridyn/inverse_dynamics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <type_traits>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/lanes.hpp"
#include "hybridyn/small_inverse.hpp"
#include "hybridyn/small_inverse_lanes.hpp"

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
    check_applied_forces(m, ws.applied, "inverse dynamics");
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

MotionInconsistency inconsistency(const Model& m, const ConstRef& q, const ConstRef& qd, const ConstRef* qdd) {
  MotionInconsistency r;
  if (m.nc() == 0) return r;
  const RowMatrix J = constraint_jacobian(m, q);  // once, for the residuals and the tolerances
  const MotionResiduals res = residuals_with(m, J, q, qd, qdd);
  const MotionResiduals tol = motion_tolerances(J, qd, qdd);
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
  } else if (qdd && (!std::isfinite(res.acceleration) || !std::isfinite(tol.acceleration))) {
    // qd of 1e160: Jdot qd (quadratic in qd) overflows, and NaN <= inf says nothing.
    std::snprintf(b, sizeof b,
                  "qd or qdd is too large for double precision: J qdd + Jdot qd overflows (max |qd| = %.3g, max "
                  "|qdd| = %.3g)",
                  qd.cwiseAbs().maxCoeff(), qdd->cwiseAbs().maxCoeff());
    r.what = W::Acceleration;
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

MotionResiduals motion_tolerances(const RowMatrix& J, const ConstRef& qd, const ConstRef* qdd) {
  const auto max_abs = [](const ConstRef& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; };
  const double Jn = J.size() ? J.cwiseAbs().maxCoeff() : 0.0, v = max_abs(qd), a = qdd ? max_abs(*qdd) : 0.0;
  MotionResiduals tol;
  tol.position = 1e-9;
  tol.velocity = 1e-9 * std::max(1.0, Jn * v);
  tol.acceleration = 1e-9 * std::max(1.0, Jn * a + Jn * v * v);
  return tol;
}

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
  if (m.nc() + m.nu() == 0) return echelon(Eigen::MatrixXd::Identity(m.nq(), m.nq()));  // nothing acts; no empty SVD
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
  Eigen::VectorXd xs(nc + nu);
  if (nc + nu == 0) {
    // Nothing acts (a passive tree: no motor, no constraint): every motion is
    // a passive mode, and the motion must be the free one (tau = 0). Eigen's
    // SVD of the empty nq x 0 matrix crashes.
    out.condition = 1.0;
    out.passive_modes = echelon(Eigen::MatrixXd::Identity(nq, nq));
  } else {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    const int rank = svd_rank(sv);
    out.condition = rank ? sv[0] / sv[rank - 1] : 1.0;
    // The left null space of [J^T B]: the motions no constraint force or effort acts on.
    out.passive_modes = echelon(svd.matrixU().rightCols(nq - rank));
    xs = svd.solve(ws.tau);
    // Redundant actuation: move along the null space of A to the smallest |u|.
    if (rank < nc + nu && nu > 0) {
      const Eigen::MatrixXd N = svd.matrixV().rightCols(nc + nu - rank);
      const Eigen::MatrixXd SN = N.bottomRows(nu);
      const Eigen::VectorXd zeta = SN.completeOrthogonalDecomposition().solve(-xs.tail(nu));
      xs += N * zeta;
    }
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
// passive coordinates, m or rad; columns: the constraints, in their units),
// on T = double or Lane: Jp(k, i) gets the scaled J_p^T, s.rp the scaled
// tau_p, s.column_scale brings lambda back; s.column_sum[i] is the column
// sum of |J_p^T| before scaling (for kappa_1 in the model's units). J(i, c) and tau(c) read J and
// tau (the workspace's or the generated terms); n = nc, an int or, for the
// fixed sizes, a std::integral_constant (their loops then unrolled).
template <class T, class Size, class Jacobian, class Tau, class Block, class S>
void equilibrate_passive(Size n, const std::vector<int>& passive, const Jacobian& J, const Tau& tau, const Block& Jp,
                         S& s) {
  for (int k = 0; k < n; ++k) {
    const int c = passive[k];
    T big{};
    for (int i = 0; i < n; ++i) {
      Jp(k, i) = J(i, c);  // J_p^T, unscaled
      const T v = lane_abs(Jp(k, i));
      big = big < v ? v : big;  // std::max(big, v)
      s.column_sum[i] = k == 0 ? v : s.column_sum[i] + v;
    }
    s.row_scale[k] = lane_inverse_power_of_two(big);
    s.rp[k] = s.row_scale[k] * tau(c);
  }
  for (int i = 0; i < n; ++i) {
    T big{};
    for (int k = 0; k < n; ++k) {
      const T v = lane_abs(s.row_scale[k] * Jp(k, i));
      big = big < v ? v : big;
    }
    s.column_scale[i] = lane_inverse_power_of_two(big);
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) Jp(k, i) = s.row_scale[k] * Jp(k, i) * s.column_scale[i];
}

// On the workspace's matrices (any nc).
template <class S>
void equilibrate_passive_block(const Model& m, const InverseDynamicsWorkspace& ws, S& s) {
  equilibrate_passive<double>(
      m.nc(), ws.passive, [&](int i, int c) { return ws.J(i, c); }, [&](int c) { return ws.tau[c]; },
      [&](int k, int i) -> double& { return s.Jp(k, i); }, s);
}

[[noreturn]] void refuse_singular(double condition, double limit, const char* measure) {
  std::ostringstream os;
  os << "inverse dynamics: singular configuration, the condition number (" << measure
     << ") of the block J_p of the constraint Jacobian for the passive coordinates is " << condition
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
  equilibrate_passive_block(m, ws, s);
  s.lu.compute(s.Jp);
  // An infinite limit skips the estimate: for callers that know their motion stays regular.
  out.condition = std::isinf(o.max_condition) ? std::numeric_limits<double>::quiet_NaN()
                                               : condition_estimate(s.lu, s.Jp, s.x, s.y, s.z);
  if (m.nc() > 0 && !std::isinf(o.max_condition) && out.condition <= o.max_condition) {
    // In the model's units too (condition_fixed says why): |J_p^T|_1 times
    // the estimate of |(J_p^T)^-1|_1 = |C J_s^-1 R|_1, from the same LU
    // (nothing to estimate for a tree without constraints: kappa_1 is 1).
    double norm = 0;
    for (int i = 0; i < m.nc(); ++i) norm = max_keeping_nan(norm, s.column_sum[i]);
    auto& t = s.lambda;  // free until the solve below
    const double inverse = inverse_norm_1_estimate(
        s.x, s.y, s.z,
        [&] {
          t = s.row_scale.cwiseProduct(s.x);
          s.y.noalias() = s.lu.solve(t);
          s.y.array() *= s.column_scale.array();
        },
        [&] {  // J_s^-T = P^T L^-T U^-T (P J_s = L U), in place on z
          s.z = s.column_scale.cwiseProduct(s.y);
          s.lu.matrixLU().template triangularView<Eigen::Upper>().transpose().solveInPlace(s.z);
          s.lu.matrixLU().template triangularView<Eigen::UnitLower>().transpose().solveInPlace(s.z);
          t = s.lu.permutationP().transpose() * s.z;
          s.z = s.row_scale.cwiseProduct(t);
        });
    const double units = norm * inverse;
    out.condition = max_keeping_nan(out.condition, std::isfinite(units) ? units : std::numeric_limits<double>::infinity());
  }
  if (!std::isinf(o.max_condition) && !(out.condition <= o.max_condition))
    refuse_singular(out.condition, o.max_condition, "kappa_1 estimate");
  s.lambda = s.lu.solve(s.rp);
  extended_residual(s.Jp, s.lambda, s.rp, s.residual);
  s.lambda += s.lu.solve(s.residual);
  s.lambda.array() *= s.column_scale.array();
  store_multipliers_and_efforts(m, ws, s.lambda, out);
}

// The fixed-size square solve (nc = N <= 6) on the stack, on T = double (one
// sample) or T = Lane (kLanes samples, lanes.hpp): the explicit inverse X of
// the equilibrated J_p^T (small_inverse.hpp says why), the exact kappa_1
// (condition_fixed), then lambda = X r_p and one step of
// mixed-precision refinement. Every operation is element-wise and in the same
// order for both, so that each lane of a batch is, bit for bit, one call.
// f(std::integral_constant<int, n>{}) for n in 1 .. kLargestFixedSquareSolve
// (one instance of the fixed-size code per size); false for any other n.
template <class F>
bool with_fixed_size(int n, F&& f) {
  static_assert(kLargestFixedSquareSolve == 6, "one case per fixed size below");
  switch (n) {
    case 1: f(std::integral_constant<int, 1>{}); return true;
    case 2: f(std::integral_constant<int, 2>{}); return true;
    case 3: f(std::integral_constant<int, 3>{}); return true;
    case 4: f(std::integral_constant<int, 4>{}); return true;
    case 5: f(std::integral_constant<int, 5>{}); return true;
    case 6: f(std::integral_constant<int, 6>{}); return true;
    default: return false;
  }
}

template <int N, class T>
struct FixedSquareSolve {
  T Jp[N][N], X[N][N], Xt[N][N];  // Xt: X by columns
  T rp[N], lambda[N], correction[N], row_scale[N], column_scale[N], residual[N];
  T column_sum[N];  // of |J_p^T| in the model's units (equilibrate_passive)
};

// The fixed-size equilibration (nc = N); J(i, c) and tau(c) read the
// generated terms.
template <int N, class T, class Jacobian, class Tau>
void equilibrate_fixed(const std::vector<int>& passive, const Jacobian& J, const Tau& tau, FixedSquareSolve<N, T>& s) {
  equilibrate_passive<T>(std::integral_constant<int, N>{}, passive, J, tau,
                         [&](int k, int i) -> T& { return s.Jp[k][i]; }, s);
}

template <int N>
unsigned invert_fixed(const double (&A)[N][N], double (&X)[N][N]) {
  return small_inverse_rows<N>(A, X) ? 1u : 0u;
}
// All lanes together: each lane bit for bit the one-matrix inverse.
template <int N>
unsigned invert_fixed(const Lane (&A)[N][N], Lane (&X)[N][N]) {
  return small_inverse_lanes<N>(A, X);
}

// |A|_1, the largest column sum, NaN kept (norm_1). The column sums are
// accumulated row after row (each in the order i = 0 .. N - 1), so that the
// loops run along the rows' contiguous entries.
template <int N, class T>
T norm_1_fixed(const T (&A)[N][N]) {
  T sum[N];
  for (int j = 0; j < N; ++j) sum[j] = lane_abs(A[0][j]);
  for (int i = 1; i < N; ++i)
    for (int j = 0; j < N; ++j) sum[j] = sum[j] + lane_abs(A[i][j]);
  T best{};
  for (int j = 0; j < N; ++j) best = lane_max_keeping_nan(best, sum[j]);
  return best;
}

// out = X v with X given by its columns (Xt[j] is column j of X), summed in
// the order j = 0 .. N - 1 for every entry: the loops run along the columns.
template <int N, class T>
void multiply_fixed(const T (&Xt)[N][N], const T (&v)[N], T (&out)[N]) {
  for (int i = 0; i < N; ++i) out[i] = Xt[0][i] * v[0];
  for (int j = 1; j < N; ++j)
    for (int i = 0; i < N; ++i) out[i] = out[i] + Xt[j][i] * v[j];
}

// lambda = X r_p, the residual r_p - J_p lambda in long double (lane by lane:
// no vector unit has it; extended_residual's sums), the correction, and the
// column scaling back.
template <int N, class T>
void refine_fixed(FixedSquareSolve<N, T>& s) {
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) s.Xt[j][i] = s.X[i][j];
  multiply_fixed<N>(s.Xt, s.rp, s.lambda);
  for (int l = 0; l < lane_count<T>; ++l)
    for (int i = 0; i < N; ++i) {
      long double acc = lane_get(s.rp[i], l);
      for (int j = 0; j < N; ++j) acc -= static_cast<long double>(lane_get(s.Jp[i][j], l)) * lane_get(s.lambda[j], l);
      lane_set(s.residual[i], l, static_cast<double>(acc));
    }
  multiply_fixed<N>(s.Xt, s.residual, s.correction);
  for (int i = 0; i < N; ++i) s.lambda[i] = (s.lambda[i] + s.correction[i]) * s.column_scale[i];
}

// kappa_1 of J_p as the limit judges it, from the equilibrated
// J_s = R J_p^T C and its inverse X: the larger of kappa_1(J_s) =
// |J_s|_1 |X|_1 and kappa_1 in the model's units, |R^-1 J_s C^-1|_1 |C X R|_1
// (R and C are powers of two: exact). Equilibration takes out the spread of
// the units (m and rad), but alone it also scales a row or column that
// vanishes at a singularity back up to the size of the others: where a
// constraint no longer sees the passive coordinates (the loop's x equation
// at the five-bar's type II singularity), its column of J_p^T is rounding
// noise (1e-17), the column scaling brings it back to unit size, and J_s
// reads as well conditioned (kappa_1 about 4) while the multipliers are
// 1e16. In the model's units that column is as small as it is. Near the
// shipped models' reference poses the two are about 2 to 3 times apart at
// most (GeneralRuntime.InverseDynamicsConditionIsKappa1OfJpEquilibratedOrInTheModelsUnits
// prints it).
template <int N, class T>
T condition_fixed(const FixedSquareSolve<N, T>& s) {
  // Column sums of |X| and of |C X| (times R below), row after row; those of
  // |X| are norm_1_fixed's.
  T xs[N], xu[N];
  for (int i = 0; i < N; ++i) {
    xs[i] = lane_abs(s.X[0][i]);
    xu[i] = xs[i] * s.column_scale[0];
  }
  for (int k = 1; k < N; ++k)
    for (int i = 0; i < N; ++i) {
      const T b = lane_abs(s.X[k][i]);
      xs[i] = xs[i] + b;
      xu[i] = xu[i] + b * s.column_scale[k];
    }
  T nu{}, nx{}, nxu{};
  for (int i = 0; i < N; ++i) {
    nu = lane_max_keeping_nan(nu, s.column_sum[i]);
    nx = lane_max_keeping_nan(nx, xs[i]);
    nxu = lane_max_keeping_nan(nxu, xu[i] * s.row_scale[i]);
  }
  return lane_max_keeping_nan(norm_1_fixed<N>(s.Jp) * nx, nu * nxu);
}

template <int N>
void solve_square_fixed(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                        const InverseDynamicsOptions& o) {
  FixedSquareSolve<N, double> s;
  equilibrate_fixed<N>(
      ws.passive, [&](int i, int c) { return ws.J(i, c); }, [&](int c) { return ws.tau[c]; }, s);
  const bool regular = invert_fixed<N>(s.Jp, s.X) != 0;
  if (std::isinf(o.max_condition)) {
    out.condition = std::numeric_limits<double>::quiet_NaN();
    // Not checked, but an exactly singular J_p (a zero pivot) has no solution to give.
    if (!regular) refuse_singular(std::numeric_limits<double>::infinity(), o.max_condition, "kappa_1");
  } else {
    // regular: J_p and X finite, so the product is finite or an overflow's inf.
    out.condition = regular ? condition_fixed<N>(s) : std::numeric_limits<double>::infinity();
    if (!(out.condition <= o.max_condition)) refuse_singular(out.condition, o.max_condition, "kappa_1");
  }
  refine_fixed<N>(s);
  store_multipliers_and_efforts(m, ws, Eigen::Map<const Eigen::Matrix<double, N, 1>>(s.lambda), out);
}

// kLanes samples of solve_square_fixed; terms: inverse_dynamics_terms_lanes'
// out with the friction and force elements taken off tau; finite_input: the
// lanes whose state and tau are finite. Returns the lanes solved and written
// (bit l); the others are left to the single call.
template <int N>
unsigned solve_square_lanes(const Model& m, const InverseDynamicsWorkspace& ws, InverseDynamicsLanes& lw,
                            const double* terms, unsigned finite_input, const InverseDynamicsOptions& o,
                            double* const (&efforts)[kLanes],
                            double* const (&multipliers)[kLanes], double (&condition)[kLanes]) {
  const int nq = m.nq(), nu = m.nu();
  const auto J = [&](int i, int c) { return lanes::load(terms + (nq + i * nq + c) * kLanes); };
  const auto tau = [&](int c) { return lanes::load(terms + c * kLanes); };
  FixedSquareSolve<N, Lane> s;
  equilibrate_fixed<N>(ws.passive, J, tau, s);
  unsigned solved = invert_fixed<N>(s.Jp, s.X) & finite_input;
  Lane cond = lanes::broadcast(std::numeric_limits<double>::quiet_NaN());
  if (!std::isinf(o.max_condition)) {
    cond = condition_fixed<N>(s);
    solved &= lane_bits(cond <= o.max_condition);
  }
  refine_fixed<N>(s);
  LaneMask finite = lane_mask(true);
  for (int i = 0; i < N; ++i) finite &= lane_finite(s.lambda[i]);
  Lane* e = lw.efforts.data();
  for (int a = 0; a < nu; ++a) {
    const int c = ws.actuated[a];
    Lane v = tau(c);
    for (int i = 0; i < N; ++i) v = v - J(i, c) * s.lambda[i];
    e[a] = v;
    finite &= lane_finite(v);
  }
  solved &= lane_bits(finite);
  for (int l = 0; l < kLanes; ++l) {
    if (!(solved >> l & 1)) continue;
    for (int a = 0; a < nu; ++a) efforts[l][a] = e[a][l];
    for (int i = 0; i < N; ++i) multipliers[l][i] = s.lambda[i][l];
    condition[l] = cond[l];
  }
  return solved;
}

}  // namespace

void solve_efforts(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                   const InverseDynamicsOptions& o) {
  if (!ws.square) return solve_efforts_general(m, ws, out, o);
  // Fixed sizes for the small loops robots have (the 3PRS-RRP's J_p is 6 x 6):
  // the same algorithm, unrolled by the compiler.
  if (with_fixed_size(m.nc(), [&](auto n) { solve_square_fixed<decltype(n)::value>(m, ws, out, o); })) return;
  solve_square(m, ws, ws.large_square, out, o);
}

InverseDynamicsLanes::InverseDynamicsLanes(const Model& m)
    : q(m.nq() * kLanes), qd(m.nq() * kLanes), qdd(m.nq() * kLanes), terms(inverse_dynamics_terms_size(m) * kLanes),
      efforts(m.nu()) {}

unsigned inverse_dynamics_lanes(const Model& m, const double* const (&q)[kLanes], const double* const (&qd)[kLanes],
                                const double* const (&qdd)[kLanes], InverseDynamicsWorkspace& ws,
                                InverseDynamicsLanes& lw, double* const (&efforts)[kLanes],
                                double* const (&multipliers)[kLanes], double (&condition)[kLanes],
                                const InverseDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc();
  if (!ws.square || nc > kLargestFixedSquareSolve || !m.generated().inverse_dynamics_terms_lanes) return 0;
  // Buffers made for another model: the single call says so.
  const std::size_t terms = static_cast<std::size_t>(inverse_dynamics_terms_size(m));
  if (lw.q.size() != static_cast<std::size_t>(nq) * kLanes || lw.terms.size() != terms * kLanes ||
      lw.efforts.size() != static_cast<std::size_t>(m.nu()) || static_cast<std::size_t>(ws.terms.size()) != terms ||
      ws.passive.size() != static_cast<std::size_t>(nc) || ws.actuated.size() != static_cast<std::size_t>(m.nu()) ||
      ws.friction.size() != nq || ws.applied.size() != nq)
    return 0;
  if (o.forces && m.has_forces() && !std::isfinite(o.time)) return 0;  // applied_forces refuses it
  // The state interleaved by lane; a lane with a value that is not finite is
  // left to the single call, which names it.
  unsigned finite = finite_lanes(q, nq) & finite_lanes(qd, nq) & finite_lanes(qdd, nq);
  if (!finite) return 0;
  interleave(q, nq, lw.q.data());
  interleave(qd, nq, lw.qd.data());
  interleave(qdd, nq, lw.qdd.data());
  m.generated().inverse_dynamics_terms_lanes(lw.q.data(), lw.qd.data(), lw.qdd.data(), m.evaluation_parameters().data(),
                                             lw.terms.data());
  // Friction and the force elements lane by lane, off tau as in the single call.
  const bool friction = o.friction && m.has_friction(), forces = o.forces && m.has_forces();
  for (int l = 0; l < kLanes && (friction || forces); ++l) {
    if (!(finite >> l & 1)) continue;
    const Eigen::Map<const Eigen::VectorXd> ql(q[l], nq), qdl(qd[l], nq);
    if (friction) {
      friction_forces(m, ql, qdl, ws.friction);
      for (int c = 0; c < nq; ++c) lw.terms[c * kLanes + l] = lw.terms[c * kLanes + l] - ws.friction[c];
    }
    if (forces) {
      applied_forces(m, ql, qdl, o.time, ws.applied);
      for (int c = 0; c < nq; ++c) lw.terms[c * kLanes + l] = lw.terms[c * kLanes + l] - ws.applied[c];
    }
  }
  LaneMask tau_finite = lane_mask(true);
  for (int c = 0; c < nq; ++c) tau_finite &= lane_finite(lanes::load(lw.terms.data() + c * kLanes));
  finite &= lane_bits(tau_finite);
  if (!finite) return 0;
  if (nc == 0) {  // a tree with a motor on every joint: the efforts are tau (kappa_1 of the empty J_p is 1)
    for (int l = 0; l < kLanes; ++l) {
      if (!(finite >> l & 1)) continue;
      for (int a = 0; a < m.nu(); ++a) efforts[l][a] = lw.terms[ws.actuated[a] * kLanes + l];
      condition[l] = std::isinf(o.max_condition) ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    }
    return finite;
  }
  unsigned solved = 0;
  with_fixed_size(nc, [&](auto n) {
    solved = solve_square_lanes<decltype(n)::value>(m, ws, lw, lw.terms.data(), finite, o, efforts, multipliers, condition);
  });
  return solved;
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
