// Force elements (the model file's forces:) of the shipped spring-loaded
// four-bar (models/fourbar_spring.yaml), each against a computation that does
// not use the generated applied_forces: the spring against finite differences
// of its generated potential and of its length from the generated points; the
// point force against the finite-difference Jacobian of its point; the body
// torque against virtual power with the angular velocity from finite
// differences of the rotation; energy balances along simulations; inverse
// dynamics through forward dynamics.
#include <cmath>
#include <cstdio>

#include "hybridyn/assembly.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

// The shipped model with every load switched off but the ones named.
Model only(std::initializer_list<std::pair<const char*, double>> loads) {
  Model m(models::fourbar_spring());
  for (const char* p : {"ks", "cs", "T0", "Ta", "Fx", "Fy", "Tr"}) m = m.with_parameter(p, 0.0);
  for (const auto& [name, value] : loads) m = m.with_parameter(name, value);
  return m;
}

// Fixed states near the reference pose (on and off the constraints: Q is a
// function of the coordinates alone) and rates.
std::vector<Eigen::VectorXd> poses(const Model& m) {
  const Eigen::VectorXd q0 = m.reference_pose();
  return {q0, wiggle(q0, 1, 0.05), wiggle(q0, 2, 0.1), assemble(m, wiggle(q0, 3, 0.08))};
}
Eigen::VectorXd rates(const Model& m, int s) { return wiggle(Eigen::VectorXd::Zero(m.nq()), s, 0.7); }

Eigen::Vector3d point(const Model& m, const Eigen::VectorXd& q, const char* name) {
  return points(m, q).row(m.point_index(name)).transpose();
}
Eigen::Matrix3d rotation(const Model& m, const Eigen::VectorXd& q, const char* frame) {
  const RowMatrix F = frames(m, q);
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = F(m.frame_index(frame), 3 * i + j);
  return R;
}

TEST(ForceElements, ModelsWithoutForceElementsHaveNone) {
  for (const auto& c : model_cases()) {
    const Model m(*c.generated);
    if (c.name == "fourbar_spring" || c.name == "spring_mass") continue;
    EXPECT_FALSE(m.has_forces()) << c.name;
    EXPECT_EQ(m.generated().nforces, 0) << c.name;
    EXPECT_EQ(m.generated().applied_forces, nullptr) << c.name;
    const Eigen::VectorXd q = m.reference_pose(), qd = rates(m, 1);
    EXPECT_EQ(applied_forces(m, q, qd, 1.0).cwiseAbs().maxCoeff(), 0.0) << c.name;
    EXPECT_EQ(spring_energy(m, q), 0.0) << c.name;
    EXPECT_EQ(damping_power(m, q, qd), 0.0) << c.name;
    EXPECT_EQ(spring_forces(m, q, qd).cwiseAbs().maxCoeff(), 0.0) << c.name;
  }
  const Model m(models::fourbar_spring());
  ASSERT_TRUE(m.has_forces());
  ASSERT_EQ(m.generated().nforces, 4);
  EXPECT_STREQ(m.generated().force_names[0], "spring");
  EXPECT_STREQ(m.generated().force_names[3], "rocker_torque");
}

// Q = -dU/dq - c ldot dl/dq: the potential's gradient by central differences
// of the generated spring_energy, the damping term from the length |B - A|
// of the generated points, differenced.
TEST(ForceElements, SpringForceIsMinusThePotentialGradientPlusDamping) {
  const double c = 3.0;
  const Model m = only({{"ks", 250.0}, {"cs", c}});
  double worst = 0;
  for (std::size_t s = 0; s < poses(m).size(); ++s) {
    const Eigen::VectorXd q = poses(m)[s], qd = rates(m, static_cast<int>(s));
    const Eigen::VectorXd Q = applied_forces(m, q, qd, 0.0);
    auto U = [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, spring_energy(m, x)); };
    auto L = [&](const Eigen::VectorXd& x) {
      return Eigen::VectorXd::Constant(1, (point(m, x, "coupler_mid") - point(m, x, "anchor")).norm());
    };
    Eigen::VectorXd grad_U(m.nq()), grad_l(m.nq());
    for (int j = 0; j < m.nq(); ++j) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(m.nq(), j);
      grad_U[j] = directional(U, q, e, 1e-4)[0];
      grad_l[j] = directional(L, q, e, 1e-4)[0];
    }
    const double ldot = grad_l.dot(qd);
    const Eigen::VectorXd expected = -grad_U - c * ldot * grad_l;
    EXPECT_TRUE(near(Q, expected, 1e-8)) << "state " << s;
    // spring_forces is the spring's part alone, with every other element on.
    const Model all = Model(models::fourbar_spring())
                          .with_parameters({{"ks", 250.0}, {"cs", c}, {"Ta", 0.3}, {"Fx", 1.5}, {"Fy", -2.0}, {"Tr", 0.7}});
    ASSERT_GT((applied_forces(all, q, qd, 0.4) - applied_forces(m, q, qd, 0.4)).cwiseAbs().maxCoeff(), 0.1);
    EXPECT_TRUE(near(spring_forces(all, q, qd), expected, 1e-8)) << "state " << s;
    EXPECT_TRUE(near(spring_forces(m, q, qd), Q, 1e-15)) << "state " << s;
    // The dampers' power c ldot^2, and the potential 1/2 k (l - l0)^2 from the length.
    EXPECT_NEAR(damping_power(m, q, qd), c * ldot * ldot, 1e-9 * std::max(1.0, c * ldot * ldot));
    const double l = L(q)[0];
    EXPECT_NEAR(spring_energy(m, q), 0.5 * 250.0 * (l - 0.15) * (l - 0.15), 1e-12);
    worst = std::max(worst, (Q - expected).cwiseAbs().maxCoeff());
  }
  std::printf("spring Q vs -grad U - c ldot grad l (differences): largest difference %.3g N m\n", worst);
}

// Q = (dp/dq)^T F_W with the point's Jacobian by central differences of the
// generated points and F_W = R_WC [Fx, Fy, 0] (the force is given in the coupler frame).
TEST(ForceElements, PointForceIsTheTransposedPointJacobianTimesTheForce) {
  const Model m = only({{"Fx", 2.5}, {"Fy", -4.0}});
  double worst = 0;
  for (std::size_t s = 0; s < poses(m).size(); ++s) {
    const Eigen::VectorXd q = poses(m)[s];
    Eigen::MatrixXd Jp(3, m.nq());
    for (int j = 0; j < m.nq(); ++j)
      Jp.col(j) = directional([&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return point(m, x, "coupler_end"); },
                              q, Eigen::VectorXd::Unit(m.nq(), j), 1e-4);
    const Eigen::Vector3d F = rotation(m, q, "coupler") * Eigen::Vector3d(2.5, -4.0, 0.0);
    const Eigen::VectorXd expected = Jp.transpose() * F;
    const Eigen::VectorXd Q = applied_forces(m, q, rates(m, 1), 0.3);
    EXPECT_TRUE(near(Q, expected, 1e-9)) << "state " << s;
    worst = std::max(worst, (Q - expected).cwiseAbs().maxCoeff());
  }
  std::printf("point force Q vs (finite-difference J)^T F: largest difference %.3g N m\n", worst);
}

// Virtual power: Q . v = tau . w for every rate v, with [w]x = Rdot R^T and
// Rdot from central differences of the generated rocker rotation along v.
TEST(ForceElements, BodyTorqueDoesTheVirtualPowerOfTheAngularVelocity) {
  const double Tr = 1.7;
  const Model m = only({{"Tr", Tr}});
  const Eigen::Vector3d tau(0, 0, Tr);  // given in world
  double worst = 0;
  for (std::size_t s = 0; s < poses(m).size(); ++s) {
    const Eigen::VectorXd q = poses(m)[s];
    const Eigen::VectorXd Q = applied_forces(m, q, Eigen::VectorXd::Zero(m.nq()), 0.0);
    for (int j = 0; j < m.nq(); ++j) {
      const Eigen::VectorXd v = Eigen::VectorXd::Unit(m.nq(), j);
      const double h = 1e-4;
      const Eigen::Matrix3d Rdot = (-rotation(m, q + 2 * h * v, "rocker") + 8 * rotation(m, q + h * v, "rocker") -
                                    8 * rotation(m, q - h * v, "rocker") + rotation(m, q - 2 * h * v, "rocker")) /
                                   (12 * h);
      const Eigen::Matrix3d W = Rdot * rotation(m, q, "rocker").transpose();
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_NEAR(Q.dot(v), tau.dot(w), 1e-9) << "state " << s << ", rate of " << m.generated().coordinate_names[j];
      worst = std::max(worst, std::fabs(Q.dot(v) - tau.dot(w)));
    }
  }
  std::printf("body torque Q . v vs tau . w (differenced rotation): largest difference %.3g W\n", worst);
}

// The file's rule on a spring's coefficients holds for the values set at run time.
TEST(ForceElements, SpringCoefficientsMustStayNonNegativeAtRunTime) {
  const Model m(models::fourbar_spring());
  for (const auto& [name, what] : {std::pair<const char*, const char*>{"ks", "a stiffness"}, {"ls", "a rest length"},
                                   {"cs", "a damping"}}) {
    try {
      (void)m.with_parameter(name, -1.0);
      ADD_FAILURE() << name << " = -1 was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("parameter " + std::string(name) + " = -1"), std::string::npos) << msg;
      EXPECT_NE(msg.find("spring 'spring' needs " + std::string(what) + " >= 0 (got -1)"), std::string::npos) << msg;
    }
  }
  EXPECT_NO_THROW((void)m.with_parameter("cs", 0.0));
}

// The spring-mass's slider on its anchor (x = 0): a spring of zero length
// has no direction, its force is NaN. Both dynamics say so and name the
// coordinate and the force elements, rather than blaming the state's size.
TEST(ForceElements, ASpringOfZeroLengthIsNamedByTheDynamics) {
  const Model m(models::spring_mass());
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1), zero = Eigen::VectorXd::Zero(1);
  ASSERT_TRUE(applied_forces(m, q, zero, 0.0).hasNaN());
  const std::string expected =
      ": the force elements' generalized forces are not numbers (NaN) on x at this state: a spring of zero length, "
      "or an expression outside its domain (the square root or logarithm of a negative value), or the state's values "
      "too large for double precision; force elements: spring";
  try {
    inverse_dynamics(m, q, zero, zero);
    ADD_FAILURE() << "inverse dynamics accepted a NaN force";
  } catch (const std::domain_error& e) {
    EXPECT_EQ(std::string(e.what()), "inverse dynamics" + expected);
  }
  try {
    forward_dynamics(m, q, zero, zero);
    ADD_FAILURE() << "forward dynamics accepted a NaN force";
  } catch (const std::domain_error& e) {
    EXPECT_EQ(std::string(e.what()), "forward dynamics" + expected);
  }
}

// The drive T0 + Ta sin(w t) on theta1 alone, at the time given.
TEST(ForceElements, GeneralizedForceIsAFunctionOfTime) {
  const Model m = only({{"T0", 0.5}, {"Ta", 0.2}});
  const Eigen::VectorXd q = m.reference_pose(), qd = rates(m, 2);
  for (double t : {0.0, 0.4, 1.3}) {
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(m.nq());
    expected[m.coordinate_index("theta1")] = 0.5 + 0.2 * std::sin(2.0 * t);
    EXPECT_TRUE(near(applied_forces(m, q, qd, t), expected, 1e-15)) << "t = " << t;
  }
}

// Inverse dynamics sees the time too: the drive acts on the actuated theta1
// itself, so the motor's effort changes by exactly -(Ta sin(w t) - Ta sin(0))
// and the multipliers not at all.
TEST(ForceElements, InverseDynamicsSeesTheTimeOfTheForceElements) {
  const Model m = Model(models::fourbar_spring()).with_parameter("Ta", 0.3);
  const Eigen::VectorXd q = m.reference_pose(), qd = consistent_rates(m, q, rates(m, 2));
  const Eigen::VectorXd qdd = consistent_accelerations(m, q, qd, Eigen::VectorXd::Zero(m.nq()));
  InverseDynamicsOptions o;
  const InverseDynamicsResult r0 = inverse_dynamics(m, q, qd, qdd, o);
  const double Ta = m.parameter("Ta"), w = m.parameter("w");
  for (double t : {0.4, 1.3}) {
    o.time = t;
    const InverseDynamicsResult r = inverse_dynamics(m, q, qd, qdd, o);
    EXPECT_NEAR(r.efforts[0] - r0.efforts[0], -Ta * std::sin(w * t), 1e-12 * (1 + std::abs(r0.efforts[0])))
        << "t = " << t;
    EXPECT_TRUE(near(r.multipliers, r0.multipliers, 1e-12)) << "t = " << t;
  }
}

double energy(const SimulationSample& s) { return s.kinetic + s.potential + s.spring_energy; }
// No actuator effort: the force elements alone drive the motion.
void no_effort(double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u.setZero(); }

// No damping, no driving loads: K + U_gravity + U_springs is constant.
TEST(ForceElements, SpringWithoutDampingConservesEnergy) {
  const Model m = only({{"ks", 200.0}});
  ForwardDynamicsOptions o;
  o.absolute_tolerance = o.relative_tolerance = 1e-12;
  o.output_step = 0.05;
  // Started with the crank turning (2 rad/s) so that the spring stretches and relaxes.
  const Eigen::VectorXd q0 = m.reference_pose();
  Eigen::VectorXd qd0 = null_space(constraint_jacobian(m, q0)).col(0);
  qd0 *= 2.0 / std::fabs(qd0[m.coordinate_index("theta1")]);
  const SimulationResult r = simulate(m, q0, qd0, 1.0, no_effort, o);
  const double e0 = energy(r.samples.front());
  double worst = 0, swing = 0;
  for (const auto& s : r.samples) {
    worst = std::max(worst, std::fabs(energy(s) - e0) / std::fabs(e0));
    swing = std::max(swing, std::fabs(s.spring_energy - r.samples.front().spring_energy));
  }
  std::printf("spring, no damping, 1 s: energy K + U_g + U_s = %.6g J drifts by %.3g relative (the spring's energy "
              "swings by %.3g J)\n", e0, worst, swing);
  EXPECT_GT(swing, 0.05 * std::fabs(e0));  // the spring does work: the check is not vacuous
  EXPECT_LT(worst, 1e-8);
}

// Damping and a constant driving torque T0: E(t) - E(0) = T0 (theta1(t) -
// theta1(0)) - integral of the generated damping power.
TEST(ForceElements, DampedSpringLosesTheIntegralOfTheDissipatedPower) {
  const double T0 = 0.5;
  const Model m = only({{"ks", 200.0}, {"cs", 2.0}, {"T0", T0}});
  ForwardDynamicsOptions o;
  o.absolute_tolerance = o.relative_tolerance = 1e-12;
  o.output_step = 0.05;
  const SimulationResult r = simulate(m, m.reference_pose(), Eigen::VectorXd::Zero(m.nq()), 1.0, no_effort, o);
  const SimulationSample& s0 = r.samples.front();
  const int i1 = m.coordinate_index("theta1");
  double worst = 0, lost = 0;
  for (const auto& s : r.samples) {
    const double input = T0 * (s.q[i1] - s0.q[i1]);
    const double balance = energy(s) - energy(s0) - input + s.damping_work;
    worst = std::max(worst, std::fabs(balance) / std::max(1.0, std::fabs(energy(s0))));
    lost = std::max(lost, s.damping_work);
    // The elements' work: drive, spring and damper together.
    EXPECT_NEAR(s.force_work, input - (s.spring_energy - s0.spring_energy) - s.damping_work, 1e-8) << "t = " << s.t;
  }
  std::printf("damped spring with a drive, 1 s: %.4g J dissipated; energy balance off by %.3g relative\n", lost, worst);
  EXPECT_GT(lost, 0.01);
  EXPECT_LT(worst, 1e-8);
}

// Inverse dynamics with every element on, at a time t, fed through forward
// dynamics at the same t, gives back the accelerations; and the efforts move
// with the drive's time dependence exactly as the drive does.
TEST(ForceElements, InverseDynamicsThroughForwardDynamicsGivesBackTheAccelerations) {
  const Model m = only({{"ks", 200.0}, {"cs", 2.0}, {"T0", 0.5}, {"Ta", 0.3}, {"Fx", 1.5}, {"Fy", -2.0}, {"Tr", 0.4}});
  const Eigen::VectorXd q = m.reference_pose();
  const RowMatrix J = constraint_jacobian(m, q);
  const Eigen::VectorXd qd = null_space(J) * Eigen::VectorXd::Constant(1, 1.3);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Constant(1, 0.25);
  double worst = 0;
  for (double t : {0.0, 0.7}) {
    ForwardDynamicsOptions fo;
    fo.time = t;
    const ForwardDynamicsResult fd = forward_dynamics(m, q, qd, u0, fo);
    InverseDynamicsOptions io;
    io.time = t;
    const InverseDynamicsResult id = inverse_dynamics(m, q, qd, fd.qdd, io);
    EXPECT_NEAR(id.efforts[0], u0[0], 1e-10) << "t = " << t;
    const ForwardDynamicsResult back = forward_dynamics(m, q, qd, id.efforts, fo);
    EXPECT_TRUE(near(back.qdd, fd.qdd, 1e-10)) << "t = " << t;
    worst = std::max(worst, (back.qdd - fd.qdd).cwiseAbs().maxCoeff());
  }
  // The same motion at two times: the actuated crank makes up the drive's change.
  ForwardDynamicsOptions fo;
  const ForwardDynamicsResult fd = forward_dynamics(m, q, qd, u0, fo);
  InverseDynamicsOptions at0, at1;
  at1.time = 0.7;
  const double du = inverse_dynamics(m, q, qd, fd.qdd, at1).efforts[0] - inverse_dynamics(m, q, qd, fd.qdd, at0).efforts[0];
  EXPECT_NEAR(du, -0.3 * (std::sin(2.0 * 0.7) - std::sin(0.0)), 1e-12);
  // Switched off, the elements' loads fall on the crank: the efforts differ.
  InverseDynamicsOptions off;
  off.forces = false;
  EXPECT_GT(std::fabs(inverse_dynamics(m, q, qd, fd.qdd, off).efforts[0] - u0[0]), 0.1);
  std::printf("inverse -> forward dynamics with force elements: largest qdd difference %.3g rad/s^2\n", worst);
}

// The damped harmonic oscillator (models/spring_mass.yaml): m x'' + c x' +
// k (x - l0) = 0 from x(0) = l0 + a, x'(0) = 0, against its closed form
// x - l0 = a e^(-zeta w0 t) (cos wd t + zeta w0 / wd sin wd t).
TEST(ForceElements, MassOnASpringDamperFollowsTheClosedFormDampedOscillation) {
  const Model m(models::spring_mass());
  const double mass = m.parameter("m"), k = m.parameter("k"), l0 = m.parameter("l0"), c = m.parameter("c");
  const double w0 = std::sqrt(k / mass), zeta = c / (2 * mass * w0), wd = w0 * std::sqrt(1 - zeta * zeta);
  const double a = 0.1;
  ForwardDynamicsOptions o;
  o.absolute_tolerance = o.relative_tolerance = 1e-12;
  o.output_step = 0.05;
  const SimulationResult r = simulate(m, Eigen::VectorXd::Constant(1, l0 + a), Eigen::VectorXd::Zero(1), 3.0, no_effort, o);
  double worst = 0;
  for (const auto& s : r.samples) {
    const double decay = a * std::exp(-zeta * w0 * s.t);
    const double x = l0 + decay * (std::cos(wd * s.t) + zeta * w0 / wd * std::sin(wd * s.t));
    const double v = -decay * (w0 * w0 / wd) * std::sin(wd * s.t);
    EXPECT_NEAR(s.q[0], x, 1e-9) << "t = " << s.t;
    EXPECT_NEAR(s.qd[0], v, 1e-8) << "t = " << s.t;
    worst = std::max(worst, std::fabs(s.q[0] - x));
  }
  EXPECT_NEAR(r.samples.back().t, 3.0, 1e-12);
  std::printf("mass on a spring-damper, 3 s (zeta = %.3f): largest |x - closed form| %.3g m\n", zeta, worst);
}

}  // namespace
}  // namespace hybridyn::test
