// Kinematics of the 3PRS-RRP model: forward and inverse position, all
// assembly modes, rates and accelerations against finite differences, and
// singular points that really are rank-deficient.
#include <cmath>

#include "hybridyn/prs3/assembly_modes.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/prs3/differential_kinematics.hpp"
#include "hybridyn/prs3/inverse_kinematics.hpp"
#include "hybridyn/prs3/singularity.hpp"
#include "hybridyn/tool_kinematics.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

class Kinematics : public ::testing::Test {
 protected:
  Model m{models::prs3_rrp()};
  HybridStructure s = prs3_rrp_structure(m);
  Eigen::VectorXd q0 = reference(m);
  Eigen::VectorXd actuated(const Eigen::VectorXd& q) {
    Eigen::VectorXd a(s.actuated.size());
    for (std::size_t i = 0; i < s.actuated.size(); ++i) a[i] = q[s.actuated[i]];
    return a;
  }
  // A grid of actuated values across the workspace around home.
  std::vector<Eigen::VectorXd> grid() {
    std::vector<Eigen::VectorXd> g;
    for (double d1 : {-0.04, 0.0, 0.05})
      for (double d2 : {-0.03, 0.02})
        for (double d3 : {-0.05, 0.0, 0.04}) {
          Eigen::VectorXd a = actuated(q0);
          a[0] += d1;
          a[1] += d2;
          a[2] += d3;
          a[3] = 0.3 * d1 * 10;
          a[4] = 0.4 + 5 * d2;
          a[5] = 0.02 + d3;
          g.push_back(a);
        }
    return g;
  }
  // A smooth motion of the actuators and its exact derivatives.
  void actuator_path(double t, Eigen::VectorXd& a, Eigen::VectorXd& ad, Eigen::VectorXd& add) {
    a = actuated(q0);
    ad = Eigen::VectorXd::Zero(a.size());
    add = Eigen::VectorXd::Zero(a.size());
    for (int i = 0; i < a.size(); ++i) {
      const double A = (i < 3 ? 0.03 : 0.3) * (1 + 0.2 * i), w = 0.7 + 0.37 * i, ph = 0.3 * i;
      a[i] += A * std::sin(w * t + ph);
      ad[i] = A * w * std::cos(w * t + ph);
      add[i] = -A * w * w * std::sin(w * t + ph);
    }
    a[4] += 0.5;  // theta14 away from zero
  }
};

TEST_F(Kinematics, InverseOfForwardAndForwardOfInverseRoundTrip) {
  for (const auto& a : grid()) {
    ForwardKinematicsResult fk = forward_kinematics(m, s, a, q0);
    EXPECT_LT(fk.residual, 1e-13);
    // The hybrid's inverse kinematics has several branches (the paper's eq. 44
    // is solved locally too): from a neighbouring pose, as a controller seeds
    // it with the previous sample, IK o FK is the identity.
    ForwardKinematicsResult ik = inverse_kinematics(m, s, fk.tool_rotation, fk.tool_position, wiggle(fk.q, 3, 0.005));
    EXPECT_TRUE(near(ik.q, fk.q, 1e-9));
    ForwardKinematicsResult back = forward_kinematics(m, s, actuated(ik.q), q0);
    EXPECT_TRUE(near(back.tool_position, fk.tool_position, 1e-10));  // FK o IK = identity on tool poses
    EXPECT_TRUE(near(back.tool_rotation, fk.tool_rotation, 1e-10));
  }
}

// The module's forward kinematics is the general assembly with the 3PRS
// outputs, and its inverse kinematics (the paper's eqs. 41-46: platform and
// arm by Newton on the stroke-free equations, then the leg quadratic) lands
// on the pose the general tool inverse kinematics finds for any model.
TEST_F(Kinematics, ThePapersMethodsAgreeWithTheGeneralAlgorithms) {
  for (const auto& a : grid()) {
    const ForwardKinematicsResult fk = forward_kinematics(m, s, a, q0);
    AssemblyOptions o;
    o.max_step = 0.2;
    const AssemblyResult general = assemble(m, a, q0, o);
    EXPECT_EQ(general.q, fk.q);
    const Eigen::VectorXd seed = wiggle(fk.q, 3, 0.005);
    const ForwardKinematicsResult ik = inverse_kinematics(m, s, fk.tool_rotation, fk.tool_position, seed);
    const ToolInverseKinematicsResult tik =
        tool_inverse_kinematics(m, Eigen::Matrix3d(fk.tool_rotation), fk.tool_position, seed);
    EXPECT_EQ(tik.undetermined, 0);
    EXPECT_TRUE(near(tik.q, ik.q, 1e-9));
  }
}

TEST_F(Kinematics, ParasiticRelationsHoldOnEveryForwardSolution) {
  const double r2 = m.parameter("r2");
  for (const auto& a : grid()) {
    for (const auto& r : assembly_modes(m, s, a)) {
      Eigen::Matrix3d R;
      RowMatrix F = frames(m, r.q);
      for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = F(s.platform_frame, i);
      EXPECT_NEAR(R(0, 1), R(1, 0), 1e-12);                              // v_x = u_y
      EXPECT_NEAR(r.q[s.qx], r2 / 2 * (R(0, 0) - R(1, 1)), 1e-12);       // q_x
      EXPECT_NEAR(r.q[s.qy], -r2 * R(1, 0), 1e-12);                      // q_y
    }
  }
}

TEST_F(Kinematics, AssemblyModesAllCloseAndIncludeTheNewtonSolution) {
  auto modes = assembly_modes(m, s, actuated(q0));
  // How many there are is counted independently in test_independent_checks.cpp.
  bool home = false;
  for (const auto& r : modes) {
    EXPECT_LT(constraints(m, r.q).cwiseAbs().maxCoeff(), 1e-12);
    home = home || (r.q - q0).cwiseAbs().maxCoeff() < 1e-9;
  }
  EXPECT_TRUE(home) << "the commanded (home) pose is not among the modes";
  for (const auto& a : grid()) {
    auto ms = assembly_modes(m, s, a);
    ForwardKinematicsResult fk = forward_kinematics(m, s, a, q0);
    bool found = false;
    for (const auto& r : ms) found = found || (r.q - fk.q).cwiseAbs().maxCoeff() < 1e-9;
    EXPECT_TRUE(found);
    EXPECT_LE(ms.size(), 16u);  // the degree-16 bound of the resultant (assembly_modes.hpp), not a measured count
    // Away from singular strokes the count does not change under small changes.
    for (double e : {1e-5, -2e-5}) {
      Eigen::VectorXd b = a;
      b.head(3) += Eigen::Vector3d(e, -e, 0.5 * e);
      EXPECT_EQ(assembly_modes(m, s, b).size(), ms.size());
    }
  }
}

TEST_F(Kinematics, RatesAndAccelerationsMatchFiniteDifferencesOfPositions) {
  const double h = 1e-4;
  Eigen::VectorXd seed = q0;
  auto pose = [&](double t) {
    Eigen::VectorXd a, ad, add;
    actuator_path(t, a, ad, add);
    return forward_kinematics(m, s, a, seed);
  };
  for (double t : {0.0, 0.8, 2.1}) {
    Eigen::VectorXd a, ad, add;
    actuator_path(t, a, ad, add);
    ForwardKinematicsResult c = pose(t);
    seed = c.q;
    ForwardKinematicsResult p1 = pose(t + h), m1 = pose(t - h), p2 = pose(t + 2 * h), m2 = pose(t - 2 * h);
    Eigen::VectorXd qd_fd = (-p2.q + 8 * p1.q - 8 * m1.q + m2.q) / (12 * h);
    Eigen::VectorXd qdd_fd = (-p2.q + 16 * p1.q - 30 * c.q + 16 * m1.q - m2.q) / (12 * h * h);
    Eigen::VectorXd qd = coordinate_rates(m, s, c.q, ad);
    Eigen::VectorXd qdd = coordinate_accelerations(m, s, c.q, qd, add);
    EXPECT_TRUE(near(qd, qd_fd, 1e-9)) << "t = " << t;
    EXPECT_TRUE(near(qdd, qdd_fd, 1e-5)) << "t = " << t;
    // Tool twist: the tool point's velocity, and omega from dR/dt R^T.
    Vector6d tw = tool_twist(m, s, c.q, qd);
    Eigen::Vector3d v_fd = (-p2.tool_position + 8 * p1.tool_position - 8 * m1.tool_position + m2.tool_position) / (12 * h);
    Eigen::Matrix3d Rd = (-p2.tool_rotation + 8 * p1.tool_rotation - 8 * m1.tool_rotation + m2.tool_rotation) / (12 * h);
    Eigen::Matrix3d W = Rd * c.tool_rotation.transpose();
    EXPECT_TRUE(near(tw.tail<3>(), v_fd, 1e-9));
    EXPECT_TRUE(near(tw.head<3>(), Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)), 1e-9));
    // Tool acceleration against differences of the twist.
    auto twist_at = [&](double tt) {
      Eigen::VectorXd aa, aad, aadd;
      actuator_path(tt, aa, aad, aadd);
      ForwardKinematicsResult r = pose(tt);
      return Vector6d(tool_twist(m, s, r.q, coordinate_rates(m, s, r.q, aad)));
    };
    Vector6d acc_fd = (-twist_at(t + 2 * h) + 8 * twist_at(t + h) - 8 * twist_at(t - h) + twist_at(t - 2 * h)) / (12 * h);
    EXPECT_TRUE(near(tool_acceleration(m, s, c.q, qd, qdd), acc_fd, 1e-8));
    // The inverse directions give back the coordinate rates and accelerations.
    EXPECT_TRUE(near(rates_from_tool_twist(m, s, c.q, tw), qd, 1e-10));
    EXPECT_TRUE(near(accelerations_from_tool(m, s, c.q, qd, tool_acceleration(m, s, c.q, qd, qdd)), qdd, 1e-9));
    // Passive joint rates.
    Eigen::VectorXd th_fd = (-p2.passive_angles + 8 * p1.passive_angles - 8 * m1.passive_angles + m2.passive_angles) / (12 * h);
    EXPECT_TRUE(near(derived_rates(m, c.q, qd), th_fd, 1e-8));
  }
}

TEST_F(Kinematics, LocatedSingularPointsAreRankDeficient) {
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
    auto path = [&](double t) { return case_sample(m, s, c, t).q; };
    auto pts = locate_singularities(m, s, path, 0.0, kCaseDuration, 0.5);
    ASSERT_FALSE(pts.empty()) << case_study_name(c);
    const SingularPoint& p = pts.front();
    EXPECT_LT(p.report.forward.sigma_min, 1e-10 * p.report.forward.sigma_max) << case_study_name(c);
    // Not just small nearby: half a degree away the block is well conditioned.
    for (double dt : {-0.5, 0.5}) {
      SingularityReport r = analyze_singularity(m, s, path(p.t + dt));
      EXPECT_GT(r.forward.sigma_min, 1e-4 * r.forward.sigma_max) << case_study_name(c) << " dt = " << dt;
    }
    // The case-study poses close every loop.
    EXPECT_LT(constraints(m, p.q).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The alpha sweep meets the rod / platform alignment of leg 1 (paper type 2).
  auto path = [&](double t) { return case_sample(m, s, CaseStudy::Alpha, t).q; };
  auto pts = locate_singularities(m, s, path, 0.0, kCaseDuration, 0.5);
  // Where it lies is checked against a second method in test_independent_checks.cpp.
  // Leg 1: confirmed from plain vectors in test_independent_checks.cpp (rod 1 parallel to its radius).
  EXPECT_EQ(pts.front().report.nearest_leg, 0);
  EXPECT_LT(pts.front().report.theta7_margin_deg, 1e-6);
}

TEST_F(Kinematics, CaseSamplesHaveConsistentRatesAndAccelerations) {
  for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta})
    for (double t : {5.0, 30.0, 45.0}) {
      CaseSample x = case_sample(m, s, c, t);
      EXPECT_LT(constraints(m, x.q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((constraint_jacobian(m, x.q) * x.qd).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((constraint_jacobian(m, x.q) * x.qdd + constraint_bias(m, x.q, x.qd)).cwiseAbs().maxCoeff(), 1e-12);
      const double h = 1e-3;
      Eigen::VectorXd fd = (case_sample(m, s, c, t + h).q - case_sample(m, s, c, t - h).q) / (2 * h);
      EXPECT_TRUE(near(x.qd, fd, 1e-7));
      Eigen::VectorXd fdd = (case_sample(m, s, c, t + h).qd - case_sample(m, s, c, t - h).qd) / (2 * h);
      EXPECT_TRUE(near(x.qdd, fdd, 1e-7));
    }
}

TEST_F(Kinematics, BadInputsGetClearErrors) {
  Eigen::VectorXd a = actuated(q0);
  Eigen::VectorXd far = a;
  far.head(3) << 3.0, 3.0, 3.0;
  EXPECT_THROW(forward_kinematics(m, s, far, q0), KinematicsError);
  EXPECT_TRUE(assembly_modes(m, s, far).empty());
  Eigen::VectorXd nan = a;
  nan[1] = std::nan("");
  EXPECT_THROW(forward_kinematics(m, s, nan, q0), std::invalid_argument);
  EXPECT_THROW(forward_kinematics(m, s, a.head(4), q0), std::invalid_argument);
  ForwardKinematicsResult home = forward_kinematics(m, s, a, q0);
  try {
    // Tool axis vertical as at home, half a metre sideways: beyond the platform's reach.
    inverse_kinematics(m, s, home.tool_rotation, Eigen::Vector3d(0.5, 0, 0.6), q0);
    ADD_FAILURE() << "an unreachable tool pose was accepted";
  } catch (const KinematicsError& e) {
    EXPECT_NE(std::string(e.what()).find("reach"), std::string::npos) << e.what();
  }
  Eigen::VectorXd q = q0;
  q[s.qz] = 1.5;  // platform far above: no stroke closes the legs
  try {
    strokes_from_platform(m, s, q);
    ADD_FAILURE() << "an unreachable platform pose was accepted";
  } catch (const KinematicsError& e) {
    EXPECT_NE(std::string(e.what()).find("leg 1 cannot reach"), std::string::npos) << e.what();
  }
  // At home theta14 = 0: the tool pose does not determine q_z against s15.
  try {
    inverse_kinematics(m, s, home.tool_rotation, home.tool_position, q0);
    ADD_FAILURE() << "a singular tool pose was accepted";
  } catch (const KinematicsError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
  Eigen::Matrix3d notR = Eigen::Matrix3d::Identity() * 2;
  EXPECT_THROW(inverse_kinematics(m, s, notR, home.tool_position, q0), std::invalid_argument);
}

}  // namespace
}  // namespace hybridyn::test
