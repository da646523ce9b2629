#include "hybridyn/forward_kinematics.hpp"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

namespace {
std::string list(const Model& m, const std::vector<int>& idx, const Eigen::VectorXd& q) {
  std::ostringstream os;
  os.precision(9);
  for (std::size_t i = 0; i < idx.size(); ++i)
    os << (i ? ", " : "") << m.generated().coordinate_names[idx[i]] << " = " << q[idx[i]];
  return os.str();
}
}  // namespace

void complete_outputs(const Model& m, const HybridStructure& s, ForwardKinematicsResult& r) {
  RowMatrix F = frames(m, r.q);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.tool_rotation(i, j) = F(s.tool_frame, 3 * i + j);
    r.tool_position[i] = F(s.tool_frame, 9 + i);
  }
  r.passive_angles = derived(m, r.q);
}

ForwardKinematicsResult forward_kinematics(const Model& m, const HybridStructure& s,
                                           const Eigen::Ref<const Eigen::VectorXd>& actuated,
                                           const Eigen::Ref<const Eigen::VectorXd>& seed,
                                           const ForwardKinematicsOptions& o) {
  if (actuated.size() != static_cast<Eigen::Index>(s.actuated.size()))
    throw std::invalid_argument("forward_kinematics: " + std::to_string(actuated.size()) +
                                " actuated values, expected " + std::to_string(s.actuated.size()));
  for (Eigen::Index i = 0; i < actuated.size(); ++i)
    if (!std::isfinite(actuated[i]))
      throw std::invalid_argument(std::string("forward_kinematics: ") +
                                  m.generated().coordinate_names[s.actuated[i]] + " is not finite");
  ForwardKinematicsResult r;
  r.q = seed;
  for (std::size_t i = 0; i < s.actuated.size(); ++i) r.q[s.actuated[i]] = actuated[i];
  const int n = static_cast<int>(s.loop_passive.size());
  Eigen::VectorXd G(m.nc());
  RowMatrix J(m.nc(), m.nq());
  Eigen::MatrixXd Jp(m.nc(), n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  for (r.iterations = 0; r.iterations <= o.max_iterations; ++r.iterations) {
    constraints(m, r.q, G);
    r.residual = G.cwiseAbs().maxCoeff();
    if (!std::isfinite(r.residual)) break;
    if (r.residual <= o.tolerance) {
      for (int c : {s.alpha, s.beta, s.gamma}) r.q[c] = std::remainder(r.q[c], 2 * M_PI);  // (-pi, pi]
      complete_outputs(m, s, r);
      return r;
    }
    if (r.iterations == o.max_iterations) break;
    constraint_jacobian(m, r.q, J);
    for (int k = 0; k < n; ++k) Jp.col(k) = J.col(s.loop_passive[k]);
    lu.compute(Jp);
    if (!(lu.rcond() > 1e-14))
      throw KinematicsError("forward kinematics: the Jacobian of the constraints with respect to the platform is "
                            "singular at iteration " + std::to_string(r.iterations) + " (" +
                            list(m, s.loop_passive, r.q) + "): a forward (type II) singularity");
    Eigen::VectorXd dq = lu.solve(G);
    // Limit the step: far from a solution a full Newton step can jump branches.
    const double big = dq.cwiseAbs().maxCoeff();
    if (big > 0.2) dq *= 0.2 / big;
    for (int k = 0; k < n; ++k) r.q[s.loop_passive[k]] -= dq[k];
  }
  std::ostringstream os;
  os << "forward kinematics did not converge in " << o.max_iterations << " iterations (max |Gamma| = " << r.residual
     << " m) for " << list(m, s.actuated, r.q)
     << ": the strokes may be out of reach, or the seed far from an assembly mode";
  throw KinematicsError(os.str());
}

}  // namespace hybridyn
