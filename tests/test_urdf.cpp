// URDF import (hybridyn-gen ROBOT.urdf --closures C.yaml, or a model file with
// a urdf: section) against the shipped native models of the same robots
// (tests/data/urdf/make_urdf.py writes the URDFs from the native files'
// numbers): the same efforts at the same consistent states, the closure
// equations reduced to an independent subset, mobility nq - rank J.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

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
    const Eigen::VectorXd b = inverse_dynamics(urdf, u.q, u.qd, u.qdd).efforts;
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
    const Eigen::VectorXd b = inverse_dynamics(urdf, u.q, u.qd, u.qdd).efforts;
    const double rel = relative_difference(b, a);
    worst = std::max(worst, rel);
    EXPECT_LT(rel, kRelTol) << "state " << s << "\n native: " << a.transpose() << "\n URDF: " << b.transpose();
  }
  std::printf("five-bar with a free pivot (under-actuated import): largest relative effort difference %.3g\n", worst);
}

}  // namespace
}  // namespace hybridyn::test
