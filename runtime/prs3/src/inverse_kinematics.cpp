#include "hybridyn/prs3/inverse_kinematics.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/levenberg_marquardt.hpp"
#include "hybridyn/tool_kinematics.hpp"

namespace hybridyn {

namespace {
// B_k moves on a line as its stroke changes: B(d) = B0 + d r; C_k is where
// the rod ends on the platform (the stroke does not move it).
struct LegLine {
  Eigen::Vector3d B0, r, C;
};
LegLine leg_line(const Model& m, const Leg& leg, const Eigen::Ref<const Eigen::VectorXd>& q, RowMatrix& P0,
                 RowMatrix& P1, Eigen::VectorXd& qa) {
  qa = q;
  qa[leg.stroke] = 0;
  points(m, qa, P0);
  qa[leg.stroke] = 1;
  points(m, qa, P1);
  const Eigen::Vector3d B0 = P0.row(leg.base_point).transpose();
  return {B0, P1.row(leg.base_point).transpose() - B0, P0.row(leg.end_point).transpose()};
}
}  // namespace

int strokes_within_reach(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q, RowMatrix& P0,
                         RowMatrix& P1, Eigen::VectorXd& qa) {
  for (std::size_t k = 0; k < s.legs.size(); ++k) {
    const Leg& leg = s.legs[k];
    const auto [B0, r, C] = leg_line(m, leg, q, P0, P1, qa);
    const double a = r.squaredNorm(), b = r.dot(B0 - C), c = (B0 - C).squaredNorm() - leg.rod_length * leg.rod_length;
    const double disc = b * b - a * c;
    if (!(disc >= 0)) return static_cast<int>(k);
    q[leg.stroke] = (-b - std::sqrt(disc)) / a;  // the smaller root (MODEL.md)
  }
  return -1;
}

void strokes_from_platform(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q, RowMatrix& P0,
                           RowMatrix& P1, Eigen::VectorXd& qa) {
  const int k = strokes_within_reach(m, s, q, P0, P1, qa);
  if (k >= 0) {
    const Leg& leg = s.legs[k];
    const auto [B0, r, C] = leg_line(m, leg, q, P0, P1, qa);
    const double a = r.squaredNorm();
    const Eigen::Vector3d w = C - B0;
    const double off = (w - w.dot(r) / a * r).norm();
    std::ostringstream os;
    os << "leg " << k + 1 << " cannot reach its S joint: C" << k + 1 << " is " << off
       << " m from the line of R joint centres of rail " << k + 1 << ", more than the rod length "
       << leg.rod_length << " m";
    throw KinematicsError(os.str());
  }
}

Eigen::VectorXd strokes_from_platform(const Model& m, const HybridStructure& s,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_in) {
  Eigen::VectorXd q = q_in, qa(m.nq());
  RowMatrix P0(m.generated().npoints, 3), P1(m.generated().npoints, 3);
  strokes_from_platform(m, s, q, P0, P1, qa);
  return q;
}

ForwardKinematicsResult inverse_kinematics(const Model& m, const HybridStructure& s, const Eigen::Matrix3d& Rt_in,
                                           const Eigen::Vector3d& pt, const Eigen::Ref<const Eigen::VectorXd>& seed,
                                           const InverseKinematicsOptions& o) {
  if (!Rt_in.allFinite() || !pt.allFinite()) throw std::invalid_argument("inverse_kinematics: the tool pose is not finite");
  const double orth = (Rt_in.transpose() * Rt_in - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-6 || Rt_in.determinant() < 0)
    throw std::invalid_argument("inverse_kinematics: the tool rotation is not a rotation matrix (|R^T R - I| = " +
                                std::to_string(orth) + ", det = " + std::to_string(Rt_in.determinant()) + ")");
  // Rounded input (9 printed digits): the nearest rotation.
  Eigen::JacobiSVD<Eigen::Matrix3d> polar(Rt_in, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d Rt = polar.matrixU() * polar.matrixV().transpose();
  const GeneratedModel& g = m.generated();
  // Unknowns: the platform pose and the arm joints. Equations: the constraints
  // that do not involve the strokes (paper eq. 44), and the tool pose.
  std::vector<int> unknowns = s.loop_passive, rows;
  unknowns.insert(unknowns.end(), s.serial.begin(), s.serial.end());
  for (int i = 0; i < g.nc; ++i) {
    bool strokes = false;
    for (int a : s.loop_actuated) strokes = strokes || g.constraint_dependence[i * g.nq + a];
    if (!strokes) rows.push_back(i);
  }
  const int n = static_cast<int>(unknowns.size());
  if (static_cast<int>(rows.size()) + 6 != n)
    throw std::invalid_argument("inverse_kinematics: " + std::to_string(rows.size()) + " + 6 equations for " +
                                std::to_string(n) + " unknowns");
  ForwardKinematicsResult r;
  r.q = seed;
  Eigen::VectorXd e(n);
  Eigen::MatrixXd A(n, n);
  auto residual = [&](const Eigen::VectorXd& q, Eigen::VectorXd& out) {
    ForwardKinematicsResult t;
    t.q = q;
    complete_outputs(m, s, t);
    Eigen::VectorXd G = constraints(m, q);
    for (std::size_t i = 0; i < rows.size(); ++i) out[i] = G[rows[i]];
    out.segment<3>(rows.size()) = orientation_error(t.tool_rotation, Rt);
    out.segment<3>(rows.size() + 3) = t.tool_position - pt;
    return out.cwiseAbs().maxCoeff();
  };
  auto jacobian = [&](const Eigen::VectorXd& q) {
    RowMatrix J = constraint_jacobian(m, q), T = frame_jacobians(m, q);
    for (int j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < rows.size(); ++i) A(i, j) = J(rows[i], unknowns[j]);
      for (int i = 0; i < 6; ++i) A(rows.size() + i, j) = T(6 * s.tool_jacobian + i, unknowns[j]);
    }
  };
  // Levenberg-Marquardt: Gauss-Newton where the Jacobian is regular, damped
  // where it is not (the home pose itself is singular for this mapping, see
  // below); to rounding level, accepted below the tolerance.
  const LevenbergMarquardtResult lm = levenberg_marquardt(
      r.q, e, A, o.max_iterations, residual, jacobian,
      [&](const Eigen::VectorXd& q, const Eigen::VectorXd& dz, Eigen::VectorXd& out) {
        out = q;
        for (int j = 0; j < n; ++j) out[unknowns[j]] -= dz[j];
      });
  r.iterations = lm.iterations;
  const double err = lm.error;
  if (!(err <= o.tolerance)) {
    std::ostringstream os;
    os << "inverse kinematics did not converge (tool pose error " << err << " after " << r.iterations
       << " iterations): the pose is out of the platform's and arm's reach";
    throw KinematicsError(os.str());
  }
  jacobian(r.q);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  if (sv[n - 1] < 1e-9 * sv[0]) {
    // Name what is undetermined: the coordinates that move together along
    // the null direction of the equations, without moving the tool.
    const Eigen::VectorXd v = svd.matrixV().col(n - 1);
    std::ostringstream os;
    os.precision(3);
    os << "inverse kinematics: the tool pose is a singular configuration of the hybrid (condition number "
       << sv[0] / sv[n - 1] << "): the tool pose does not determine the coordinates; these move together "
       << "without moving the tool:";
    const char* sep = " ";
    for (int j = 0; j < n; ++j)
      if (std::fabs(v[j]) > 0.05) {
        os << sep << g.coordinate_names[unknowns[j]] << " (" << v[j] << ")";
        sep = ", ";
      }
    os << "; at this pose";
    sep = " ";
    for (int j : unknowns) {
      os << sep << g.coordinate_names[j] << " = " << r.q[j];
      sep = ", ";
    }
    throw KinematicsError(os.str());
  }
  r.q = strokes_from_platform(m, s, r.q);
  r.residual = constraints(m, r.q).cwiseAbs().maxCoeff();
  if (r.residual > 1e-9) throw KinematicsError("inverse kinematics: the legs do not close (residual " +
                                               std::to_string(r.residual) + ")");
  complete_outputs(m, s, r);
  return r;
}

}  // namespace hybridyn
