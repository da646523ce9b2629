// Constrained dynamics: Newton-Euler against Lagrange, power and energy
// balances, passive motion, inverse dynamics fed back through forward
// dynamics, friction, and refusal at singular configurations.
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <sstream>

#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/models.hpp"
#include "hybridyn/prs3/newton_euler.hpp"
#include "hybridyn/prs3/singularity.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

class Dynamics : public ::testing::Test {
 protected:
  Model m{models::prs3_rrp()};
  HybridStructure s = prs3_rrp_structure(m);
  Model with_friction() const {
    return m.with_parameter("c_P", 20.0).with_parameter("c_R", 0.3).with_parameter("c_S", 0.1)
        .with_parameter("c_13", 0.01).with_parameter("c_14", 0.02).with_parameter("c_15", 0.5);
  }
  double singular_time(CaseStudy c) {
    auto path = [&](double t) { return case_sample(m, s, c, t).q; };
    return locate_singularities(m, s, path, 0.0, kCaseDuration, 0.5).front().t;
  }
  static void zero(double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u.setZero(); }
};

TEST_F(Dynamics, NewtonEulerAgreesWithLagrangeAlongBothCaseStudies) {
  // With friction in every joint too: the free-body equations carry it as
  // joint loads, Lagrange through the generated Rayleigh function.
  for (const Model& mm : {m, with_friction()})
    for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
      const double ts = singular_time(c);
      double worst = 0, friction_effect = 0;
      for (double t = 0; t < ts - 1.0; t += 0.5) {
        CaseSample x = case_sample(mm, s, c, t);
        InverseDynamicsResult L = inverse_dynamics(mm, x.q, x.qd, x.qdd);
        NewtonEulerResult N = inverse_dynamics_newton_euler(mm, x.q, x.qd, x.qdd);
        const double scale = std::max(1.0, L.efforts.cwiseAbs().maxCoeff());
        worst = std::max(worst, (L.efforts - N.efforts).cwiseAbs().maxCoeff() / scale);
        friction_effect = std::max(friction_effect, (L.efforts - inverse_dynamics(m, x.q, x.qd, x.qdd).efforts).cwiseAbs().maxCoeff());
      }
      EXPECT_LT(worst, 1e-10) << case_study_name(c);
      // The comparison with friction means something only if friction moves the efforts.
      if (mm.has_friction()) {
        EXPECT_GT(friction_effect, 1e-3) << case_study_name(c);
      }
    }
}

// Forward dynamics as accurate as the problem allows, against the KKT system
// solved in extended precision: at the case-study states, and with inertias
// spread over many orders of magnitude (a featherweight arm, a heavy platform).
// Then fed its own inverse-dynamics efforts, it gives the exact case
// accelerations back to the accuracy of the efforts.
TEST_F(Dynamics, ForwardDynamicsIsAccurateAgainstAnExtendedPrecisionSolve) {
  const Model spread = m.with_parameter("m4", 1e-4).with_parameter("m3", 1e3).with_parameter("m6", 1e-3);
  for (const Model& mm : {m, with_friction(), spread})
    for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
      const double ts = singular_time(c);
      double worst = 0, worst_residual = 0, worst_back = 0, worst_id = 0;
      for (double t = 2.5; t < ts - 2.0; t += 2.5) {  // at t = 0 theta14 = 0 leaves theta13 without inertia
        const CaseSample x = case_sample_with_efforts(mm, s, c, t);
        const ForwardDynamicsResult fd = forward_dynamics(mm, x.q, x.qd, x.efforts);
        const KktReference ref = kkt_reference(mm, x.q, x.qd, x.efforts);
        worst = std::max(worst, (fd.qdd - ref.qdd).norm() / std::max(ref.qdd.norm(), 1e-300));
        worst_residual = std::max(worst_residual, ref.relative_residual(fd.qdd, fd.multipliers));
        worst_back = std::max(worst_back, (fd.qdd - x.qdd).norm() / x.qdd.norm());
        // Inverse dynamics likewise: [J^T B] [lambda; u] = tau - Q_f in extended precision.
        using LMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
        const RowMatrix J = constraint_jacobian(mm, x.q);
        const Eigen::VectorXd tau = inverse_dynamics_residual(mm, x.q, x.qd, x.qdd) - friction_forces(mm, x.q, x.qd);
        LMatrix A = LMatrix::Zero(mm.nq(), mm.nq());
        for (int i = 0; i < mm.nq(); ++i)
          for (int k = 0; k < mm.nc(); ++k) A(i, k) = J(k, i);
        for (int a = 0; a < mm.nu(); ++a) A(mm.generated().actuated_coordinates[a], mm.nc() + a) = 1;
        const Eigen::Matrix<long double, Eigen::Dynamic, 1> sol =
            Eigen::FullPivLU<LMatrix>(A).solve(tau.cast<long double>());
        const Eigen::VectorXd u_ref = sol.tail(mm.nu()).cast<double>(), lambda_ref = sol.head(mm.nc()).cast<double>();
        worst_id = std::max(worst_id, (x.efforts - u_ref).norm() / u_ref.norm());
        worst_id = std::max(worst_id, (x.multipliers - lambda_ref).norm() / lambda_ref.norm());
      }
      EXPECT_LT(worst, 1e-10) << case_study_name(c);
      EXPECT_LT(worst_residual, 1e-15) << case_study_name(c);
      EXPECT_LT(worst_id, 1e-13) << case_study_name(c);
      // Back to the exact case accelerations: the efforts and the generated
      // terms are rounded to double, and the map from them to the
      // accelerations amplifies that by the conditioning of the
      // configuration (the engine of issue 14 reached 7e-9 here).
      EXPECT_LT(worst_back, 3e-8) << case_study_name(c);
      std::printf("[ kkt ] %s, %s: accelerations vs extended precision %.2e, KKT residual %.2e; efforts and "
                  "multipliers vs extended precision %.2e; accelerations vs the exact case accelerations %.2e\n",
                  mm.parameter("m3") > 100 ? "spread inertias" : mm.has_friction() ? "friction" : "paper values",
                  case_study_name(c).c_str(), worst, worst_residual, worst_id, worst_back);
    }
}

// A case sample with its efforts carries those of its own motion, with the
// model's friction, and they are the free-body equations' efforts too.
TEST_F(Dynamics, CaseSampleCarriesTheEffortsOfItsMotion) {
  const Model f = with_friction();
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
    const CaseSample x = case_sample_with_efforts(f, s, c, 25.0);
    const CaseSample plain = case_sample(f, s, c, 25.0);
    EXPECT_EQ(plain.efforts.size(), 0);  // the motion only
    EXPECT_EQ(x.q, plain.q);
    ASSERT_EQ(x.efforts.size(), f.nu());
    ASSERT_EQ(x.multipliers.size(), f.nc());
    const NewtonEulerResult N = inverse_dynamics_newton_euler(f, x.q, x.qd, x.qdd);
    EXPECT_LT((x.efforts - N.efforts).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, N.efforts.cwiseAbs().maxCoeff()))
        << case_study_name(c);
    InverseDynamicsOptions off;
    off.friction = false;
    EXPECT_GT((x.efforts - inverse_dynamics(f, x.q, x.qd, x.qdd, off).efforts).cwiseAbs().maxCoeff(), 1e-3);
  }
  // Where the dynamics is singular the motion is still given, the efforts refused.
  const double ts = singular_time(CaseStudy::Alpha);
  EXPECT_NO_THROW(case_sample(m, s, CaseStudy::Alpha, ts));
  EXPECT_THROW(case_sample_with_efforts(m, s, CaseStudy::Alpha, ts), SingularConfigurationError);
}

// The convenience call and the workspace call apply the model's own friction
// unless told not to; the change is the generalized friction force mapped
// through the same multipliers (checked here on the actuated sliders' own
// term: F_k changes by c_P times the stroke rate, plus the passive joints' share).
TEST_F(Dynamics, InverseDynamicsAppliesTheModelsFrictionUnlessSwitchedOff) {
  Model f = m.with_parameter("c_P", 10.0).with_parameter("c_15", 3.0);
  CaseSample x = case_sample(f, s, CaseStudy::Alpha, 30.0);
  InverseDynamicsResult plain = inverse_dynamics(m, x.q, x.qd, x.qdd);
  InverseDynamicsResult with = inverse_dynamics(f, x.q, x.qd, x.qdd);
  InverseDynamicsOptions off;
  off.friction = false;
  InverseDynamicsResult without = inverse_dynamics(f, x.q, x.qd, x.qdd, off);
  EXPECT_TRUE(near(without.efforts, plain.efforts, 1e-14));
  // Only slider and s15 friction: they act on actuated coordinates directly.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(with.efforts[k] - plain.efforts[k], 10.0 * x.qd[s.actuated[k]], 1e-12);
  EXPECT_NEAR(with.efforts[5] - plain.efforts[5], 3.0 * x.qd[s.actuated[5]], 1e-12);
  EXPECT_GT(std::fabs(with.efforts[0] - plain.efforts[0]), 1e-3);
  InverseDynamicsWorkspace ws(f);
  InverseDynamicsResult r;
  inverse_dynamics(f, x.q, x.qd, x.qdd, ws, r);
  EXPECT_TRUE(near(r.efforts, with.efforts, 1e-14));
}

// Results that double precision cannot hold are refused, and the message
// says which way: an infinity overflowed, a NaN is not a number (inf - inf).
TEST_F(Dynamics, UnrepresentableResultsSayWhatHappened) {
  const Eigen::VectorXd q = reference(m), zero = Eigen::VectorXd::Zero(m.nq());
  auto message = [](const Model& on, const Eigen::VectorXd& at, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    try {
      inverse_dynamics(on, at, qd, qdd);
    } catch (const std::domain_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string nan = message(m, q, Eigen::VectorXd::Constant(m.nq(), 1e200), zero);
  EXPECT_NE(nan.find("are not numbers (NaN)"), std::string::npos) << nan;
  // One force that overflows alone: 2 kg of slider times 1e308 m/s^2 (on the
  // 3PRS-RRP the platform's overflowed weight meets zero lever arms at the
  // reference pose, and 0 inf is NaN).
  const Model slider(hybridyn::models::spring_mass());
  const std::string inf = message(slider, reference(slider), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1e308));
  EXPECT_NE(inf.find("overflowed"), std::string::npos) << inf;
  EXPECT_EQ(inf.find("NaN"), std::string::npos) << inf;
  // An infinite limit skips the condition estimate, nothing else.
  CaseSample x = case_sample(m, s, CaseStudy::Alpha, 10.0);
  InverseDynamicsOptions unchecked;
  unchecked.max_condition = std::numeric_limits<double>::infinity();
  InverseDynamicsResult a = inverse_dynamics(m, x.q, x.qd, x.qdd), b = inverse_dynamics(m, x.q, x.qd, x.qdd, unchecked);
  EXPECT_TRUE(std::isnan(b.condition));
  EXPECT_GT(a.condition, 1.0);
  EXPECT_EQ(a.efforts, b.efforts);
}

TEST_F(Dynamics, MotionResidualsSeeInconsistentRatesAndAccelerations) {
  CaseSample x = case_sample(m, s, CaseStudy::Alpha, 20.0);
  MotionResiduals ok = consistent_motion_residuals(m, x.q, x.qd, x.qdd);
  EXPECT_LT(std::max({ok.position, ok.velocity, ok.acceleration}), 1e-12);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(m.nq()), qdd = Eigen::VectorXd::Zero(m.nq());
  qdd[s.actuated[0]] = 1.0;  // a slider accelerates while the platform stays at rest
  MotionResiduals bad = consistent_motion_residuals(m, x.q, qd, qdd);
  EXPECT_LT(bad.velocity, 1e-15);
  EXPECT_GT(bad.acceleration, 0.1);
  qd[s.actuated[1]] = 1.0;
  EXPECT_GT(consistent_motion_residuals(m, x.q, qd, Eigen::VectorXd::Zero(m.nq())).velocity, 0.1);
}

TEST_F(Dynamics, InverseDynamicsRefusesAtTheSingularPointWithTheConditionNumber) {
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
    const double ts = singular_time(c);
    CaseSample x = case_sample(m, s, c, ts);
    try {
      inverse_dynamics(m, x.q, x.qd, x.qdd);
      ADD_FAILURE() << "efforts at a singular point were accepted";
    } catch (const SingularConfigurationError& e) {
      EXPECT_GT(e.condition(), 1e8);
      EXPECT_NE(std::string(e.what()).find("condition number"), std::string::npos);
    }
    CaseSample y = case_sample(m, s, c, ts - 1.0);
    EXPECT_NO_THROW(inverse_dynamics(m, y.q, y.qd, y.qdd));
  }
}

// Towards a singular KKT matrix: at t = 0 of the case studies theta14 = 0
// leaves theta13 without inertia (M singular, and no constraint sees the
// coordinate). Near it the inertia about theta13 vanishes, which the
// equilibration absorbs (kappa_1 of the scaled K stays about 20); the
// structured factorization stays in use (no fallback), as accurate as the
// extended-precision solve, its condition estimate within a factor of 3 below
// the exact kappa_1; at t = 0 both factorizations refuse. (A type II point
// leaves K regular: J keeps full rank through the actuated columns.) Its
// condition bound is above the exact kappa_1 and the estimate, and proves
// the default limit, so that the estimate does not run.
TEST_F(Dynamics, StructuredKktSolveHoldsUpToASingularKktMatrix) {
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
    const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(m.nu(), -20.0, 30.0);
    for (double t : {1.0, 0.1, 0.01}) {
      const CaseSample x = case_sample(m, s, c, t);
      const KktSolveCheck r = check_kkt_solves(m, x.q, x.qd, u);
      EXPECT_TRUE(r.structured) << case_study_name(c) << " t = " << t;
      EXPECT_LT(r.structured_error, 1e-10) << case_study_name(c) << " t = " << t;
      EXPECT_LT(r.structured_residual, 1e-15) << case_study_name(c) << " t = " << t;
      EXPECT_LE(r.structured_kappa, r.exact_kappa * (1 + 1e-8)) << case_study_name(c) << " t = " << t;
      EXPECT_GE(r.structured_kappa, r.exact_kappa / 3) << case_study_name(c) << " t = " << t;
      EXPECT_GE(r.condition_bound, r.exact_kappa * (1 - 1e-15 * 18 * r.exact_kappa)) << case_study_name(c) << " t = " << t;
      EXPECT_GE(r.condition_bound, r.structured_kappa) << case_study_name(c) << " t = " << t;
      EXPECT_FALSE(r.condition_estimated) << case_study_name(c) << " t = " << t;
      std::printf("[ kkt ] %s, t = %g s: kappa_1 %.3g (estimate %.3g, bound %.3g), structured vs extended "
                  "precision %.2e (LU %.2e), residual %.2e\n", case_study_name(c).c_str(), t, r.exact_kappa,
                  r.structured_kappa, r.condition_bound, r.structured_error, r.lu_error, r.structured_residual);
    }
    // At t = 0 the structured factorization breaks down and the LU, whose
    // bound is infinite (a zero pivot), refuses with its estimate.
    const CaseSample x = case_sample(m, s, c, 0.0);
    ForwardDynamicsWorkspace ws(m);
    Eigen::VectorXd qdd(m.nq()), lambda(m.nc());
    for (KktSolver solver : {KktSolver::Structured, KktSolver::Lu}) {
      ForwardDynamicsOptions o;
      o.kkt_solver = solver;
      try {
        forward_dynamics(m, x.q, x.qd, u, ws, qdd, lambda, o);
        ADD_FAILURE() << "accelerations with a singular KKT matrix were accepted";
      } catch (const SingularConfigurationError& e) {
        EXPECT_GT(e.condition(), o.max_condition);
        EXPECT_EQ(ws.solved_by, KktSolver::Lu);
        EXPECT_TRUE(ws.condition_estimated);
        EXPECT_TRUE(std::isinf(ws.condition_bound));
      }
    }
    // An infinite limit skips the conditioning: no bound, no estimate.
    const CaseSample y = case_sample(m, s, c, 1.0);
    ForwardDynamicsOptions unchecked;
    unchecked.max_condition = std::numeric_limits<double>::infinity();
    forward_dynamics(m, y.q, y.qd, u, ws, qdd, lambda, unchecked);
    EXPECT_TRUE(std::isnan(ws.condition_bound));
    EXPECT_FALSE(ws.condition_estimated);
  }
}

// The structured solve skips the kappa_1 estimate only where its upper bound
// proves kappa_1 within the limit. With a limit between the exact kappa_1 and
// the bound, the estimate runs and accepts (it is a lower bound); with a limit
// below the exact kappa_1 it runs and refuses, with its estimate; the
// accelerations are the same whether or not it ran.
TEST_F(Dynamics, TheConditionEstimateRunsWhereTheBoundDoesNotProveTheLimit) {
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(m.nu(), -20.0, 30.0);
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta})
    for (double t : {5.0, 30.0}) {
      const CaseSample x = case_sample(m, s, c, t);
      const KktSolveCheck r = check_kkt_solves(m, x.q, x.qd, u);
      ASSERT_GT(r.condition_bound, 2 * r.exact_kappa) << "no room for a limit between them";
      ForwardDynamicsWorkspace ws(m);
      Eigen::VectorXd qdd(m.nq()), lambda(m.nc()), qdd_skipped(m.nq()), lambda_skipped(m.nc());
      forward_dynamics(m, x.q, x.qd, u, ws, qdd_skipped, lambda_skipped);
      EXPECT_FALSE(ws.condition_estimated);
      ForwardDynamicsOptions between;
      between.max_condition = std::sqrt(r.condition_bound * r.exact_kappa);
      forward_dynamics(m, x.q, x.qd, u, ws, qdd, lambda, between);
      EXPECT_TRUE(ws.condition_estimated);
      EXPECT_EQ(ws.solved_by, KktSolver::Structured);
      EXPECT_EQ(qdd, qdd_skipped);
      EXPECT_EQ(lambda, lambda_skipped);
      ForwardDynamicsOptions below;
      below.max_condition = r.exact_kappa / 4;
      try {
        forward_dynamics(m, x.q, x.qd, u, ws, qdd, lambda, below);
        ADD_FAILURE() << "a limit below kappa_1 was accepted";
      } catch (const SingularConfigurationError& e) {
        EXPECT_TRUE(ws.condition_estimated);
        EXPECT_NEAR(e.condition(), r.structured_kappa, 1e-9 * r.structured_kappa);
        EXPECT_NE(std::string(e.what()).find("kappa_1 estimate"), std::string::npos) << e.what();
      }
    }
}

// sum u . qd_actuated = d(K + U)/dt (+ dissipated power with friction).
TEST_F(Dynamics, PowerBalanceAlongATrajectory) {
  for (const Model& mm : {m, with_friction()}) {
    for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta})
      for (double t : {5.0, 25.0, 40.0}) {
        CaseSample x = case_sample(mm, s, c, t);
        InverseDynamicsWorkspace ws(mm);
        InverseDynamicsResult r;
        inverse_dynamics(mm, x.q, x.qd, x.qdd, ws, r);
        double power = 0;
        for (std::size_t i = 0; i < s.actuated.size(); ++i) power += r.efforts[i] * x.qd[s.actuated[i]];
        auto E = [&](double tt) {
          CaseSample y = case_sample(mm, s, c, tt);
          return kinetic_energy(mm, y.q, y.qd) + potential_energy(mm, y.q);
        };
        const double h = 1e-3;
        const double dE = (-E(t + 2 * h) + 8 * E(t + h) - 8 * E(t - h) + E(t - 2 * h)) / (12 * h);
        EXPECT_NEAR(power, dE + dissipation_power(mm, x.q, x.qd), 1e-8 * std::max(1.0, std::fabs(power)))
            << case_study_name(c) << " t = " << t;
      }
  }
}

// The Rayleigh function written out from the joint rates (coordinate rates and
// the separately generated passive-angle rates); its gradient by differences
// must be minus the generated friction forces.
TEST_F(Dynamics, FrictionForcesAreMinusTheGradientOfTheRayleighFunction) {
  Model f = with_friction();
  CaseSample x = case_sample(f, s, CaseStudy::Beta, 20.0);
  auto F = [&](const Eigen::VectorXd& qd) {
    Eigen::VectorXd th = derived_rates(f, x.q, qd);
    double sum = 0;
    for (int k = 1; k <= 3; ++k) {
      const std::string ks = std::to_string(k);
      sum += f.parameter("c_P") * std::pow(qd[f.coordinate_index("d" + ks + "5")], 2);
      sum += f.parameter("c_R") * std::pow(th[f.derived_index("theta" + ks + "6")], 2);
      for (const char* j : {"7", "8", "9"}) sum += f.parameter("c_S") * std::pow(th[f.derived_index("theta" + ks + j)], 2);
    }
    sum += f.parameter("c_13") * std::pow(qd[f.coordinate_index("theta13")], 2);
    sum += f.parameter("c_14") * std::pow(qd[f.coordinate_index("theta14")], 2);
    sum += f.parameter("c_15") * std::pow(qd[f.coordinate_index("s15")], 2);
    return sum / 2;
  };
  Eigen::VectorXd Q = friction_forces(f, x.q, x.qd), fd(f.nq());
  for (int j = 0; j < f.nq(); ++j) {
    Eigen::VectorXd e = 1e-4 * Eigen::VectorXd::Unit(f.nq(), j);
    fd[j] = -(F(x.qd + e) - F(x.qd - e)) / 2e-4;  // F is quadratic in qd: exact
  }
  EXPECT_TRUE(near(Q, fd, 1e-9));
  EXPECT_NEAR(dissipation_power(f, x.q, x.qd), 2 * F(x.qd), 1e-10 * F(x.qd));
  EXPECT_GT(F(x.qd), 0.0);
  EXPECT_NEAR(dissipation_power(m, x.q, x.qd), 0.0, 1e-15);  // zero coefficients by default
  EXPECT_FALSE(m.has_friction());
  EXPECT_TRUE(f.has_friction());
}

TEST_F(Dynamics, PassiveMotionConservesEnergyWithBoundedDrift) {
  // The four-bar under gravity, 10 s.
  Model fb(models::fourbar());
  Eigen::VectorXd q = reference(fb), qd = Eigen::VectorXd::Zero(fb.nq());
  SimulationResult r = simulate(fb, q, qd, 10.0, zero);
  const double E0 = r.samples.front().kinetic + r.samples.front().potential;
  for (const auto& p : r.samples) {
    EXPECT_NEAR(p.kinetic + p.potential, E0, 1e-8 * std::fabs(E0)) << "t = " << p.t;
    EXPECT_LT(p.position_drift, 1e-12);
    EXPECT_LT(p.velocity_drift, 1e-12);
  }
  // The 3PRS-RRP coasting without gravity for 10 s (under gravity, with no
  // effort on the sliders, it collapses into a singular configuration within a second).
  // Backward along the alpha sweep at 3 deg/s from 40 deg, the arm spinning:
  // far from the singular point and from theta14 = 0 for the whole run.
  Model free = m.with_parameter("g", 0.0);
  CaseSample x = case_sample(free, s, CaseStudy::Alpha, 40.0);
  x.qd *= -3.0;
  x.qd[m.coordinate_index("theta13")] = 0.5;
  project_onto_constraints(free, x.q, x.qd);
  for (Stabilization st : {Stabilization::Projection, Stabilization::Baumgarte}) {
    ForwardDynamicsOptions o;
    o.stabilization = st;
    o.output_step = 0.1;
    SimulationResult rr = simulate(free, x.q, x.qd, 10.0, zero, o);
    const double K0 = rr.samples.front().kinetic;
    for (const auto& p : rr.samples) {
      EXPECT_NEAR(p.kinetic + p.potential, K0, 1e-7 * K0) << "t = " << p.t;
      EXPECT_LT(p.position_drift, st == Stabilization::Projection ? 1e-12 : 1e-8) << "t = " << p.t;
    }
  }
}

TEST_F(Dynamics, SimulationTimesAndErrorsAreAbsolute) {
  Model fb(models::fourbar());
  Eigen::VectorXd q = assemble(fb, reference(fb)), qd = Eigen::VectorXd::Zero(fb.nq());
  ForwardDynamicsOptions o;
  o.start_time = 10.0;
  o.output_step = 0.1;
  std::vector<double> seen;
  auto efforts = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) {
    seen.push_back(t);
    u.setZero();
  };
  SimulationResult r = simulate(fb, q, qd, 0.5, efforts, o);
  EXPECT_DOUBLE_EQ(r.samples.front().t, 10.0);
  EXPECT_NEAR(r.samples.back().t, 10.5, 1e-12);
  EXPECT_GE(*std::min_element(seen.begin(), seen.end()), 10.0);
  // An effort that jumps without bound: the step size underflows, and the
  // error says so (not "singular configuration") with the absolute time.
  auto wild = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) {
    u.setConstant(t > 10.2 ? 1e6 * std::sin(1e9 * t) : 0.0);
  };
  try {
    simulate(fb, q, qd, 0.5, wild, o);
    ADD_FAILURE() << "an integration whose step underflowed was accepted";
  } catch (const SimulationError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("step size fell below"), std::string::npos) << w;
    EXPECT_NE(w.find("t = 10.2"), std::string::npos) << w;
  }
}

// A state that is no motion of the mechanism is refused before the first
// step, naming the residual and its tolerance; the assembled state with
// consistent rates is accepted.
TEST_F(Dynamics, SimulationFromAStateThatIsNoMotionIsRefused) {
  Model fb(models::fourbar());
  const Eigen::VectorXd q = assemble(fb, reference(fb));
  auto zero = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u.setZero(); };
  auto message = [&](const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
    try {
      simulate(fb, q0, qd0, 0.01, zero);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Eigen::VectorXd bent = q;
  bent[1] += 0.1;  // a passive angle moved: the loop opens
  const double gap = constraints(fb, bent).cwiseAbs().maxCoeff();
  ASSERT_GT(gap, 1e-3);
  std::ostringstream expected;
  expected.precision(3);
  expected << "simulate: the initial state's q does not satisfy the constraints (max |Gamma| = " << gap
           << ", tolerance 1e-09); assemble it first from its actuated values, seeded by it (C++ assemble, Python "
              "forward_kinematics) (or allow an inconsistent start: allow_inconsistent_start; Python "
              "allow_inconsistent=True)";
  EXPECT_EQ(message(bent, Eigen::VectorXd::Zero(fb.nq())), expected.str());
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(fb.nq());
  qd[1] = 1.0;  // a passive rate alone: the loop's length changes
  const std::string w = message(q, qd);
  EXPECT_EQ(w.rfind("simulate: the initial state's qd violates the velocity constraints (max |J qd| = ", 0), 0u) << w;
  EXPECT_NE(w.find("); consistent_rates gives the rates the mechanism can have"), std::string::npos) << w;
  EXPECT_EQ(message(q, consistent_rates(fb, q, qd)), "accepted");
  // Allowed: integrated from where it is (here with projection, which closes the loop at the first step).
  ForwardDynamicsOptions o;
  o.allow_inconsistent_start = true;
  const SimulationResult r = simulate(fb, bent, Eigen::VectorXd::Zero(fb.nq()), 0.01, zero, o);
  EXPECT_EQ(r.samples.front().position_drift, gap);
  EXPECT_LT(r.samples.back().position_drift, 1e-10);
}

TEST_F(Dynamics, ProjectionThatCannotConvergeSaysSo) {
  Model fb(models::fourbar());
  Eigen::VectorXd q = reference(fb), qd = Eigen::VectorXd::Zero(fb.nq());
  // Every link along x: the loop misses by 5 cm along x while every column of
  // J points along y, so a Gauss-Newton step cannot reduce |Gamma|.
  q.setZero();
  try {
    project_onto_constraints(fb, q, qd);
    ADD_FAILURE() << "a failed projection was accepted, |Gamma| = " << constraints(fb, q).cwiseAbs().maxCoeff();
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge: max |Gamma| = "), std::string::npos) << e.what();
  }
}

TEST_F(Dynamics, FrictionDissipatesExactlyTheLostEnergy) {
  Model fb = Model(models::fourbar()).with_parameter("c", 0.02);
  Eigen::VectorXd q = reference(fb), qd = Eigen::VectorXd::Zero(fb.nq());
  SimulationResult r = simulate(fb, q, qd, 5.0, zero);
  const double E0 = r.samples.front().kinetic + r.samples.front().potential;
  EXPECT_GT(r.samples.back().dissipated_work, 1e-3);  // friction did something
  for (const auto& p : r.samples)
    EXPECT_NEAR(p.kinetic + p.potential - E0, -p.dissipated_work, 1e-8 * std::fabs(E0)) << "t = " << p.t;
}

TEST_F(Dynamics, InverseDynamicsEffortsDriveForwardDynamicsAlongTheTrajectory) {
  for (const Model& mm : {m, with_friction()})
    for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
      const double t0 = 10.0;
      CaseSample x0 = case_sample(mm, s, c, t0);
      InverseDynamicsWorkspace ws(mm);
      InverseDynamicsResult idr;
      auto efforts = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) {
        CaseSample x = case_sample(mm, s, c, t0 + t);
        inverse_dynamics(mm, x.q, x.qd, x.qdd, ws, idr);
        u = idr.efforts;
      };
      ForwardDynamicsOptions o;
      o.absolute_tolerance = o.relative_tolerance = 1e-12;
      o.output_step = 0.05;
      // Half a second: the arm's feed-forward motion is open-loop unstable
      // (theta13 has almost no inertia), errors grow about tenfold every 0.15 s.
      SimulationResult r = simulate(mm, x0.q, x0.qd, 0.5, efforts, o);
      for (const auto& p : r.samples) {
        CaseSample want = case_sample(mm, s, c, t0 + p.t);
        EXPECT_TRUE(near(p.q, want.q, 1e-8)) << case_study_name(c) << " t = " << p.t;
        EXPECT_TRUE(near(p.qd, want.qd, 1e-7)) << case_study_name(c) << " t = " << p.t;
      }
    }
}

// The paper's extended formulation (passive angles as coordinates, eq. 62)
// and the reduced one (12 coordinates) are one mechanism: same efforts.
TEST_F(Dynamics, ExtendedAndReducedFormulationsGiveTheSameEfforts) {
  Model ext(models::prs3_rrp_extended());
  // MODEL.md: 12 coordinates plus theta_k6..theta_k9, 6 constraints plus 12 (eq. 62).
  ASSERT_EQ(ext.nq(), 24);
  ASSERT_EQ(ext.nc(), 18);
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta})
    for (double t : {0.0, 15.0, 35.0, 50.0}) {
      CaseSample x = case_sample(m, s, c, t);
      Eigen::VectorXd q(24), qd(24), qdd(24);
      q << x.q, derived(m, x.q);
      qd << x.qd, derived_rates(m, x.q, x.qd);
      ASSERT_LT(constraints(ext, q).cwiseAbs().maxCoeff(), 1e-12);
      ASSERT_LT((constraint_jacobian(ext, q) * qd).cwiseAbs().maxCoeff(), 1e-12);
      // The passive angles' accelerations from the extended constraints.
      RowMatrix J = constraint_jacobian(ext, q);
      qdd << x.qdd, Eigen::VectorXd::Zero(12);
      Eigen::VectorXd rhs = -(J.leftCols(12) * x.qdd) - constraint_bias(ext, q, qd);
      qdd.tail(12) = J.rightCols(12).colPivHouseholderQr().solve(rhs);
      ASSERT_LT((J * qdd + constraint_bias(ext, q, qd)).cwiseAbs().maxCoeff(), 1e-10);
      InverseDynamicsResult reduced = inverse_dynamics(m, x.q, x.qd, x.qdd);
      InverseDynamicsResult extended = inverse_dynamics(ext, q, qd, qdd);
      EXPECT_TRUE(near(extended.efforts, reduced.efforts, 1e-9)) << case_study_name(c) << " t = " << t;
      EXPECT_NEAR(kinetic_energy(ext, q, qd), kinetic_energy(m, x.q, x.qd), 1e-12);
      EXPECT_NEAR(potential_energy(ext, q), potential_energy(m, x.q), 1e-12);
    }
}

TEST_F(Dynamics, KktAccelerationsSatisfyTheEquationsOfMotion) {
  CaseSample x = case_sample(m, s, CaseStudy::Beta, 30.0);
  InverseDynamicsResult idr = inverse_dynamics(m, x.q, x.qd, x.qdd);
  ForwardDynamicsWorkspace ws(m);
  Eigen::VectorXd qdd(m.nq()), lambda(m.nc());
  forward_dynamics(m, x.q, x.qd, idr.efforts, ws, qdd, lambda);
  EXPECT_TRUE(near(qdd, x.qdd, 1e-8));
  EXPECT_TRUE(near(lambda, idr.multipliers, 1e-8));
}

}  // namespace
}  // namespace hybridyn::test
