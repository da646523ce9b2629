#include "hybridyn/prs3/singular_locus.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hybridyn/prs3/inverse_kinematics.hpp"
#include "hybridyn/prs3/singularity.hpp"

namespace hybridyn {

namespace {
constexpr double kRad = M_PI / 180;
}

OrientationPoseWorkspace::OrientationPoseWorkspace(const Model& m)
    : solve(m), P0(m.generated().npoints, 3), P1(m.generated().npoints, 3), qa(m.nq()) {}

bool strokes_on_branch(const Model& m, const HybridStructure& s, Eigen::Ref<Eigen::VectorXd> q,
                       OrientationPoseWorkspace& ws) {
  return strokes_within_reach(m, s, q, ws.P0, ws.P1, ws.qa) < 0;
}

PrescribedPose platform_orientation_problem(const Model& m, const HybridStructure& s) {
  return prescribed_pose(m, {s.alpha, s.beta, s.qz});
}

bool platform_orientation_pose(const Model& m, const PrescribedPose& p, const HybridStructure& s, double alpha,
                               double beta, Eigen::Ref<Eigen::VectorXd> q, OrientationPoseWorkspace& ws) {
  q[s.alpha] = alpha;
  q[s.beta] = beta;
  return solve_prescribed_pose(m, p, q, ws.solve) && strokes_on_branch(m, s, q, ws);
}

std::vector<LocusPoint> ray_singularities(const Model& m, const HybridStructure& s,
                                          const Eigen::Ref<const Eigen::VectorXd>& start, double direction_deg,
                                          const SingularLocusOptions& o) {
  if (!(o.step_deg > 0) || !(o.range_deg > 0) || !(o.tolerance_deg > 0))
    throw std::invalid_argument("ray_singularities: expected a positive step, range and tolerance");
  const PrescribedPose p = platform_orientation_problem(m, s);
  OrientationPoseWorkspace ws(m);
  const double c = std::cos(direction_deg * kRad), sn = std::sin(direction_deg * kRad);
  Eigen::VectorXd seed = start;
  // The pose at distance t (deg) along the ray, continued from the last one solved.
  auto solve = [&](double t, Eigen::VectorXd& q) {
    q = seed;
    if (!platform_orientation_pose(m, p, s, t * c * kRad, t * sn * kRad, q, ws)) return false;
    seed = q;
    return true;
  };
  auto path = [&](double t) {
    Eigen::VectorXd q;
    if (!solve(t, q)) throw KinematicsError("out of reach");
    return q;
  };
  auto point = [&](double t, const Eigen::VectorXd& q, const std::string& type) {
    LocusPoint lp;
    lp.direction_deg = direction_deg;
    lp.distance_deg = t;
    lp.alpha_deg = t * c;
    lp.beta_deg = t * sn;
    lp.type = type;
    const SingularityMeasures sm = singularity_measures(m, q);
    lp.forward_ratio = sm.forward.ratio();
    lp.inverse_ratio = sm.inverse.ratio();
    return lp;
  };
  std::vector<LocusPoint> out;
  // Forward: the existing sign-change walk and bisection (that of the case studies).
  const std::vector<SingularPoint> found = locate_singularities(m, s, path, 0.0, o.range_deg, o.step_deg, o.tolerance_deg);
  double first_inverse = INFINITY;
  Eigen::VectorXd q_inverse;
  bool have_forward = false;
  for (const SingularPoint& sp : found) {
    if (sp.kind.rfind("forward", 0) == 0 && !have_forward) {
      out.push_back(point(sp.t, sp.q, "forward"));
      have_forward = true;
    } else if (sp.kind.rfind("inverse", 0) == 0 && sp.t < first_inverse) {
      first_inverse = sp.t;
      q_inverse = sp.q;
    }
  }
  // Inverse: the edge of the reachable set, walked and bisected on reachability.
  seed = start;
  Eigen::VectorXd q, q_lo;
  double lo = 0, hi = NAN;
  if (!solve(0, q_lo)) return out;
  const int steps = static_cast<int>(std::ceil(o.range_deg / o.step_deg - 1e-9));
  for (int i = 1; i <= steps && std::isnan(hi); ++i) {
    const double t = std::min(o.range_deg, i * o.step_deg);
    if (solve(t, q)) {
      lo = t;
      q_lo = q;
    } else {
      hi = t;
    }
  }
  if (!std::isnan(hi) && lo < first_inverse) {
    while (hi - lo > o.tolerance_deg) {
      const double mid = 0.5 * (lo + hi);
      seed = q_lo;
      if (solve(mid, q)) {
        lo = mid;
        q_lo = q;
      } else {
        hi = mid;
      }
    }
    LocusPoint lp = point(lo, q_lo, "inverse");
    // A type I point: a rod (nearly) perpendicular to its rail, J_a losing rank.
    if (!(lp.inverse_ratio < 1e-3)) lp.type = "reach";
    lp.distance_deg = lo;
    out.push_back(lp);
  } else if (std::isfinite(first_inverse)) {
    out.push_back(point(first_inverse, q_inverse, "inverse"));
  }
  return out;
}

std::vector<LocusPoint> singular_locus(const Model& m, const HybridStructure& s,
                                       const Eigen::Ref<const Eigen::VectorXd>& start, WorkerPool& pool,
                                       const SingularLocusOptions& o) {
  if (o.rays < 1) throw std::invalid_argument("singular_locus: expected at least one ray");
  std::vector<std::vector<LocusPoint>> per_ray(o.rays);
  const Eigen::VectorXd home = start;
  pool.run(o.rays, [&](int, int k) { per_ray[k] = ray_singularities(m, s, home, 360.0 * k / o.rays, o); });
  std::vector<LocusPoint> out;
  for (const char* type : {"forward", "inverse", "reach"})
    for (const auto& ray : per_ray)
      for (const LocusPoint& lp : ray)
        if (lp.type == type) out.push_back(lp);
  return out;
}

}  // namespace hybridyn
