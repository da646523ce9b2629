// The shipped 3PRS-RRP model against shared/spec/MODEL.md: home-pose check
// values, the leg chains closing on the platform, the meaning of the passive
// angles, and the parasitic motions implied by the leg-plane constraints.
#include <cmath>

#include "hybridyn/parameter_files.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

class Prs3Rrp : public ::testing::Test {
 protected:
  Model m{models::prs3_rrp()};
  Eigen::VectorXd home() {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
    q[m.coordinate_index("qz")] = 0.5256;
    return q;
  }
  std::vector<Eigen::VectorXd> assembled() {
    std::vector<Eigen::VectorXd> out;
    Eigen::VectorXd q0 = reference(m);
    for (int s = 0; s < 4; ++s) out.push_back(assemble(m, wiggle(q0, s, 0.15)));
    return out;
  }
  Eigen::Vector3d point(const Eigen::VectorXd& q, const std::string& name) {
    return points(m, q).row(m.point_index(name)).transpose();
  }
  Eigen::Matrix3d rotation(const RowMatrix& F, const std::string& frame) {
    Eigen::Matrix3d R;
    int k = m.frame_index(frame);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = F(k, 3 * i + j);
    return R;
  }
  Eigen::Vector3d origin(const RowMatrix& F, const std::string& frame) {
    int k = m.frame_index(frame);
    return Eigen::Vector3d(F(k, 9), F(k, 10), F(k, 11));
  }
};

TEST_F(Prs3Rrp, HomePoseMatchesModelSpecCheckValues) {
  // The leg quadratic by bisection on the generated rod-length constraint:
  // both roots, then the smaller one (MODEL.md's branch).
  Eigen::VectorXd q = home();
  for (int k = 0; k < 3; ++k) {
    auto gamma = [&](double d) {
      Eigen::VectorXd q = home();
      q[k] = d;
      return constraints(m, q)[k];
    };
    std::vector<double> roots;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      double a = -1.0 + 2.5 * i / n, b = -1.0 + 2.5 * (i + 1) / n;
      if (gamma(a) * gamma(b) > 0) continue;
      for (int it = 0; it < 200; ++it) {
        double c = 0.5 * (a + b);
        (gamma(a) * gamma(c) <= 0 ? b : a) = c;
      }
      roots.push_back(0.5 * (a + b));
    }
    ASSERT_EQ(roots.size(), 2u) << "leg " << k + 1;
    // MODEL.md's check values (mm, 3 decimals); recomputed in closed form from the
    // parameters in test_independent_checks.cpp.
    EXPECT_NEAR(roots[0] * 1e3, 64.082, 5e-4) << "leg " << k + 1;
    q[k] = roots[0];
  }
  EXPECT_LT(constraints(m, q).norm(), 1e-14);
  Eigen::Vector3d B1 = point(q, "B1") * 1e3, C1 = point(q, "C1") * 1e3;
  EXPECT_NEAR(B1.x(), 319.503, 5e-4);
  EXPECT_NEAR(B1.y(), 0.0, 1e-9);
  EXPECT_NEAR(B1.z(), -11.260, 5e-4);
  EXPECT_NEAR(C1.x(), 200.0, 1e-9);
  EXPECT_NEAR(C1.y(), 0.0, 1e-9);
  EXPECT_NEAR(C1.z(), 525.6, 1e-9);
  EXPECT_NEAR((C1 - B1).norm(), 550.0, 1e-9);
}

TEST_F(Prs3Rrp, LegChainsEndExactlyInThePlatformFrame) {
  for (const auto& q : assembled()) {
    ASSERT_LT(constraints(m, q).norm(), 1e-13);
    RowMatrix F = frames(m, q);
    for (int k = 1; k <= 3; ++k) {
      const std::string leg = "leg" + std::to_string(k);
      EXPECT_TRUE(near(rotation(F, leg + "_12"), rotation(F, "platform"), 1e-12)) << leg;
      EXPECT_TRUE(near(origin(F, leg + "_12"), origin(F, "platform"), 1e-12)) << leg;
      EXPECT_TRUE(near(origin(F, leg + "_7"), point(q, "C" + std::to_string(k)), 1e-12)) << leg;
      EXPECT_TRUE(near(origin(F, leg + "_6"), point(q, "B" + std::to_string(k)), 1e-12)) << leg;
    }
  }
}

TEST_F(Prs3Rrp, PassiveAnglesMeanWhatThePaperSays) {
  for (const auto& q : assembled()) {
    RowMatrix F = frames(m, q);
    Eigen::VectorXd th = derived(m, q);
    Eigen::Vector3d qc = point(q, "q");
    for (int k = 1; k <= 3; ++k) {
      const std::string ks = std::to_string(k);
      Eigen::Vector3d B = point(q, "B" + ks), C = point(q, "C" + ks);
      Eigen::Vector3d rod = (C - B).normalized(), radius = (qc - C).normalized();
      Eigen::Vector3d rail = rotation(F, "leg" + ks + "_5").col(2);
      Eigen::Vector3d normal = rotation(F, "leg" + ks + "_6").col(2);
      const double t6 = th[m.derived_index("theta" + ks + "6")], t7 = th[m.derived_index("theta" + ks + "7")],
                   t8 = th[m.derived_index("theta" + ks + "8")];
      // theta_k6: the angle from the rail (direction of increasing d_k5) to the rod.
      EXPECT_NEAR(std::cos(t6), rail.dot(rod), 1e-12);
      // theta_k7, theta_k8: the rod against the platform radius, in and out of the leg plane.
      EXPECT_NEAR(std::cos(t7) * std::cos(t8), rod.dot(radius), 1e-12);
      EXPECT_NEAR(std::sin(t8), -normal.dot(radius), 1e-12);
    }
  }
  // At home the radius lies in the leg plane and the platform is level.
  Eigen::VectorXd th = derived(m, reference(m));
  for (int k = 1; k <= 3; ++k) {
    const std::string ks = std::to_string(k);
    EXPECT_NEAR(th[m.derived_index("theta" + ks + "8")], 0.0, 1e-12);
    EXPECT_NEAR(th[m.derived_index("theta" + ks + "9")], 0.0, 1e-12);
  }
}

TEST_F(Prs3Rrp, ParasiticMotionsHoldOnEveryAssembledPose) {
  const double r2 = m.parameter("r2");
  for (const auto& q : assembled()) {
    Eigen::Matrix3d R = rotation(frames(m, q), "platform");
    Eigen::Vector3d u = R.col(0), v = R.col(1);
    EXPECT_NEAR(v.x(), u.y(), 1e-13);                                        // eq. 18
    EXPECT_NEAR(q[m.coordinate_index("qx")], r2 / 2 * (u.x() - v.y()), 1e-13);  // eq. 20
    EXPECT_NEAR(q[m.coordinate_index("qy")], -r2 * u.y(), 1e-13);            // eq. 22
  }
}

TEST_F(Prs3Rrp, ParametersAreRuntimeValues) {
  Eigen::VectorXd q = reference(m);
  Model longer = m.with_parameter("a6", 0.6);
  EXPECT_NEAR(constraints(longer, q)[0], (std::pow(0.55, 2) - std::pow(0.6, 2)) / (2 * 0.6), 1e-12);
  Model fromfile = with_parameters_from_file(m, std::string(HYBRIDYN_SOURCE_DIR) + "/models/3prs_rrp.yaml");
  EXPECT_EQ(fromfile.parameters(), m.parameters());
  EXPECT_THROW(m.with_parameter("a7", 1.0), std::invalid_argument);
  EXPECT_THROW(m.with_parameter("a6", std::nan("")), std::invalid_argument);
  Eigen::VectorXd bad = q;
  bad[3] = std::nan("");
  EXPECT_THROW(mass_matrix(m, bad), std::invalid_argument);
  EXPECT_THROW(mass_matrix(m, q.head(9)), std::invalid_argument);
}

}  // namespace
}  // namespace hybridyn::test
