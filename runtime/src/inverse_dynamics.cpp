#include "hybridyn/inverse_dynamics.hpp"

#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

InverseDynamicsWorkspace::InverseDynamicsWorkspace(const Model& m)
    : tau(m.nq()), rhs(m.nq()), x(m.nq()), J(m.nc(), m.nq()), A(m.nq(), m.nq()), lu(m.nq()) {
  if (m.nc() + m.nu() != m.nq())
    throw std::invalid_argument("inverse_dynamics: needs as many constraints plus actuators as coordinates (" +
                                std::to_string(m.nc()) + " + " + std::to_string(m.nu()) + " != " +
                                std::to_string(m.nq()) + ")");
}

void inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                      const Eigen::Ref<const Eigen::VectorXd>& friction, InverseDynamicsWorkspace& ws,
                      InverseDynamicsResult& out, const InverseDynamicsOptions& o) {
  const int nq = m.nq(), nc = m.nc(), nu = m.nu();
  inverse_dynamics_residual(m, q, qd, qdd, ws.tau);
  constraint_jacobian(m, q, ws.J);
  ws.rhs = ws.tau;
  if (friction.size() != 0) {
    if (friction.size() != nq)
      throw std::invalid_argument("inverse_dynamics: friction has " + std::to_string(friction.size()) +
                                  " entries, expected " + std::to_string(nq));
    ws.rhs -= friction;
  }
  ws.A.leftCols(nc) = ws.J.transpose();
  ws.A.rightCols(nu).setZero();
  for (int i = 0; i < nu; ++i) ws.A(m.generated().actuated_coordinates[i], nc + i) = 1.0;
  ws.lu.compute(ws.A);
  const double rc = ws.lu.rcond();
  out.condition = rc > 0 ? 1.0 / rc : std::numeric_limits<double>::infinity();
  if (!(out.condition <= o.max_condition)) {
    std::ostringstream os;
    os << "inverse dynamics: singular configuration, the condition number of [J^T B] is " << out.condition
       << " (limit " << o.max_condition << "); the efforts would be meaningless";
    throw SingularConfigurationError(os.str(), out.condition);
  }
  ws.x = ws.lu.solve(ws.rhs);
  if (out.multipliers.size() != nc) out.multipliers.resize(nc);
  if (out.efforts.size() != nu) out.efforts.resize(nu);
  out.multipliers = ws.x.head(nc);
  out.efforts = ws.x.tail(nu);
}

InverseDynamicsResult inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       const Eigen::Ref<const Eigen::VectorXd>& qdd, const InverseDynamicsOptions& o) {
  InverseDynamicsWorkspace ws(m);
  InverseDynamicsResult r;
  inverse_dynamics(m, q, qd, qdd, Eigen::VectorXd(), ws, r, o);
  return r;
}

}  // namespace hybridyn
