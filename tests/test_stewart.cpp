// The Gough-Stewart 6-UPS model (models/stewart_ups.yaml) against an
// independent computation in plain Eigen: the actuator forces by the
// principle of virtual power in platform-pose coordinates, from the geometry
// (the model's parameters) and hand-written inverse kinematics, never from a
// generated function. hybridyn's inverse_dynamics must give the same forces
// at states built from that inverse kinematics.
#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/models.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat3 rot_x(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 rot_y(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// The platform pose X = (x, y, z, alpha, beta, gamma), R = Ry(alpha) Rx(beta) Rz(gamma).
// E maps the angle rates to the world angular velocity: omega = a' e_y + b' Ry e_x + c' Ry Rx e_z.
struct Pose {
  Vec3 x;
  Mat3 R, E;
  explicit Pose(const Vec6& X) : x(X.head<3>()) {
    const Mat3 Ry = rot_y(X[3]), Ryx = Ry * rot_x(X[4]);
    R = Ryx * rot_z(X[5]);
    E << Vec3::UnitY(), Ry * Vec3::UnitX(), Ryx * Vec3::UnitZ();
  }
};

// The geometry from the model's parameters, written from the source's
// description (the SimMechanics demo's joint circles and numbering), not read
// from the generated frames.
struct Stewart {
  std::array<Vec3, 6> A, p;  // base joints (world), platform joints (platform frame)
  double m_top, I_top_xy, I_top_z;
  double m_cyl, m_pis, c, Ic, Icz, Ip, Ipz;
  Vec3 g{0, 0, 0};
  explicit Stewart(const Model& m) {
    const double rb = m.parameter("r_b"), rt = m.parameter("r_t"), ab = m.parameter("alpha_b"),
                 at = m.parameter("alpha_t");
    for (int k = 0; k < 6; ++k) {
      // Legs 2i-1, 2i (k = 2i-2, 2i-1) share the base pair i at 120 deg (i-1) -+ alpha_b; their
      // platform joints are 120 deg (i-1) - 60 deg + alpha_t and 120 deg (i-1) + 60 deg - alpha_t.
      const double pair = 2 * M_PI / 3 * (k / 2), s = (k % 2 == 0) ? -1.0 : 1.0;
      const double tb = pair + s * ab, tt = pair + s * (M_PI / 3 - at);
      A[k] = Vec3(rb * std::cos(tb), rb * std::sin(tb), 0);
      p[k] = Vec3(rt * std::cos(tt), rt * std::sin(tt), 0);
    }
    m_top = m.parameter("m_top");
    const double t = m.parameter("t_top");
    I_top_xy = m_top * (3 * rt * rt + t * t) / 12;  // solid cylinder about its centre
    I_top_z = m_top * rt * rt / 2;
    m_cyl = m.parameter("m_cyl");
    m_pis = m.parameter("m_pis");
    c = m.parameter("c_tube");
    const double lt = m.parameter("l_tube"), ro = m.parameter("r_out"), ri = m.parameter("r_in");
    Ic = m_cyl * (3 * (ro * ro + ri * ri) + lt * lt) / 12;  // tube
    Icz = m_cyl * (ro * ro + ri * ri) / 2;
    Ip = m_pis * (3 * ri * ri + lt * lt) / 12;  // solid rod
    Ipz = m_pis * ri * ri / 2;
    g.z() = -m.parameter("g");
  }
};

// Leg k at a platform pose: the vector d from the base joint to the platform joint.
struct Leg {
  Vec3 d, n, r;  // r = R p_k, the platform joint relative to the platform origin
  double L;
};
Leg leg(const Stewart& s, const Pose& P, int k) {
  Leg l;
  l.r = P.R * s.p[k];
  l.d = P.x + l.r - s.A[k];
  l.L = l.d.norm();
  l.n = l.d / l.L;
  return l;
}

// Inverse kinematics: q = (X, then per leg ux, uy, l). The U joint turns ux
// about world x, then uy about the turned y; the leg is Rx(ux) Ry(uy) e_z =
// (sin uy, -sin ux cos uy, cos ux cos uy), so uy = asin(n_x), ux = atan2(-n_y, n_z).
Eigen::VectorXd ik(const Stewart& s, const Vec6& X) {
  Eigen::VectorXd q(24);
  q.head<6>() = X;
  const Pose P(X);
  for (int k = 0; k < 6; ++k) {
    const Leg l = leg(s, P, k);
    q.segment<3>(6 + 3 * k) << std::atan2(-l.n.y(), l.n.z()), std::asin(l.n.x()), l.L;
  }
  return q;
}

// A smooth platform motion about the home pose (centred, 2 m up, level).
struct Path {
  Vec6 X0, amp, w, ph;
  Path() {
    X0 << 0, 0, 2.0, 0, 0, 0;
    amp << 0.12, -0.09, 0.15, 0.1, -0.12, 0.14;
    w << 1.3, 0.9, 1.7, 1.1, 0.7, 1.5;
    ph << 0.2, 1.1, 0.5, 2.0, 0.8, 1.4;
  }
  Vec6 X(double t, int order) const {
    Vec6 r;
    for (int i = 0; i < 6; ++i) {
      const double a = w[i] * t + ph[i];
      r[i] = order == 0 ? X0[i] + amp[i] * std::sin(a)
             : order == 1 ? amp[i] * w[i] * std::cos(a)
                          : -amp[i] * w[i] * w[i] * std::sin(a);
    }
    return r;
  }
};

// Central differences of eighth order, first and second derivative.
Eigen::VectorXd d1(const std::function<Eigen::VectorXd(double)>& f, double t, double h) {
  const double c[4] = {4.0 / 5, -1.0 / 5, 4.0 / 105, -1.0 / 280};
  Eigen::VectorXd r = Eigen::VectorXd::Zero(f(t).size());
  for (int j = 1; j <= 4; ++j) r += c[j - 1] * (f(t + j * h) - f(t - j * h));
  return r / h;
}
Eigen::VectorXd d2(const std::function<Eigen::VectorXd(double)>& f, double t, double h) {
  const double c0 = -205.0 / 72, c[4] = {8.0 / 5, -1.0 / 5, 8.0 / 315, -1.0 / 560};
  Eigen::VectorXd r = c0 * f(t);
  for (int j = 1; j <= 4; ++j) r += c[j - 1] * (f(t + j * h) + f(t - j * h));
  return r / (h * h);
}

// A consistent state along the path: q from the inverse kinematics, qd and
// qdd its derivatives in time by eighth-order differences.
struct State {
  Eigen::VectorXd q, qd, qdd;
};
constexpr double kStep = 1e-2;  // truncation ~ (w h)^8, rounding ~ 1e-16 |q| / h^2: both < 1e-11
State state(const Stewart& s, const Path& path, double t) {
  auto q = [&](double u) { return ik(s, path.X(u, 0)); };
  return {q(t), d1(q, t, kStep), d2(q, t, kStep)};
}

// The virtual power of the inertial and gravity forces for a virtual motion
// dX of the platform pose at X, with the actual motion's accelerations:
//   sum over bodies (m (a_G - g) . dv_G + (I alpha + omega x I omega) . domega).
// Each body's virtual velocities are derived by hand from dX (see below).
double virtual_power(const Stewart& s, const Path& path, double t, const State& st, const Vec6& dX) {
  const Vec6 X = path.X(t, 0), Xd = path.X(t, 1), Xdd = path.X(t, 2);
  const Pose P(X);
  // Platform: omega = E theta', alpha = E theta'' + Edot theta'. Edot's columns:
  // 0, (a' e_y) x Ry e_x, (a' e_y + b' Ry e_x) x Ry Rx e_z.
  const Vec3 th_d = Xd.tail<3>();
  const Vec3 om = P.E * th_d;
  Mat3 Ed;
  Ed << Vec3::Zero(), (th_d[0] * P.E.col(0)).cross(P.E.col(1)),
      (th_d[0] * P.E.col(0) + th_d[1] * P.E.col(1)).cross(P.E.col(2));
  const Vec3 al = P.E * Xdd.tail<3>() + Ed * th_d;
  const Mat3 Ib = Vec3(s.I_top_xy, s.I_top_xy, s.I_top_z).asDiagonal();
  const Mat3 Iw = P.R * Ib * P.R.transpose();
  const Vec3 dom = P.E * dX.tail<3>();
  double power = s.m_top * (Xdd.head<3>() - s.g).dot(dX.head<3>()) + (Iw * al + om.cross(Iw * om)).dot(dom);

  for (int k = 0; k < 6; ++k) {
    const Leg l = leg(s, P, k);
    const Vec3& n = l.n;
    // Virtual motion of the leg: the platform joint moves by dP = dx + domega x r;
    // dL = n . dP, dn = (dP - dL n) / L. The leg turns by n x dn across itself
    // and spins about itself as the U joint forces: omega = ux' e_x + uy' b with
    // b (the second U axis) normal to n, so omega . n = ux' n_x, and
    // ux = atan2(-n_y, n_z) gives dux = (n_y dn_z - n_z dn_y) / (n_y^2 + n_z^2).
    const Vec3 dP = dX.head<3>() + dom.cross(l.r);
    const double dL = n.dot(dP);
    const Vec3 dn = (dP - dL * n) / l.L;
    const double dux = (n.y() * dn.z() - n.z() * dn.y()) / (n.y() * n.y() + n.z() * n.z());
    const Vec3 dom_leg = n.cross(dn) + n.x() * dux * n;
    const Vec3 dv_cyl = s.c * dn, dv_pis = dL * n + (l.L - s.c) * dn;

    // The actual motion's accelerations: the centres of mass A + c n and
    // A + (L - c) n differenced twice in time; the leg's angular velocity and
    // acceleration from the U joint rates (omega = ux' e_x + uy' Rx(ux) e_y).
    auto com = [&](double u) -> Eigen::VectorXd {
      const Leg lu = leg(s, Pose(path.X(u, 0)), k);
      Eigen::VectorXd r(6);
      r << s.A[k] + s.c * lu.n, s.A[k] + (lu.L - s.c) * lu.n;
      return r;
    };
    const Eigen::VectorXd acc = d2(com, t, kStep);
    const int i = 6 + 3 * k;
    const double ux = st.q[i], uxd = st.qd[i], uyd = st.qd[i + 1], uxdd = st.qdd[i], uydd = st.qdd[i + 1];
    const Vec3 b = rot_x(ux) * Vec3::UnitY();
    const Vec3 om_leg = uxd * Vec3::UnitX() + uyd * b;
    const Vec3 al_leg = uxdd * Vec3::UnitX() + uydd * b + uxd * Vec3::UnitX().cross(uyd * b);
    // Both bodies are cylinders about the leg axis: I = I_perp (1 - n n^T) + I_axial n n^T.
    const Mat3 nn = n * n.transpose();
    const Mat3 Icw = s.Ic * (Mat3::Identity() - nn) + s.Icz * nn;
    const Mat3 Ipw = s.Ip * (Mat3::Identity() - nn) + s.Ipz * nn;
    power += s.m_cyl * (acc.head<3>() - s.g).dot(dv_cyl) + s.m_pis * (acc.tail<3>() - s.g).dot(dv_pis) +
             ((Icw + Ipw) * al_leg + om_leg.cross((Icw + Ipw) * om_leg)).dot(dom_leg);
  }
  return power;
}

// The forces by virtual power: sum_k F_k dL_k(dX) = virtual_power(dX) for the
// six virtual motions dX = e_j, i.e. J_L^T F = b with J_L(k, j) = dL_k / dX_j.
Eigen::VectorXd forces_by_virtual_power(const Stewart& s, const Path& path, double t, const State& st) {
  const Pose P(path.X(t, 0));
  Eigen::Matrix<double, 6, 6> JL;
  Vec6 b;
  for (int j = 0; j < 6; ++j) {
    const Vec6 dX = Vec6::Unit(j);
    const Vec3 dom = P.E * dX.tail<3>();
    for (int k = 0; k < 6; ++k) {
      const Leg l = leg(s, P, k);
      JL(k, j) = l.n.dot(dX.head<3>() + dom.cross(l.r));
    }
    b[j] = virtual_power(s, path, t, st, dX);
  }
  return JL.transpose().partialPivLu().solve(b);
}

class Stewart6Ups : public ::testing::Test {
 protected:
  Model full{models::stewart_ups()};
  Path path;
  // max |a - b| / max |b|
  static double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
  }
  void compare(const Model& m, const char* what) {
    const Stewart s(m);
    ASSERT_EQ(m.nq(), 24);
    ASSERT_EQ(m.nc(), 18);
    ASSERT_EQ(m.nu(), 6);
    for (int k = 0; k < 6; ++k) {
      ASSERT_EQ(std::string(m.generated().effort_names[k]), "F" + std::to_string(k + 1));
      ASSERT_EQ(m.coordinate_index("l" + std::to_string(k + 1)), 8 + 3 * k);
    }
    double worst = 0;
    for (double t : {0.0, 0.9, 2.3, 4.1}) {
      const State st = state(s, path, t);
      // The state is a motion of the mechanism: hybridyn's constraints, their
      // rates and accelerations vanish on it (up to the differences' error).
      EXPECT_LT(constraints(m, st.q).cwiseAbs().maxCoeff(), 1e-14) << what << " t = " << t;
      EXPECT_LT((constraint_jacobian(m, st.q) * st.qd).cwiseAbs().maxCoeff(), 1e-11) << what << " t = " << t;
      EXPECT_LT((constraint_jacobian(m, st.q) * st.qdd + constraint_bias(m, st.q, st.qd)).cwiseAbs().maxCoeff(),
                1e-9)
          << what << " t = " << t;
      // The hand-derived leg spin (n x n' + ux' n_x n) and the U joint's rates describe
      // the same angular velocity.
      const Pose P(path.X(t, 0));
      for (int k = 0; k < 6; ++k) {
        auto nk = [&](double u) -> Eigen::VectorXd { return leg(s, Pose(path.X(u, 0)), k).n; };
        const Vec3 n = nk(t), nd = d1(nk, t, kStep);
        const int i = 6 + 3 * k;
        const Vec3 om_u = st.qd[i] * Vec3::UnitX() + st.qd[i + 1] * (rot_x(st.q[i]) * Vec3::UnitY());
        EXPECT_LT((n.cross(nd) + st.qd[i] * n.x() * n - om_u).norm(), 1e-10) << "leg " << k + 1;
      }
      const Eigen::VectorXd want = forces_by_virtual_power(s, path, t, st);
      const Eigen::VectorXd got = inverse_dynamics(m, st.q, st.qd, st.qdd).efforts;
      const double rel = relative(got, want);
      worst = std::max(worst, rel);
      // The differences' error (< 1e-11 relative in qdd and the accelerations) bounds the gap.
      EXPECT_LT(rel, 1e-8) << what << " t = " << t << "\n got:  " << got.transpose()
                           << "\n want: " << want.transpose();
    }
    RecordProperty(std::string(what) + "_max_relative_difference", std::to_string(worst));
    std::printf("[ stewart ] %s: largest relative difference in F1..F6 = %.3e\n", what, worst);
  }
};

// Massless legs: the forces are J_L^-T applied to the platform's wrench alone.
TEST_F(Stewart6Ups, MasslessLegsForcesAreJacobianTransposeOfPlatformWrench) {
  const Model m = full.with_parameter("m_cyl", 0).with_parameter("m_pis", 0);
  compare(m, "massless legs");
}

TEST_F(Stewart6Ups, ForcesWithLegMassesMatchVirtualPower) { compare(full, "with leg masses"); }

// The legs matter: with their masses the forces differ from the massless case by far more
// than the tolerance, so the second test does check the legs' terms.
TEST_F(Stewart6Ups, LegMassesChangeTheForces) {
  const Model m0 = full.with_parameter("m_cyl", 0).with_parameter("m_pis", 0);
  const Stewart s(full);
  const State st = state(s, path, 0.9);
  const Eigen::VectorXd f0 = inverse_dynamics(m0, st.q, st.qd, st.qdd).efforts;
  const Eigen::VectorXd f1 = inverse_dynamics(full, st.q, st.qd, st.qdd).efforts;
  EXPECT_GT(relative(f1, f0), 1e-2);
}

// The model's reference pose is the source's home pose: centred, level, 2 m up,
// all legs of one length.
TEST_F(Stewart6Ups, ReferencePoseIsTheHomePose) {
  const Stewart s(full);
  const Eigen::VectorXd q0 = reference(full);
  Vec6 home;
  home << 0, 0, 2.0, 0, 0, 0;
  EXPECT_TRUE(near(q0, ik(s, home), 1e-10));
  for (int k = 1; k < 6; ++k) EXPECT_NEAR(q0[8 + 3 * k], q0[8], 1e-12);
}

// models/stewart_distances.yaml is the same machine with massless legs, each
// leg one distance constraint |A_k P_k| = l_k on the platform pose: 12
// coordinates and 6 constraints instead of 24 and 18. At the same platform
// motion it must need the same forces as the explicit U-P chains with
// m_cyl = m_pis = 0, and both the forces by virtual power.
TEST_F(Stewart6Ups, VariableLengthDistancesGiveTheForcesOfTheExplicitChains) {
  const Model chains = full.with_parameter("m_cyl", 0).with_parameter("m_pis", 0);
  const Model legs{models::stewart_distances()};
  ASSERT_EQ(legs.nq(), 12);
  ASSERT_EQ(legs.nc(), 6);
  ASSERT_EQ(legs.nu(), 6);
  // Its parameters are written as expressions (10*pi/180, pi r_t^2 t_top rho);
  // they evaluate to the numbers stewart_ups.yaml gives.
  for (const char* p : {"r_b", "r_t", "alpha_b", "alpha_t", "t_top", "m_top", "g"})
    EXPECT_NEAR(legs.parameter(p), full.parameter(p), 1e-14 * std::abs(full.parameter(p))) << p;
  const Stewart s(chains);
  double worst = 0, worst_vp = 0;
  for (double t : {0.0, 0.9, 2.3, 4.1}) {
    const State st = state(s, path, t);
    Eigen::VectorXd q(12), qd(12), qdd(12);
    q.head<6>() = st.q.head<6>();
    qd.head<6>() = st.qd.head<6>();
    qdd.head<6>() = st.qdd.head<6>();
    for (int k = 0; k < 6; ++k) {
      ASSERT_EQ(legs.coordinate_index("l" + std::to_string(k + 1)), 6 + k);
      q[6 + k] = st.q[8 + 3 * k];
      qd[6 + k] = st.qd[8 + 3 * k];
      qdd[6 + k] = st.qdd[8 + 3 * k];
    }
    EXPECT_LT(constraints(legs, q).cwiseAbs().maxCoeff(), 1e-14) << "t = " << t;
    const Eigen::VectorXd got = inverse_dynamics(legs, q, qd, qdd).efforts;
    const Eigen::VectorXd want = inverse_dynamics(chains, st.q, st.qd, st.qdd).efforts;
    const Eigen::VectorXd vp = forces_by_virtual_power(s, path, t, st);
    worst = std::max(worst, relative(got, want));
    worst_vp = std::max(worst_vp, relative(got, vp));
    // Both models are exact for the same state; only rounding separates them.
    EXPECT_LT(relative(got, want), 1e-12) << "t = " << t << "\n distances: " << got.transpose()
                                          << "\n U-P chains: " << want.transpose();
    EXPECT_LT(relative(got, vp), 1e-8) << "t = " << t;
  }
  RecordProperty("distances_vs_chains_max_relative_difference", std::to_string(worst));
  std::printf("[ stewart ] distances vs U-P chains: largest relative difference in F1..F6 = %.3e "
              "(vs virtual power %.3e)\n",
              worst, worst_vp);
}

}  // namespace
}  // namespace hybridyn::test
