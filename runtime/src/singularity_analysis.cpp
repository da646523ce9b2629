#include "hybridyn/singularity_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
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
#include "hybridyn/tool_kinematics.hpp"

namespace hybridyn {

namespace {
constexpr int kMaxHalvings = 200;  // far beyond a double's bits: t stops changing first
constexpr double kContinuityShrink = 256;

// The coordinate that changed most from a to b, and by how much (angles
// modulo 2 pi: a path that wraps at pi is continuous).
std::pair<int, double> largest_coordinate_change(const Model& m, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const bool* angle = m.generated().coordinate_is_angle;
  std::pair<int, double> r{-1, 0.0};
  for (int i = 0; i < a.size(); ++i) {
    const double d = angle[i] ? std::fabs(std::remainder(b[i] - a[i], 2 * M_PI)) : std::fabs(b[i] - a[i]);
    if (r.first < 0 || d > r.second) r = {i, d};
  }
  return r;
}
}  // namespace

BlockConditioning block_conditioning(const Eigen::MatrixXd& A) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  return block_conditioning(A, svd);
}

void output_jacobian(const Model& m, const RowMatrix& J, const RowMatrix& frames, bool position_only,
                     Eigen::Ref<Eigen::MatrixXd> S) {
  need_tool(m, "output_jacobian");
  const GeneratedModel& g = m.generated();
  const int nq = m.nq(), nc = m.nc(), nt = position_only ? 3 : 6;
  if (J.rows() != nc || J.cols() != nq || frames.rows() != 6 * g.njacobians || frames.cols() != nq ||
      S.rows() != nc + nt || S.cols() != nq)
    throw std::invalid_argument("output_jacobian: expected J " + std::to_string(nc) + " x " + std::to_string(nq) +
                                ", the frame Jacobians " + std::to_string(6 * g.njacobians) + " x " +
                                std::to_string(nq) + " and S " + std::to_string(nc + nt) + " x " + std::to_string(nq));
  const double L = m.length_scale();
  if (nc) S.topRows(nc) = J;
  // Rows 6k..6k+2 angular, 6k+3..6k+5 the origin's velocity.
  S.bottomRows(nt) = frames.middleRows(6 * g.tool_jacobian + 6 - nt, nt);
  S.bottomRows(3) /= L;
  for (int j = 0; j < nq; ++j)
    if (!g.coordinate_is_angle[j]) S.col(j) *= L;
  // The loops' rows in their own units (m for a closure, 1 for an
  // alignment, m^2 for a squared distance): each to unit length, so that
  // the ratio is the same for the robot at any size.
  for (int i = 0; i < nc; ++i) {
    const double n = S.row(i).norm();
    if (n > 0 && std::isfinite(n)) S.row(i) /= n;
  }
}

Eigen::MatrixXd output_jacobian(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, bool position_only) {
  need_tool(m, "output_jacobian");
  Eigen::MatrixXd S(m.nc() + (position_only ? 3 : 6), m.nq());
  output_jacobian(m, constraint_jacobian(m, q), frame_jacobians(m, q), position_only, S);
  return S;
}

double output_ratio(const Eigen::Ref<const Eigen::VectorXd>& singular_values, int nq, int nullity) {
  const auto& s = singular_values;
  if (nullity < 0 || nullity >= nq || s.size() == 0 || !(s[0] > 0)) return s.size() && std::isnan(s[0]) ? s[0] : 0.0;
  const int i = nq - 1 - nullity;  // past the computed ones: a wide S's zeros
  return i < s.size() ? s[i] / s[0] : 0.0;
}

namespace {
// The singular values of S, nq of them: a wide S (fewer rows than nq) has
// nq - rows more zeros.
Eigen::VectorXd padded_singular_values(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, int nq) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(nq);
  s.head(svd.singularValues().size()) = svd.singularValues();
  return s;
}

// S's SVD (with V) and its nq singular values (padded_singular_values);
// false where S is not finite (Eigen's SVD leaves its values unset then).
bool output_svd(const Eigen::MatrixXd& S, int nq, Eigen::JacobiSVD<Eigen::MatrixXd>& svd, Eigen::VectorXd& s) {
  if (!S.allFinite()) return false;
  svd.compute(S, Eigen::ComputeFullV);
  s = padded_singular_values(svd, nq);
  return true;
}

// The singular values of the motors' rows of V's last k columns (an
// orthonormal basis of S's k smallest directions), largest first: how far
// those directions move the motors.
Eigen::VectorXd motor_singular_values(const Model& m, const Eigen::MatrixXd& V, int k) {
  const std::vector<int> actuated = coordinate_roles(m).actuated;
  if (actuated.empty() || k == 0) return Eigen::VectorXd();
  Eigen::MatrixXd Na(actuated.size(), k);
  for (std::size_t i = 0; i < actuated.size(); ++i) Na.row(i) = V.row(actuated[i]).tail(k);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Na).singularValues();
}

// output_conditioning with the constraint Jacobian J at q already at hand.
OutputConditioning output_conditioning(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, const RowMatrix& J,
                                       const OutputTest& test) {
  OutputConditioning r;
  const int nq = m.nq(), nullity = test.nullity;
  if (nullity < 0 || !has_tool(m) || nullity >= nq) return r;
  r.available = true;
  r.nullity = nullity;
  r.motor_rank = test.motor_rank < 0 ? nullity : test.motor_rank;
  Eigen::MatrixXd S(m.nc() + (test.position_only ? 3 : 6), nq);
  output_jacobian(m, J, frame_jacobians(m, q), test.position_only, S);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::VectorXd s;
  if (!output_svd(S, nq, svd, s)) {
    r.sigma_1 = r.sigma = r.motor_share = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.sigma_1 = s[0];
  r.sigma = s[nq - 1 - nullity];
  // The enlarged null space: V's last nullity + 1 columns. Its directions
  // move the motors with rank motor_rank + 1 where the new one moves them.
  const Eigen::VectorXd a = motor_singular_values(m, svd.matrixV(), nullity + 1);
  r.motor_share = r.motor_rank < a.size() ? a[r.motor_rank] : 0.0;
  return r;
}
}  // namespace

OutputConditioning output_conditioning(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const OutputTest& test) {
  return output_conditioning(m, q, constraint_jacobian(m, q), test);
}

OutputGenericRank output_generic_rank(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, bool position_only) {
  OutputGenericRank best;
  if (!has_tool(m)) return best;
  const GeneratedModel& g = m.generated();
  const int nq = m.nq(), nu = m.nu();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::VectorXd s;
  auto at = [&](const Eigen::VectorXd& x) {
    if (!output_svd(output_jacobian(m, x, position_only), nq, svd, s)) return;  // not defined there: the others decide
    OutputGenericRank r;
    r.nullity = 0;
    for (int i = 0; i < nq; ++i) r.nullity += !(s[i] > kOutputRankTolerance * s[0]);
    const Eigen::VectorXd a = motor_singular_values(m, svd.matrixV(), r.nullity);
    for (int i = 0; i < a.size(); ++i) r.motor_rank += a[i] >= kOutputMotorShare;
    if (best.nullity < 0 || r.nullity < best.nullity) best = r;
  };
  at(q);
  const std::vector<int> roles = coordinate_roles(m).actuated;
  Eigen::VectorXd actuated(nu);
  for (int i = 0; i < nu; ++i) actuated[i] = q[roles[i]];
  const double L = m.length_scale();
  for (int pattern = 1; pattern <= 4 && best.nullity > 0; ++pattern) {
    Eigen::VectorXd moved = actuated;
    // Fixed, unlike one another: each motor moved by its own fraction of 0.05.
    for (int i = 0; i < nu; ++i)
      moved[i] += 0.05 * std::sin(1.3 * pattern * (i + 1) + 0.7) * (g.coordinate_is_angle[roles[i]] ? 1.0 : L);
    try {
      at(assemble(m, moved, q).q);
    } catch (const KinematicsError&) {
      // out of reach or singular there: the other patterns decide
    }
  }
  return best;
}

int output_generic_nullity(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q, bool position_only) {
  return output_generic_rank(m, q, position_only).nullity;
}

SingularityMeasures singularity_measures(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const OutputTest& output) {
  const CoordinateRoles roles = coordinate_roles(m);
  const RowMatrix J = constraint_jacobian(m, q);
  const Eigen::MatrixXd Jp = select_columns(J, roles.loop_passive), Ja = select_columns(J, roles.loop_actuated);
  SingularityMeasures r;
  r.forward = block_conditioning(Jp);
  r.inverse = block_conditioning(Ja);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.forward_determinant = Jp.rows() == Jp.cols() ? (Jp.size() ? Jp.determinant() : 1.0) : nan;
  r.inverse_determinant = Ja.rows() == Ja.cols() ? (Ja.size() ? Ja.determinant() : 1.0) : nan;
  r.output = output_conditioning(m, q, J, output);
  return r;
}

PathWalk walk_sign_changes(const Model& m, const std::function<Eigen::VectorXd(double)>& path, int count,
                           const PathIndicators& indicators, double t0, double t1, double dt, double ttol,
                           const std::string& who, const std::vector<double>& refine_below) {
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument(who + ": the step must be > 0");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 >= t0))
    throw std::invalid_argument(who + ": expected finite t0 <= t1");
  if (!(ttol > 0)) throw std::invalid_argument(who + ": the t tolerance must be > 0");
  // A count that does not fit (or takes days) would end the walk before it began.
  const double step_count = std::ceil((t1 - t0) / dt - 1e-9);
  if (!(step_count <= kMaxPathSteps)) {
    std::ostringstream os;
    os << who << ": (t1 - t0) / dt = " << (t1 - t0) / dt << " steps, more than " << kMaxPathSteps
       << "; expected a larger step";
    throw std::invalid_argument(os.str());
  }
  PathWalk out;
  out.reached = t0;
  // The indicators at path(t), or false where the path has no pose there.
  auto eval = [&](double t, Eigen::VectorXd& q, double* v, std::string* why = nullptr) {
    try {
      q = path(t);
    } catch (const KinematicsError& e) {
      if (why) *why = e.what();
      return false;
    }
    if (q.size() != m.nq() || !q.allFinite()) {
      std::ostringstream os;
      os << who << ": path(" << t << ") gave " << q.size() << " values" << (q.allFinite() ? "" : ", not all finite") << "; expected nq = "
         << m.nq() << " finite values";
      throw std::invalid_argument(os.str());
    }
    // A pose off the constraints has no meaning for J_p and J_a there.
    const double gap = m.nc() ? constraints(m, q).cwiseAbs().maxCoeff() : 0.0;
    if (!(gap <= kPathPoseTolerance)) {
      std::ostringstream os;
      os << who << ": path(" << t << ") is not an assembled pose (max |Gamma| = " << gap << ", tolerance " << kPathPoseTolerance
         << "); expected poses that close the loops";
      throw std::invalid_argument(os.str());
    }
    indicators(t, q, v);
    return true;
  };
  Eigen::VectorXd qa, qb, qm;
  std::vector<double> va(count), vb(count), vm(count), vz(count);
  if (!eval(t0, qa, va.data(), &out.stopped)) {
    out.reached = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  // The sample before ta (tz, vz), for the minima of the refined indicators.
  double tz = std::numeric_limits<double>::quiet_NaN();
  // A minimum of indicator c at ta below refine_below[c], between tz and tb:
  // golden-section search down to ttol (the indicators are evaluated at each
  // pose it visits, so the caller sees the pose nearest the minimum). Where
  // a path reaches a singularity and turns back on its branch (it folds back),
  // the distance to singular falls linearly to zero at one t, which samples
  // a step apart see as a modest minimum (2e-4 at a 3-RRR's fold, 2e-7 with
  // 100 times smaller steps).
  auto refine_minimum = [&](int c, double sample, double next) {
    constexpr double kGolden = 0.3819660112501051;  // 2 - the golden ratio
    // The bracket (lo, mid, hi), f(mid) the smallest: at first the walk's sample.
    double lo = tz, mid = sample, hi = next, fmid = va[c];
    Eigen::VectorXd qmid = qa;
    for (int k = 0; k < kMaxHalvings && hi - lo > ttol; ++k) {
      const bool right = hi - mid > mid - lo;  // probe the larger side
      const double x = right ? mid + kGolden * (hi - mid) : mid - kGolden * (mid - lo);
      if (!(x > lo && x < hi) || x == mid) break;  // as narrow as t allows
      if (!eval(x, qm, vm.data())) break;          // no pose there: what was found stands
      if (vm[c] < fmid) {
        (right ? lo : hi) = mid;
        mid = x, fmid = vm[c], qmid = qm;
      } else {
        (right ? hi : lo) = x;
      }
    }
    out.minima.push_back({c, mid, lo, hi, fmid, vz[c], vb[c], std::move(qmid)});
  };
  // The walk stopped between ta (a pose) and tb (none): where the poses end,
  // by bisection (the indicators are evaluated at each pose it visits).
  auto locate_end = [&](double lo, double hi, Eigen::VectorXd q) {
    out.end_step_q = q;
    for (int k = 0; k < kMaxHalvings && hi - lo > ttol; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi)) break;  // as narrow as t allows
      if (eval(mid, qm, vm.data())) lo = mid, q = qm;
      else hi = mid;
    }
    out.end_low = lo, out.end_high = hi, out.end_q = std::move(q);
  };
  const int steps = static_cast<int>(step_count);
  double ta = t0;
  for (int i = 1; i <= steps; ++i) {
    const double tb = std::min(t1, t0 + i * dt);
    if (!eval(tb, qb, vb.data(), &out.stopped)) {
      locate_end(ta, tb, qa);
      break;
    }
    for (int c = 0; c < count; ++c) {
      if (!(va[c] * vb[c] < 0)) continue;  // NaN never changes sign
      // lo is always a t with a pose. change[k]: the pose's change across the
      // bracket after k splits.
      SignChange sc;
      sc.indicator = c;
      sc.step_low = ta, sc.step_high = tb;
      double lo = ta, hi = tb, flo = va[c];
      sc.q_low = qa, sc.q_high = qb;
      std::array<double, kMaxHalvings + 1> change{}, width{};
      change[0] = largest_coordinate_change(m, sc.q_low, sc.q_high).second;
      width[0] = hi - lo;
      int splits = 0;
      while ((hi - lo > ttol || splits < kContinuityHalvings) && splits < kMaxHalvings) {
        // The midpoint; where the path has no pose there, a quarter point
        // (a hole narrower than the bracket is walked round).
        double mid = 0;
        bool have = false, inside = false;
        for (double f : {0.5, 0.25, 0.75}) {
          mid = lo + f * (hi - lo);
          if (!(mid > lo && mid < hi)) continue;
          inside = true;
          if (eval(mid, qm, vm.data())) {
            have = true;
            break;
          }
        }
        if (!have) {
          sc.gap = inside;  // else the bracket is a few ulps of t wide: as located as t allows
          break;
        }
        if (flo * vm[c] <= 0) {
          hi = mid, sc.q_high = qm;
        } else {
          lo = mid, flo = vm[c], sc.q_low = qm;
        }
        change[++splits] = largest_coordinate_change(m, sc.q_low, sc.q_high).second;
        width[splits] = hi - lo;
      }
      sc.t_low = lo, sc.t_high = hi;
      sc.change = change[splits];
      // The pose's change did not shrink while the bracket shrank 256 times
      // (a continuous path's would shrink by 256 where it is smooth, by 16 at
      // a square-root fold); a bracket that did not shrink so far (a hole
      // round the sign change) tells nothing.
      int wide = splits;
      while (wide > 0 && width[wide] < kContinuityShrink * width[splits]) --wide;
      const double scale = 1 + std::max(sc.q_low.cwiseAbs().maxCoeff(), sc.q_high.cwiseAbs().maxCoeff());
      sc.jump = width[wide] >= kContinuityShrink * width[splits] && change[splits] > 0.5 * change[wide] &&
                change[splits] > 1e-7 * scale;
      // The pose at the bracket's middle now, next to the bisection's own
      // evaluations (a path that seeds each pose from the last one it gave).
      sc.t = 0.5 * (lo + hi);
      if (!eval(sc.t, sc.q, vm.data())) sc.t = lo, sc.q = sc.q_low;
      out.changes.push_back(std::move(sc));
    }
    // After the bisections: their poses are followed from the same earlier
    // poses as without the search (a path that seeds each pose from the
    // latest one before it), and the walk's later ones too (all past tb).
    bool searched = false;
    if (!std::isnan(tz))
      for (int c = 0; c < count && c < static_cast<int>(refine_below.size()); ++c) {
        // A minimum: below the sample before by more than rounding noise (a
        // ratio that stays 1 is no minimum), not above the one after (a
        // minimum halfway between two equal samples is searched from the first).
        const double below = refine_below[c];
        if (below > 0 && va[c] < below && va[c] < vz[c] - 1e-9 * std::fabs(vz[c]) &&
            va[c] <= vb[c] + 1e-9 * std::fabs(vb[c])) {
          refine_minimum(c, ta, tb);
          searched = true;
        }
      }
    // The path's latest pose is tb's again (a path that seeds each pose from
    // the one it gave last goes on from there).
    if (searched && !eval(tb, qb, vb.data(), &out.stopped)) {
      locate_end(ta, tb, qa);
      break;
    }
    tz = ta;
    vz = va;
    ta = tb;
    std::swap(qa, qb);
    std::swap(va, vb);
    out.reached = tb;
  }
  return out;
}

namespace {
// The block's smaller sigma_min/sigma_max at the bracket's two ends.
double end_clearance(const Model& m, const SignChange& c, bool forward) {
  double r = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd* q : {&c.q_low, &c.q_high}) {
    const SingularityMeasures s = singularity_measures(m, *q);
    r = std::min(r, (forward ? s.forward : s.inverse).ratio());
  }
  return r;
}
}  // namespace

bool is_path_discontinuity(const Model& m, const SignChange& c, bool forward) {
  return c.jump && end_clearance(m, c, forward) >= kJumpClearRatio;
}

PathSingularities locate_path_singularities(const Model& m, const std::function<Eigen::VectorXd(double)>& path,
                                            double t0, double t1, double dt, double ttol, bool tool_position_only) {
  PathSingularities out;
  auto closest = [](double ratio, double t, double& smallest, double& at) {
    if (!std::isnan(smallest) && !(ratio >= smallest)) smallest = ratio, at = t;
  };
  // The output's generic null directions, counted where the walk begins (a
  // path with no pose there, or not one of nq finite values, is refused or
  // reported by the walk; the reference pose then stands in).
  OutputTest test;
  test.position_only = tool_position_only;
  if (has_tool(m)) {
    Eigen::VectorXd q0 = m.reference_pose();
    try {
      const Eigen::VectorXd q = path(t0);
      if (q.size() == m.nq() && q.allFinite()) q0 = q;
    } catch (const KinematicsError&) {
    }
    const OutputGenericRank g = output_generic_rank(m, q0, tool_position_only);
    test.nullity = g.nullity, test.motor_rank = g.motor_rank;
  }
  out.output_nullity = test.nullity;
  out.output_motor_rank = test.motor_rank;
  // Runs of the walk's own samples (t0 + i dt) at which S is singular to
  // its rank tolerance: two or more in a row are a stretch, not a point.
  double last_sample = -std::numeric_limits<double>::infinity(), run_from = 0, run_to = 0;
  int run = 0;
  auto close_run = [&] {
    if (run >= 2) out.output_singular_stretches.push_back({run_from, run_to, run});
    run = 0;
  };
  // The determinants change sign at a crossing; the ratios' minima are searched.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto indicators = [&](double t, const Eigen::VectorXd& q, double* v) {
    const SingularityMeasures s = singularity_measures(m, q, test);
    closest(s.forward.ratio(), t, out.smallest_forward_ratio, out.smallest_forward_t);
    closest(s.inverse.ratio(), t, out.smallest_inverse_ratio, out.smallest_inverse_t);
    v[0] = s.forward_determinant, v[1] = s.inverse_determinant;
    v[2] = s.forward.ratio(), v[3] = s.inverse.ratio();
    v[4] = s.output.available ? s.output.ratio() : nan;
    if (s.output.available) {
      closest(v[4], t, out.smallest_output_ratio, out.smallest_output_t);
      out.largest_output_ratio = std::max(out.largest_output_ratio, v[4]);
      // A sample of the walk (t0 + i dt, or t1 for the last), not of a search.
      if (t > last_sample && (t == t1 || t == t0 + std::round((t - t0) / dt) * dt)) {
        last_sample = t;
        if (!(v[4] >= kOutputRankTolerance)) {
          if (run++ == 0) run_from = t;
          run_to = t;
        } else {
          close_run();
        }
      }
    }
  };
  PathWalk w = walk_sign_changes(m, path, 5, indicators, t0, t1, dt, ttol, "locate_path_singularities",
                                 {0, 0, kRefineRatioBelow, kRefineRatioBelow, kRefineRatioBelow});
  close_run();
  out.reached = w.reached;
  out.stopped = std::move(w.stopped);
  out.inverse_from_output = test.nullity >= 0 && out.largest_output_ratio >= kOutputRankTolerance;
  for (SignChange& c : w.changes) {
    if (c.indicator == 1 && out.inverse_from_output) continue;  // the output's test instead
    const char* kind = c.indicator == 0 ? "forward (type II)" : "inverse (type I)";
    if (is_path_discontinuity(m, c, c.indicator == 0)) {
      PathDiscontinuity d;
      d.t_low = c.t_low, d.t_high = c.t_high;
      d.step_low = c.step_low, d.step_high = c.step_high;
      d.kind = kind;
      std::tie(d.coordinate, d.jump) = largest_coordinate_change(m, c.q_low, c.q_high);
      d.q_low = std::move(c.q_low), d.q_high = std::move(c.q_high);
      out.discontinuities.push_back(std::move(d));
      continue;
    }
    PathSingularity p;
    p.t_low = c.t_low, p.t_high = c.t_high;
    p.t = c.t;
    p.q = std::move(c.q);
    p.kind = kind;
    p.jump = c.jump ? c.change : 0.0;
    p.gap = c.gap;
    if (c.gap) p.clearance = end_clearance(m, c, c.indicator == 0);
    p.measures = singularity_measures(m, p.q, test);
    out.points.push_back(std::move(p));
  }
  // The output's inverse points: minima of its ratio that reach 0 to the
  // search's resolution, with the motors moving in the enlarged null space,
  // not inside or next to a singular stretch. Reaching 0: below
  // kOutputSingularRatio, and no more than a crossing leaves there. Where the
  // ratio crosses 0 at t* between the walk's samples, each at least dt / 2
  // from t* (else one of them would be the smaller sample), it is at most
  // 2 max(before, after) / dt times |t - t*|, and the search's best t is
  // within its last bracket of t*; a pass 3e-7 from singular is far above
  // that. A touch (the ratio 0 only at t*) is at rounding level there.
  if (out.inverse_from_output)
    for (PathWalk::Minimum& mn : w.minima) {
      const double width = std::max(mn.t_high - mn.t_low, ttol);
      const double crossing = 4 * std::max(mn.before, mn.after) * width / dt + kOutputRoundingLevel;
      if (mn.indicator != 4 || !(mn.value < kOutputSingularRatio) || !(mn.value <= crossing)) continue;
      bool in_stretch = false;
      for (const auto& st : out.output_singular_stretches)
        in_stretch = in_stretch || (mn.t >= st.t_from - 1.5 * dt && mn.t <= st.t_to + 1.5 * dt);
      if (in_stretch) continue;
      SingularityMeasures s = singularity_measures(m, mn.q, test);
      if (!(s.output.motor_share >= kOutputMotorShare)) continue;
      PathSingularity p;
      p.t = mn.t, p.t_low = mn.t_low, p.t_high = mn.t_high;
      p.q = std::move(mn.q);
      p.kind = "inverse (type I)";
      p.measures = std::move(s);
      out.points.push_back(std::move(p));
    }
  if (out.inverse_from_output)  // in the order of t, as the walk's own are
    std::stable_sort(out.points.begin(), out.points.end(),
                     [](const PathSingularity& a, const PathSingularity& b) { return a.t < b.t; });
  // The last pose next to a forward singularity: the path ends there.
  if (w.end_q.size()) {
    const SingularityMeasures s = singularity_measures(m, w.end_q, test);
    const double before = singularity_measures(m, w.end_step_q).forward.ratio();
    if (!(s.forward.ratio() >= kEndRatioBelow) && !(s.forward.ratio() >= 0.1 * before)) {
      PathSingularity p;
      p.t = p.t_low = w.end_low;
      p.t_high = w.end_high;
      p.q = std::move(w.end_q);
      p.kind = "forward (type II)";
      p.measures = s;
      p.end = true;
      out.points.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace hybridyn
