// Inverse kinematics of the tool frame (the model's outputs.tool) for any
// model: every coordinate such that the loops close and the tool reaches a
// pose (or a position), by Levenberg-Marquardt on Gamma(q) = 0 stacked with
// the tool's pose error, with the generated constraint and tool Jacobians.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "assembly.hpp"

namespace hybridyn {

struct ToolPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R_WT
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // p_WT (m)
};
// The orientation error of R from target as a rotation vector (axis times
// angle, rad, in world axes): R = exp([e]x) target. Its derivative along a
// motion is the angular velocity to first order, so it pairs with the
// angular rows of the frame Jacobians.
Eigen::Vector3d orientation_error(const Eigen::Matrix3d& R, const Eigen::Matrix3d& target);

// Whether the model names a tool frame (outputs.tool); need_tool throws
// std::invalid_argument, naming fn, where it does not.
bool has_tool(const Model& m);
void need_tool(const Model& m, const char* fn);

// The tool frame's pose at q. Throws std::invalid_argument when the model has no tool.
ToolPose tool_pose(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q);

struct ToolInverseKinematicsOptions {
  double tolerance = 1e-11;  // accepted error (m, rad; constraints in their units)
  int max_iterations = 100;
};

struct ToolInverseKinematicsResult {
  Eigen::VectorXd q;     // every coordinate, angles wrapped
  double error = 0;      // largest remaining error (m, rad)
  int iterations = 0;
  // Directions of q that move neither the tool nor the loops (nq minus the
  // rank of the stacked Jacobian): 0 for a determined pose; for a redundant
  // robot or a singular pose the solution returned is the one LM reached
  // from the seed.
  int undetermined = 0;
};

// rotation: the tool orientation, or std::nullopt for position only. seed: a
// full pose to start from (Model::reference_pose() or the previous sample).
// Throws KinematicsError when the pose is out of reach (the remaining error
// says how far), std::invalid_argument for a model without a tool, wrong
// sizes, NaN or a matrix that is not a rotation.
ToolInverseKinematicsResult tool_inverse_kinematics(const Model& m, const std::optional<Eigen::Matrix3d>& rotation,
                                                    const Eigen::Vector3d& position,
                                                    const Eigen::Ref<const Eigen::VectorXd>& seed,
                                                    const ToolInverseKinematicsOptions& options = {});

}  // namespace hybridyn
