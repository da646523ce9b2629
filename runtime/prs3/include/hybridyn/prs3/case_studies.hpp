// The paper's two case studies (§8, §9) as read in shared/spec/MODEL.md: the
// platform turns at 1 deg/s about v (alpha) or u (beta) at constant height,
// with its parasitic motions, while the arm follows theta14 = the angle and
// s15 = 1 mm/s t. Exact time derivatives (the printed eq. 65 drops the
// alpha-dot^2 term of qx-ddot; this follows qx = r2/2 (cos alpha - 1)).
#pragma once

#include <Eigen/Core>
#include <string>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/prs3/hybrid_structure.hpp"
#include "hybridyn/inverse_dynamics.hpp"  // SmallMatrix

namespace hybridyn {

enum class CaseStudy { Alpha, Beta };

CaseStudy case_study_from_name(const std::string& name);  // "alpha" or "beta"
std::string case_study_name(CaseStudy c);

struct CaseSample {
  Eigen::VectorXd q, qd, qdd;  // complete (strokes from the leg quadratic and the kinematics)
  // The actuator efforts (nu, N or N m, effort order) and multipliers (nc)
  // that produce this motion, with the model's friction: filled by
  // case_sample_with_efforts only (empty from case_sample, which also works
  // where the dynamics is singular).
  Eigen::VectorXd efforts, multipliers;
};

// The prescribed coordinates at time t (s): platform pose and arm joints with
// their first and second derivatives; the strokes are left at zero.
void case_prescribed(const Model& m, const HybridStructure& s, CaseStudy c, double t, Eigen::VectorXd& q,
                     Eigen::VectorXd& qd, Eigen::VectorXd& qdd);

// The complete state at time t: strokes from the leg quadratic (smaller root),
// stroke rates and accelerations from the constraint Jacobian and its bias.
// Throws KinematicsError where a leg cannot reach or the strokes' block of J is
// singular (kappa_1 estimate above kMaxCondition, conditioning.hpp).
CaseSample case_sample(const Model& m, const HybridStructure& s, CaseStudy c, double t);

// The same with the efforts and multipliers of inverse_dynamics (the model's
// friction included). Also throws SingularConfigurationError where J_p is
// singular (a forward, type II, singularity).
CaseSample case_sample_with_efforts(const Model& m, const HybridStructure& s, CaseStudy c, double t);

// Buffers for case_sample; reused, so a call allocates nothing.
struct CaseSampleWorkspace {
  CaseSampleWorkspace(const Model& m, const HybridStructure& s);
  RowMatrix J, P0, P1;
  Eigen::VectorXd bias, qa;
  SmallMatrix A;
  SmallVector b, d, x, y, z;
  Eigen::PartialPivLU<SmallMatrix> lu;
  InverseDynamicsWorkspace dynamics;
  InverseDynamicsResult efforts;
};
// The same into out (whose vectors are resized to nq once).
void case_sample(const Model& m, const HybridStructure& s, CaseStudy c, double t, CaseSampleWorkspace& ws,
                 CaseSample& out);
void case_sample_with_efforts(const Model& m, const HybridStructure& s, CaseStudy c, double t,
                              CaseSampleWorkspace& ws, CaseSample& out);

constexpr double kCaseDuration = 90.0;   // s
constexpr double kCaseRate = M_PI / 180; // rad/s (1 deg/s)
constexpr double kCaseHeight = 0.5256;   // m, q_z in both case studies

}  // namespace hybridyn
