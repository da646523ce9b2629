// Forward kinematics (paper §5.1): actuated coordinates -> every coordinate,
// the tool pose and the passive joint angles. The solve is the general
// assembly (assembly.hpp: damped Newton on the constraints with the generated
// Jacobian); this adds the 3PRS-RRP's outputs and its step limit.
#pragma once

#include <Eigen/Core>

#include "hybridyn/assembly.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/prs3/hybrid_structure.hpp"

namespace hybridyn {

struct ForwardKinematicsOptions {
  double tolerance = 1e-13;  // on max |Gamma_i| (m)
  int max_iterations = 50;
  // Refuse a Newton step when the kappa_1 estimate of J_p exceeds this (conditioning.hpp).
  double max_condition = kMaxCondition;
  // Largest change of one platform coordinate per iteration (m or rad): small
  // enough that a seed from the previous sample stays in its assembly mode.
  double max_step = 0.2;
};

struct ForwardKinematicsResult {
  Eigen::VectorXd q;               // all coordinates (nq), SI
  Eigen::Matrix3d tool_rotation;   // R_WT
  Eigen::Vector3d tool_position;   // p_WT, the tool point e (m)
  Eigen::VectorXd passive_angles;  // the model's derived angles (rad)
  int iterations = 0;
  double residual = 0;             // max |Gamma_i| at the solution
};

// actuated: the actuated coordinates in effort order (nu; for 3PRS-RRP
// d15 d25 d35 theta13 theta14 s15). seed: a full pose whose passive loop
// coordinates start the iteration (the previous sample's solution, or the
// reference pose). Throws KinematicsError when Newton does not converge or
// meets a singular Jacobian; std::invalid_argument for wrong sizes or NaN.
ForwardKinematicsResult forward_kinematics(const Model& m, const HybridStructure& s,
                                           const Eigen::Ref<const Eigen::VectorXd>& actuated,
                                           const Eigen::Ref<const Eigen::VectorXd>& seed,
                                           const ForwardKinematicsOptions& options = {});

// Buffers for forward_kinematics; reused, so a call from a seed allocates nothing.
struct ForwardKinematicsWorkspace {
  ForwardKinematicsWorkspace(const Model& m, const HybridStructure& s);
  AssemblyWorkspace assembly;
  AssemblyResult solution;
  RowMatrix F;  // frames
};
// The same into out (its vectors resized once).
void forward_kinematics(const Model& m, const HybridStructure& s, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                        const Eigen::Ref<const Eigen::VectorXd>& seed, ForwardKinematicsWorkspace& ws,
                        ForwardKinematicsResult& out, const ForwardKinematicsOptions& options = {});

// The tool pose and passive angles of a complete pose q.
void complete_outputs(const Model& m, const HybridStructure& s, ForwardKinematicsResult& r);
// The same with a caller's frames buffer (nframes x 12): no allocation once r is sized.
void complete_outputs(const Model& m, const HybridStructure& s, ForwardKinematicsResult& r, RowMatrix& frames_buffer);

}  // namespace hybridyn
