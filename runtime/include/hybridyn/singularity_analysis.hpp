// Singularity analysis of any model from the blocks of the constraint
// Jacobian (Gosselin and Angeles): the forward (type II) condition where the
// block J_p of the passive loop coordinates loses rank (the actuators no
// longer determine the mechanism), the inverse (type I) condition where the
// block J_a of the actuated loop coordinates does (the mechanism loses a
// direction of motion). Reports the exact sigma_min / sigma_max of each block
// (SVD); locates singular points along a path by the sign change of det J_p
// (square) or, for J_a, of det J_a, then bisection.
// J_a's rank loss is a motion of the motors with every passive coordinate
// still. That is the inverse singularity where the passive coordinates are
// the output's (a platform's pose, legs written as distance constraints, as
// the 3PRS-RRP's rods). Where a model keeps passive joints between a motor
// and the output as coordinates, it is not, either way: a 3-RRR's leg
// stretched straight lets the motor move with the output still but the elbow
// moving, which J_a does not see; and the five-bar's J_a loses rank when its
// end point is on the line through the two motors, where the end point can
// still be moved by them.
// Where the model names its output (outputs.tool), the inverse test is the
// output's own: an inverse (type I) singularity is a pose where the
// mechanism gains a motion that leaves the tool frame still, i.e. where the
// loops' Jacobian stacked with the tool's, S = [J; J_tool], gains a null
// direction beyond those it has at generic poses (a redundant robot's
// self-motions; output_conditioning). That sees the 3-RRR's stretched leg,
// and not the five-bar's motors in line with its end point.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "generated_terms.hpp"
#include "model.hpp"

namespace hybridyn {

struct BlockConditioning {
  double sigma_min = 0, sigma_max = 0;
  double condition = 0;  // sigma_max / sigma_min (inf when singular)
  double ratio() const { return sigma_max > 0 ? sigma_min / sigma_max : 0; }
};
// sigma_min, sigma_max of A (empty: 1, 1), with the caller's SVD: a
// fixed-capacity Matrix type and an SVD sized once make it allocation-free.
template <class Matrix>
BlockConditioning block_conditioning(const Matrix& A, Eigen::JacobiSVD<Matrix>& svd) {
  BlockConditioning b;
  if (A.size() == 0) {
    b.sigma_min = b.sigma_max = b.condition = 1;
    return b;
  }
  svd.compute(A);
  const auto& s = svd.singularValues();
  b.sigma_max = s[0];
  b.sigma_min = s[s.size() - 1];
  b.condition = b.sigma_min > 0 ? b.sigma_max / b.sigma_min : std::numeric_limits<double>::infinity();
  return b;
}
BlockConditioning block_conditioning(const Eigen::MatrixXd& A);

// The output's inverse test: S = [J; J_tool], (nc + 6) x nq, with the length
// coordinates' columns in units of the model's length scale L
// (Model::length_scale(): times L) and the tool's velocity rows divided by
// L, so that m and rad weigh alike. J_tool is the tool frame's world twist
// (angular rows first; tool_kinematics.hpp), or with position_only its
// origin's velocity alone ((nc + 3) x nq: where the tool's turn is not an
// output, as a five-bar's end point on a distal link). A null vector of S
// is a motion q_dot with J q_dot = 0 and the tool frame (or its origin)
// still. S has `nullity` such directions at generic poses (0 where the tool
// fixes every coordinate's rate; a planar tool on a 3-RRR with a wrist
// leaves 1: the wrist against the platform's turn); an inverse singularity
// adds one.
struct OutputConditioning {
  bool available = false;  // the model has a tool frame (and nullity >= 0 was given)
  int nullity = 0;         // the generic null directions assumed
  int motor_rank = 0;      // the rank with which they move the motors (OutputTest)
  double sigma_1 = 0;      // the largest singular value of S
  // The (nullity + 1)-th smallest singular value of S: 0 at an inverse
  // singularity, where S's null space grows to nullity + 1 directions.
  double sigma = 0;
  // How much the enlarged null space's new direction moves the motors: the
  // (motor_rank + 1)-th largest singular value of the actuated coordinates'
  // rows of its orthonormal basis (0 to 1). Near 0, the new direction leaves
  // every motor still: a passive motion invisible at the tool, which is
  // J_p's rank loss (forward), not an inverse singularity. (A generic null
  // direction that moves no motor, as a passive joint beyond the tool, is
  // left out by motor_rank.)
  double motor_share = 0;
  // NaN where S is not finite (a model that is not defined there).
  double ratio() const { return sigma_1 > 0 ? sigma / sigma_1 : std::isnan(sigma_1) ? sigma_1 : 0; }
};
struct OutputTest {
  int nullity = -1;            // S's generic null directions (output_generic_rank); -1: no output test
  bool position_only = false;  // the tool origin's velocity only (above)
  int motor_rank = -1;         // the rank with which they move the motors; -1: nullity (each moves a motor)
};
// S at q (above); throws std::invalid_argument for a model without a tool.
Eigen::MatrixXd output_jacobian(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, bool position_only = false);
// The same from J (nc x nq) and the frame Jacobians (frame_jacobians, 6
// njacobians x nq) at one pose, into S ((nc + 6, or 3 with position_only)
// x nq): allocates nothing. Throws std::invalid_argument for other sizes.
void output_jacobian(const Model& m, const RowMatrix& J, const RowMatrix& frames, bool position_only,
                     Eigen::Ref<Eigen::MatrixXd> S);
// sigma / sigma_1 from S's singular values (in decreasing order, as an SVD
// gives them; fewer than nq for a wide S, whose others are 0): its
// (nullity + 1)-th smallest of nq over the largest; 0 where S is 0, NaN
// where the values are.
double output_ratio(const Eigen::Ref<const Eigen::VectorXd>& singular_values, int nq, int nullity);
// S's measures at q assuming test.nullity generic null directions (not
// available, all 0, for a model without a tool or nullity < 0).
OutputConditioning output_conditioning(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const OutputTest& test);
// S's null directions at generic poses: the fewest (singular values below
// kOutputRankTolerance of the largest) at q and at poses assembled from q's
// actuated values moved by up to 0.05 rad or 0.05 L (4 patterns; one that
// does not assemble is skipped): q itself may be singular (the 3PRS-RRP's
// home pose is, with the tool's axis along the platform's normal). -1 for a
// model without a tool.
// motor_rank: the rank of the motors' rows of those directions' basis
// (singular values of at least kOutputMotorShare), at the same pose: less
// than nullity where a generic null direction moves no motor (a passive
// joint beyond the tool). nullity -1 for a model without a tool.
constexpr double kOutputRankTolerance = 1e-10;
constexpr double kOutputMotorShare = 1e-3;
struct OutputGenericRank {
  int nullity = -1, motor_rank = 0;
};
OutputGenericRank output_generic_rank(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                      bool position_only = false);
int output_generic_nullity(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, bool position_only = false);

struct SingularityMeasures {
  BlockConditioning forward;       // J_p: nc x (passive loop coordinates)
  BlockConditioning inverse;       // J_a: nc x (actuated loop coordinates)
  double forward_determinant = 0;  // det J_p when square (NaN otherwise)
  double inverse_determinant = 0;  // det J_a when square (NaN otherwise)
  OutputConditioning output;       // S = [J; J_tool] (available only with a tool and output.nullity >= 0)
};
// output: the output's test (nullity -1, the default: J_p and J_a alone).
SingularityMeasures singularity_measures(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const OutputTest& output = {});

struct PathSingularity {
  double t = 0;
  // The bracket that holds the determinant's sign change, t in it: narrower
  // than t_tolerance (or a few ulps of t), unless the path had no pose at a
  // midpoint of the bisection (gap; it leaves the workspace inside the step);
  // t is then t_low.
  double t_low = 0, t_high = 0;
  Eigen::VectorXd q;
  std::string kind;  // "forward (type II)" or "inverse (type I)"
  SingularityMeasures measures;  // with the output's where the inverse test is the output's
  // 0, or where the path hops across the bracket between branches that are
  // close near a singular pose (its block's sigma_min/sigma_max below
  // kJumpClearRatio at an end): the largest coordinate change (m or rad).
  double jump = 0;
  // Only bracketed: the bisection ended where the path has no pose inside
  // the bracket (wider than t_tolerance then; a bracket a few ulps of t wide,
  // at large t, is as located as t allows, and no gap).
  bool gap = false;
  // With a gap: the block's smaller sigma_min/sigma_max at the bracket's two
  // ends; kJumpClearRatio or more says the sign change may as well be a jump
  // of the pose across the gap. 0 otherwise.
  double clearance = 0;
  // The path's last pose: it has none at t_high (the walk stopped there),
  // and J_p at t = t_low is within kEndRatioBelow of singular, and ten times
  // nearer than at the walk's step before (the ratio fell towards the end, as
  // at a fold, rather than the assembly failing for another reason). No sign change
  // is needed: the path leaves the workspace at its edge (a fold), or the
  // assembly cannot follow it through a branch point (a biglide's legs in
  // line). Always forward (type II); t = t_low.
  bool end = false;
};

// A sign change of a determinant across which the path jumps, far from
// singular on both sides: the pose changes by as much however narrow the
// bracket (another assembly or working mode, as a path assembled from a
// fixed seed gives where the seed's basin changes, or one seeded from the
// previous pose over too long a step), and the block's sigma_min/sigma_max
// is kJumpClearRatio or more at both ends. No singular point is claimed.
struct PathDiscontinuity {
  double t_low = 0, t_high = 0;        // the bracket (wider than t_tolerance where the path has a hole there)
  double step_low = 0, step_high = 0;  // the walk's samples it lay between
  Eigen::VectorXd q_low, q_high;       // the poses at its ends
  std::string kind;               // whose determinant changed sign, as PathSingularity::kind
  int coordinate = -1;            // the coordinate that changed most (angles modulo 2 pi)
  double jump = 0;                // by how much (m or rad)
};

// What a walk along a path found: the singular points, how far it went, and
// how near it came to a singularity where it crossed none (a path that folds
// back at one, say).
struct PathSingularities {
  std::vector<PathSingularity> points;
  std::vector<PathDiscontinuity> discontinuities;  // sign changes across a jump of the path
  double reached = 0;   // the last step with a pose: t1 when the walk went the whole way, NaN: none at t0
  std::string stopped;  // "" or why it stopped before t1: the path's KinematicsError message
  // The smallest sigma_min/sigma_max of J_p (forward) and of J_a (inverse) at
  // the poses the walk, its bisections and its searches of minima visited, and the t of each (NaN
  // where none was visited). A NaN ratio, once met, is kept: it is the news.
  // A ratio is blind to scale: a block that shrinks as a whole keeps ratio 1
  // (the delta's J_a at its legs' stretched pose is 2e-11 I); the sign change
  // of its determinant still locates that point.
  double smallest_forward_ratio = std::numeric_limits<double>::infinity();
  double smallest_forward_t = std::numeric_limits<double>::quiet_NaN();
  double smallest_inverse_ratio = std::numeric_limits<double>::infinity();
  double smallest_inverse_t = std::numeric_limits<double>::quiet_NaN();
  // The inverse test used: the output's (the model has a tool frame and S
  // had more than its generic null directions' rank somewhere on the walk:
  // largest_output_ratio >= kOutputRankTolerance), or J_a's. output_nullity:
  // S's generic null directions (-1 without a tool).
  bool inverse_from_output = false;
  int output_nullity = -1;
  int output_motor_rank = -1;  // the rank with which those directions move the motors
  // Where S is singular (below kOutputRankTolerance) at two or more of the
  // walk's samples in a row: from the first such sample to the last. The
  // tool stands still while the mechanism moves all along (the 3PRS-RRP
  // with its sliders level); no point is claimed inside.
  struct Stretch {
    double t_from = 0, t_to = 0;
    int samples = 0;
  };
  std::vector<Stretch> output_singular_stretches;
  double smallest_output_ratio = std::numeric_limits<double>::infinity();
  double smallest_output_t = std::numeric_limits<double>::quiet_NaN();
  double largest_output_ratio = 0;
};

// The threshold of sigma_min/sigma_max at the ends of a jump below which it
// is taken as a hop between branches near a singular pose (a point), not a
// discontinuity.
constexpr double kJumpClearRatio = 1e-2;

// The walk under both searches (this one and a robot's own indicators, as
// the 3PRS-RRP's per-leg one): path(t) from t0 to t1 in steps dt, and each
// sign change of an indicator bisected to a bracket narrower than t_tolerance
// (and at least kContinuityHalvings times). indicators(t, q, values) writes
// the count values at the pose q = path(t); it is called at every pose the
// walk visits, so a caller may record more there. Where the midpoint has no
// pose a quarter point splits the bracket; where neither has, the bisection
// ends with a wider bracket. A sign change across which the pose's change did
// not shrink with the bracket (more than half of what it was across a bracket
// 256 times wider, and above 1e-7 (1 + |q|); angles modulo 2 pi) is a jump of
// the path: the indicator is continuous along a continuous path; a bracket
// that did not shrink 256 times tells nothing (jump false). The walk stops
// where path throws KinematicsError.
// refine_below[c] (optional, one per indicator; 0 or less: not searched): a
// minimum of indicator c at a sample of the walk, below that value, below the
// sample before by more than 1e-9 of its value and not above the one after,
// is searched (golden section, down to t_tolerance) between those two
// samples, after the step's bisections; the poses it visits go to indicators
// as any other, and path(tb) is asked again after it, so that a path that
// seeds each pose from its last one goes on from the walk's latest pose. The
// walk then asks path for t up to two steps behind its latest t. The first
// and the last sample (t1, or where the walk stops) are not searched.
// Refuses (std::invalid_argument, the message starting with who) a step that
// is not > 0, more than kMaxPathSteps steps, a t tolerance not > 0, and a
// pose of the path that is not nq finite values or leaves the constraints
// by more than kPathPoseTolerance (max |Gamma|, absolute).
constexpr double kPathPoseTolerance = 1e-9;
struct SignChange {
  int indicator = 0;                   // which of the indicators changed sign
  double step_low = 0, step_high = 0;  // the walk's samples it lay between
  double t_low = 0, t_high = 0;        // the bisected bracket
  Eigen::VectorXd q_low, q_high;       // the poses at its ends
  double t = 0;                        // its middle (t_low where the path has no pose there)
  Eigen::VectorXd q;                   // the pose at t, evaluated right after the bisection
  double change = 0;                   // the largest coordinate change across the bracket
  bool jump = false;                   // the path jumps across the bracket
  bool gap = false;                    // the bisection ended where the path has no pose inside the bracket
};
struct PathWalk {
  std::vector<SignChange> changes;  // in the order of the walk, then of the indicators
  double reached = 0;               // as PathSingularities::reached
  std::string stopped;              // as PathSingularities::stopped
  // Where the walk stopped after t0: the last t with a pose and the first
  // without, bisected to t_tolerance (or as far as t's resolution allows),
  // and the pose at end_low, and at the step before the bisection
  // (end_step_q). NaN (q empty) otherwise.
  double end_low = std::numeric_limits<double>::quiet_NaN(), end_high = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd end_q, end_step_q;
  // Each searched minimum of a refined indicator (refine_below): the
  // smallest value the search met, its t and pose, and the search's last
  // bracket [t_low, t_high].
  struct Minimum {
    int indicator = 0;
    double t = 0, t_low = 0, t_high = 0, value = 0;
    double before = 0, after = 0;  // the indicator at the walk's samples on either side
    Eigen::VectorXd q;
  };
  std::vector<Minimum> minima;
};
using PathIndicators = std::function<void(double t, const Eigen::VectorXd& q, double* values)>;
PathWalk walk_sign_changes(const Model& m, const std::function<Eigen::VectorXd(double)>& path, int count,
                           const PathIndicators& indicators, double t0, double t1, double dt, double t_tolerance,
                           const std::string& who, const std::vector<double>& refine_below = {});
// A jump of the path (c.jump) with the block (forward: J_p; inverse: J_a)
// at sigma_min/sigma_max kJumpClearRatio or more at both ends: a
// discontinuity. A jump next to a singular pose, where two branches are
// close and a path hops between them, is a singular point.
bool is_path_discontinuity(const Model& m, const SignChange& c, bool forward);

// Walks path(t) from t0 to t1 in steps dt and bisects each sign change of
// det J_p and det J_a (walk_sign_changes). A minimum of sigma_min/sigma_max
// of J_p or J_a at a sample below kRefineRatioBelow is searched between its
// neighbouring samples (the ratio falls linearly towards a fold: 0.027 at a
// sample 0.1 s from the four-bar's), so that the smallest ratios are those of the poses
// nearest singular, not of the nearest samples: a path that reaches a
// singularity and folds back there (det keeps its sign) comes within the
// search's resolution of it. A sign change is a singular point
// unless it is a discontinuity (is_path_discontinuity: the pose jumps across
// it, far from singular on both sides); a point across a jump between close
// branches says so in jump, one only bracketed (a gap in the path) its
// clearance. The walk stops where path throws KinematicsError (the path left
// the workspace), and says so in the result; where J_p is within
// kEndRatioBelow of singular at the last pose (bisected between the last
// step with a pose and the first without), that pose is a singular point
// too (PathSingularity::end). Refuses (std::invalid_argument)
// what walk_sign_changes refuses, a path pose off the constraints included.
// With a tool frame the inverse test is the output's (above): S's generic
// null directions are counted at path(t0) (output_generic_rank), the
// ratio sigma/sigma_1 of output_conditioning is searched for its minima as
// J_p's is, and a minimum below kOutputSingularRatio whose null space moves
// a motor (motor_share at least kOutputMotorShare) is an inverse point (at a
// crossing the ratio falls linearly to 0, and the search narrows it to the t
// tolerance: no more than a crossing leaves there, 4 max(ratio at the
// samples on either side) times the search's last bracket over dt, plus
// kOutputRoundingLevel, which a pass within 3e-7 of singular is not; where the path only touches the
// singularity, the ratio is at rounding level over about sqrt(1e-16) of t
// round it, and the point is located only that closely); det J_a's sign
// changes are then not inverse points. Two or more samples in a row at
// which S is singular are a stretch (output_singular_stretches). Where S
// has no more rank than its generic null directions leave anywhere on the
// walk (largest_output_ratio below kOutputRankTolerance), the inverse test
// stays J_a's.
constexpr double kOutputSingularRatio = 1e-6;
constexpr double kOutputRoundingLevel = 1e-14;
constexpr double kRefineRatioBelow = 0.5;
constexpr double kEndRatioBelow = 1e-3;
constexpr double kMaxPathSteps = 1e7;
constexpr int kContinuityHalvings = 12;
constexpr double kPathTimeTolerance = 1e-10;  // the default t_tolerance
// tool_position_only: the output's test on the tool origin's velocity alone (OutputTest).
PathSingularities locate_path_singularities(const Model& m, const std::function<Eigen::VectorXd(double)>& path,
                                            double t0, double t1, double dt, double t_tolerance = kPathTimeTolerance,
                                            bool tool_position_only = false);

}  // namespace hybridyn
