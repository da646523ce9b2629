#include "hybridyn/singularity_analysis.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "hybridyn/assembly.hpp"
#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

namespace {
constexpr int kMaxHalvings = 200;  // far beyond a double's bits: t stops changing first
}  // namespace

BlockConditioning block_conditioning(const Eigen::MatrixXd& A) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  return block_conditioning(A, svd);
}

SingularityMeasures singularity_measures(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const CoordinateRoles roles = coordinate_roles(m);
  const RowMatrix J = constraint_jacobian(m, q);
  const Eigen::MatrixXd Jp = select_columns(J, roles.loop_passive), Ja = select_columns(J, roles.loop_actuated);
  SingularityMeasures r;
  r.forward = block_conditioning(Jp);
  r.inverse = block_conditioning(Ja);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.forward_determinant = Jp.rows() == Jp.cols() ? (Jp.size() ? Jp.determinant() : 1.0) : nan;
  r.inverse_determinant = Ja.rows() == Ja.cols() ? (Ja.size() ? Ja.determinant() : 1.0) : nan;
  return r;
}

PathSingularities locate_path_singularities(const Model& m, const std::function<Eigen::VectorXd(double)>& path,
                                            double t0, double t1, double dt, double ttol) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("locate_path_singularities: the step must be > 0");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 >= t0))
    throw std::invalid_argument("locate_path_singularities: expected finite t0 <= t1");
  if (!(ttol > 0)) throw std::invalid_argument("locate_path_singularities: the t tolerance must be > 0");
  // A count that does not fit (or takes days) would end the walk before it began.
  const double step_count = std::ceil((t1 - t0) / dt - 1e-9);
  if (!(step_count <= kMaxPathSteps)) {
    std::ostringstream os;
    os << "locate_path_singularities: (t1 - t0) / dt = " << (t1 - t0) / dt << " steps, more than " << kMaxPathSteps
       << "; expected a larger step";
    throw std::invalid_argument(os.str());
  }
  PathSingularities out;
  out.reached = t0;
  auto closest = [](double ratio, double t, double& smallest, double& at) {
    if (!std::isnan(smallest) && !(ratio >= smallest)) smallest = ratio, at = t;
  };
  // The measures at path(t), or false where the path has no pose there.
  auto eval = [&](double t, Eigen::VectorXd& q, SingularityMeasures& s, std::string* why = nullptr) {
    try {
      q = path(t);
    } catch (const KinematicsError& e) {
      if (why) *why = e.what();
      return false;
    }
    s = singularity_measures(m, q);
    closest(s.forward.ratio(), t, out.smallest_forward_ratio, out.smallest_forward_t);
    closest(s.inverse.ratio(), t, out.smallest_inverse_ratio, out.smallest_inverse_t);
    return true;
  };
  // The coordinate that changed most from a to b, and by how much (angles
  // modulo 2 pi: a path that wraps at pi is continuous).
  const bool* angle = m.generated().coordinate_is_angle;
  auto largest_change = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    std::pair<int, double> r{-1, 0.0};
    for (int i = 0; i < a.size(); ++i) {
      const double d = angle[i] ? std::fabs(std::remainder(b[i] - a[i], 2 * M_PI)) : std::fabs(b[i] - a[i]);
      if (r.first < 0 || d > r.second) r = {i, d};
    }
    return r;
  };
  auto determinant = [](const SingularityMeasures& s, int c) {
    return c == 0 ? s.forward_determinant : s.inverse_determinant;
  };
  Eigen::VectorXd qa, qb, qm;
  SingularityMeasures sa, sb, sm;
  if (!eval(t0, qa, sa, &out.stopped)) {
    out.reached = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const int steps = static_cast<int>(step_count);
  double ta = t0;
  for (int i = 1; i <= steps; ++i) {
    const double tb = std::min(t1, t0 + i * dt);
    if (!eval(tb, qb, sb, &out.stopped)) break;
    for (int c = 0; c < 2; ++c) {
      if (!(determinant(sa, c) * determinant(sb, c) < 0)) continue;  // NaN (not square) never changes sign
      // lo is always a t with a pose: where a midpoint has none (the path
      // leaves the workspace within the step), the point is reported at lo.
      // change[k]: the pose's change across the bracket after k halvings.
      double lo = ta, hi = tb, flo = determinant(sa, c);
      Eigen::VectorXd qlo = qa, qhi = qb;
      SingularityMeasures slo = sa;
      std::array<double, kMaxHalvings + 1> change{};
      change[0] = largest_change(qlo, qhi).second;
      int halvings = 0;
      while ((hi - lo > ttol || halvings < kContinuityHalvings) && halvings < kMaxHalvings) {
        const double mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) break;  // the bracket is one ulp wide
        if (!eval(mid, qm, sm)) break;
        if (flo * determinant(sm, c) <= 0) {
          hi = mid, qhi = qm;
        } else {
          lo = mid, flo = determinant(sm, c);
          qlo = qm, slo = sm;
        }
        change[++halvings] = largest_change(qlo, qhi).second;
      }
      const char* kind = c == 0 ? "forward (type II)" : "inverse (type I)";
      // The determinant is continuous along a continuous path: a sign change
      // across a change of pose that does not shrink is a jump of the path
      // (with or without a hole: Newton from a fixed seed fails at the edge
      // of its basin). Fewer than 10 halvings before a hole tell nothing.
      const int back = std::min(halvings, 10);
      const double scale = 1 + std::max(qlo.cwiseAbs().maxCoeff(), qhi.cwiseAbs().maxCoeff());
      if (back >= 10 && change[halvings] > 0.5 * change[halvings - back] && change[halvings] > 1e-7 * scale) {
        PathDiscontinuity d;
        d.t_low = lo, d.t_high = hi;
        d.q_low = qlo, d.q_high = qhi;
        d.kind = kind;
        std::tie(d.coordinate, d.jump) = largest_change(qlo, qhi);
        out.discontinuities.push_back(d);
        continue;
      }
      PathSingularity p;
      p.t_low = lo, p.t_high = hi;
      p.t = 0.5 * (lo + hi);
      if (!eval(p.t, p.q, p.measures)) p.t = lo, p.q = qlo, p.measures = slo;
      p.kind = kind;
      out.points.push_back(p);
    }
    ta = tb;
    qa = qb;
    sa = sb;
    out.reached = tb;
  }
  return out;
}

}  // namespace hybridyn
