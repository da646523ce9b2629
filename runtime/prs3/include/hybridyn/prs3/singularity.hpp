// Singularity analysis: the Jacobian view (forward / type II where the block of
// J for the passive loop coordinates J_p loses rank; inverse / type I where the
// block for the loop actuators J_a does) and the paper's four types (§6):
// 1 theta_k6 = 90 deg (rod perpendicular to its rail), 2 theta_k7 = 0 (rod in
// line with the platform radius), 3 both, 4 the platform turned over.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "hybridyn/prs3/hybrid_structure.hpp"
#include "hybridyn/singularity_analysis.hpp"  // BlockConditioning

namespace hybridyn {


struct SingularityReport {
  BlockConditioning forward;   // J_p, nc x (passive loop coordinates)
  BlockConditioning inverse;   // J_a, nc x (loop actuators)
  double forward_determinant = 0;  // det J_p (square), changes sign through a type II point
  std::vector<int> paper_types;    // paper types met within the angle tolerance
  int nearest_leg = -1;            // the leg whose angles are nearest a paper type
  double theta6_margin_deg = 0;    // min_k | |theta_k6| - 90 | (deg)
  double theta7_margin_deg = 0;    // min_k |theta_k7| (deg)
  std::string describe() const;
};

SingularityReport analyze_singularity(const Model& m, const HybridStructure& s,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, double angle_tolerance_deg = 0.5);

struct SingularPoint {
  double t = 0;             // where on the path
  Eigen::VectorXd q;        // the pose there
  SingularityReport report;
  std::string kind;         // "forward (type II)" or "inverse (type I)"
  std::string how;          // how it was found
};

// Walks a path q(t) from t0 to t1 in steps dt, and locates each point where
// det J_p (forward) or a column of J_a (inverse: the stroke's own constraint
// derivative dGamma_k/dd_k) changes sign, by bisection to |dt| < t_tolerance:
// the general walk_sign_changes (singularity_analysis.hpp) with these
// indicators; a sign change across a jump of the path far from singular
// (is_path_discontinuity) is no point, and a point whose bracket's middle
// has no pose is reported at its bracket's low end. The path may end early
// (path throws KinematicsError): the walk stops there.
std::vector<SingularPoint> locate_singularities(const Model& m, const HybridStructure& s,
                                                const std::function<Eigen::VectorXd(double)>& path, double t0,
                                                double t1, double dt, double t_tolerance = 1e-10);

}  // namespace hybridyn
