#include "hybridyn/tool_kinematics.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/levenberg_marquardt.hpp"

namespace hybridyn {

bool has_tool(const Model& m) { return m.generated().tool_frame >= 0 && m.generated().tool_jacobian >= 0; }

void need_tool(const Model& m, const char* fn) {
  if (!has_tool(m))
    throw std::invalid_argument(std::string(fn) + ": model '" + m.name() +
                                "' has no tool frame (add outputs: {tool: FRAME} to its model file)");
}

Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& target) {
  Eigen::AngleAxisd aa(R * target.transpose());
  return aa.angle() * aa.axis();
}

ToolPose tool_pose(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q) {
  need_tool(m, "tool_pose");
  const RowMatrix F = frames(m, q);
  const int k = m.generated().tool_frame;
  ToolPose p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.rotation(i, j) = F(k, 3 * i + j);
    p.position[i] = F(k, 9 + i);
  }
  return p;
}

ToolInverseKinematicsResult tool_inverse_kinematics(const Model& m, const std::optional<Eigen::Matrix3d>& rotation,
                                                    const Eigen::Vector3d& position,
                                                    const Eigen::Ref<const Eigen::VectorXd>& seed,
                                                    const ToolInverseKinematicsOptions& o) {
  need_tool(m, "tool_inverse_kinematics");
  if (seed.size() != m.nq())
    throw std::invalid_argument("tool_inverse_kinematics: the seed has " + std::to_string(seed.size()) +
                                " entries, expected " + std::to_string(m.nq()));
  if (!seed.allFinite() || !position.allFinite() || (rotation && !rotation->allFinite()))
    throw std::invalid_argument("tool_inverse_kinematics: the pose or the seed is not finite");
  if (rotation) {
    const double orth = (rotation->transpose() * *rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orth > 1e-6 || rotation->determinant() < 0)
      throw std::invalid_argument("tool_inverse_kinematics: the tool rotation is not a rotation matrix (|R^T R - I| = " +
                                  std::to_string(orth) + ", det " + std::to_string(rotation->determinant()) + ")");
  }
  const int nq = m.nq(), nc = m.nc(), nt = rotation ? 6 : 3, ne = nc + nt;
  const int tj = m.generated().tool_jacobian;
  ToolInverseKinematicsResult r;
  r.q = seed;
  Eigen::VectorXd e(ne);
  Eigen::MatrixXd A(ne, nq);
  auto residual = [&](const Eigen::VectorXd& q, Eigen::VectorXd& out) {
    if (nc) out.head(nc) = constraints(m, q);
    const ToolPose p = tool_pose(m, q);
    if (rotation) out.segment<3>(nc) = orientation_error(p.rotation, *rotation);
    out.tail<3>() = p.position - position;
    return out.cwiseAbs().maxCoeff();
  };
  auto jacobian = [&](const Eigen::VectorXd& q) {
    if (nc) A.topRows(nc) = constraint_jacobian(m, q);
    const RowMatrix T = frame_jacobians(m, q);  // rows 6k..6k+2 angular, 6k+3..6k+5 linear
    if (rotation) A.middleRows(nc, 3) = T.middleRows(6 * tj, 3);
    A.bottomRows(3) = T.middleRows(6 * tj + 3, 3);
  };
  const LevenbergMarquardtResult lm =
      levenberg_marquardt(r.q, e, A, o.max_iterations, residual, jacobian,
                          [](const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::VectorXd& out) { out = q - dq; });
  r.iterations = lm.iterations;
  const double err = lm.error;
  r.error = err;
  if (!(err <= o.tolerance)) {
    std::ostringstream os;
    os << "tool inverse kinematics did not converge (remaining error " << err << " after " << r.iterations
       << " iterations): the " << (rotation ? "pose" : "position") << " is out of reach from this seed";
    throw KinematicsError(os.str());
  }
  jacobian(r.q);
  r.undetermined = nq - numerical_rank(A);
  r.q = wrap_angles(m, r.q);
  return r;
}

}  // namespace hybridyn
