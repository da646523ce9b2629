#include "hybridyn/prs3/singularity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

namespace {

double wrap_deg(double rad) {
  double d = std::remainder(rad * 180 / M_PI, 360.0);
  return d;
}

// Quantities whose sign change marks a singular point: det J_p, then for each
// leg the derivative of its rod-length constraint along its own stroke.
std::vector<double> indicators(const Model& m, const HybridStructure& s, const Eigen::VectorXd& q) {
  RowMatrix J = constraint_jacobian(m, q);
  std::vector<double> v = {select_columns(J, s.loop_passive).determinant()};
  for (const Leg& leg : s.legs) v.push_back(J(leg.length_constraint, leg.stroke));
  return v;
}

}  // namespace

std::string SingularityReport::describe() const {
  std::ostringstream os;
  os.precision(4);
  os << "forward block J_p: sigma_min " << forward.sigma_min << ", condition " << forward.condition
     << "; inverse block J_a: sigma_min " << inverse.sigma_min << ", condition " << inverse.condition
     << "; nearest paper type on leg " << nearest_leg + 1 << ": ||theta_k6| - 90| = " << theta6_margin_deg
     << " deg, |theta_k7| = " << theta7_margin_deg << " deg";
  if (!paper_types.empty()) {
    os << "; paper type";
    for (int t : paper_types) os << " " << t;
  }
  return os.str();
}

SingularityReport analyze_singularity(const Model& m, const HybridStructure& s,
                                      const Eigen::Ref<const Eigen::VectorXd>& q, double tol) {
  SingularityReport r;
  RowMatrix J = constraint_jacobian(m, q);
  Eigen::MatrixXd Jp = select_columns(J, s.loop_passive), Ja = select_columns(J, s.loop_actuated);
  r.forward = block_conditioning(Jp);
  r.inverse = block_conditioning(Ja);
  r.forward_determinant = Jp.determinant();
  Eigen::VectorXd th = derived(m, q);
  r.theta6_margin_deg = r.theta7_margin_deg = std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < s.legs.size(); ++k) {
    const std::string ks = std::to_string(k + 1);
    const double m6 = std::fabs(std::fabs(wrap_deg(th[m.derived_index("theta" + ks + "6")])) - 90.0);
    const double m7 = std::fabs(wrap_deg(th[m.derived_index("theta" + ks + "7")]));
    r.theta6_margin_deg = std::min(r.theta6_margin_deg, m6);
    r.theta7_margin_deg = std::min(r.theta7_margin_deg, m7);
    if (std::min(m6, m7) < best) {
      best = std::min(m6, m7);
      r.nearest_leg = static_cast<int>(k);
    }
  }
  const bool t1 = r.theta6_margin_deg < tol, t2 = r.theta7_margin_deg < tol;
  if (t1) r.paper_types.push_back(1);
  if (t2) r.paper_types.push_back(2);
  if (t1 && t2) r.paper_types.push_back(3);
  RowMatrix F = frames(m, q);
  if (F(s.platform_frame, 8) <= 0) r.paper_types.push_back(4);  // w_z <= 0: the platform turned over
  return r;
}

std::vector<SingularPoint> locate_singularities(const Model& m, const HybridStructure& s,
                                                const std::function<Eigen::VectorXd(double)>& path, double t0,
                                                double t1, double dt, double ttol) {
  const int count = 1 + static_cast<int>(s.legs.size());
  auto values = [&](double, const Eigen::VectorXd& q, double* v) {
    const std::vector<double> x = indicators(m, s, q);
    std::copy(x.begin(), x.end(), v);
  };
  // The general walk; its discontinuities (another assembly mode, far from
  // singular) are no singular points.
  const PathWalk w = walk_sign_changes(m, path, count, values, t0, t1, dt, ttol, "locate_singularities");
  std::vector<SingularPoint> out;
  for (const SignChange& c : w.changes) {
    if (is_path_discontinuity(m, c, c.indicator == 0)) continue;  // each leg's indicator is a column of J_a
    SingularPoint p;
    p.t = c.t;
    p.q = c.q;
    p.report = analyze_singularity(m, s, p.q);
    p.kind = c.indicator == 0 ? "forward (type II): det J_p changes sign"
                              : "inverse (type I): leg " + std::to_string(c.indicator) +
                                    "'s rod turns perpendicular to its rail";
    std::ostringstream how;
    how << "sign change between samples t = " << c.step_low << " and " << c.step_high << ", bisected to |dt| < "
        << (c.t_high - c.t_low);
    p.how = how.str();
    out.push_back(p);
  }
  return out;
}

}  // namespace hybridyn
