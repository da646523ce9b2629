#include "hybridyn/singularity_analysis.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "hybridyn/assembly.hpp"
#include "hybridyn/generated_terms.hpp"

namespace hybridyn {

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

std::vector<PathSingularity> locate_path_singularities(const Model& m,
                                                       const std::function<Eigen::VectorXd(double)>& path, double t0,
                                                       double t1, double dt, double ttol) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("locate_path_singularities: the step must be > 0");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 >= t0))
    throw std::invalid_argument("locate_path_singularities: expected finite t0 <= t1");
  std::vector<PathSingularity> out;
  auto eval = [&](double t, Eigen::VectorXd& q, double v[2]) {
    try {
      q = path(t);
      const SingularityMeasures s = singularity_measures(m, q);
      v[0] = s.forward_determinant;
      v[1] = s.inverse_determinant;
      return true;
    } catch (const KinematicsError&) {
      return false;
    }
  };
  Eigen::VectorXd qa, qb, qm;
  double va[2], vb[2], vm[2];
  if (!eval(t0, qa, va)) return out;
  const int steps = static_cast<int>(std::ceil((t1 - t0) / dt - 1e-9));
  double ta = t0;
  for (int i = 1; i <= steps; ++i) {
    const double tb = std::min(t1, t0 + i * dt);
    if (!eval(tb, qb, vb)) break;
    for (int c = 0; c < 2; ++c) {
      if (!(va[c] * vb[c] < 0)) continue;  // NaN (not square) never changes sign
      double lo = ta, hi = tb, flo = va[c];
      for (int it = 0; hi - lo > ttol && it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (!eval(mid, qm, vm)) break;
        if (flo * vm[c] <= 0) hi = mid;
        else {
          lo = mid;
          flo = vm[c];
        }
      }
      PathSingularity p;
      p.t = 0.5 * (lo + hi);
      if (!eval(p.t, p.q, vm)) continue;
      p.kind = c == 0 ? "forward (type II)" : "inverse (type I)";
      p.measures = singularity_measures(m, p.q);
      out.push_back(p);
    }
    ta = tb;
    va[0] = vb[0];
    va[1] = vb[1];
  }
  return out;
}

}  // namespace hybridyn
