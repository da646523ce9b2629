// The general runtime on models it was not written for: assembly from the
// actuated coordinates, consistent rates and accelerations against finite
// differences, singular points along a path, the tool's inverse kinematics,
// and inverse dynamics through forward dynamics. No 3PRS-RRP code is used.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "hybridyn/assembly.hpp"
#include "hybridyn/batch_dynamics.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/grid_continuation.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/lanes.hpp"
#include "hybridyn/singularity_analysis.hpp"
#include "hybridyn/tool_kinematics.hpp"
#include "hybridyn/trajectory.hpp"
#include "hybridyn/written_kkt_comparison.hpp"

#include <fstream>
#include <random>
#include "support.hpp"

namespace hybridyn::test {
namespace {

TEST(GeneralRuntime, RolesComeFromTheDescriptor) {
  Model fb(models::fourbar());
  const CoordinateRoles r = coordinate_roles(fb);
  ASSERT_EQ(r.actuated.size(), 1u);
  EXPECT_EQ(r.actuated[0], fb.coordinate_index("theta1"));
  EXPECT_EQ(r.loop_passive.size(), 2u);  // theta2, theta3: what the loop closes on
  EXPECT_TRUE(r.free_passive.empty());
}

// The reference pose holds the motors at the model file's values (the
// four-bar's crank at 1.5708 rad, the 3PRS-RRP's strokes at 0.064082 m), in
// the generated pose and when a geometry change makes the runtime assemble it
// again; the passive angles are those that close the loop there (the rocker
// end on both circles, computed by hand).
TEST(GeneralRuntime, TheReferencePoseHoldsTheMotorsAtTheFilesValues) {
  const Model prs(models::prs3_rrp());
  for (int a = 0; a < prs.nu(); ++a) {
    const int i = prs.generated().actuated_coordinates[a];
    EXPECT_EQ(prs.reference_pose()[i], prs.generated().coordinate_references[i]) << prs.generated().coordinate_names[i];
  }
  EXPECT_EQ(prs.reference_pose()[0], 0.064082);  // d15
  for (double l0 : {0.3, 0.31}) {
    const Model fb = Model(models::fourbar()).with_parameter("l0", l0);
    const Eigen::VectorXd q = fb.reference_pose();
    EXPECT_EQ(q[0], 1.5708) << "l0 = " << l0;
    const double l1 = fb.parameter("l1"), l2 = fb.parameter("l2"), l3 = fb.parameter("l3");
    const Eigen::Vector2d C(l1 * std::cos(q[0]), l1 * std::sin(q[0])), P(l0, 0);
    const double d = (P - C).norm(), a = (l2 * l2 - l3 * l3 + d * d) / (2 * d), h = std::sqrt(l2 * l2 - a * a);
    const Eigen::Vector2d e = (P - C) / d, n(-e.y(), e.x()), R = C + a * e + h * n;  // the file's branch
    EXPECT_NEAR(q[1], std::atan2(R.y() - C.y(), R.x() - C.x()) - q[0], 1e-12) << "l0 = " << l0;
    EXPECT_NEAR(q[2], std::atan2(R.y(), R.x() - l0), 1e-12) << "l0 = " << l0;
  }
}

// L is the farthest point or frame origin at the reference pose: for the
// four-bar the rocker's pivot (l0 from the origin), the crank's end (l1) or
// the coupler-rocker pivot R (the circle intersection), and 1000 times that
// with its lengths in millimetres. assemble_from's steps are 0.05 rad of an
// angle and 0.05 L of a length.
TEST(GeneralRuntime, LengthScaleIsTheFarthestPointAndScalesTheFollowSteps) {
  const Model fb(models::fourbar());
  const Eigen::VectorXd q = fb.reference_pose();
  const double l0 = fb.parameter("l0"), l1 = fb.parameter("l1"), l2 = fb.parameter("l2"), l3 = fb.parameter("l3");
  const Eigen::Vector2d C(l1 * std::cos(q[0]), l1 * std::sin(q[0])), P(l0, 0);
  const double d = (P - C).norm(), a = (l2 * l2 - l3 * l3 + d * d) / (2 * d), h = std::sqrt(l2 * l2 - a * a);
  const Eigen::Vector2d e = (P - C) / d, R = C + a * e + h * Eigen::Vector2d(-e.y(), e.x());
  const double L = std::max({l0, l1, R.norm()});
  EXPECT_NEAR(fb.length_scale(), L, 1e-12);
  const Model mm = fb.with_parameters({{"l0", 1000 * l0}, {"l1", 1000 * l1}, {"l2", 1000 * l2}, {"l3", 1000 * l3}});
  EXPECT_NEAR(mm.length_scale(), 1000 * L, 1e-9);
  EXPECT_EQ(follow_steps(fb, Eigen::VectorXd::Constant(1, 0.99)), 20);  // rad, whatever the lengths' unit
  EXPECT_EQ(follow_steps(mm, Eigen::VectorXd::Constant(1, -0.99)), 20);
  EXPECT_EQ(follow_steps(fb, Eigen::VectorXd::Constant(1, 0.0)), 1);
  EXPECT_EQ(follow_steps(fb, Eigen::VectorXd::Constant(1, 1e12)), kMaxFollowSteps);
  const Model prs(models::prs3_rrp());  // strokes in m: 0.05 L each
  Eigen::VectorXd way = Eigen::VectorXd::Zero(prs.nu());
  way[0] = 0.09 * prs.length_scale();
  EXPECT_EQ(follow_steps(prs, way), 2);
  way[1] = -0.26 * prs.length_scale();
  EXPECT_EQ(follow_steps(prs, way), 6);
}

// A sweep along one axis (sample_grid with no second axis): the four-bar with
// a 0.2 m crank reaches theta1 only where the coupler and rocker can span the
// distance d from the crank's end to the rocker's pivot, d >= l2 - l3, i.e.
// cos(theta1) <= 0.1075 / 0.12. At each reachable sample the passive angles
// are the circle intersection on the reference pose's branch and the motor's
// static effort is dU/dtheta1 along the linkage's one-parameter path (central
// differences of the potential energy of the analytic pose).
TEST(GeneralRuntime, SweepAlongOneAxisIsTheAnalyticFourBarPath) {
  const Model fb = Model(models::fourbar()).with_parameter("l1", 0.2);
  const double l0 = fb.parameter("l0"), l1 = 0.2, l2 = fb.parameter("l2"), l3 = fb.parameter("l3");
  const double g = fb.parameter("g"), m1 = fb.parameter("m1"), m2 = fb.parameter("m2"), m3 = fb.parameter("m3");
  const double limit = std::acos(0.1075 / 0.12);
  const auto pivot = [&](double th, Eigen::Vector2d& C) {  // R, the coupler-rocker pivot
    C = Eigen::Vector2d(l1 * std::cos(th), l1 * std::sin(th));
    const Eigen::Vector2d P(l0, 0);
    const double d = (P - C).norm(), a = (l2 * l2 - l3 * l3 + d * d) / (2 * d), h = std::sqrt(l2 * l2 - a * a);
    const Eigen::Vector2d e = (P - C) / d;
    return Eigen::Vector2d(C + a * e + h * Eigen::Vector2d(-e.y(), e.x()));
  };
  const auto potential = [&](double th) {
    Eigen::Vector2d C;
    const Eigen::Vector2d R = pivot(th, C), P(l0, 0);
    return g * (m1 * C.y() / 2 + m2 * (C.y() + R.y()) / 2 + m3 * (P.y() + R.y()) / 2);
  };
  GridAxis a;
  a.coordinate = 0;
  a.first = 0.1;
  a.last = 1.7;
  a.count = 161;
  WorkerPool pool(1);
  const GridSamples s = sample_grid(fb, fb.reference_pose(), a, GridAxis{}, {}, pool);
  ASSERT_EQ(s.samples(), 161);
  int reachable = 0;
  for (int i = 0; i < a.count; ++i) {
    const double th = a.value(i);
    if (std::fabs(th - limit) < 1e-6) continue;  // at the fold: either
    EXPECT_EQ(s.reachable[i] != 0, th > limit) << "theta1 = " << th;
    if (!s.reachable[i]) continue;
    ++reachable;
    Eigen::Vector2d C;
    const Eigen::Vector2d R = pivot(th, C);
    EXPECT_NEAR(std::remainder(s.q(1, i) - (std::atan2(R.y() - C.y(), R.x() - C.x()) - th), 2 * M_PI), 0, 1e-10) << th;
    EXPECT_NEAR(std::remainder(s.q(2, i) - std::atan2(R.y(), R.x() - l0), 2 * M_PI), 0, 1e-10) << th;
    const double dU = (potential(th + 1e-6) - potential(th - 1e-6)) / 2e-6;
    EXPECT_NEAR(s.efforts(0, i), dU, 1e-6 * std::max(1.0, std::fabs(dU))) << th;
  }
  EXPECT_GT(reachable, 100);
  try {
    sample_grid(fb, fb.reference_pose(), GridAxis{}, GridAxis{}, {}, pool);
    ADD_FAILURE() << "no axis accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sample_grid: axis 1 needs a coordinate, axis 2 one or a single value");
  }
  EXPECT_THROW(follow_steps(fb, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

// The four-bar's crank turns; assembly follows it, and its rates and
// accelerations are the derivatives of the assembled path.
TEST(GeneralRuntime, AssemblyAlongACrankMotionMatchesDifferences) {
  Model fb(models::fourbar());
  Eigen::VectorXd last = fb.reference_pose();
  auto crank = [&](double t) { return Eigen::VectorXd::Constant(1, 1.5708 + 0.3 * std::sin(t)); };
  auto pose = [&](double t) { return assemble(fb, crank(t), last).q; };
  for (double t : {0.0, 0.4, 1.1}) {
    const AssemblyResult r = assemble(fb, crank(t), last);
    last = r.q;
    EXPECT_LT(r.residual, 1e-13);
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(3), qdd = Eigen::VectorXd::Zero(3);
    qd[0] = 0.3 * std::cos(t);
    qdd[0] = -0.3 * std::sin(t);
    qd = consistent_rates(fb, r.q, qd);
    qdd = consistent_accelerations(fb, r.q, qd, qdd);
    const double h = 1e-3;
    const Eigen::VectorXd p2 = pose(t + 2 * h), p1 = pose(t + h), m1 = pose(t - h), m2 = pose(t - 2 * h);
    EXPECT_TRUE(near(qd, (-p2 + 8 * p1 - 8 * m1 + m2) / (12 * h), 1e-9));
    EXPECT_TRUE(near(qdd, (-p2 + 16 * p1 - 30 * r.q + 16 * m1 - m2) / (12 * h * h), 1e-6));
  }
}

TEST(GeneralRuntime, AssemblyRefusesWhatCannotClose) {
  Model fb(models::fourbar());
  Model broken = fb;
  // A crank longer than the others together cannot turn all the way round:
  // at theta1 = 0 the four-bar does not close.
  broken = fb.with_parameter("l1", 0.3);
  try {
    assemble(broken, Eigen::VectorXd::Constant(1, M_PI), broken.reference_pose());
    ADD_FAILURE() << "an open loop was accepted";
  } catch (const KinematicsError& e) {
    EXPECT_NE(std::string(e.what()).find("assembly did not converge"), std::string::npos) << e.what();
  }
  EXPECT_THROW(assemble(fb, Eigen::VectorXd::Constant(1, std::nan("")), fb.reference_pose()), std::invalid_argument);
  EXPECT_THROW(assemble(fb, Eigen::VectorXd::Zero(2), fb.reference_pose()), std::invalid_argument);
}

// Forward dynamics driven by the inverse-dynamics efforts of a prescribed
// crank motion reproduces that motion (both general, any model).
TEST(GeneralRuntime, InverseDynamicsDrivesForwardDynamicsAlongAPrescribedMotion) {
  Model fb(models::fourbar());
  Eigen::VectorXd last = fb.reference_pose();
  auto state = [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
    q = assemble(fb, Eigen::VectorXd::Constant(1, 1.5708 + 0.5 * std::sin(2 * t)), last).q;
    last = q;
    qd = Eigen::VectorXd::Zero(3);
    qdd = Eigen::VectorXd::Zero(3);
    qd[0] = std::cos(2 * t);
    qdd[0] = -2 * std::sin(2 * t);
    qd = consistent_rates(fb, q, qd);
    qdd = consistent_accelerations(fb, q, qd, qdd);
  };
  Eigen::VectorXd q0, qd0, qdd0;
  state(0, q0, qd0, qdd0);
  auto efforts = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) {
    Eigen::VectorXd q, qd, qdd;
    state(t, q, qd, qdd);
    u = inverse_dynamics(fb, q, qd, qdd).efforts;
  };
  const SimulationResult r = simulate(fb, q0, qd0, 1.0, efforts);
  Eigen::VectorXd q, qd, qdd;
  state(1.0, q, qd, qdd);
  EXPECT_TRUE(near(r.samples.back().q, q, 1e-7));
  EXPECT_TRUE(near(r.samples.back().qd, qd, 1e-6));
}

// The condition number inverse dynamics reports and refuses by, recomputed
// here from J (constraint_jacobian) with Eigen's inverse: kappa_1 of J_p^T
// equilibrated by powers of two (rows by their largest entry, then columns,
// from frexp) and in the model's units, the larger of the two. Exact for
// nc <= 6; beyond, an estimate (a lower bound, within a factor of 3 here).
TEST(GeneralRuntime, InverseDynamicsConditionIsKappa1OfJpEquilibratedOrInTheModelsUnits) {
  const auto power = [](double v) {  // the power of two that scales v into [1, 2)
    int e = 0;
    std::frexp(v, &e);
    return v > 0 && std::isfinite(v) ? std::ldexp(1.0, 1 - e) : 1.0;
  };
  const auto kappa_1 = [](const Eigen::MatrixXd& A) {
    return A.cwiseAbs().colwise().sum().maxCoeff() * Eigen::MatrixXd(A.inverse()).cwiseAbs().colwise().sum().maxCoeff();
  };
  int models_checked = 0, units_larger = 0;
  double largest_ratio = 1;
  for (const ModelCase& c : model_cases()) {
    const Model m(*c.generated);
    const int nc = m.nc(), nu = m.nu();
    if (nc == 0 || nc + nu != m.nq()) continue;
    SCOPED_TRACE(c.name);
    std::vector<int> passive;
    for (int i = 0; i < m.nq(); ++i)
      if (std::find(m.generated().actuated_coordinates, m.generated().actuated_coordinates + nu, i) ==
          m.generated().actuated_coordinates + nu)
        passive.push_back(i);
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd q = assemble(m, wiggle(reference(m), k, 0.03));
      const RowMatrix J = constraint_jacobian(m, q);
      Eigen::MatrixXd Jpt(nc, nc);
      for (int r = 0; r < nc; ++r)
        for (int i = 0; i < nc; ++i) Jpt(r, i) = J(i, passive[r]);
      Eigen::MatrixXd S = Jpt;
      for (int r = 0; r < nc; ++r) S.row(r) *= power(S.row(r).cwiseAbs().maxCoeff());
      for (int i = 0; i < nc; ++i) S.col(i) *= power(S.col(i).cwiseAbs().maxCoeff());
      const double expected = std::max(kappa_1(S), kappa_1(Jpt));
      units_larger += kappa_1(Jpt) > kappa_1(S);
      largest_ratio = std::max(largest_ratio, std::max(kappa_1(Jpt) / kappa_1(S), kappa_1(S) / kappa_1(Jpt)));
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nq());
      const double got = inverse_dynamics(m, q, zero, zero).condition;
      if (nc <= 6) {
        EXPECT_NEAR(got, expected, 1e-10 * expected) << "state " << k;
      } else {
        EXPECT_LE(got, expected * (1 + 1e-10)) << "state " << k;
        EXPECT_GE(got, expected / 3) << "state " << k;
      }
    }
    ++models_checked;
  }
  EXPECT_GE(models_checked, 7);
  EXPECT_GE(units_larger, 1);  // the max is taken: the 3PRS-RRP's is about 2 x in its units
  std::printf("kappa_1 of J_p in the model's units against equilibrated: at most %.3g times apart (%d models, 3 states each)\n",
              largest_ratio, models_checked);
}

// J_p larger than 6 x 6 goes through the LU and Hager's estimate: the
// extended 3PRS-RRP (18 constraints), its J at the reference pose with one
// constraint's passive entries shrunk to 1e-14 of their size (a constraint
// that all but stops seeing the passive coordinates, as at the five-bar's
// singularity). Equilibrated, that column of J_p^T is scaled back and kappa_1
// stays as it was; in the model's units it is 1e14 times larger, and the
// condition reported is that one (an estimate: within a factor of 3 below
// the exact value from Eigen's inverse), refused at the default limit.
TEST(GeneralRuntime, InverseDynamicsLuPathSeesAVanishingConstraintInTheModelsUnits) {
  const Model m(models::prs3_rrp_extended());
  ASSERT_GT(m.nc(), 6);
  const Eigen::VectorXd q = reference(m), zero = Eigen::VectorXd::Zero(m.nq());
  InverseDynamicsWorkspace ws(m);
  InverseDynamicsResult out;
  inverse_dynamics(m, q, zero, zero, ws, out);
  const double regular = out.condition;
  std::vector<int> passive;
  for (int i = 0; i < m.nq(); ++i)
    if (std::find(m.generated().actuated_coordinates, m.generated().actuated_coordinates + m.nu(), i) ==
        m.generated().actuated_coordinates + m.nu())
      passive.push_back(i);
  const int nc = m.nc();
  ASSERT_EQ(static_cast<int>(passive.size()), nc);
  for (int c : passive) ws.J(0, c) *= 1e-14;
  Eigen::MatrixXd Jpt(nc, nc);
  for (int r = 0; r < nc; ++r)
    for (int i = 0; i < nc; ++i) Jpt(r, i) = ws.J(i, passive[r]);
  const double exact =
      Jpt.cwiseAbs().colwise().sum().maxCoeff() * Eigen::MatrixXd(Jpt.inverse()).cwiseAbs().colwise().sum().maxCoeff();
  EXPECT_GT(exact, 1e6 * regular);
  InverseDynamicsOptions loose;
  loose.max_condition = 1e30;
  solve_efforts(m, ws, out, loose);
  EXPECT_LE(out.condition, exact * (1 + 1e-10));
  EXPECT_GE(out.condition, exact / 3);
  try {
    solve_efforts(m, ws, out);
    ADD_FAILURE() << "accepted with condition " << out.condition;
  } catch (const SingularConfigurationError& e) {
    EXPECT_GE(e.condition(), exact / 3);
    EXPECT_NE(std::string(e.what()).find("kappa_1 estimate"), std::string::npos) << e.what();
  }
}

// kLanes five-bar poses for the batches, one lane-wise call: row 1 is q_s,
// its type II pose, the others a regular one, (pi - 0.3, 0.3) from q_s.
RowMatrix regular_and_type_ii_poses(const Model& m, const Eigen::VectorXd& q_s) {
  const double pi = std::acos(-1.0);
  RowMatrix q(kLanes, 4);
  Eigen::VectorXd qa(2);
  qa << pi - 0.3, 0.3;
  const Eigen::VectorXd regular = assemble(m, qa, q_s).q;
  for (int r = 0; r < kLanes; ++r) q.row(r) = (r == 1 ? q_s : regular).transpose();
  return q;
}

// The batch call refuses row `row`, with `text` in its message.
template <class Batch>
void expect_row_refused(Batch&& batch, int row, const std::string& text) {
  try {
    batch();
    ADD_FAILURE() << "the batch accepted row " << row;
  } catch (const BatchSampleError& e) {
    EXPECT_EQ(e.sample(), row);
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

// The five-bar's forward (type II) singularity at theta1 = pi, theta2 = 0:
// both distal links line up with the base, and the loop's x constraint no
// longer sees the passive coordinates. Its column of J_p^T is rounding noise
// (about 1e-17), which equilibration alone scaled back up (kappa_1 about 4, with
// multipliers of 3e16 returned); inverse dynamics refuses it, a batch leaves
// that row to the single call, which names it, and near it kappa_1 grows as
// 1 / distance.
TEST(GeneralRuntime, InverseDynamicsRefusesTheFivebarsTypeIISingularity) {
  const Model m(models::fivebar());
  const double pi = std::acos(-1.0);
  Eigen::VectorXd q_s(4);
  q_s << pi, 0, -pi, pi;
  ASSERT_LT(constraints(m, q_s).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  try {
    const InverseDynamicsResult r = inverse_dynamics(m, q_s, zero, zero);
    ADD_FAILURE() << "accepted: condition " << r.condition << ", multipliers " << r.multipliers.transpose();
  } catch (const SingularConfigurationError& e) {
    EXPECT_GT(e.condition(), 1e15);
    EXPECT_NE(std::string(e.what()).find("singular configuration"), std::string::npos) << e.what();
  }
  // Towards it along the actuated coordinates (pi - d, d).
  double first = 0;
  for (double d : {1e-2, 1e-4, 1e-6}) {
    Eigen::VectorXd qa(2);
    qa << pi - d, d;
    const Eigen::VectorXd q = assemble(m, qa, q_s).q;
    const double cond = inverse_dynamics(m, q, zero, zero).condition;
    if (d == 1e-2) first = cond * d;
    EXPECT_NEAR(cond * d, first, 0.1 * first) << "d = " << d << ", condition " << cond;
  }
  EXPECT_GT(first, 0.5);
  // A batch of regular rows and the singular one in one lane-wise call: the
  // error names row 1, whose lane was left to the single call.
  const RowMatrix q = regular_and_type_ii_poses(m, q_s);
  RowMatrix qd = RowMatrix::Zero(kLanes, 4), efforts(kLanes, 2), multipliers(kLanes, 2);
  InverseDynamicsBatchWorkspace ws(m);
  expect_row_refused([&] { inverse_dynamics_batch(m, q, qd, qd, ws, efforts, multipliers); }, 1,
                     "singular configuration");
  EXPECT_EQ(lane_rows_done(ws), kLanes - 1);
}

// At the same pose J_p is singular: the passive rates are not determined by
// the actuated ones. Rates that already close the loops (at rest) are kept;
// others are refused, naming the singularity and the residual.
TEST(GeneralRuntime, ConsistentRatesAtTheFivebarsTypeIIPoseKeepRatesThatCloseTheLoops) {
  const Model m(models::fivebar());
  const double pi = std::acos(-1.0);
  Eigen::VectorXd q_s(4);
  q_s << pi, 0, -pi, pi;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  EXPECT_EQ(consistent_rates(m, q_s, zero), zero);
  const Eigen::VectorXd qd = consistent_rates(m, q_s, zero), qdd = consistent_accelerations(m, q_s, qd, zero);
  EXPECT_LE((constraint_jacobian(m, q_s) * qdd + constraint_bias(m, q_s, qd)).cwiseAbs().maxCoeff(), 1e-12);
  // A rate of the passive coordinates along J_p's null vector (a motion the
  // motors do not determine there) closes the loops too, and is kept as given.
  const CoordinateRoles roles = coordinate_roles(m);
  // J_p at a pose, and the passive motion along its last right singular vector.
  const auto passive_block = [&](const Eigen::VectorXd& at) {
    const RowMatrix J = constraint_jacobian(m, at);
    Eigen::MatrixXd Jp(J.rows(), roles.loop_passive.size());
    for (std::size_t k = 0; k < roles.loop_passive.size(); ++k) Jp.col(k) = J.col(roles.loop_passive[k]);
    return Jp;
  };
  const auto null_motion = [&](const Eigen::VectorXd& at) {
    const Eigen::MatrixXd Jp = passive_block(at);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jp, Eigen::ComputeFullV);
    Eigen::VectorXd v = zero;
    for (std::size_t k = 0; k < roles.loop_passive.size(); ++k)
      v[roles.loop_passive[k]] = svd.matrixV()(static_cast<Eigen::Index>(k), Jp.cols() - 1);
    return v;
  };
  {
    const Eigen::VectorXd self_motion = null_motion(q_s);
    ASSERT_LT((constraint_jacobian(m, q_s) * self_motion).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(consistent_rates(m, q_s, self_motion), self_motion);
  }
  // A rate of an actuated joint moves the loop out of its singular pose in a
  // way J_p cannot follow: refused.
  Eigen::VectorXd moving = zero;
  moving[roles.actuated[0]] = 1;
  try {
    const Eigen::VectorXd r = consistent_rates(m, q_s, moving);
    ADD_FAILURE() << "accepted: " << r.transpose();
  } catch (const KinematicsError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("consistent rates: the constraint Jacobian's block of the passive loop coordinates has rank 1 of "
                     "2: a singular configuration (forward, type II); the given rates do not satisfy the constraints "
                     "either (max residual "), std::string::npos) << w;
  }
  // Away from it the passive rates are solved for as before.
  Eigen::VectorXd qa(2);
  qa << pi - 0.3, 0.3;
  const Eigen::VectorXd q = assemble(m, qa, q_s).q;
  EXPECT_LE((constraint_jacobian(m, q) * consistent_rates(m, q, moving)).cwiseAbs().maxCoeff(), 1e-12);
  // Next to it (sigma_min/sigma_max of J_p below 1e-10, inverse dynamics'
  // limit): refused too. Before, the rank-revealing solve counted J_p as
  // regular and returned passive rates of order one along its null vector
  // (a user's 3-RPS at a pitchfork singularity).
  {
    const Eigen::VectorXd near = q_s + 1e-12 * null_motion(q_s);
    const Eigen::VectorXd sv = passive_block(near).jacobiSvd().singularValues();
    ASSERT_GT(sv[sv.size() - 1], 0.0);
    ASSERT_LT(sv[sv.size() - 1] / sv[0], 1e-10);
    ASSERT_LE(constraints(m, near).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_THROW(consistent_rates(m, near, moving), KinematicsError);
  }
}

// Rates of a pose that is not assembled, and accelerations of rates that are
// not those of a motion, mean nothing: refused, with the residual. Before,
// both returned numbers.
TEST(GeneralRuntime, ConsistentRatesAndAccelerationsRefuseAnUnassembledPoseOrInconsistentRates) {
  const Model m(models::fivebar());
  const Eigen::VectorXd q = m.reference_pose(), zero = Eigen::VectorXd::Zero(m.nq());
  Eigen::VectorXd given = zero;
  given[coordinate_roles(m).actuated[0]] = 1;
  const auto message = [](auto f) {
    try {
      f();
    } catch (const KinematicsError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const Eigen::VectorXd off = q + Eigen::VectorXd::Constant(m.nq(), 0.01);
  EXPECT_NE(message([&] { consistent_rates(m, off, given); })
                .find("consistent rates: q does not satisfy the constraints (max |Gamma| = "),
            std::string::npos);
  EXPECT_NE(message([&] { consistent_accelerations(m, off, zero, zero); })
                .find("consistent accelerations: q does not satisfy the constraints"),
            std::string::npos);
  EXPECT_NE(message([&] { consistent_accelerations(m, q, given, zero); })
                .find("consistent accelerations: qd violates the velocity constraints (max |J qd| = "),
            std::string::npos);
  // With consistent rates they work as before.
  const Eigen::VectorXd qd = consistent_rates(m, q, given), qdd = consistent_accelerations(m, q, qd, zero);
  EXPECT_LE((constraint_jacobian(m, q) * qdd + constraint_bias(m, q, qd)).cwiseAbs().maxCoeff(), 1e-12);
}

// Forward dynamics at the same pose: the loop's x row of J is rounding noise
// (1e-16 of the other row). Equilibrated, that noise row constrained the
// accelerations along a direction of rounding: at rest they came out
// [35.6, -35.6, -59.3, 59.3] rad/s^2, with a multiplier of 7e15. There they
// have no value: their limit depends on the way there, [71.2, -71.2, -13.1,
// 13.1] along (pi - d, d) and [64.8, -80.5, -20.5, 25.8] along (pi + d, 0),
// from either side. Now refused, naming the constraint; near the pose the
// accelerations are accepted and are those of an independent null-space
// solve (the motion through it, with a stage 1.7e-7 rad away, is the
// README's Python sample).
TEST(GeneralRuntime, ForwardDynamicsRefusesTheFivebarsTypeIISingularity) {
  const Model m(models::fivebar());
  const double pi = std::acos(-1.0);
  Eigen::VectorXd q_s(4);
  q_s << pi, 0, -pi, pi;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4), u = Eigen::VectorXd::Zero(2);
  try {
    const ForwardDynamicsResult r = forward_dynamics(m, q_s, zero, u);
    ADD_FAILURE() << "accepted: qdd " << r.qdd.transpose() << ", multipliers " << r.multipliers.transpose();
  } catch (const SingularConfigurationError& e) {
    EXPECT_GT(e.condition(), 1e15);
    EXPECT_NE(std::string(e.what()).find("singular configuration, the constraint 'loop_x' no longer sees the "
                                         "coordinates"), std::string::npos) << e.what();
  }
  for (KktSolver solver : {KktSolver::Structured, KktSolver::Lu}) {  // the row test comes before either solve
    ForwardDynamicsOptions o;
    o.kkt_solver = solver;
    try {
      forward_dynamics(m, q_s, zero, u, o);
      ADD_FAILURE() << "accepted with solver " << static_cast<int>(solver);
    } catch (const SingularConfigurationError& e) {
      EXPECT_NE(std::string(e.what()).find("'loop_x' no longer sees"), std::string::npos) << e.what();
    }
  }
  // Towards it along two ways, from either side (d = 1e-5 and more: nearer,
  // assembly stops at |Gamma| = O(d^2) below its tolerance, off the mode):
  // accepted, each the null-space solve q'' = N (N^T M N)^-1 N^T (-g) at rest
  // (N spans J's null space), and the two ways' limits apart.
  const auto null_space_accelerations = [&](const Eigen::VectorXd& q) {
    const Eigen::MatrixXd N = null_space(constraint_jacobian(m, q));
    const Eigen::MatrixXd M = mass_matrix(m, q);
    return Eigen::VectorXd(N * (N.transpose() * M * N).ldlt().solve(-N.transpose() * gravity(m, q)));
  };
  Eigen::VectorXd limit[2];
  for (int way = 0; way < 2; ++way)
    for (double d : {1e-3, -1e-3, 1e-5, -1e-5}) {
      Eigen::VectorXd qa(2);
      if (way == 0) qa << pi - d, d;
      else qa << pi + d, 0;
      const Eigen::VectorXd q = assemble(m, qa, q_s).q;
      const ForwardDynamicsResult r = forward_dynamics(m, q, zero, u);
      const Eigen::VectorXd expected = null_space_accelerations(q);
      EXPECT_LT((r.qdd - expected).norm(), 1e-10 * expected.norm()) << "way " << way << ", d = " << d;
      EXPECT_GT(r.multipliers.cwiseAbs().maxCoeff(), 1.0 / std::abs(d));  // the multiplier grows as 1/d
      limit[way] = r.qdd;
    }
  EXPECT_GT((limit[0] - limit[1]).norm(), 0.1 * limit[0].norm()) << limit[0].transpose() << " | " << limit[1].transpose();
  // A batch of regular rows and the singular one (kLanes rows: one lane-wise
  // call): the error names row 1, whose lane was left to the single call, and
  // row 0 is the single call's.
  const RowMatrix q = regular_and_type_ii_poses(m, q_s);
  RowMatrix qd = RowMatrix::Zero(kLanes, 4), efforts = RowMatrix::Zero(kLanes, 2), qdd(kLanes, 4),
            multipliers(kLanes, 2);
  ForwardDynamicsBatchWorkspace ws(m);
  expect_row_refused([&] { forward_dynamics_batch(m, q, qd, efforts, ws, qdd, multipliers); }, 1,
                     "'loop_x' no longer sees");
  EXPECT_EQ(lane_rows_done(ws), kLanes - 1);
  const ForwardDynamicsResult r0 = forward_dynamics(m, q.row(0).transpose(), zero, u);
  EXPECT_EQ(Eigen::VectorXd(qdd.row(0).transpose()), r0.qdd);
  // An infinite limit skips the conditioning, this test too.
  ForwardDynamicsOptions unchecked;
  unchecked.max_condition = std::numeric_limits<double>::infinity();
  EXPECT_NO_THROW(forward_dynamics(m, q_s, zero, u, unchecked));
}

// A singular point of a four-bar that is not Grashof (a 0.2 m crank): moving
// its rocker through its range takes the mechanism through the pose where
// coupler and rocker line up, a forward (type II) point where the crank
// reverses. The path is written by hand (circle intersections), det J_p's
// sign change along it locates the point, and there coupler and rocker are
// parallel.
TEST(GeneralRuntime, PathSingularityOfAFourbarIsTheCouplerRockerAlignment) {
  Model fb = Model(models::fourbar()).with_parameter("l1", 0.2);
  const double l0 = fb.parameter("l0"), l1 = fb.parameter("l1"), l2 = fb.parameter("l2"), l3 = fb.parameter("l3");
  auto path = [&](double theta3) {
    const Eigen::Vector2d R(l0 + l3 * std::cos(theta3), l3 * std::sin(theta3));
    // Crank end C on |C| = l1 and |C - R| = l2, the branch above the line O-R.
    const double d = R.norm(), a = (l1 * l1 - l2 * l2 + d * d) / (2 * d), h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
    const Eigen::Vector2d e = R / d, n(-e.y(), e.x());
    const Eigen::Vector2d C = a * e + h * n;
    Eigen::VectorXd q(3);
    q[0] = std::atan2(C.y(), C.x());
    q[1] = std::atan2(R.y() - C.y(), R.x() - C.x()) - q[0];
    q[2] = theta3;
    return wrap_angles(fb, q);
  };
  // The hand-written path closes the loop.
  for (double t : {4.5, 5.3, 6.1}) EXPECT_LT(constraints(fb, path(t)).cwiseAbs().maxCoeff(), 1e-13);
  const PathSingularities r = locate_path_singularities(fb, path, 4.5, 6.2, 0.01);
  ASSERT_FALSE(r.points.empty()) << "no sign change of det J_p along the rocker sweep";
  for (const auto& p : r.points) {
    EXPECT_EQ(p.kind, "forward (type II)");
    EXPECT_LT(p.measures.forward.ratio(), 1e-8);
    const double c = p.q[0] + p.q[1], k = p.q[2];  // coupler and rocker directions
    EXPECT_LT(std::fabs(std::sin(c - k)), 1e-8) << "t = " << p.t;
  }
  EXPECT_EQ(r.reached, 6.2);
  EXPECT_EQ(r.stopped, "");
  // The smallest ratio met is one at a pose visited: at most the located
  // point's and every step's, and the measure of its own t's pose.
  double grid_smallest = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 170; ++i)
    grid_smallest = std::min(grid_smallest, singularity_measures(fb, path(std::min(6.2, 4.5 + i * 0.01))).forward.ratio());
  EXPECT_LE(r.smallest_forward_ratio, grid_smallest);
  EXPECT_LE(r.smallest_forward_ratio, r.points[0].measures.forward.ratio());
  EXPECT_EQ(singularity_measures(fb, path(r.smallest_forward_t)).forward.ratio(), r.smallest_forward_ratio);
  EXPECT_EQ(singularity_measures(fb, path(r.smallest_inverse_t)).inverse.ratio(), r.smallest_inverse_ratio);

  // A path that leaves the workspace after the singular point: the walk
  // keeps what it found, stops at the last step with a pose and says why.
  auto leaving = [&](double t) {
    if (t > 6.0) throw KinematicsError("no pose beyond 6");
    return path(t);
  };
  const PathSingularities cut = locate_path_singularities(fb, leaving, 4.5, 6.2, 0.01);
  ASSERT_EQ(cut.points.size(), r.points.size());  // J_p regular at the last pose: no point there
  EXPECT_FALSE(cut.points.back().end);
  EXPECT_EQ(cut.points[0].t, r.points[0].t);
  EXPECT_NEAR(cut.reached, 6.0, 1e-12);
  EXPECT_EQ(cut.stopped, "no pose beyond 6");
  // None at t0: nothing walked.
  const PathSingularities none = locate_path_singularities(fb, leaving, 6.1, 6.2, 0.01);
  EXPECT_TRUE(none.points.empty());
  EXPECT_TRUE(std::isnan(none.reached));
  EXPECT_TRUE(std::isnan(none.smallest_forward_t));
  EXPECT_EQ(none.stopped, "no pose beyond 6");

  // No pose inside the step that holds the point (but at both its ends): the
  // point is kept, only bracketed, and says so by its bracket.
  const double t_star = r.points[0].t;
  const double ta = 4.5 + std::floor((t_star - 4.5) / 0.01) * 0.01;
  ASSERT_GT(t_star - ta, 0.0005);
  ASSERT_LT(t_star - ta, 0.0095);
  auto holed = [&](double t) {
    if (t > ta + 0.0005 && t < ta + 0.0095) throw KinematicsError("a hole around the point");
    return path(t);
  };
  const PathSingularities h = locate_path_singularities(fb, holed, 4.5, 6.2, 0.01);
  ASSERT_EQ(h.points.size(), r.points.size());
  EXPECT_EQ(h.stopped, "");
  EXPECT_EQ(h.reached, 6.2);
  EXPECT_GT(h.points[0].t_high - h.points[0].t_low, 1e-10);
  EXPECT_LE(h.points[0].t_low, t_star);
  EXPECT_GE(h.points[0].t_high, t_star);
  EXPECT_EQ(h.points[0].t, h.points[0].t_low);
  EXPECT_TRUE(h.points[0].gap);
  EXPECT_FALSE(r.points[0].gap);
  // Its clearance: the smaller J_p ratio at the bracket's ends.
  EXPECT_EQ(h.points[0].clearance, std::min(singularity_measures(fb, path(h.points[0].t_low)).forward.ratio(),
                                            singularity_measures(fb, path(h.points[0].t_high)).forward.ratio()));
  EXPECT_EQ(r.points[0].clearance, 0.0);
  // Located: its bracket is within the tolerance.
  EXPECT_LE(r.points[0].t_high - r.points[0].t_low, 1e-10);

  // A path that jumps to the other branch (the crank end mirrored across the
  // line O-R) at t_switch, away from the point: det J_p changes sign across
  // the jump (mirror poses have opposite orientation), but it is no singular
  // point. The jump is reported as such, at t_switch, by the crank's change
  // between the branches computed here; the singular point stays.
  auto branch = [&](double theta3, double side) {
    const Eigen::Vector2d R(l0 + l3 * std::cos(theta3), l3 * std::sin(theta3));
    const double d = R.norm(), a = (l1 * l1 - l2 * l2 + d * d) / (2 * d), h = std::sqrt(std::max(0.0, l1 * l1 - a * a));
    const Eigen::Vector2d e = R / d, n(-e.y(), e.x());
    const Eigen::Vector2d C = a * e + side * h * n;
    Eigen::VectorXd q(3);
    q[0] = std::atan2(C.y(), C.x());
    q[1] = std::atan2(R.y() - C.y(), R.x() - C.x()) - q[0];
    q[2] = theta3;
    return wrap_angles(fb, q);
  };
  ASSERT_LT((branch(5.0, 1) - path(5.0)).norm(), 1e-15);
  // A switch where the branches' det J_p have opposite signs, 0.05 or more from t_star.
  double t_switch = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 120 && std::isnan(t_switch); ++k) {
    const double t = 4.5137 + 0.0137 * k;
    if (std::fabs(t - t_star) > 0.05 && singularity_measures(fb, path(t)).forward_determinant *
                                                singularity_measures(fb, branch(t, -1)).forward_determinant < 0)
      t_switch = t;
  }
  ASSERT_FALSE(std::isnan(t_switch)) << "det J_p has the same sign on both branches";
  auto jumping = [&](double t) { return t < t_switch ? path(t) : branch(t, -1); };
  EXPECT_LT(constraints(fb, branch(t_switch, -1)).cwiseAbs().maxCoeff(), 1e-13);
  const PathSingularities j = locate_path_singularities(fb, jumping, 4.5, 6.2, 0.01);
  ASSERT_EQ(j.discontinuities.size(), 1u);
  const PathDiscontinuity& d = j.discontinuities[0];
  EXPECT_EQ(d.kind, "forward (type II)");
  EXPECT_LE(d.t_low, t_switch);
  EXPECT_GE(d.t_high, t_switch);
  EXPECT_LE(d.t_high - d.t_low, 1e-10);
  const Eigen::VectorXd jump_by_hand = wrap_angles(fb, branch(t_switch, -1) - path(t_switch));
  Eigen::Index largest;
  jump_by_hand.cwiseAbs().maxCoeff(&largest);
  EXPECT_EQ(d.coordinate, largest);
  EXPECT_NEAR(d.jump, std::fabs(jump_by_hand[largest]), 1e-8);
  EXPECT_LT((d.q_low - path(d.t_low)).norm(), 1e-15);
  EXPECT_LT((d.q_high - branch(d.t_high, -1)).norm(), 1e-15);
  // The genuine point stays, on whichever branch the path is on there.
  ASSERT_FALSE(j.points.empty());
  for (const auto& p : j.points) EXPECT_LT(p.measures.forward.ratio(), 1e-8) << "t = " << p.t;
  EXPECT_TRUE(r.discontinuities.empty());

  // A path that depends on what it gave before (as one seeded from its last
  // pose): once asked beyond 6.1, it gives the other branch below 6.0. The
  // point's pose is the one of its own bisection, on the walked branch, not
  // one asked for after the walk went on.
  bool far = false;
  auto sticky = [&](double t) {
    if (t > 6.1) far = true;
    return far && t < 6.0 ? branch(t, -1) : path(t);
  };
  const PathSingularities st = locate_path_singularities(fb, sticky, 4.5, 6.2, 0.01);
  ASSERT_EQ(st.points.size(), r.points.size());
  EXPECT_EQ(st.points[0].t, t_star);
  EXPECT_LT((st.points[0].q - path(t_star)).norm(), 1e-15);
  EXPECT_LT(st.points[0].measures.forward.ratio(), 1e-8);

  // A path that gives no pose of the mechanism is refused, naming its t.
  auto refusal = [&](const std::function<Eigen::VectorXd(double)>& bad) {
    try {
      locate_path_singularities(fb, bad, 4.5, 6.2, 0.01);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal([&](double t) { return Eigen::VectorXd(path(t).head(2)); }),
            "locate_path_singularities: path(4.5) gave 2 values; expected nq = 3 finite values");
  EXPECT_EQ(refusal([&](double t) { return Eigen::VectorXd(path(t) * std::nan("")); }),
            "locate_path_singularities: path(4.5) gave 3 values, not all finite; expected nq = 3 finite values");
  const double gap = constraints(fb, Eigen::Vector3d(path(4.51) + Eigen::Vector3d(1e-3, 0, 0))).cwiseAbs().maxCoeff();
  ASSERT_GT(gap, 1e-5);
  std::ostringstream expected;
  expected << "locate_path_singularities: path(4.51) is not an assembled pose (max |Gamma| = " << gap
           << ", tolerance 1e-09); expected poses that close the loops";
  EXPECT_EQ(refusal([&](double t) { return Eigen::VectorXd(t > 4.505 ? path(t) + Eigen::Vector3d(1e-3, 0, 0) : path(t)); }),
            expected.str());

  // A step count beyond kMaxPathSteps is refused, not walked as zero steps.
  try {
    locate_path_singularities(fb, path, 4.5, 6.2, 1e-12);
    ADD_FAILURE() << "1.7e12 steps were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "locate_path_singularities: (t1 - t0) / dt = 1.7e+12 steps, more than 1e+07; expected a larger step");
  }
}
}  // namespace
}  // namespace hybridyn::test

namespace hybridyn::test {
namespace {

// Fewer motors than coordinates (the double pendulum's elbow is passive, no
// constraints): a motion the passive joint makes by itself (simulated under
// a known torque) gives that torque back; an arbitrary motion is refused
// naming the passive coordinate.
TEST(GeneralRuntime, UnderActuatedInverseDynamicsAcceptsOnlyConsistentMotions) {
  Model p(models::pendulum());
  ASSERT_EQ(p.nc(), 0);
  ASSERT_EQ(p.nu(), 1);
  auto torque = [](double t) { return 0.8 * std::sin(3 * t); };
  auto u = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& e) { e[0] = torque(t); };
  ForwardDynamicsOptions o;
  o.output_step = 0.05;
  const SimulationResult r = simulate(p, p.reference_pose(), Eigen::VectorXd::Zero(2), 0.5, u, o);
  ForwardDynamicsWorkspace ws(p);
  Eigen::VectorXd qdd(2), lambda(0);
  for (const auto& s : r.samples) {
    forward_dynamics(p, s.q, s.qd, Eigen::VectorXd::Constant(1, torque(s.t)), ws, qdd, lambda);
    const InverseDynamicsResult id = inverse_dynamics(p, s.q, s.qd, qdd);
    EXPECT_NEAR(id.efforts[0], torque(s.t), 1e-9) << "t = " << s.t;
  }
  const SimulationSample& s = r.samples.back();
  Eigen::VectorXd wrong = qdd;
  wrong[p.coordinate_index("theta2")] += 1.0;  // the elbow accelerates with nothing to drive it
  try {
    inverse_dynamics(p, s.q, s.qd, wrong);
    ADD_FAILURE() << "a motion the passive elbow cannot make was accepted";
  } catch (const InconsistentMotionError& e) {
    EXPECT_NE(std::string(e.what()).find("largest on theta2"), std::string::npos) << e.what();
    EXPECT_GT(e.residual(), 1e-3);
  }
}

// A serial arm (no constraints, every joint actuated): the efforts are the
// generated residual itself, and forward dynamics inverts them.
TEST(GeneralRuntime, SerialArmDynamicsWithoutConstraints) {
  Model arm(models::puma560());
  ASSERT_EQ(arm.nc(), 0);
  const Eigen::VectorXd q = arm.reference_pose(), qd = wiggle(Eigen::VectorXd::Zero(6), 1, 0.5),
                        qdd = wiggle(Eigen::VectorXd::Zero(6), 2, 1.0);
  const InverseDynamicsResult id = inverse_dynamics(arm, q, qd, qdd);
  EXPECT_TRUE(near(id.efforts, inverse_dynamics_residual(arm, q, qd, qdd), 1e-13));
  EXPECT_EQ(id.multipliers.size(), 0);
  ForwardDynamicsWorkspace ws(arm);
  Eigen::VectorXd back(6), lambda(0);
  forward_dynamics(arm, q, qd, id.efforts, ws, back, lambda);
  EXPECT_TRUE(near(back, qdd, 1e-10));
  const ForwardDynamicsResult fd = forward_dynamics(arm, q, qd, id.efforts);  // the allocating form, same numbers
  EXPECT_TRUE(near(fd.qdd, back, 0.0));
  EXPECT_EQ(fd.multipliers.size(), 0);
  const SimulationResult r = simulate(arm, q, qd, 0.2, [](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                          Eigen::VectorXd& u) { u.setZero(); });
  const double E0 = r.samples.front().kinetic + r.samples.front().potential;
  for (const auto& s : r.samples) EXPECT_NEAR(s.kinetic + s.potential, E0, 1e-7 * std::max(1.0, std::fabs(E0)));
}
}  // namespace
}  // namespace hybridyn::test

namespace hybridyn::test {
namespace {

// The same four-bar driven by its crank, theta1 = 1 - t, assembled by hand
// (rocker end R on the circles of radius l2 round the crank end C and l3 round
// the rocker pivot P): no pose once |P - C| < l2 - l3, at theta1* =
// acos((l0^2 + l1^2 - (l2 - l3)^2) / (2 l0 l1)) = 0.46049 rad. The walk's
// last pose, bisected to 1e-10, is that edge: a singular point that ends
// the path (PathSingularity::end), J_p singular there.
TEST(GeneralRuntime, PathThatLeavesTheWorkspaceAtAFoldEndsAtASingularPoint) {
  Model fb = Model(models::fourbar()).with_parameter("l1", 0.2);
  const double l0 = fb.parameter("l0"), l1 = fb.parameter("l1"), l2 = fb.parameter("l2"), l3 = fb.parameter("l3");
  auto path = [&](double t) {
    const double theta1 = 1.0 - t;
    const Eigen::Vector2d C(l1 * std::cos(theta1), l1 * std::sin(theta1)), P(l0, 0);
    const double d = (P - C).norm();
    if (d < l2 - l3) throw KinematicsError("the crank end is too near the rocker pivot");
    const double a = (l2 * l2 - l3 * l3 + d * d) / (2 * d), h = std::sqrt(std::max(0.0, l2 * l2 - a * a));
    const Eigen::Vector2d e = (P - C) / d, n(-e.y(), e.x());
    const Eigen::Vector2d R = C + a * e + h * n;
    Eigen::VectorXd q(3);
    q[0] = theta1;
    q[1] = std::atan2(R.y() - C.y(), R.x() - C.x()) - theta1;
    q[2] = std::atan2(R.y(), R.x() - l0);
    return wrap_angles(fb, q);
  };
  for (double t : {0.0, 0.3, 0.5}) EXPECT_LT(constraints(fb, path(t)).cwiseAbs().maxCoeff(), 1e-13);
  const double t_star = 1.0 - std::acos((l0 * l0 + l1 * l1 - (l2 - l3) * (l2 - l3)) / (2 * l0 * l1));
  const PathSingularities r = locate_path_singularities(fb, path, 0.0, 1.0, 0.01);
  ASSERT_EQ(r.points.size(), 1u);
  const PathSingularity& p = r.points[0];
  EXPECT_TRUE(p.end);
  EXPECT_EQ(p.kind, "forward (type II)");
  EXPECT_EQ(p.t, p.t_low);
  EXPECT_LE(p.t_high - p.t_low, 1e-10);
  EXPECT_LE(p.t_low, t_star + 1e-15);
  EXPECT_GE(p.t_high, t_star - 1e-15);
  EXPECT_LT(p.measures.forward.ratio(), 1e-4);
  EXPECT_EQ(p.q, path(p.t));
  EXPECT_EQ(r.stopped, "the crank end is too near the rocker pivot");
  EXPECT_NEAR(r.reached, 0.53, 1e-12);  // the walk's last step with a pose
  // The smallest ratio met is the end's.
  EXPECT_EQ(r.smallest_forward_ratio, p.measures.forward.ratio());
}

// A five-bar whose crank theta1 turns a whole revolution, each pose assembled
// from the reference pose (a fixed seed): Newton lands in another working
// mode where the seed's basin changes, and det J_p and det J_a change sign
// across those jumps without passing through zero. None is a singular point:
// J_p and J_a are far from singular on both sides, and following the same
// motion by continuation (each pose seeded from the previous) crosses no
// sign change at all.
// The minima of sigma_min/sigma_max are searched, the determinants' are not:
// a path standing still (both ratios constant) is asked exactly once per
// step, whatever the signs of det J_p and det J_a (a negative determinant was
// once taken for a minimum below the search's limit, at every step). A path
// that passes near a singular pose (a V-shaped minimum between two steps)
// gets the search.
TEST(GeneralRuntime, PathWalkSearchesTheRatiosMinimaOnly) {
  const Model fb(models::fivebar());
  const double pi = std::acos(-1.0);
  Eigen::VectorXd mirrored = fb.reference_pose();
  mirrored[2] = -mirrored[2], mirrored[3] = -mirrored[3];  // the elbows the other way
  const CoordinateRoles roles = coordinate_roles(fb);
  Eigen::VectorXd qa(2);
  for (int i = 0; i < 2; ++i) qa[i] = mirrored[roles.actuated[i]];
  mirrored = assemble(fb, qa, mirrored).q;
  const SingularityMeasures a = singularity_measures(fb, fb.reference_pose()), b = singularity_measures(fb, mirrored);
  ASSERT_LT(a.forward_determinant * b.forward_determinant, 0) << "two modes with det J_p of both signs";
  for (const Eigen::VectorXd& q : {fb.reference_pose(), mirrored}) {
    int calls = 0;
    const PathSingularities r = locate_path_singularities(fb, [&](double) { ++calls; return q; }, 0.0, 1.0, 0.01);
    EXPECT_EQ(calls, 101) << "det J_p " << singularity_measures(fb, q).forward_determinant;
    EXPECT_TRUE(r.points.empty());
  }
  // Towards the type II pose (pi, 0) and back, nearest it between two steps.
  const Eigen::VectorXd q_s = (Eigen::VectorXd(4) << pi, 0, -pi, pi).finished();
  int calls = 0;
  Eigen::VectorXd last = q_s;
  auto near = [&](double t) {
    ++calls;
    const double d = 0.05 + 0.3 * std::fabs(t - 0.505);
    Eigen::VectorXd to(2);
    to << pi - d, d;
    return last = assemble(fb, to, last).q;
  };
  const PathSingularities r = locate_path_singularities(fb, near, 0.0, 1.0, 0.01);
  EXPECT_GT(calls, 101 + 20);  // the search
  EXPECT_NEAR(r.smallest_forward_t, 0.505, 1e-8);
  EXPECT_LT(r.smallest_forward_ratio, singularity_measures(fb, near(0.5)).forward.ratio());
}

// With a tool frame the inverse test is the output's: S = [J; J_tool] gains a
// null direction where the tool stands still while a motor moves. On the
// PUMA 560 (no loops: S is the tool's Jacobian), that is the wrist
// singularity q5 = 0, where joints 4 and 6 turn about one axis (their
// columns of the angular Jacobian are equal, a fact of the geometry checked
// here apart from any SVD). The 3PRS-RRP's home pose is such a pose too:
// MODEL.md, "the tool axis coincides with the platform normal, so the hybrid
// inverse kinematics is singular there".
TEST(GeneralRuntime, OutputInverseSingularityIsTheToolStandingStill) {
  const Model puma(models::puma560());
  Eigen::VectorXd q0(6);
  q0 << 0.3, -0.5, 0.4, 0.7, 0.0, -0.2;
  // q5 crosses 0 at t = 0.31234, between the walk's steps.
  auto path = [&](double t) {
    Eigen::VectorXd q = q0;
    q[4] = t - 0.31234;
    return q;
  };
  EXPECT_EQ(output_generic_nullity(puma, path(0.31234)), 0) << "q5 = 0 is singular; the moved poses are not";
  const PathSingularities r = locate_path_singularities(puma, path, 0.0, 1.0, 0.05);
  EXPECT_TRUE(r.inverse_from_output);
  EXPECT_EQ(r.output_nullity, 0);
  ASSERT_EQ(r.points.size(), 1u);
  const PathSingularity& p = r.points[0];
  EXPECT_EQ(p.kind, "inverse (type I)");
  EXPECT_NEAR(p.t, 0.31234, 1e-9);
  EXPECT_LE(p.t_low, p.t);
  EXPECT_GE(p.t_high, p.t);
  EXPECT_LT(p.measures.output.ratio(), kOutputSingularRatio);
  EXPECT_GT(p.measures.output.motor_share, 0.5);
  // Joint axes: the angular rows of the tool's Jacobian.
  auto axes_apart = [&](const Eigen::VectorXd& q) {
    const RowMatrix T = frame_jacobians(puma, q).middleRows(6 * puma.generated().tool_jacobian, 3);
    return (T.col(3) - T.col(5)).norm();
  };
  EXPECT_LT(axes_apart(p.q), 1e-8) << "joints 4 and 6 about one axis";
  EXPECT_GT(axes_apart(path(0.8)), 0.1) << "apart where q5 = 0.49";
  EXPECT_GE(r.smallest_output_ratio, 0.0);
  EXPECT_LE(r.smallest_output_ratio, p.measures.output.ratio());
  // The workspace sweep's allocation-free ratio is the same measure: along
  // q5 (the other coordinates fixed) to rounding, 0 at q5 = 0.
  WorkerPool pool(1);
  GridAxis a;
  a.coordinate = 4, a.first = -0.3, a.last = 0.7, a.count = 11;
  q0[4] = 0;
  const GridSamples g = sample_grid(puma, q0, a, GridAxis{}, {0, 1, 2, 3, 5}, pool);
  EXPECT_EQ(g.output_nullity, 0);
  for (int k = 0; k < g.samples(); ++k) {
    ASSERT_TRUE(g.reachable[k]);
    const double want = singularity_measures(puma, g.q.col(k), {0, false}).output.ratio();
    EXPECT_NEAR(g.output_ratio[k], want, 1e-13 * (1 + want)) << "q5 = " << a.value(k);
  }
  EXPECT_LT(g.output_ratio[3], 1e-15) << "q5 = 0";

  // A pass within 3e-7 of the wrist singularity is no point (its minimum is
  // not far below the steps on either side, as a crossing's is); a path that
  // only touches it is one, located to about sqrt(1e-16) of t, where the
  // ratio is at rounding level.
  for (double gap : {3e-7, 0.0}) {
    auto touch = [&](double t) {
      Eigen::VectorXd q = q0;
      q[4] = 0.5 * (t - 0.51234) * (t - 0.51234) + gap;
      return q;
    };
    const PathSingularities n = locate_path_singularities(puma, touch, 0.0, 1.0, 0.05);
    if (gap > 0) {
      EXPECT_TRUE(n.points.empty()) << n.points.size() << " points, the first at t = " << n.points[0].t;
      EXPECT_NEAR(n.smallest_output_t, 0.51234, 1e-6);
      EXPECT_LT(n.smallest_output_ratio, 1e-6);
    } else {
      ASSERT_EQ(n.points.size(), 1u);
      EXPECT_NEAR(n.points[0].t, 0.51234, 3e-8);
    }
  }

  // The ratio is the robot's shape's, whatever its size: the delta with
  // every length 1e-5 times as long, at the same angles.
  const Model delta(models::delta());
  Model tiny = delta;
  for (int i = 0; i < delta.generated().np; ++i)
    if (std::string(delta.generated().parameter_units[i]) == "m")
      tiny = tiny.with_parameter(delta.generated().parameter_names[i], 1e-5 * delta.parameters()[i]);
  const Eigen::VectorXd qd = delta.reference_pose();
  Eigen::VectorXd qt = qd;  // the same pose: the platform's position 1e-5 times as far
  for (int i = 0; i < delta.nq(); ++i)
    if (!delta.generated().coordinate_is_angle[i]) qt[i] *= 1e-5;
  EXPECT_LT(constraints(tiny, qt).cwiseAbs().maxCoeff(), 1e-5 * 1e-12);
  EXPECT_NEAR(tiny.length_scale(), 1e-5 * delta.length_scale(), 1e-12 * delta.length_scale());
  const OutputTest dt{output_generic_nullity(delta, qd), false};
  EXPECT_EQ(dt.nullity, 0);
  EXPECT_EQ(output_generic_nullity(tiny, qt), 0);
  const double big = singularity_measures(delta, qd, dt).output.ratio(), small = singularity_measures(tiny, qt, dt).output.ratio();
  EXPECT_GT(big, 1e-2);
  EXPECT_NEAR(small, big, 1e-9 * big);

  const Model prs(models::prs3_rrp());
  const OutputTest pose{output_generic_nullity(prs, prs.reference_pose()), false};
  EXPECT_EQ(pose.nullity, 0);
  EXPECT_LT(singularity_measures(prs, prs.reference_pose(), pose).output.ratio(), 1e-14);

  // A model without a tool: J_a's test, as before.
  const Model fb(models::fivebar());
  EXPECT_EQ(output_generic_nullity(fb, fb.reference_pose()), -1);
  EXPECT_FALSE(singularity_measures(fb, fb.reference_pose(), {0, false}).output.available);
  const PathSingularities none = locate_path_singularities(fb, [&](double) { return fb.reference_pose(); }, 0.0, 1.0, 0.1);
  EXPECT_FALSE(none.inverse_from_output);
  EXPECT_EQ(none.output_nullity, -1);
  EXPECT_THROW(output_jacobian(fb, fb.reference_pose()), std::invalid_argument);
}

TEST(GeneralRuntime, JumpsOfAFixedSeedPathAreNoSingularPoints) {
  Model fb(models::fivebar());
  const Eigen::VectorXd q0 = fb.reference_pose();
  auto actuated = [&](double t) { return Eigen::Vector2d(q0[0] + t, q0[1]); };
  auto fixed_seed = [&](double t) { return assemble(fb, actuated(t), q0).q; };
  const PathSingularities r = locate_path_singularities(fb, fixed_seed, 0.0, 6.28, 0.01);
  EXPECT_TRUE(r.points.empty()) << r.points.size() << " points, the first at t = " << r.points[0].t;
  EXPECT_EQ(r.stopped, "");
  // Two jumps, each with both determinants changing sign across it.
  ASSERT_EQ(r.discontinuities.size(), 4u);
  for (std::size_t i = 0; i < 4; i += 2) {
    EXPECT_EQ(r.discontinuities[i].kind, "forward (type II)");
    EXPECT_EQ(r.discontinuities[i + 1].kind, "inverse (type I)");
    EXPECT_NEAR(r.discontinuities[i].t_low, r.discontinuities[i + 1].t_low, 1e-7);
  }
  for (const auto& d : r.discontinuities) {
    EXPECT_GT(d.jump, 0.5) << "t = " << d.t_low;
    EXPECT_LT(d.t_high - d.t_low, 1e-7);
    // Far from singular on both sides: the sign change is the jump's.
    for (const Eigen::VectorXd& q : {d.q_low, d.q_high}) {
      const SingularityMeasures s = singularity_measures(fb, q);
      EXPECT_GT(s.forward.ratio(), 0.1) << "t = " << d.t_low;
      EXPECT_GT(s.inverse.ratio(), 0.1) << "t = " << d.t_low;
    }
  }
  Eigen::VectorXd last = q0;
  double t_last = 0;
  auto continued = [&](double t) {
    if (t < t_last) last = q0, t_last = 0;  // the walk goes forward but for its bisections and searches: restart there
    for (double s = t_last; s < t; s = std::min(t, s + 0.005)) last = assemble(fb, actuated(std::min(t, s + 0.005)), last).q;
    t_last = t;
    return last;
  };
  const PathSingularities c = locate_path_singularities(fb, continued, 0.0, 6.28, 0.01);
  EXPECT_TRUE(c.points.empty());
  EXPECT_TRUE(c.discontinuities.empty());
  EXPECT_GT(c.smallest_forward_ratio, 0.01);
  // The first jump is where the fixed seed leaves the mode the continuation
  // follows from the reference pose: on its left both give the same pose.
  const PathDiscontinuity& first = r.discontinuities[0];
  EXPECT_LT(wrap_angles(fb, first.q_low - continued(first.t_low)).norm(), 1e-9);
  EXPECT_GT(wrap_angles(fb, first.q_high - continued(first.t_high)).norm(), 0.5);

  // A hole (no pose) within 3e-6 of each jump, as Newton from a fixed seed
  // fails near the edge of its basin: the bisection walks round it and
  // still tells the jumps, not singular points.
  auto holed = [&](double t) {
    for (const auto& d : r.discontinuities)
      if (std::fabs(t - d.t_low) < 3e-6) throw KinematicsError("a hole at the jump");
    return fixed_seed(t);
  };
  const PathSingularities h = locate_path_singularities(fb, holed, 0.0, 6.28, 0.01);
  EXPECT_TRUE(h.points.empty()) << h.points.size() << " points, the first at t = " << h.points[0].t;
  EXPECT_EQ(h.discontinuities.size(), 4u);
  // A hole of 1e-3 round each: the bracket cannot shrink enough to tell;
  // the points are only bracketed, and their clearance (far from singular
  // at both ends) says they may as well be jumps.
  auto wide_hole = [&](double t) {
    for (const auto& d : r.discontinuities)
      if (std::fabs(t - d.t_low) < 1e-3) throw KinematicsError("a wide hole at the jump");
    return fixed_seed(t);
  };
  const PathSingularities w = locate_path_singularities(fb, wide_hole, 0.0, 6.28, 0.01);
  ASSERT_EQ(w.points.size(), 4u);
  for (const auto& p : w.points) {
    EXPECT_GT(p.t_high - p.t_low, 1e-3);
    EXPECT_TRUE(p.gap);
    EXPECT_GE(p.clearance, kJumpClearRatio);
  }
}

// The trajectory reader: a natural cubic spline through samples of a smooth
// motion has its derivatives (away from the ends, where the natural end
// condition holds only for zero acceleration); given _dot/_ddot columns are used as given.
TEST(GeneralRuntime, TrajectorySplineAndGivenDerivatives) {
  Model fb(models::fivebar());
  const std::string path = ::testing::TempDir() + "/spline.csv";
  {
    std::ofstream f(path);
    f.precision(17);
    f << "t,theta1,theta2\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.015 * k;
      f << t << "," << std::sin(t) << "," << 0.5 * t * t << "\n";
    }
  }
  const ActuatorTrajectory tr(fb, path);
  Eigen::VectorXd a, ad, add;
  for (double t : {0.7, 1.234, 2.1}) {
    tr.sample(t, a, ad, add);
    EXPECT_NEAR(a[0], std::sin(t), 1e-8);
    EXPECT_NEAR(ad[0], std::cos(t), 1e-6);
    EXPECT_NEAR(add[0], -std::sin(t), 1e-3);
    EXPECT_NEAR(ad[1], t, 1e-6);
  }
  const ActuatorTrajectory given(fb, std::string(HYBRIDYN_SOURCE_DIR) + "/tests/data/fivebar_trajectory.csv");
  given.sample(0.5, a, ad, add);
  EXPECT_NEAR(ad[0], 0.2 * std::cos(1.0), 1e-15);
  EXPECT_NEAR(add[1], 0.72 * std::sin(1.5), 1e-15);
  // Bad files: what was expected and where.
  auto message = [&](const std::string& text) {
    const std::string p = ::testing::TempDir() + "/bad.csv";
    std::ofstream(p) << text;
    try {
      ActuatorTrajectory bad(fb, p);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("t,theta1\n0,1\n1,2\n").find(":1: no column for the actuated coordinate 'theta2'"), std::string::npos);
  // A misspelt column is named.
  EXPECT_NE(message("t,theta1,Theta2\n0,1,2\n1,2,3\n")
                .find(":1: no column for the actuated coordinate 'theta2' (columns that name no actuated coordinate: 'Theta2')"),
            std::string::npos);
  EXPECT_NE(message("t,theta1,theta2\n0,1,2\n0,1,2\n").find(":3: t must increase (0 after 0)"), std::string::npos);
  // Both times as written (the earlier one was printed with six decimals).
  EXPECT_NE(message("t,theta1,theta2\n0.1,1,2\n0.2,1,2\n0.20000000000000001,1,2\n")
                .find(":4: t must increase (0.20000000000000001 after 0.2)"),
            std::string::npos);
  EXPECT_NE(message("t,theta1,theta2\n0,1,nan\n1,1,2\n").find(":2: 'nan' is not a finite number"), std::string::npos);
  EXPECT_NE(message("t,theta1,theta2\n0,1,2\n").find("at least two rows"), std::string::npos);
}

// The smoothing spline: noise filtered out of the derivatives, the
// interpolating spline at lambda = 0, and the least-squares line (computed
// here by the normal equations) as lambda grows without bound.
TEST(GeneralRuntime, TrajectorySmoothingSpline) {
  Model fb(models::fivebar());
  const std::string path = ::testing::TempDir() + "/noisy.csv";
  std::vector<double> ts, ys;
  {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> noise(-1e-4, 1e-4);
    std::ofstream f(path);
    f.precision(17);
    f << "t,theta1,theta2\n";
    for (int k = 0; k <= 200; ++k) {
      const double t = 0.015 * k, y = std::sin(t) + noise(rng);
      ts.push_back(t);
      ys.push_back(y);
      f << t << "," << y << "," << 0.3 * t << "\n";
    }
  }
  // lambda chosen as a user would: the curve departs from the samples by
  // about the noise amplitude (most of it at the natural end t = 3, where
  // sin'' is not zero).
  const ActuatorTrajectory raw(fb, path), smooth(fb, path, 1e-4);
  EXPECT_EQ(raw.smoothing_residual(), 0.0);
  EXPECT_GT(smooth.smoothing_residual(), 0.0);
  EXPECT_LT(smooth.smoothing_residual(), 3e-4);
  double raw_rate = 0, raw_acc = 0, rate = 0, acc = 0;
  Eigen::VectorXd a, ad, add;
  for (double t = 0.5; t <= 2.5; t += 0.0037) {  // away from the natural ends (f'' = 0 there)
    raw.sample(t, a, ad, add);
    raw_rate = std::max(raw_rate, std::abs(ad[0] - std::cos(t)));
    raw_acc = std::max(raw_acc, std::abs(add[0] + std::sin(t)));
    smooth.sample(t, a, ad, add);
    rate = std::max(rate, std::abs(ad[0] - std::cos(t)));
    acc = std::max(acc, std::abs(add[0] + std::sin(t)));
    EXPECT_NEAR(ad[1], 0.3, 1e-9);  // a straight line is left alone
  }
  EXPECT_LT(rate, raw_rate / 5) << "rate error: smoothed " << rate << ", interpolated " << raw_rate;
  EXPECT_LT(acc, raw_acc / 20) << "acceleration error: smoothed " << acc << ", interpolated " << raw_acc;
  EXPECT_LT(acc, 0.05);
  // lambda = 0 is the interpolating spline itself.
  const ActuatorTrajectory zero(fb, path, 0.0);
  Eigen::VectorXd b, bd, bdd;
  raw.sample(1.2345, a, ad, add);
  zero.sample(1.2345, b, bd, bdd);
  EXPECT_EQ(a, b);
  EXPECT_EQ(add, bdd);
  // lambda -> inf: the least-squares line y = c0 + c1 t.
  Eigen::Matrix2d N = Eigen::Matrix2d::Zero();
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Eigen::Vector2d row(1.0, ts[i]);
    N += row * row.transpose();
    r += row * ys[i];
  }
  const Eigen::Vector2d c = N.ldlt().solve(r);
  const ActuatorTrajectory line(fb, path, 1e12);
  for (double t : {0.0, 0.77, 3.0}) {
    line.sample(t, a, ad, add);
    EXPECT_NEAR(a[0], c[0] + c[1] * t, 1e-6) << t;
    EXPECT_NEAR(ad[0], c[1], 1e-6) << t;
  }
  try {
    ActuatorTrajectory bad(fb, path, -1.0);
    ADD_FAILURE() << "a negative smoothing was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected a finite lambda >= 0, got -1"), std::string::npos) << e.what();
  }
}

// Every shipped model: forward dynamics at a state near the reference pose,
// with efforts of order one, against the KKT system solved in extended
// precision (support.hpp), and its residual at rounding level.
TEST(GeneralRuntime, ForwardDynamicsOfEveryModelAgreesWithAnExtendedPrecisionSolve) {
  for (const ModelCase& c : model_cases()) {
    const Model m(*c.generated);
    double worst = 0, worst_residual = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::VectorXd q = test::assemble(m, wiggle(reference(m), k, 0.02));
      const Eigen::VectorXd qd = consistent_rates(m, q, wiggle(Eigen::VectorXd::Zero(m.nq()), k + 7, 0.3));
      const Eigen::VectorXd u = wiggle(Eigen::VectorXd::Zero(m.nu()), k + 3, 1.0);
      const ForwardDynamicsResult fd = forward_dynamics(m, q, qd, u);
      const KktReference ref = kkt_reference(m, q, qd, u);
      worst = std::max(worst, (fd.qdd - ref.qdd).norm() / std::max(ref.qdd.norm(), 1e-300));
      worst_residual = std::max(worst_residual, ref.relative_residual(fd.qdd, fd.multipliers));
    }
    EXPECT_LT(worst, 1e-10) << c.name;
    EXPECT_LT(worst_residual, 1e-15) << c.name;
    std::printf("[ kkt ] %-18s accelerations vs extended precision %.2e, KKT residual %.2e\n", c.name.c_str(), worst,
                worst_residual);
  }
}

// The generator writes forward dynamics' KKT factorization and solve out for
// each model's sparsity (kkt.cpp) where they are small enough; elsewhere the
// runtime's loops run. On every shipped model, at assembled states and at
// states far from any assembly (the generated terms are defined at every q,
// so their zeros are tested where no symmetry of the reference pose helps),
// against the loops on a copy of the descriptor without them
// (WrittenKktComparison, the comparison verify's written_kkt check runs on a
// user's own model): the same
// factors to rounding, with L exactly zero wherever the written code leaves
// it zero (an entry it wrongly took for a structural zero would show there),
// and the same accelerations and multipliers. (Its refinement step is what
// brings the 3PRS-RRP's case-study accelerations within 1e-10 of the
// extended-precision solve, Dynamics.ForwardDynamicsIsAccurateAgainstAnExtendedPrecisionSolve:
// without it they are 1.2e-9 to 8.6e-9 off, measured at stop 38; at the
// states here both solves are at rounding level either way.)
TEST(GeneralRuntime, WrittenKktFactorizationAgreesWithTheLoopsOnEveryModel) {
  int written = 0, looped = 0;
  for (const ModelCase& c : model_cases()) {
    const Model m(*c.generated);
    const bool has = WrittenKktComparison::has_written_kkt(m);
    EXPECT_EQ(has, c.generated->kkt_factor_and_solve_lanes != nullptr) << c.name;
    (has ? written : looped) += 1;
    if (!has) {
      EXPECT_THROW(WrittenKktComparison{m}, std::invalid_argument) << c.name;
      continue;
    }
    WrittenKktComparison compare(m);
    EXPECT_TRUE(compare.pattern_consistent()) << c.name;
    const int nq = m.nq();
    double factor_difference = 0, solution_difference = 0;
    int zeros = 0, compared = 0;
    for (int k = 0; k < 6; ++k) {
      const bool assembled = k < 3;
      const Eigen::VectorXd q = assembled ? test::assemble(m, wiggle(reference(m), k, 0.02))
                                          : wiggle(reference(m), k, 1.0);
      const Eigen::VectorXd qd = assembled ? consistent_rates(m, q, wiggle(Eigen::VectorXd::Zero(nq), k + 7, 0.3))
                                           : wiggle(Eigen::VectorXd::Zero(nq), k + 7, 0.3);
      const Eigen::VectorXd u = wiggle(Eigen::VectorXd::Zero(m.nu()), k + 3, 1.0);
      ForwardDynamicsOptions o;
      o.max_condition = std::numeric_limits<double>::infinity();  // far from any assembly too
      const WrittenKktDifference d = compare.compare(q, qd, u, o);
      EXPECT_EQ(d.refusal, "") << c.name << " state " << k;
      ASSERT_TRUE(d.same_outcome) << c.name << " state " << k;
      if (!d.compared) continue;  // a pivot broke down in both: the LU decided
      ++compared;
      zeros += d.zeros;
      EXPECT_EQ(d.zeros_violated, 0) << c.name << " state " << k;
      factor_difference = std::max(factor_difference, d.factors);
      solution_difference = std::max(solution_difference, d.solution);
    }
    // Both factorizations round each entry's sum in their own order; the
    // refined solutions then differ by rounding of the solution.
    EXPECT_GE(compared, 5) << c.name << ": too few states factored to compare";
    EXPECT_LT(factor_difference, 1e-12) << c.name;
    EXPECT_LT(solution_difference, 1e-14) << c.name;
    std::printf("[ kkt ] %-18s factors apart by %.2e, solutions by %.2e, %d zeros of L compared\n", c.name.c_str(),
                factor_difference, solution_difference, zeros);
  }
  // Both kinds among the shipped models: the 3PRS-RRP written out, its
  // extended form (9,988 multiplications) factored by the loops.
  EXPECT_NE(models::prs3_rrp().kkt_factor_and_solve, nullptr);
  EXPECT_EQ(models::prs3_rrp_extended().kkt_factor_and_solve, nullptr);
  EXPECT_GT(written, 0);
  EXPECT_GT(looped, 0);
}

// Every shipped model: the structured KKT factorization (the default) is the
// one used, not its LU fallback, and it and the LU are each as accurate as
// the extended-precision solve allows; both kappa_1 estimates are lower
// bounds of the exact kappa_1 of the equilibrated K within a factor of 3; the
// structured solve's upper bound from its factors is above the exact kappa_1
// and, at these regular states, within the default limit, so that the
// estimate is skipped.
TEST(GeneralRuntime, StructuredKktSolveOfEveryModelAgreesWithTheLuAndBoundsTheCondition) {
  for (const ModelCase& c : model_cases()) {
    const Model m(*c.generated);
    double worst = 0, worst_residual = 0, kappa = 0, overestimate = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::VectorXd q = test::assemble(m, wiggle(reference(m), k, 0.02));
      const Eigen::VectorXd qd = consistent_rates(m, q, wiggle(Eigen::VectorXd::Zero(m.nq()), k + 7, 0.3));
      const Eigen::VectorXd u = wiggle(Eigen::VectorXd::Zero(m.nu()), k + 3, 1.0);
      const KktSolveCheck r = check_kkt_solves(m, q, qd, u);
      EXPECT_TRUE(r.structured) << c.name << " state " << k << ": fell back to the LU";
      EXPECT_LT(r.structured_error, 1e-10) << c.name;
      EXPECT_LT(r.lu_error, 1e-10) << c.name;
      EXPECT_LT(r.structured_residual, 1e-15) << c.name;
      EXPECT_LT(r.lu_residual, 1e-15) << c.name;
      for (double e : {r.structured_kappa, r.lu_kappa}) {
        EXPECT_LE(e, r.exact_kappa * (1 + 1e-8)) << c.name << " state " << k;
        EXPECT_GE(e, r.exact_kappa / 3) << c.name << " state " << k;
      }
      // Above kappa_1 of the matrix the computed factors represent: K's to
      // about n u kappa_1 relative; and above the estimate, which the skip
      // relies on.
      const double n = m.nq() + m.nc(), rounding = 1e-15 * n * r.exact_kappa;
      EXPECT_GE(r.condition_bound, r.exact_kappa * (1 - rounding)) << c.name << " state " << k;
      EXPECT_GE(r.condition_bound, r.structured_kappa * (1 - rounding)) << c.name << " state " << k;
      EXPECT_LE(r.condition_bound, kMaxCondition) << c.name << " state " << k;
      EXPECT_FALSE(r.condition_estimated) << c.name << " state " << k;
      worst = std::max({worst, r.structured_error, r.lu_error});
      worst_residual = std::max({worst_residual, r.structured_residual, r.lu_residual});
      kappa = std::max(kappa, r.exact_kappa);
      overestimate = std::max(overestimate, r.condition_bound / r.exact_kappa);
    }
    std::printf("[ kkt ] %-18s structured and LU vs extended precision %.2e, residual %.2e, kappa_1 up to %.2e, "
                "bound up to %.3gx kappa_1\n", c.name.c_str(), worst, worst_residual, kappa, overestimate);
  }
}

// Forward kinematics without a seed follows the reference pose's assembly
// mode (assemble_from). One Newton solve from the reference pose at a crank
// angle 2.5 rad away lands the four-bar in its other mode; the mode is the
// sign of sin(theta3 - theta1 - theta2), the rocker's angle against the
// coupler's (the side of the coupler the rocker pivot lies on).
TEST(GeneralRuntime, AssembleFromTheReferencePoseKeepsItsAssemblyMode) {
  const Model m(models::fourbar());
  const Eigen::VectorXd ref = m.reference_pose();
  const auto mode = [](const Eigen::VectorXd& q) { return std::sin(q[2] - q[0] - q[1]); };
  Eigen::VectorXd a(1);
  a << ref[0] - 2.5;
  const Eigen::VectorXd direct = assemble(m, a, ref).q;
  const FollowedAssembly f = assemble_from(m, a, ref);
  EXPECT_TRUE(f.followed) << f.why;
  EXPECT_GE(f.steps, 50);  // 2.5 rad in steps of at most kFollowStep = 0.05
  EXPECT_LE(f.steps, 51);
  EXPECT_EQ(f.pose.q[0], a[0]);
  EXPECT_LT(constraints(m, f.pose.q).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_GT(mode(f.pose.q) * mode(ref), 0) << f.pose.q.transpose();
  EXPECT_LT(mode(direct) * mode(ref), 0) << direct.transpose();  // the defect the continuation removes
  // Where the line leaves the workspace (the 3PRS-RRP's strokes far apart):
  // one solve from the start, not followed, and the step that failed named
  // (d15 0.87 m from the reference's in steps of 0.05 L, L = 0.6056 m: 29;
  // step 17's d15 = 0.064082 + 0.8715412 * 17 / 29).
  const Model prs(models::prs3_rrp());
  Eigen::VectorXd far(6);
  far << 0.9356232236700424, 0.15216447632605132, -0.032906454811447564, -0.3362363754693054, 0.29314670952726624,
      0.024467622221190772;
  const FollowedAssembly g = assemble_from(prs, far, prs.reference_pose());
  EXPECT_FALSE(g.followed);
  EXPECT_EQ(g.steps, 1);
  EXPECT_NE(g.why.find("step 17 of 29: assembly did not converge in 50 iterations (max |Gamma| = "), std::string::npos)
      << g.why;
  EXPECT_NE(g.why.find("for d15 = 0.574985476, "), std::string::npos) << g.why;
  EXPECT_EQ(g.pose.q, assemble(prs, far, prs.reference_pose()).q);
  // Bad input as assemble says it.
  EXPECT_THROW(assemble_from(m, Eigen::VectorXd::Zero(2), ref), std::invalid_argument);
  Eigen::VectorXd nan(1);
  nan << std::nan("");
  EXPECT_THROW(assemble_from(m, nan, ref), std::invalid_argument);
}

}  // namespace
}  // namespace hybridyn::test

