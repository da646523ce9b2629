#include "hybridyn/inverse_dynamics.hpp"

#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

InverseDynamicsWorkspace::InverseDynamicsWorkspace(const Model& m)
    : tau(m.nq()), J(m.nc(), m.nq()), Jp(m.nc(), m.nc()), rp(m.nc()), lambda(m.nc()), lu(m.nc()) {
  if (m.nc() + m.nu() != m.nq())
    throw std::invalid_argument("inverse_dynamics: needs as many constraints plus actuators as coordinates (" +
                                std::to_string(m.nc()) + " + " + std::to_string(m.nu()) + " != " +
                                std::to_string(m.nq()) + ")");
  if (m.nc() > kMaxConstraints)
    throw std::invalid_argument("inverse_dynamics: at most " + std::to_string(kMaxConstraints) +
                                " constraints, got " + std::to_string(m.nc()));
  std::vector<bool> act(m.nq(), false);
  for (int i = 0; i < m.nu(); ++i) {
    act[m.generated().actuated_coordinates[i]] = true;
    actuated.push_back(m.generated().actuated_coordinates[i]);
  }
  for (int i = 0; i < m.nq(); ++i)
    if (!act[i]) passive.push_back(i);
}

void inverse_dynamics(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                      const Eigen::Ref<const Eigen::VectorXd>& friction, InverseDynamicsWorkspace& ws,
                      InverseDynamicsResult& out, const InverseDynamicsOptions& o) {
  const int nq = m.nq();
  inverse_dynamics_residual(m, q, qd, qdd, ws.tau);
  constraint_jacobian(m, q, ws.J);
  if (friction.size() != 0) {
    if (friction.size() != nq)
      throw std::invalid_argument("inverse_dynamics: friction has " + std::to_string(friction.size()) +
                                  " entries, expected " + std::to_string(nq));
    ws.tau -= friction;
  }
  // Finite but huge inputs (1e308) can overflow: say so rather than return inf.
  if (!ws.tau.allFinite())
    throw std::domain_error("inverse dynamics: the generalized forces overflowed; the state's values are too large");
  solve_efforts(m, ws, out, o);
  if (!out.efforts.allFinite() || !out.multipliers.allFinite())
    throw std::domain_error("inverse dynamics: the efforts overflowed; the state's values are too large");
}

void solve_efforts(const Model& m, InverseDynamicsWorkspace& ws, InverseDynamicsResult& out,
                   const InverseDynamicsOptions& o) {
  const int nc = m.nc(), nu = m.nu();
  for (int k = 0; k < nc; ++k) {
    ws.rp[k] = ws.tau[ws.passive[k]];
    for (int i = 0; i < nc; ++i) ws.Jp(k, i) = ws.J(i, ws.passive[k]);  // J_p^T
  }
  ws.lu.compute(ws.Jp);
  out.condition = pivot_ratio(ws.lu);
  if (!(out.condition <= o.max_condition)) {
    std::ostringstream os;
    os << "inverse dynamics: singular configuration, the condition number (pivot ratio) of the platform block J_p "
          "of the constraint Jacobian is "
       << out.condition << " (limit " << o.max_condition << "); the efforts would be meaningless";
    throw SingularConfigurationError(os.str(), out.condition);
  }
  ws.lambda = ws.lu.solve(ws.rp);
  if (out.multipliers.size() != nc) out.multipliers.resize(nc);
  if (out.efforts.size() != nu) out.efforts.resize(nu);
  out.multipliers = ws.lambda;
  for (int a = 0; a < nu; ++a) {
    const int c = ws.actuated[a];
    double s = ws.tau[c];
    for (int i = 0; i < nc; ++i) s -= ws.J(i, c) * ws.lambda[i];
    out.efforts[a] = s;
  }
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
