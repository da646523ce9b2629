// Inverse dynamics by Lagrange's equations with multipliers (paper §7, eq. 55
// and its appendix): the generated residual tau = M qdd + h + g must equal the
// actuator efforts on the actuated coordinates plus the constraint forces,
//   tau(q, qd, qdd) - Q_friction = J^T lambda + B u,
// solved for the multipliers lambda (nc) and the efforts u (nu). Needs
// nc + nu = nq (the actuators are not redundant). B has no entries on the
// passive rows, so lambda = J_p^-T tau_p and u = tau_a - J_a^T lambda: one
// nc x nc factorization of J_p, the block whose singularity is the forward
// (type II) singularity, is all [J^T B] needs.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <limits>
#include <stdexcept>
#include <vector>

#include "model.hpp"

namespace hybridyn {

// A configuration where [J^T B] is too ill-conditioned to give meaningful
// efforts (a singular configuration). what() gives the condition number.
class SingularConfigurationError : public std::runtime_error {
 public:
  SingularConfigurationError(const std::string& what, double condition)
      : std::runtime_error(what), condition_(condition) {}
  double condition() const { return condition_; }

 private:
  double condition_;
};

// Conditioning of an LU factorization: the ratio of its largest to its
// smallest pivot. A cheap lower bound of the condition number (no extra
// solves, no allocation) that grows without bound exactly where the matrix
// becomes singular.
template <class LU>
double pivot_ratio(const LU& lu) {
  const auto d = lu.matrixLU().diagonal().cwiseAbs();
  const double lo = d.minCoeff(), hi = d.maxCoeff();
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

struct InverseDynamicsOptions {
  // Refuse above this conditioning of J_p (pivot_ratio of its LU factors). At
  // 1e8 the efforts keep about 8 significant digits of the state's 16.
  double max_condition = 1e8;
};

struct InverseDynamicsResult {
  Eigen::VectorXd efforts;      // nu, in effort order (N or N m)
  Eigen::VectorXd multipliers;  // nc (N for the length constraints, in the constraints' units)
  double condition = 0;         // conditioning of J_p (pivot_ratio)
};

// Small dense blocks live on the stack (at most this many constraints), so
// the per-sample call allocates nothing.
constexpr int kMaxConstraints = 32;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxConstraints, kMaxConstraints>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraints, 1>;

// Buffers for inverse_dynamics: reused, so a call with the same model allocates nothing.
struct InverseDynamicsWorkspace {
  explicit InverseDynamicsWorkspace(const Model& m);
  std::vector<int> passive, actuated;  // coordinate indices
  Eigen::VectorXd tau, friction_none;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J;
  SmallMatrix Jp;
  SmallVector rp, lambda;
  Eigen::PartialPivLU<SmallMatrix> lu;
};

// q, qd, qdd: a consistent state (constraints, their rates and accelerations
// zero). friction: generalized friction forces Q_f (nq) or an empty vector.
// Throws SingularConfigurationError past the condition threshold and
// std::invalid_argument for wrong sizes or non-finite input.
void inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                      const Eigen::Ref<const Eigen::VectorXd>& friction, InverseDynamicsWorkspace& ws,
                      InverseDynamicsResult& out, const InverseDynamicsOptions& options = {});

InverseDynamicsResult inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd,
                                       const InverseDynamicsOptions& options = {});

// The solve alone: efforts and multipliers from a residual ws.tau (the
// generalized forces the motion needs, friction removed) and ws.J.
void solve_efforts(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                   const InverseDynamicsOptions& options = {});

}  // namespace hybridyn
