// Inverse kinematics (paper §6, eqs. 41-46): tool pose -> arm joints, platform
// pose with its parasitic motions, and the strokes from the leg quadratic.
#pragma once

#include <Eigen/Core>

#include "hybridyn/prs3/forward_kinematics.hpp"
#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

struct InverseKinematicsOptions {
  double tolerance = 1e-11;  // accepted tool pose error (m, rad); iterates on to rounding level
  int max_iterations = 60;
};

// The strokes that close every leg for the platform pose in q (eq. 46): the
// smaller root of |B_k(d) - C_k| = rod length, the branch of MODEL.md. Returns
// q with the strokes set. Throws KinematicsError naming the leg that cannot reach.
Eigen::VectorXd strokes_from_platform(const Model& m, const HybridStructure& s,
                                      const Eigen::Ref<const Eigen::VectorXd>& q);
// The same in place, with caller-owned buffers (npoints x 3 each, nq): no allocation.
void strokes_from_platform(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q, RowMatrix& P0,
                           RowMatrix& P1, Eigen::VectorXd& qa);
// The same without throwing: returns -1, or the first leg that cannot reach
// (its stroke and the later legs' are then left as they were).
int strokes_within_reach(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q, RowMatrix& P0,
                         RowMatrix& P1, Eigen::VectorXd& qa);

// Tool pose (R_WT, p_WT) -> a complete pose. seed: a full pose to start from
// (the reference pose or the previous sample). Throws KinematicsError when the
// pose is out of reach (naming the leg) or the arm is singular there.
ForwardKinematicsResult inverse_kinematics(const Model& m, const HybridStructure& s,
                                           const Eigen::Matrix3d& tool_rotation,
                                           const Eigen::Vector3d& tool_position,
                                           const Eigen::Ref<const Eigen::VectorXd>& seed,
                                           const InverseKinematicsOptions& options = {});

}  // namespace hybridyn
