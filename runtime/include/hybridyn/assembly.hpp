// Assembly (forward kinematics) of any model: given the actuated coordinates,
// solve the constraints Gamma(q) = 0 for the passive coordinates of the closed
// loops, then the rates and accelerations that keep them closed. What plays
// which role comes from the generated descriptor (actuated coordinates, the
// coordinates the constraints depend on), not from names.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <stdexcept>
#include <string>
#include <vector>

#include "conditioning.hpp"
#include "generated_terms.hpp"
#include "model.hpp"

namespace hybridyn {

// A kinematic failure the caller can act on: no convergence, an unreachable
// pose, a singular configuration. what() says which and where.
class KinematicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The coordinates of a model by their role (indices into q).
struct CoordinateRoles {
  std::vector<int> actuated;       // in effort order
  std::vector<int> loop_passive;   // not actuated, the constraints depend on them: solved by assembly
  std::vector<int> loop_actuated;  // actuated, the constraints depend on them
  std::vector<int> free_passive;   // neither actuated nor in a loop (a passive serial joint)
};
CoordinateRoles coordinate_roles(const Model& m);

struct AssemblyOptions {
  double tolerance = 1e-13;  // on max |Gamma_i| (the constraints' units, m for lengths)
  int max_iterations = 50;
  double max_step = 0.5;     // largest change of one coordinate per iteration (damping far from a solution)
  double max_condition = kMaxCondition;  // refuse a square Newton step beyond this kappa_1 of J_p
  // What the caller calls this solve, first in error messages (a robot's
  // module may say "forward kinematics").
  const char* name = "assembly";
};

struct AssemblyResult {
  Eigen::VectorXd q;  // every coordinate; the actuated ones as given, angles in (-pi, pi]
  int iterations = 0;
  double residual = 0;  // max |Gamma_i| at q
};

// actuated: the actuated coordinates' values in effort order (nu). seed: a
// full pose (nq) whose passive coordinates start the iteration (the previous
// solution, or Model::reference_pose()). Damped Newton with the generated
// Jacobian block J_p of the loop-passive coordinates (least squares when J_p
// is not square). Throws KinematicsError when it does not converge (naming
// the residual and the actuated values) or J_p is singular there;
// std::invalid_argument for wrong sizes, non-finite values, or an actuated
// angle beyond kLargestAngle (2^30 rad).
AssemblyResult assemble(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                        const Eigen::Ref<const Eigen::VectorXd>& seed, const AssemblyOptions& options = {});

// The pose at `actuated` in the assembly mode of `start` (an assembled pose,
// such as Model::reference_pose()): the actuated values are moved from
// start's to `actuated` along a straight line (an angle the short way round,
// within pi) in steps of at most
// kFollowStep (rad, or kFollowStep times the model's length_scale() for a
// length; at most kMaxFollowSteps steps: follow_steps), each pose seeding
// the next, so that the passive coordinates stay on start's branch. One
// Newton solve from start instead can land in another mode far from it (a
// slider-crank's slider on the other side of the crank's pivot). Where the
// line meets a singularity or leaves the workspace, the pose is that one
// Newton solve's, with followed = false and why naming the step that failed.
// Throws as assemble does for wrong sizes, non-finite values, and when that
// solve fails too.
struct FollowedAssembly {
  AssemblyResult pose;
  bool followed = true;  // in start's assembly mode, step by step
  int steps = 0;         // the steps taken (1: one solve)
  std::string why;       // when not followed: the step's actuated values and assemble's message
};
constexpr double kFollowStep = 0.05;
// The largest actuated angle assemble accepts, in rad (2^30): beyond it a
// double is spaced 2.4e-7 rad or more apart.
constexpr double kLargestAngle = 1073741824.0;
constexpr int kMaxFollowSteps = 2000;
FollowedAssembly assemble_from(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
                               const Eigen::Ref<const Eigen::VectorXd>& start, const AssemblyOptions& options = {});
// The steps of assemble_from for a change `way` of the actuated values (nu,
// effort order): 1 to kMaxFollowSteps, each at most kFollowStep rad of an
// angle and kFollowStep length_scale() of a length.
int follow_steps(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& way);

// Buffers for assemble: reused, so a call allocates nothing when J_p is
// square with at most kMaxConstraints rows (every model whose motors match
// its mobility); the least-squares path allocates its factorization.
struct AssemblyWorkspace {
  explicit AssemblyWorkspace(const Model& m);
  CoordinateRoles roles;
  bool square;  // as many loop-passive coordinates as constraints
  Eigen::VectorXd G;
  RowMatrix J;
  SmallMatrix Jp;
  SmallVector dq, x, y, z;  // x, y, z: scratch of the condition estimate
  Eigen::PartialPivLU<SmallMatrix> lu;
};
// The same into out (out.q resized to nq once).
void assemble(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& actuated,
              const Eigen::Ref<const Eigen::VectorXd>& seed, AssemblyWorkspace& ws, AssemblyResult& out,
              const AssemblyOptions& options = {});

// Rates that keep the loops closed: the entries of qd that are not
// loop-passive are taken as given, the loop-passive ones solve J qd = 0.
// Where the block J_p of the loop-passive coordinates is singular (a forward,
// type II, singularity; or within 1e-10 of the largest pivot of its
// rank-revealing factorization, inverse dynamics' kMaxCondition) they are not
// determined: qd_given is kept if it
// already satisfies J qd = 0 (max |J qd| <= 1e-9 max(1, |J| |qd|), as
// motion_inconsistency), as at rest at such a pose; else KinematicsError.
// q must be assembled (max |Gamma| <= 1e-9), else KinematicsError.
Eigen::VectorXd consistent_rates(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd_given);
// Accelerations likewise from J qdd + Jdot qd = 0, with the same rule where
// J_p is singular; q assembled and qd consistent (max |J qd| within
// motion_tolerances), else KinematicsError.
Eigen::VectorXd consistent_accelerations(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                                         const Eigen::Ref<const Eigen::VectorXd>& qdd_given);

// x less whole turns of 2 pi, in [-pi, pi] to within rounding, with 2 pi to
// 3e-31 (Cody and Waite): x's residue to about an ulp of pi (4e-16 rad) up
// to 2^31 turns (x itself where |x| <= pi).
double wrap_angle(double x);
// q with every angle coordinate (unit rad) wrapped by wrap_angle.
Eigen::VectorXd wrap_angles(const Model& m, Eigen::VectorXd q);
// The same in place (no allocation).
void wrap_angles_in_place(const Model& m, Eigen::Ref<Eigen::VectorXd> q);
// Every angle coordinate of q moved by whole turns (2 pi) to the one nearest
// near's (nq values): an assembled pose, whose angles are in (-pi, pi], with
// the turns a user gave (a start at 7.2 rad stays at 7.2, not 0.917).
void keep_whole_turns(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& near, Eigen::Ref<Eigen::VectorXd> q);

// "name = value, ..." of the coordinates idx of q, for error messages.
std::string coordinate_listing(const Model& m, const std::vector<int>& idx, const Eigen::VectorXd& q);

}  // namespace hybridyn
