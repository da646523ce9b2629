// The singular loci of the 3PRS platform over its orientations (alpha, beta)
// at a fixed height: along rays from the home orientation, the first forward
// (type II, det J_p changes sign) and the first inverse (type I) point, each
// located by bisection. On the MODEL.md branch of the strokes (the smaller
// root of each leg quadratic) a type I point is where the two roots meet and
// the leg stops reaching: the rod turns perpendicular to its rail, and the
// orientations beyond it are out of reach. So the inverse point of a ray is
// the edge of the reachable set, bisected on reachability.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hybridyn/grid_continuation.hpp"
#include "hybridyn/prs3/hybrid_structure.hpp"

namespace hybridyn {

struct LocusPoint {
  double direction_deg = 0;  // 0: +alpha, 90: +beta
  double distance_deg = 0;   // along the ray: alpha = d cos(direction), beta = d sin(direction)
  double alpha_deg = 0, beta_deg = 0;
  std::string type;          // "forward" (type II) or "inverse" (type I; "reach" where the edge of the
                             // reachable set is not a type I point)
  double forward_ratio = 0, inverse_ratio = 0;  // sigma_min/sigma_max of J_p, J_a there
};

struct SingularLocusOptions {
  double range_deg = 70;        // rays from 0 to this distance
  double step_deg = 0.5;        // walk before bisection
  double tolerance_deg = 1e-6;  // bisection bracket
  int rays = 72;                // every 360/rays deg
};

// Buffers of platform_orientation_pose beyond the solve's.
struct OrientationPoseWorkspace {
  explicit OrientationPoseWorkspace(const Model& m);
  PrescribedPoseWorkspace solve;
  RowMatrix P0, P1;
  Eigen::VectorXd qa;
};
// Puts the strokes of q on the MODEL.md branch (each leg quadratic's smaller
// root) in place; false where a leg cannot reach. Allocates nothing.
bool strokes_on_branch(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q,
                       OrientationPoseWorkspace& ws);

// The platform pose at alpha, beta (rad) with gamma, q_x, q_y and the strokes
// solved from the constraints, the other coordinates as in q (the seed).
// Returns false where out of reach. Allocates nothing.
bool platform_orientation_pose(const Model& m, const PrescribedPose& p, const HybridStructure& s, double alpha,
                               double beta, Eigen::Ref<Eigen::VectorXd> q, OrientationPoseWorkspace& ws);

// What a map at height start[q_z] prescribes: alpha, beta, q_z.
PrescribedPose platform_orientation_problem(const Model& m, const HybridStructure& s);

// The first forward and the first inverse point along one ray (either may be
// missing within the range). start: the assembled home pose at the height.
std::vector<LocusPoint> ray_singularities(const Model& m, const HybridStructure& s,
                                          const Eigen::Ref<const Eigen::VectorXd>& start, double direction_deg,
                                          const SingularLocusOptions& options = {});

// Every ray, spread over the pool; sorted by type (forward first), then direction.
std::vector<LocusPoint> singular_locus(const Model& m, const HybridStructure& s,
                                       const Eigen::Ref<const Eigen::VectorXd>& start, WorkerPool& pool,
                                       const SingularLocusOptions& options = {});

}  // namespace hybridyn
