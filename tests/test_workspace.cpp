// Workspace maps (grid_continuation.hpp, prs3/singular_locus.hpp) against
// what they must agree with: the case studies' located singular points, the
// leg quadratic and forward kinematics, inverse dynamics and virtual work.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hybridyn/grid_continuation.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/prs3/forward_kinematics.hpp"
#include "hybridyn/prs3/inverse_kinematics.hpp"
#include "hybridyn/prs3/singular_locus.hpp"
#include "hybridyn/prs3/singularity.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct Prs3 {
  Model m{models::prs3_rrp()};
  HybridStructure s = prs3_rrp_structure(m);
  // Home orientation at the case studies' height.
  Eigen::VectorXd home(double height = kCaseHeight) const {
    Eigen::VectorXd q = m.reference_pose();
    q[s.qz] = height;
    q[s.alpha] = q[s.beta] = 0;
    OrientationPoseWorkspace ws(m);
    EXPECT_TRUE(platform_orientation_pose(m, platform_orientation_problem(m, s), s, 0, 0, q, ws));
    return q;
  }
  GridSamples grid(WorkerPool& pool, double range_deg, int count, double height = kCaseHeight) const {
    GridAxis a{s.alpha, -range_deg / kDeg, range_deg / kDeg, count}, b{s.beta, -range_deg / kDeg, range_deg / kDeg, count};
    std::vector<OrientationPoseWorkspace> branch;
    for (int w = 0; w < pool.size(); ++w) branch.emplace_back(m);
    GridSamplingOptions o;
    o.complete = [&](Eigen::Ref<Eigen::VectorXd> q, int worker) { return strokes_on_branch(m, s, q, branch[worker]); };
    return sample_grid(m, home(height), a, b, {s.qz}, pool, o);
  }
};

double first_forward_deg(const Prs3& r, CaseStudy c) {
  auto path = [&](double t) { return case_sample(r.m, r.s, c, t).q; };
  for (const auto& p : locate_singularities(r.m, r.s, path, 0.0, kCaseDuration, 0.1))
    if (p.kind.rfind("forward", 0) == 0) return p.t * kCaseRate * kDeg;
  return NAN;
}

// Independently of the grid's Newton solve: gamma, q_x, q_y in closed form
// from the parasitic relations (v_x = u_y, q_x = r2/2 (u_x - v_y), q_y =
// -r2 u_y of R = Ry(alpha) Rx(beta) Rz(gamma)), then the strokes from the
// leg quadratic. False where a leg cannot reach.
bool closed_form_pose(const Prs3& r, double height, double al, double be, Eigen::VectorXd& q) {
  const double r2 = r.m.parameter("r2");
  q = r.home(height);
  q[r.s.alpha] = al;
  q[r.s.beta] = be;
  q[r.s.gamma] = std::atan2(std::sin(al) * std::sin(be), std::cos(al) + std::cos(be));
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(al, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(be, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(q[r.s.gamma], Eigen::Vector3d::UnitZ())).toRotationMatrix();
  q[r.s.qx] = r2 / 2 * (R(0, 0) - R(1, 1));
  q[r.s.qy] = -r2 * R(1, 0);
  Eigen::VectorXd qa(r.m.nq());
  RowMatrix P0(r.m.generated().npoints, 3), P1(r.m.generated().npoints, 3);
  try {
    strokes_from_platform(r.m, r.s, q, P0, P1, qa);
  } catch (const KinematicsError&) {
    return false;
  }
  return true;
}

TEST(Workspace, LocusAlongTheAxesIsTheCaseStudiesSingularPoints) {
  Prs3 r;
  const Eigen::VectorXd home = r.home();
  for (auto [direction, c] : {std::pair{0.0, CaseStudy::Alpha}, std::pair{90.0, CaseStudy::Beta}}) {
    const double expected = first_forward_deg(r, c);
    ASSERT_TRUE(std::isfinite(expected));
    double found = NAN;
    for (const LocusPoint& p : ray_singularities(r.m, r.s, home, direction))
      if (p.type == "forward") found = p.distance_deg;
    EXPECT_NEAR(found, expected, 1e-6) << case_study_name(c);
  }
}

TEST(Workspace, EveryReachableSampleAssemblesAndTheRestIsOutOfReach) {
  Prs3 r;
  WorkerPool pool(2);
  // Every 5 deg at a height where some orientations are out of the legs' reach.
  const double height = 0.6;
  const GridSamples g = r.grid(pool, 70, 29, height);
  int reachable = 0;
  for (int k = 0; k < g.samples(); ++k) {
    const int i = k / g.axis2.count, j = k % g.axis2.count;
    const double al = g.axis1.value(i), be = g.axis2.value(j);
    Eigen::VectorXd q2;
    const bool legs_reach = closed_form_pose(r, height, al, be, q2);
    EXPECT_EQ(legs_reach, g.reachable[k] != 0) << "alpha " << al * kDeg << " beta " << be * kDeg;
    if (!g.reachable[k] || !legs_reach) continue;
    EXPECT_LT((q2 - g.q.col(k)).cwiseAbs().maxCoeff(), 1e-12) << "sample " << k;
    ++reachable;
    const Eigen::VectorXd q = g.q.col(k);
    EXPECT_EQ(q[r.s.alpha], g.axis1.value(i));
    EXPECT_EQ(q[r.s.beta], g.axis2.value(j));
    EXPECT_EQ(q[r.s.qz], height);
    EXPECT_LT(constraints(r.m, q).cwiseAbs().maxCoeff(), 1e-14) << "sample " << k;
    // Forward kinematics of those strokes, seeded nearby, gives the pose back.
    Eigen::VectorXd act(r.s.actuated.size());
    for (std::size_t a = 0; a < r.s.actuated.size(); ++a) act[a] = q[r.s.actuated[a]];
    Eigen::VectorXd seed = q;
    seed[r.s.alpha] += 1e-3;
    seed[r.s.beta] -= 1e-3;
    if (g.forward_ratio[k] > 1e-3) {
      const ForwardKinematicsResult fk = forward_kinematics(r.m, r.s, act, seed);
      EXPECT_LT((fk.q - q).cwiseAbs().maxCoeff(), 1e-9) << "sample " << k;
    }
  }
  EXPECT_GT(reachable, g.samples() / 4);
  EXPECT_LT(reachable, g.samples() - 50);  // the 70 deg square reaches past the legs' reach
}

TEST(Workspace, UnreachableSamplesAreBeyondALegsReach) {
  // The edge of each ray bisected on reachability is a type I point: a rod
  // perpendicular to its rail, J_a losing rank.
  Prs3 r;
  const Eigen::VectorXd home = r.home(0.6);
  int inverse = 0;
  for (double direction : {0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0})
    for (const LocusPoint& p : ray_singularities(r.m, r.s, home, direction))
      if (p.type == "inverse") {
        ++inverse;
        EXPECT_LT(p.inverse_ratio, 1e-3) << direction;
      }
  EXPECT_GT(inverse, 0);
}

TEST(Workspace, StaticForceMapIsInverseDynamicsAtZeroRates) {
  Prs3 r;
  WorkerPool pool(2);
  const GridSamples g = r.grid(pool, 40, 9);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r.m.nq());
  int checked = 0;
  for (int k = 0; k < g.samples(); k += 3) {
    if (!g.reachable[k] || !std::isfinite(g.efforts(0, k))) continue;
    const Eigen::VectorXd q = g.q.col(k);
    const InverseDynamicsResult id = inverse_dynamics(r.m, q, zero, zero);
    EXPECT_EQ((id.efforts - g.efforts.col(k)).cwiseAbs().maxCoeff(), 0.0) << "sample " << k;
    // Virtual work: along any motion the loops allow, the efforts' power
    // equals that of gravity (g(q) = dU/dq).
    Eigen::VectorXd qd_given = Eigen::VectorXd::Zero(r.m.nq());
    for (std::size_t a = 0; a < r.s.actuated.size(); ++a) qd_given[r.s.actuated[a]] = 0.1 * (a + 1) * (a % 2 ? -1 : 1);
    const Eigen::VectorXd qd = consistent_rates(r.m, q, qd_given);
    double effort_power = 0;
    for (std::size_t a = 0; a < r.s.actuated.size(); ++a) effort_power += g.efforts(a, k) * qd[r.s.actuated[a]];
    const double gravity_power = gravity(r.m, q).dot(qd);
    EXPECT_NEAR(effort_power, gravity_power, 1e-9 * (1 + std::fabs(gravity_power))) << "sample " << k;
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(Workspace, TheSamplesDoNotDependOnTheNumberOfThreads) {
  Prs3 r;
  WorkerPool one(1), three(3);
  const GridSamples a = r.grid(one, 70, 15), b = r.grid(three, 70, 15);
  EXPECT_EQ(a.reachable, b.reachable);
  for (int k = 0; k < a.samples(); ++k) {
    if (!a.reachable[k]) continue;
    EXPECT_EQ(a.q.col(k), b.q.col(k));
    EXPECT_EQ(a.forward_ratio[k], b.forward_ratio[k]);
  }
}

TEST(Workspace, ALengthAxisGivesTheClosedFormPoses) {
  // Axes q_z (a length) and alpha, beta held at 0: the same poses as the
  // closed form at each height, whatever the prescribed set.
  Prs3 r;
  WorkerPool pool(2);
  const GridAxis z{r.s.qz, kCaseHeight - 0.05, kCaseHeight + 0.05, 11}, a{r.s.alpha, -30 / kDeg, 30 / kDeg, 7};
  const GridSamples g = sample_grid(r.m, r.home(), z, a, {r.s.beta}, pool);
  int reachable = 0;
  for (int k = 0; k < g.samples(); ++k) {
    const int i = k / g.axis2.count, j = k % g.axis2.count;
    Eigen::VectorXd q2;
    const bool legs_reach = closed_form_pose(r, g.axis1.value(i), g.axis2.value(j), 0.0, q2);
    EXPECT_EQ(legs_reach, g.reachable[k] != 0) << "qz " << g.axis1.value(i) << " alpha " << g.axis2.value(j) * kDeg;
    if (!g.reachable[k] || !legs_reach) continue;
    ++reachable;
    EXPECT_LT((q2 - g.q.col(k)).cwiseAbs().maxCoeff(), 1e-12) << "sample " << k;
    EXPECT_EQ(g.q(r.s.qz, k), g.axis1.value(i));
  }
  EXPECT_EQ(reachable, g.samples());  // +-5 cm and +-30 deg about the case height stay in reach
}

TEST(Workspace, BadAxesAreRefusedNamingThem) {
  Prs3 r;
  try {
    prescribed_pose(r.m, {r.s.alpha, r.s.beta});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected 6 of them, got 7 (d15, d25, d35, gamma, qx, qy, qz)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hybridyn::test
