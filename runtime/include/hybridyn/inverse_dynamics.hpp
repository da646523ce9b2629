// Inverse dynamics by Lagrange's equations with multipliers (paper §7, eq. 55
// and its appendix): the generated residual tau = M qdd + h + g must equal the
// actuator efforts on the actuated coordinates plus the constraint forces,
//   tau(q, qd, qdd) - Q_friction = J^T lambda + B u,
// solved for the multipliers lambda (nc) and the efforts u (nu). Needs
// nc + nu = nq (the actuators are not redundant).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <stdexcept>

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

struct InverseDynamicsOptions {
  // Refuse above this estimated condition number of [J^T B] (1-norm). At 1e8
  // efforts keep about 8 significant digits of the 16 in the state.
  double max_condition = 1e8;
};

struct InverseDynamicsResult {
  Eigen::VectorXd efforts;      // nu, in effort order (N or N m)
  Eigen::VectorXd multipliers;  // nc (N for the length constraints, in the constraints' units)
  double condition = 0;         // estimated condition number of [J^T B]
};

// Buffers for inverse_dynamics: reused, so a call with the same model allocates nothing.
struct InverseDynamicsWorkspace {
  explicit InverseDynamicsWorkspace(const Model& m);
  Eigen::VectorXd tau, rhs, x;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J;
  Eigen::MatrixXd A;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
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

}  // namespace hybridyn
