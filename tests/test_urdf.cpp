// URDF import (hybridyn-gen ROBOT.urdf --closures C.yaml, or a model file with
// a urdf: section) against native models of the same robots
// (tests/data/urdf/make_urdf.py writes the URDFs from the native files'
// numbers): the same efforts at the same consistent states, the closure
// equations reduced to an independent subset, mobility nq - rank J; a
// spatial RSSR whose ball joints are revolutes through massless links and
// whose rod spins between them (a passive mode).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "hybridyn/assembly.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/model_files.hpp"
#include "hybridyn/models.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

// Both sides evaluate the same mechanics by different routes (other frames,
// other elementary transforms, other constraint rows); 1e-10 would be a
// modelling difference, not round-off.
constexpr double kRelTol = 1e-10;

const GeneratedModel& imported(const std::string& file, const std::string& closures = "") {
  ModelFileOptions o;
  o.generator = HYBRIDYN_GEN;
  o.cache_dir = HYBRIDYN_URDF_CACHE;
  o.closures = closures.empty() ? "" : std::string(HYBRIDYN_SOURCE_DIR) + "/tests/data/urdf/" + closures;
  return *load_model_file(std::string(HYBRIDYN_SOURCE_DIR) + "/tests/data/urdf/" + file, o).model;
}

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

int rank(const RowMatrix& J) {
  if (J.rows() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const auto s = svd.singularValues();
  int r = 0;
  for (int i = 0; i < s.size(); ++i) r += s[i] > 1e-9 * s[0];
  return r;
}

struct State {
  Eigen::VectorXd q, qd, qdd;
};

// A consistent state of the native model near its reference pose: q on the
// constraints, qd in the null space of J, J qdd = -Jdot qd.
State native_state(const Model& m, int s) {
  State st;
  st.q = assemble(m, wiggle(m.reference_pose(), s, 0.05));
  const RowMatrix J = constraint_jacobian(m, st.q);
  const Eigen::MatrixXd N = null_space(J);
  Eigen::VectorXd c(N.cols()), d(N.cols());
  for (int i = 0; i < N.cols(); ++i) {
    c[i] = 0.7 * std::cos(1.3 * i + s);
    d[i] = 2.1 * std::sin(0.9 * i + 2 * s);
  }
  st.qd = N * c;
  st.qdd = N * d - J.completeOrthogonalDecomposition().solve(constraint_bias(m, st.q, st.qd));
  return st;
}

double motion_residual(const Model& m, const State& s) {
  const RowMatrix J = constraint_jacobian(m, s.q);
  double r = constraints(m, s.q).cwiseAbs().maxCoeff();
  if (J.rows()) {
    r = std::max(r, (J * s.qd).cwiseAbs().maxCoeff());
    r = std::max(r, (J * s.qdd + constraint_bias(m, s.q, s.qd)).cwiseAbs().maxCoeff());
  }
  return r;
}

void expect_same_efforts(const char* what, const Model& native, const Model& urdf,
                         State (*to_urdf)(const State&)) {
  double worst = 0;
  for (int s = 0; s < 6; ++s) {
    const State n = native_state(native, s);
    const State u = to_urdf(n);
    EXPECT_LT(motion_residual(urdf, u), 1e-12) << what << ": the state is not consistent on the import";
    const Eigen::VectorXd a = inverse_dynamics(native, n.q, n.qd, n.qdd).efforts;
    const InverseDynamicsResult r = inverse_dynamics(urdf, u.q, u.qd, u.qdd);
    const Eigen::VectorXd& b = r.efforts;
    EXPECT_EQ(r.passive_modes.rows(), urdf.nq());
    EXPECT_EQ(r.passive_modes.cols(), 0) << what << ": as many motors as mobility, no passive mode";
    const double rel = relative_difference(b, a);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRelTol) << what << " state " << s << "\n native: " << a.transpose() << "\n URDF: " << b.transpose();
  }
  std::printf("%s: largest relative effort difference URDF import - native %.3g\n", what, worst);
}

State same(const State& s) { return s; }

// The pin model's fifth coordinate: the end pivot, distal 2 relative to distal 1.
State with_pivot(const State& s) {
  State r;
  auto add = [](const Eigen::VectorXd& v) {
    Eigen::VectorXd w(5);
    w << v, v[1] + v[3] - v[0] - v[2];
    return w;
  };
  r.q = add(s.q);
  r.qd = add(s.qd);
  r.qdd = add(s.qdd);
  return r;
}

TEST(Urdf, FiveBarClosed3dHasTheNativeEfforts) {
  const Model native(models::fivebar());
  const Model urdf(imported("fivebar_3d_model.yaml"));
  ASSERT_EQ(urdf.nq(), 4);
  EXPECT_EQ(urdf.nc(), 2);  // x, y: the z equation is dropped as dependent
  EXPECT_EQ(urdf.nu(), 2);
  EXPECT_EQ(urdf.nq() - rank(constraint_jacobian(urdf, urdf.reference_pose())), 2);
  expect_same_efforts("five-bar, URDF closed '3d'", native, urdf, same);
}

TEST(Urdf, FiveBarClosed6dThroughThePivotJointHasTheNativeEfforts) {
  const Model native(models::fivebar());
  const Model urdf(imported("fivebar_6d_model.yaml"));
  ASSERT_EQ(urdf.nq(), 5);
  EXPECT_EQ(urdf.nc(), 3);  // of 6 equations: x, y and the rotation about z
  EXPECT_EQ(urdf.nq() - rank(constraint_jacobian(urdf, urdf.reference_pose())), 2);
  expect_same_efforts("five-bar, URDF closed '6d' (redundant)", native, urdf, with_pivot);
}

TEST(Urdf, FiveBar6dAgrees3d) {
  const Model a(imported("fivebar_3d_model.yaml")), b(imported("fivebar_6d_model.yaml"));
  expect_same_efforts("five-bar, '6d' import - '3d' import", a, b, with_pivot);
}

TEST(Urdf, MassesOffByManyOrdersStillGiveTheNativeEffortsAndAccelerations) {
  // 650 t proximal links and 0.4 g distal links (the inertias follow): the
  // native file with those masses is the independent side.
  const Model native = Model(models::fivebar()).with_parameters({{"m1", 6.5e5}, {"m2", 4e-4}});
  const Model urdf(imported("fivebar_wild_masses_model.yaml"));
  expect_same_efforts("five-bar, URDF with 650 t and 0.4 g links", native, urdf, same);
  // Forward dynamics of the native efforts: the same accelerations, though
  // M spans nine orders of magnitude.
  double worst = 0;
  for (int s = 0; s < 6; ++s) {
    const State n = native_state(native, s);
    const Eigen::VectorXd u = inverse_dynamics(native, n.q, n.qd, n.qdd).efforts;
    const Eigen::VectorXd a = forward_dynamics(urdf, n.q, n.qd, u).qdd;
    const double rel = relative_difference(a, n.qdd);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRelTol) << "state " << s << "\n requested: " << n.qdd.transpose() << "\n URDF FD: " << a.transpose();
  }
  std::printf("wild masses: largest relative acceleration difference, URDF forward dynamics - native motion %.3g\n", worst);
}

TEST(Urdf, TiltedFourBarWithOffAxisJointsHasTheNativeEfforts) {
  const Model native(models::fourbar());
  const Model urdf(imported("fourbar_tilted_model.yaml"));
  ASSERT_EQ(urdf.nq(), 3);
  EXPECT_EQ(urdf.nc(), 2);
  EXPECT_EQ(urdf.nq() - rank(constraint_jacobian(urdf, urdf.reference_pose())), 1);
  expect_same_efforts("four-bar in a tilted plane, axes off the coordinate axes", native, urdf, same);
}

TEST(Urdf, ZeroPoseIsAssembledOntoTheClosures) {
  // No reference values: the URDF's zero pose (all links along x, the loop
  // open by 0.2 m) is brought onto the closure.
  const Model urdf(imported("fivebar.urdf", "fivebar_3d.yaml"));
  EXPECT_LT(constraints(urdf, urdf.reference_pose()).norm(), 1e-12);
  EXPECT_EQ(urdf.nq() - rank(constraint_jacobian(urdf, urdf.reference_pose())), 2);
  for (int i = 0; i < urdf.nq(); ++i) EXPECT_LE(std::fabs(urdf.reference_pose()[i]), M_PI + 1e-12);  // wrapped
}

// The pin import's pivot link has no mass: its row of M is zero, so the tree's
// M is singular although the closed system is regular (the KKT solve must not
// factor M alone). Forward dynamics of the efforts inverse dynamics gives must
// return the accelerations asked for.
TEST(Urdf, PinImportRoundTripsForwardAndInverseDynamics) {
  const Model native(models::fivebar());
  const Model urdf(imported("fivebar_6d_model.yaml"));
  EXPECT_LT(std::fabs(mass_matrix(urdf, urdf.reference_pose())(4, 4)), 1e-300);
  double worst = 0;
  for (int s = 0; s < 4; ++s) {
    const State st = with_pivot(native_state(native, s));
    const Eigen::VectorXd u = inverse_dynamics(urdf, st.q, st.qd, st.qdd).efforts;
    const Eigen::VectorXd qdd = forward_dynamics(urdf, st.q, st.qd, u).qdd;
    const double err = (qdd - st.qdd).cwiseAbs().maxCoeff() / st.qdd.cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-9) << "state " << s << "\n asked " << st.qdd.transpose() << "\n got " << qdd.transpose();
  }
  std::printf("five-bar '6d' import: forward(inverse(qdd)) - qdd, largest relative %.3g\n", worst);
}

// The same singular M: the structured KKT factorization handles it itself
// (M + B^T B is positive definite where the closed system is regular), as
// accurately as the extended-precision solve, with the LU's condition.
TEST(Urdf, SingularMassMatrixIsSolvedByTheStructuredFactorization) {
  const Model native(models::fivebar());
  const Model urdf(imported("fivebar_6d_model.yaml"));
  for (int s = 0; s < 4; ++s) {
    const State st = with_pivot(native_state(native, s));
    const Eigen::VectorXd u = inverse_dynamics(urdf, st.q, st.qd, st.qdd).efforts;
    const KktSolveCheck r = check_kkt_solves(urdf, st.q, st.qd, u);
    EXPECT_TRUE(r.structured) << "state " << s << ": fell back to the LU";
    EXPECT_LT(r.structured_error, 1e-10) << "state " << s;
    EXPECT_LT(r.structured_residual, 1e-15) << "state " << s;
    EXPECT_LT(r.lu_error, 1e-10) << "state " << s;
    EXPECT_LE(r.structured_kappa, r.exact_kappa * (1 + 1e-8)) << "state " << s;
    EXPECT_GE(r.structured_kappa, r.exact_kappa / 3) << "state " << s;
    std::printf("five-bar '6d' import, state %d: structured vs extended precision %.2e (LU %.2e), residual %.2e, "
                "kappa_1 %.3g (estimates %.3g, LU %.3g)\n", s, r.structured_error, r.lu_error, r.structured_residual,
                r.exact_kappa, r.structured_kappa, r.lu_kappa);
  }
}

// Passive under gravity: K + U conserved to the integrator's tolerance, the
// closures kept at rounding level. 0.15 s: falling from rest, the linkage
// reaches a singular pose (distal links in line) after about 0.2 s.
TEST(Urdf, PassiveSimulationOfAnImportConservesEnergyOnTheClosures) {
  const Model urdf(imported("fivebar_6d_model.yaml"));
  ForwardDynamicsOptions o;
  o.relative_tolerance = o.absolute_tolerance = 1e-11;
  const auto none = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u.setZero(); };
  const SimulationResult r = simulate(urdf, urdf.reference_pose(), Eigen::VectorXd::Zero(urdf.nq()), 0.15, none, o);
  ASSERT_GT(r.samples.size(), 10u);
  const double e0 = r.samples.front().kinetic + r.samples.front().potential;
  double drift = 0, gap = 0, kmax = 0;
  for (const auto& x : r.samples) {
    drift = std::max(drift, std::fabs(x.kinetic + x.potential - e0));
    gap = std::max(gap, constraints(urdf, x.q).cwiseAbs().maxCoeff());
    kmax = std::max(kmax, x.kinetic);
  }
  EXPECT_GT(kmax, 1e-3);  // it does move
  EXPECT_LT(drift, 1e-7 * kmax);
  EXPECT_LT(gap, 1e-12);
  std::printf("five-bar '6d' import, 0.15 s passive: energy drift %.3g J (largest K %.3g J), largest |Gamma| %.3g\n", drift,
              kmax, gap);
}

// Closed '3d' only, the pin five-bar's massless pivot link turns freely: a
// passive internal mode, fewer motors (2) than the mobility (3). Its motion
// needs no force, so inverse dynamics (least squares on [J^T B]) must give
// the native efforts whatever the pivot does.
TEST(Urdf, UnderActuatedImportWithAFreePivotHasTheNativeEfforts) {
  const Model native(models::fivebar());
  const Model urdf(imported("fivebar_pin_3d_model.yaml"));
  ASSERT_EQ(urdf.nq(), 5);
  EXPECT_EQ(urdf.nc(), 2);
  EXPECT_EQ(urdf.nu(), 2);
  EXPECT_EQ(urdf.nq() - rank(constraint_jacobian(urdf, urdf.reference_pose())), 3);
  double worst = 0;
  for (int s = 0; s < 4; ++s) {
    const State n = native_state(native, s);
    State u = with_pivot(n);
    u.q[4] += 0.4 * std::sin(s + 1.0);  // any pivot angle, rate and acceleration
    u.qd[4] = 1.3 * std::cos(2.0 * s);
    u.qdd[4] = -2.2 + s;
    EXPECT_LT(motion_residual(urdf, u), 1e-12);
    const Eigen::VectorXd a = inverse_dynamics(native, n.q, n.qd, n.qdd).efforts;
    const InverseDynamicsResult r = inverse_dynamics(urdf, u.q, u.qd, u.qdd);
    const Eigen::VectorXd& b = r.efforts;
    const double rel = relative_difference(b, a);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRelTol) << "state " << s << "\n native: " << a.transpose() << "\n URDF: " << b.transpose();
    // The one passive mode is the pivot's turning alone.
    ASSERT_EQ(r.passive_modes.cols(), 1);
    EXPECT_EQ(r.passive_modes.col(0), Eigen::VectorXd::Unit(5, 4)) << r.passive_modes.transpose();
  }
  std::printf("five-bar with a free pivot (under-actuated import): largest relative effort difference %.3g\n", worst);
}

// ---- the spatial RSSR (rssr.urdf, rssr_6d.yaml; natively rssr_native.yaml) ----
// q = (theta1, ball1_x, ball1_y, ball1_z, theta3, ball2_x, ball2_y, ball2_z):
// the crank, ball 1 (three revolutes through zero-mass links), the rocker,
// ball 2 (likewise, its last link massless too, closed '6d' on the rod's end).
constexpr int kCrank = 0, kRocker = 4;

const Model& rssr() {
  static const Model m(imported("rssr_model.yaml"));
  return m;
}
const Model& rssr_native() {
  static const Model m(imported("rssr_native.yaml"));
  return m;
}

// A state of the import near its reference pose: assembled, qd on the
// constraints (any spin rate); the native state is its crank and rocker.
State rssr_state(int s) {
  const Model& m = rssr();
  State st;
  st.q = assemble(m, wiggle(m.reference_pose(), s, 0.05));
  const Eigen::MatrixXd N = null_space(constraint_jacobian(m, st.q));
  st.qd = N * Eigen::Vector2d(0.8 * std::cos(1.1 * s + 0.3), 1.5 * std::sin(0.7 * s + 1.0));
  st.qdd = Eigen::VectorXd::Zero(m.nq());
  return st;
}
State crank_and_rocker(const State& u) {
  State n;
  n.q = Eigen::Vector2d(u.q[kCrank], u.q[kRocker]);
  n.qd = Eigen::Vector2d(u.qd[kCrank], u.qd[kRocker]);
  n.qdd = Eigen::Vector2d(u.qdd[kCrank], u.qdd[kRocker]);
  return n;
}

// Sizes: 8 coordinates, 6 closure equations all independent, mobility 2
// (the crank's motion and the rod's spin) with one motor; the tree's M has
// zero rows for ball 2 (only massless links move with it): singular.
TEST(Urdf, SpatialRssrHasAPassiveSpinAndASingularTreeMassMatrix) {
  const Model& m = rssr();
  ASSERT_EQ(m.nq(), 8);
  EXPECT_EQ(m.nc(), 6);
  EXPECT_EQ(m.nu(), 1);
  const Eigen::VectorXd q = m.reference_pose();
  EXPECT_EQ(m.nq() - rank(constraint_jacobian(m, q)), 2);
  const RowMatrix M = mass_matrix(m, q);
  for (int i = 5; i < 8; ++i) EXPECT_EQ(M.row(i).cwiseAbs().maxCoeff(), 0.0) << "row " << i;
  // The passive mode: on the constraints, the crank still, and it is the spin:
  // it moves no point of the rod (the ball centres and the rod's end stay).
  const Eigen::MatrixXd v = passive_modes(m, q);
  ASSERT_EQ(v.rows(), 8);
  ASSERT_EQ(v.cols(), 1);
  EXPECT_LT((constraint_jacobian(m, q) * v).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(v(kCrank, 0), 0.0);
  EXPECT_LT(std::fabs(v(kRocker, 0)), 1e-12);
  const int rod = m.frame_index("rod");
  const auto pose = [&](const Eigen::VectorXd& x) {
    const RowMatrix F = frames(m, x);
    return Eigen::VectorXd(F.row(rod).transpose());
  };
  const Eigen::VectorXd dF = directional(pose, q, v.col(0), 1e-4);
  // Row-major rotation (0..8), then the origin (9..11): the origin stays, the axis x (column 0) stays.
  EXPECT_LT(dF.tail(3).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(std::max({std::fabs(dF[0]), std::fabs(dF[3]), std::fabs(dF[6])}), 1e-9);
  EXPECT_GT(dF.head(9).cwiseAbs().maxCoeff(), 0.1);  // and the rod turns
  std::printf("RSSR import: nq %d, closure equations 6, independent %d, mobility %d, motors %d; passive %s\n",
              m.nq(), m.nc(), m.nq() - rank(constraint_jacobian(m, q)), m.nu(), describe_passive_modes(m, v).c_str());
}

// Forward dynamics (the KKT system, M alone is singular) against the native
// RSSR, whose rod has no spin: the crank and rocker accelerate alike for any
// effort and any spin rate (the spin's momentum is conserved by itself and
// exerts nothing on the crank). Inverse dynamics at the state forward
// dynamics gives (a motion consistent with the spin's own dynamics) returns
// the effort: the round trip, by least squares on [J^T B].
TEST(Urdf, SpatialRssrForwardDynamicsAgreesWithTheNativeAndRoundTrips) {
  const Model& m = rssr();
  const Model& native = rssr_native();
  double worst_fd = 0, worst_trip = 0, worst_lambda = 0, worst_residual = 0;
  for (int s = 0; s < 6; ++s) {
    State u = rssr_state(s);
    const Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 0.4 * std::sin(1.9 * s) - 0.1);
    const ForwardDynamicsResult f = forward_dynamics(m, u.q, u.qd, tau);
    u.qdd = f.qdd;
    EXPECT_LT(motion_residual(m, u), 1e-12) << "state " << s;
    const State n = crank_and_rocker(u);
    EXPECT_LT(std::max(constraints(native, n.q).cwiseAbs().maxCoeff(),
                       (constraint_jacobian(native, n.q) * n.qd).cwiseAbs().maxCoeff()),
              1e-13);
    const Eigen::VectorXd qdd_native = forward_dynamics(native, n.q, n.qd, tau).qdd;
    const double fd = relative_difference(n.qdd, qdd_native);
    worst_fd = std::max(worst_fd, fd);
    EXPECT_LT(fd, kRelTol) << "state " << s << "\n native: " << qdd_native.transpose() << "\n URDF: " << n.qdd.transpose();
    const InverseDynamicsResult r = inverse_dynamics(m, u.q, u.qd, u.qdd);
    const double trip = std::fabs(r.efforts[0] - tau[0]) / std::fabs(tau[0]);
    worst_trip = std::max(worst_trip, trip);
    EXPECT_LT(trip, kRelTol) << "state " << s << ": asked " << tau[0] << ", got " << r.efforts[0];
    EXPECT_EQ(r.passive_modes.cols(), 1);
    // What the least squares left over, recomputed here: tau - J^T lambda - B u at rounding level.
    const Eigen::VectorXd t = inverse_dynamics_residual(m, u.q, u.qd, u.qdd);
    Eigen::VectorXd left = t - constraint_jacobian(m, u.q).transpose() * r.multipliers;
    left[kCrank] -= r.efforts[0];
    const double res = left.cwiseAbs().maxCoeff() / t.cwiseAbs().maxCoeff();
    worst_residual = std::max(worst_residual, res);
    EXPECT_LT(res, 1e-13) << "state " << s;
    // The multipliers are forward dynamics' too (the constraint forces are determined).
    const double lam = relative_difference(r.multipliers, f.multipliers);
    worst_lambda = std::max(worst_lambda, lam);
    EXPECT_LT(lam, 1e-9) << "state " << s;
  }
  std::printf("RSSR import: forward dynamics - native, largest relative %.3g; inverse(forward(tau)) - tau, largest "
              "relative %.3g; multipliers %.3g; residual of [J^T B] relative to tau %.3g\n",
              worst_fd, worst_trip, worst_lambda, worst_residual);
}

// Inverse dynamics at the native model's states: the import's crank effort is
// the native one whatever the spin rate, once the spin's acceleration is the
// one its dynamics gives (found here along the passive mode so that the
// spin's equation holds: a motion that is otherwise the native's).
TEST(Urdf, SpatialRssrInverseDynamicsHasTheNativeEffort) {
  const Model& m = rssr();
  const Model& native = rssr_native();
  double worst = 0;
  for (int s = 0; s < 6; ++s) {
    State u = rssr_state(s);
    // Any crank acceleration: the rest on the constraints, minimum norm.
    const RowMatrix J = constraint_jacobian(m, u.q);
    Eigen::MatrixXd A(7, 8);
    A << J, Eigen::RowVectorXd::Unit(8, kCrank);
    Eigen::VectorXd b(7);
    b << -constraint_bias(m, u.q, u.qd), 1.7 * std::cos(s + 0.2);
    u.qdd = A.completeOrthogonalDecomposition().solve(b);
    // The spin's equation v^T (tau(q, qd, qdd + a v)) = 0 is affine in a.
    const Eigen::VectorXd v = passive_modes(m, u.q).col(0);
    const double r0 = v.dot(inverse_dynamics_residual(m, u.q, u.qd, u.qdd));
    const double r1 = v.dot(inverse_dynamics_residual(m, u.q, u.qd, u.qdd + v));
    u.qdd += (-r0 / (r1 - r0)) * v;
    EXPECT_LT(motion_residual(m, u), 1e-12);
    const State n = crank_and_rocker(u);
    const Eigen::VectorXd a = inverse_dynamics(native, n.q, n.qd, n.qdd).efforts;
    const Eigen::VectorXd e = inverse_dynamics(m, u.q, u.qd, u.qdd).efforts;
    const double rel = relative_difference(e, a);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRelTol) << "state " << s << "\n native: " << a.transpose() << "\n URDF: " << e.transpose();
  }
  std::printf("RSSR import: inverse dynamics - native, largest relative %.3g\n", worst);
}

// A motion the constraints allow but the spin's dynamics do not (a spin
// acceleration no torque can give: no motor acts on it) is refused with the
// residual, naming the passive mode.
TEST(Urdf, SpatialRssrRefusesAMotionInconsistentWithTheSpin) {
  const Model& m = rssr();
  State u = rssr_state(2);
  u.qdd = forward_dynamics(m, u.q, u.qd, Eigen::VectorXd::Constant(1, 0.2)).qdd;
  const Eigen::VectorXd v = passive_modes(m, u.q).col(0);
  u.qdd += 0.5 * v;  // J v = 0: still on the constraints, the crank's acceleration unchanged
  EXPECT_LT(motion_residual(m, u), 1e-12);
  try {
    inverse_dynamics(m, u.q, u.qd, u.qdd);
    FAIL() << "an inconsistent spin acceleration was accepted";
  } catch (const InconsistentMotionError& e) {
    // 0.5 rad/s^2 of spin on the rod's axial inertia 3e-5 kg m^2: about 1.5e-5 N m unmatched, far above rounding.
    EXPECT_GT(e.residual(), 1e-6);
    EXPECT_NE(std::string(e.what()).find("not consistent with the dynamics of the passive modes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mode 1: ball"), std::string::npos) << e.what();
    std::printf("RSSR import, spin acceleration off by 0.5 rad/s^2: refused, residual %.3g N m\n", e.residual());
  }
}

// Passive under gravity, the rod spinning: K + U conserved to the
// integrator's tolerance, the closures at rounding level, and the rod's spin
// rate (its angular velocity along its axis) conserved too: nothing exerts a
// torque about the axis of a rod between two ball joints.
TEST(Urdf, SpatialRssrPassiveSimulationConservesEnergyAndSpin) {
  const Model& m = rssr();
  const Eigen::VectorXd q0 = m.reference_pose();
  const Eigen::VectorXd qd0 = 3.0 * passive_modes(m, q0).col(0);
  ForwardDynamicsOptions o;
  o.relative_tolerance = o.absolute_tolerance = 1e-11;
  const auto none = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u.setZero(); };
  const SimulationResult r = simulate(m, q0, qd0, 0.2, none, o);
  ASSERT_GT(r.samples.size(), 10u);
  const int rod = m.frame_index("rod");
  // The spin rate: (R^T dR/dt)(2, 1), dR/dt by central differences along qd.
  const auto spin = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const auto R = [&](const Eigen::VectorXd& x) {
      const RowMatrix F = frames(m, x);
      Eigen::Matrix3d Rm;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) Rm(i, k) = F(rod, 3 * i + k);
      return Rm;
    };
    const double h = 1e-6;
    const Eigen::Matrix3d dR = (R(q + h * qd) - R(q - h * qd)) / (2 * h);
    return (R(q).transpose() * dR)(2, 1);
  };
  const double e0 = r.samples.front().kinetic + r.samples.front().potential, w0 = spin(q0, qd0);
  double drift = 0, gap = 0, kmax = 0, spin_drift = 0, crank = 0;
  for (const auto& x : r.samples) {
    drift = std::max(drift, std::fabs(x.kinetic + x.potential - e0));
    gap = std::max(gap, constraints(m, x.q).cwiseAbs().maxCoeff());
    kmax = std::max(kmax, x.kinetic);
    spin_drift = std::max(spin_drift, std::fabs(spin(x.q, x.qd) - w0));
    crank = std::max(crank, std::fabs(x.q[kCrank] - q0[kCrank]));
  }
  EXPECT_GT(crank, 0.01);  // the linkage falls, not only the spin
  EXPECT_LT(drift, 1e-7 * kmax);
  EXPECT_LT(gap, 1e-12);
  EXPECT_LT(spin_drift, 1e-6 * std::fabs(w0));
  std::printf("RSSR import, 0.2 s passive with spin %.3g rad/s: energy drift %.3g J (largest K %.3g J), largest |Gamma| "
              "%.3g, spin rate drift %.3g rad/s, crank moved %.3g rad\n",
              w0, drift, kmax, gap, spin_drift, crank);
}

// The URDF's <limit> of each joint in the descriptor: revolute joints'
// bounds, speeds and efforts; continuous joints without bounds, with or
// without a <limit>; infinite where the URDF gives nothing.
TEST(Urdf, JointLimitsAreKeptInTheDescriptor) {
  const GeneratedModel& g = rssr().generated();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(g.coordinate_lower[kCrank], -1.2);
  EXPECT_EQ(g.coordinate_upper[kCrank], 1.5);
  EXPECT_EQ(g.velocity_limits[kCrank], 6.5);
  EXPECT_EQ(g.effort_limits[kCrank], 12);
  EXPECT_EQ(g.coordinate_lower[kRocker], -2.5);
  EXPECT_EQ(g.coordinate_upper[kRocker], 0.5);
  EXPECT_EQ(g.velocity_limits[kRocker], 4);
  EXPECT_EQ(g.effort_limits[kRocker], 0);
  for (int i : {1, 2, 3}) {  // ball 1: continuous, no <limit>
    EXPECT_EQ(g.coordinate_lower[i], -inf);
    EXPECT_EQ(g.coordinate_upper[i], inf);
    EXPECT_EQ(g.velocity_limits[i], inf);
    EXPECT_EQ(g.effort_limits[i], inf);
  }
  for (int i : {5, 6, 7}) {  // ball 2: continuous with <limit effort="0" velocity="20"/>
    EXPECT_EQ(g.coordinate_lower[i], -inf);
    EXPECT_EQ(g.coordinate_upper[i], inf);
    EXPECT_EQ(g.velocity_limits[i], 20);
    EXPECT_EQ(g.effort_limits[i], 0);
  }
  // A native model without limits: all infinite.
  const GeneratedModel& n = rssr_native().generated();
  for (int i = 0; i < n.nq; ++i) EXPECT_EQ(n.coordinate_upper[i], inf);
}

// Joint origins with pitches at and near +-pi/2 (gimbal lock of the URDF's
// roll-pitch-yaw): the imported frames are the products of the rpy the file
// writes, Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) Rz(q), to rounding. urdfdom's
// getRPY rounds a pitch within 4.5e-3 rad of +-pi/2 to +-pi/2: j1's 1.567
// came out as pi/2, its frame 3.8e-3 rad off.
TEST(Urdf, OriginRotationsNearGimbalLockAreKept) {
  const Model m(imported("gimbal_chain.urdf", "gimbal_chain.yaml"));
  struct Origin {
    double x, y, z, roll, pitch, yaw;
  };
  const Origin origins[5] = {{0, 0, 0.1, 0.3, 1.567, 0.2},
                             {0.2, 0, 0, 0.1, 1.5707963267948966, -0.4},
                             {0, 0.15, 0.05, -0.2, -1.5705, 0.7},
                             {0.1, -0.05, 0.2, 0.5, 0.4, -0.3},
                             {0.1, 0, 0, 0, 0.5, 0.5}};
  Eigen::VectorXd q(5);
  q << 0.4, -0.7, 1.1, 0.25, -0.6;
  const RowMatrix F = frames(m, q);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  double worst = 0;
  for (int i = 0; i < 5; ++i) {
    const Origin& o = origins[i];
    T = T * Eigen::Translation3d(o.x, o.y, o.z) * Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()) *
        Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ());
    const int f = m.frame_index("l" + std::to_string(i + 1));
    ASSERT_GE(f, 0);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(F(f, 3 * r + c) - T.linear()(r, c)));
      worst = std::max(worst, std::abs(F(f, 9 + r) - T.translation()[r]));
    }
  }
  EXPECT_LT(worst, 1e-14);
  std::printf("gimbal chain: largest difference of the imported frames from the URDF's rpy products %.3g\n", worst);
}

// A closed mechanism without a motor: nothing to move, so forward
// kinematics from a pose is that pose brought onto the closures (the
// continuation read the largest of an empty vector of actuated steps).
TEST(Urdf, ClosedMechanismWithoutMotorsAssemblesFromItsPose) {
  const Model m(imported("fivebar.urdf", "fivebar_3d_passive.yaml"));
  ASSERT_EQ(m.nu(), 0);
  ASSERT_GT(m.nc(), 0);
  const Eigen::VectorXd none(0), ref = m.reference_pose();
  const FollowedAssembly f = assemble_from(m, none, ref);
  EXPECT_TRUE(f.followed);
  EXPECT_EQ(f.steps, 1);
  EXPECT_EQ(f.pose.q, assemble(m, none, ref).q);
  EXPECT_LT(constraints(m, f.pose.q).cwiseAbs().maxCoeff(), 1e-13);
}

}  // namespace
}  // namespace hybridyn::test
