// The command line's subcommands for any model (the general runtime); the
// 3PRS-RRP subcommands (--strokes, --case, cases) are in main.cpp.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/model.hpp"

namespace hybridyn::cli {

void info(const Model& m, bool json);
// seed_given: --seed was given (one Newton solve from it); otherwise the pose
// is followed from the reference pose (assemble_from), in its assembly mode.
void forward_kinematics(const Model& m, const Eigen::VectorXd& actuated, const Eigen::VectorXd& seed, bool seed_given,
                        bool json);
void inverse_kinematics(const Model& m, const Eigen::Vector3d& position, const std::optional<Eigen::Matrix3d>& rotation,
                        const Eigen::VectorXd& seed, bool json);
// time (s): the t the force elements see. note: printed first (or as "note"
// in JSON) when not empty.
void inverse_dynamics(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                      double time, bool json, const std::string& note);
// Efforts and multipliers at every row of a trajectory CSV (trajectory.hpp),
// written to out as t, the efforts, the multipliers (by name).
void inverse_dynamics_along_trajectory(const Model& m, const std::string& csv, const std::string& out,
                                       double smoothing);
struct SimulateRequest {
  Eigen::VectorXd q0, qd0, efforts;  // q0 assembled already; efforts constant (nu)
  double from = 0, to = 1;
  ForwardDynamicsOptions options;
  std::string csv;  // "" = none
};
void simulate(const Model& m, const SimulateRequest& r);
// A CSV with t and a column per actuated coordinate (named as in the model).
void singular_along_trajectory(const Model& m, const std::string& csv, double step, double smoothing,
                               bool tool_position_only);

}  // namespace hybridyn::cli
