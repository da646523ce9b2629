#include "hybridyn/verification.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/lanes.hpp"
#include "hybridyn/written_kkt_comparison.hpp"

namespace hybridyn {

bool VerificationReport::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const VerificationCheck& c) { return c.passed; });
}

std::vector<std::string> VerificationReport::failed() const {
  std::vector<std::string> out;
  for (const auto& c : checks)
    if (!c.passed) out.push_back(c.name);
  return out;
}

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using VecFn = std::function<Vec(const Vec&)>;

// Largest absolute entry (0 for an empty matrix).
double amax(const Mat& a) { return a.size() ? a.cwiseAbs().maxCoeff() : 0.0; }

// One check accumulated over the samples: the largest difference and the
// largest magnitude of what it is compared with, the error their ratio.
struct Accumulator {
  VerificationCheck c;
  double diff = 0, scale = 0;
  Accumulator(std::string name, std::string against, double tolerance) {
    c.name = std::move(name);
    c.against = std::move(against);
    c.tolerance = tolerance;
  }
  void add(const Mat& got, const Mat& want, double extra_scale = 0) {
    ++c.samples;
    if (got.size() == 0) return;
    // A value that is not finite fails: NaN against NaN would otherwise read
    // as a difference of 0 (maxCoeff and std::max drop NaN).
    const bool finite = got.allFinite() && want.allFinite();
    diff = std::max(diff, (got.size() == want.size() && finite) ? amax(got - want) : INFINITY);
    if (finite) scale = std::max({scale, amax(want), amax(got), extra_scale});
  }
  // Equal bit for bit or not: an entry whose bits differ counts at least the
  // smallest double (a zero of the other sign) and as infinite where one side
  // is NaN, so that tolerance 0 fails on any difference.
  void add_bits(const Vec& got, const Vec& want) {
    ++c.samples;
    if (got.size() != want.size()) {
      diff = INFINITY;
      return;
    }
    for (Eigen::Index i = 0; i < got.size(); ++i) {
      if (std::memcmp(&got[i], &want[i], sizeof(double)) == 0) continue;
      const double d = std::fabs(got[i] - want[i]);
      diff = std::max(diff, std::isnan(d) ? INFINITY : std::max(d, std::numeric_limits<double>::denorm_min()));
    }
    scale = std::max({scale, amax(want), amax(got)});
  }
  // An error that is already relative (a residual of an identity).
  void add_relative(double e) {
    ++c.samples;
    diff = std::max(diff, std::isnan(e) ? INFINITY : e);
    scale = std::max(scale, 1.0);
  }
  VerificationCheck done() {
    c.max_error = scale > 0 ? diff / scale : (diff > 0 ? INFINITY : 0.0);
    if (diff > 0 && c.max_error == 0) c.max_error = std::numeric_limits<double>::denorm_min();  // no underflow to a pass
    if (!std::isfinite(diff)) c.max_error = INFINITY;
    c.passed = c.max_error <= c.tolerance;
    return c;
  }
};

// Fourth-order central differences of f along v at x, step h: the first and
// the second derivative of e -> f(x + e v) at e = 0.
Vec directional(const VecFn& f, const Vec& x, const Vec& v, double h) {
  return (-f(x + 2 * h * v) + 8 * f(x + h * v) - 8 * f(x - h * v) + f(x - 2 * h * v)) / (12 * h);
}
Vec second(const VecFn& f, const Vec& x, const Vec& v, double h) {
  return (-f(x + 2 * h * v) + 16 * f(x + h * v) - 30 * f(x) + 16 * f(x - h * v) - f(x - 2 * h * v)) / (12 * h * h);
}

class Verifier {
 public:
  Verifier(const Model& m, const VerificationOptions& o) : m_(m), o_(o), n_(m.nq()), rng_(o.seed) {}

  VerificationReport run() {
    const auto start = std::chrono::steady_clock::now();
    if (o_.samples < 1) throw std::invalid_argument("verify: expected at least 1 sample, got " + std::to_string(o_.samples));
    const GeneratedModel& g = m_.generated();
    r_.model = g.name;
    r_.motors = g.nu;
    scales();
    states();
    reference_pose();
    jacobian();
    bias();
    independence();
    mass_matrix_checks();
    gravity_check();
    euler_lagrange();
    derived_check();
    frame_checks();
    friction_check();
    forces_check();
    fused_check();
    lanes_check();
    written_kkt_check();
    r_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r_;
  }

 private:
  // s_j: 1 for an angle, L for a length; the coordinates are compared as q_j / s_j.
  void scales() {
    const GeneratedModel& g = m_.generated();
    const double L = m_.length_scale();
    r_.length_scale = L;
    s_ = Vec::Ones(n_);
    for (int j = 0; j < n_; ++j)
      if (!g.coordinate_is_angle[j]) s_[j] = L;
  }

  // Random assembled states near the reference pose, random rates and accelerations.
  void states() {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec q0 = m_.reference_pose();
    for (int k = 0; k < o_.samples; ++k) {
      Vec q;
      bool ok = false;
      for (double amp = 0.1; amp > 1e-4 && !ok; amp /= 2) {
        q = q0;
        for (int j = 0; j < n_; ++j) q[j] += amp * s_[j] * u(rng_);
        ok = assemble(q);
      }
      if (!ok)
        throw std::runtime_error("verify: no assembled state found near the reference pose of model '" + m_.name() + "'");
      Vec qd(n_), qdd(n_);
      for (int j = 0; j < n_; ++j) {
        qd[j] = s_[j] * u(rng_);
        qdd[j] = s_[j] * u(rng_);
      }
      q_.push_back(q);
      qd_.push_back(qd);
      qdd_.push_back(qdd);
    }
  }
  bool assemble(Vec& q) const {
    if (m_.nc() == 0) return true;
    for (int it = 0; it < 60; ++it) {
      const Vec G = constraints(m_, q);
      if (!G.allFinite()) return false;
      if (G.cwiseAbs().maxCoeff() < 1e-13 * r_.length_scale) return true;
      // J by differences of Gamma: the states must not depend on the
      // generated J, one of the things under test.
      const Mat J = jacobian_by_differences([&](const Vec& x) { return constraints(m_, x); }, q, m_.nc(), 1e-4);
      q -= J.completeOrthogonalDecomposition().solve(G);
    }
    return false;
  }

  // Differences in normalized coordinates: the step h is relative to s_j.
  Mat jacobian_by_differences(const VecFn& f, const Vec& q, int rows, double h) const {
    Mat D(rows, n_);
    for (int j = 0; j < n_; ++j) D.col(j) = directional(f, q, s_[j] * Vec::Unit(n_, j), h) / s_[j];
    return D;
  }
  Mat normalize_columns(Mat A) const {
    for (int j = 0; j < n_; ++j) A.col(j) *= s_[j];
    return A;
  }
  Vec normalize(const Vec& v) const { return v.cwiseProduct(s_); }  // generalized forces: tau_j s_j
  // d f / d qd at qd by central differences of step 1e-2 s_j: exact up to
  // rounding for the quadratic forms it is used on (K, the dissipated powers).
  Vec rate_gradient(const std::function<double(const Vec&)>& f, const Vec& qd) const {
    Vec grad(n_);
    for (int j = 0; j < n_; ++j) {
      const Vec e = 1e-2 * s_[j] * Vec::Unit(n_, j);
      grad[j] = (f(qd + e) - f(qd - e)) / (2e-2 * s_[j]);
    }
    return grad;
  }

  void reference_pose() {
    Accumulator a("reference_pose", "the constraints vanish at Model::reference_pose() (|Gamma| / L)", 1e-9);
    if (m_.nc() > 0) a.add_relative(amax(constraints(m_, m_.reference_pose())) / r_.length_scale);
    else a.add_relative(0);
    r_.checks.push_back(a.done());
  }

  void jacobian() {
    if (m_.nc() == 0) return;
    Accumulator a("constraint_jacobian", "central differences of the constraints Gamma", 1e-7);
    for (const Vec& q : q_) {
      const Mat fd = jacobian_by_differences([&](const Vec& x) { return constraints(m_, x); }, q, m_.nc(), 1e-3);
      a.add(normalize_columns(constraint_jacobian(m_, q)), normalize_columns(fd));
    }
    r_.checks.push_back(a.done());
  }

  void bias() {
    if (m_.nc() == 0) return;
    Accumulator a("constraint_bias", "second differences of the constraints along qd (d2/de2 Gamma(q + e qd))", 1e-7);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& qd = qd_[k];
      const Vec fd = second([&](const Vec& x) { return constraints(m_, x); }, q_[k], qd, 1e-3);
      // Its terms are of the size |J| |qd|^2 (normalized), though it can vanish.
      const double terms = amax(normalize_columns(constraint_jacobian(m_, q_[k]))) * std::pow(amax(qd.cwiseQuotient(s_)), 2);
      a.add(constraint_bias(m_, q_[k], qd), fd, terms);
    }
    r_.checks.push_back(a.done());
  }

  void independence() {
    Accumulator a("constraints_independent",
                  "rank of J = nc at every sample (sigma_min / sigma_max of the normalized J above 1e-9)", 0);
    int mobility = -1;
    bool same = true;
    for (const Vec& q : q_) {
      int rank = 0;
      if (m_.nc() > 0) {
        const Eigen::VectorXd sv = Eigen::JacobiSVD<Mat>(normalize_columns(constraint_jacobian(m_, q))).singularValues();
        for (int i = 0; i < sv.size(); ++i)
          if (sv[i] > 1e-9 * std::max(1e-300, sv[0])) ++rank;
      }
      if (mobility >= 0 && mobility != n_ - rank) same = false;
      mobility = n_ - rank;
      a.add_relative(rank == m_.nc() ? 0.0 : 1.0);
    }
    r_.mobility = mobility;
    VerificationCheck c = a.done();
    if (!same) c.passed = false;
    r_.checks.push_back(c);
  }

  void mass_matrix_checks() {
    Accumulator sym("mass_matrix_symmetric", "its transpose", 1e-14);
    Accumulator psd("mass_matrix_positive", "positive semi-definite: -lambda_min / lambda_max of the normalized M", 1e-12);
    Accumulator hes("mass_matrix_hessian", "the Hessian of the kinetic energy K in qd (second differences)", 1e-8);
    Accumulator ke("kinetic_energy_quadratic", "a form homogeneous of degree 2 in qd: K(q, 0) = 0, K(q, -qd) = K(q, qd), K(q, 2 qd) = 4 K(q, qd)", 1e-12);
    const double h = 1e-2;  // K is quadratic in qd: the second difference is exact up to rounding
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      const Vec& qd = qd_[k];
      const RowMatrix M = mass_matrix(m_, q);
      const Mat S = s_.asDiagonal();
      const Mat Mn = S * M * S;
      sym.add(Mn, Mn.transpose());
      Eigen::SelfAdjointEigenSolver<Mat> es(0.5 * (Mn + Mn.transpose()), Eigen::EigenvaluesOnly);
      const double top = std::max(1e-300, es.eigenvalues().cwiseAbs().maxCoeff());
      psd.add_relative(std::max(0.0, -es.eigenvalues().minCoeff() / top));
      Mat H(n_, n_);
      auto K = [&](const Vec& v) { return kinetic_energy(m_, q, v); };
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j) {
          const Vec ei = h * s_[i] * Vec::Unit(n_, i), ej = h * s_[j] * Vec::Unit(n_, j);
          H(i, j) = (K(qd + ei + ej) - K(qd + ei - ej) - K(qd - ei + ej) + K(qd - ei - ej)) / (4 * h * h);
        }
      hes.add(Mn, H);
      const double K1 = kinetic_energy(m_, q, qd);
      Eigen::Vector3d got, want;
      got << kinetic_energy(m_, q, Vec::Zero(n_)), kinetic_energy(m_, q, -qd), kinetic_energy(m_, q, 2 * qd) / 4;
      want << 0, K1, K1;
      ke.add(got, want);
    }
    r_.checks.push_back(sym.done());
    r_.checks.push_back(psd.done());
    r_.checks.push_back(hes.done());
    r_.checks.push_back(ke.done());
  }

  // A generalized-force scale of the model at a state: |M qdd| + |g| (normalized).
  double force_scale(const Vec& q, const Vec& qdd) const {
    const RowMatrix M = mass_matrix(m_, q);
    return amax(normalize(M * qdd)) + amax(normalize(gravity(m_, q)));
  }

  void gravity_check() {
    Accumulator a("gravity", "the gradient of the potential energy U by differences", 1e-8);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      const Mat fd = jacobian_by_differences(
          [&](const Vec& x) { return Vec::Constant(1, potential_energy(m_, x)); }, q, 1, 1e-3);
      a.add(normalize(gravity(m_, q)), normalize(fd.row(0).transpose()), force_scale(q, qdd_[k]));
    }
    r_.checks.push_back(a.done());
  }

  // d/dt dK/dqd - dK/dq along q(t) = q0 + v t + a t^2 / 2 (rates v and
  // accelerations a at t = 0), by differences of the generated K only.
  Vec lagrange_by_differences(const Vec& q0, const Vec& v, const Vec& a) const {
    auto momentum = [&](double t) {
      const Vec q = q0 + v * t + 0.5 * a * t * t, qd = v + a * t;
      return rate_gradient([&](const Vec& x) { return kinetic_energy(m_, q, x); }, qd);
    };
    const double h = 1e-3;
    const Vec dp = (-momentum(2 * h) + 8 * momentum(h) - 8 * momentum(-h) + momentum(-2 * h)) / (12 * h);
    const Mat dK = jacobian_by_differences([&](const Vec& x) { return Vec::Constant(1, kinetic_energy(m_, x, v)); }, q0, 1, 1e-3);
    return dp - dK.row(0).transpose();
  }

  // tau = d/dt dK/dqd - dK/dq + dU/dq, and h = the same with qdd = 0 and
  // without dU/dq: each generated function against the energies alone.
  void euler_lagrange() {
    Accumulator el("inverse_dynamics", "the Euler-Lagrange equations by differences of K and U along a path", 1e-7);
    Accumulator hv("velocity_product", "the Euler-Lagrange equations with qdd = 0, without gravity, by differences of K", 1e-7);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec q0 = q_[k], v = qd_[k], a = qdd_[k];
      const Mat dU = jacobian_by_differences([&](const Vec& x) { return Vec::Constant(1, potential_energy(m_, x)); }, q0, 1, 1e-3);
      const Vec tau_fd = lagrange_by_differences(q0, v, a) + dU.row(0).transpose();
      const Vec h_fd = lagrange_by_differences(q0, v, Vec::Zero(n_));
      const Vec h = velocity_product(m_, q0, v);
      const double scale = force_scale(q0, a) + amax(normalize(h));
      el.add(normalize(inverse_dynamics_residual(m_, q0, v, a)), normalize(tau_fd), scale);
      hv.add(normalize(h), normalize(h_fd), scale);
    }
    r_.checks.push_back(el.done());
    r_.checks.push_back(hv.done());
  }

  void derived_check() {
    if (m_.generated().nderived == 0) return;
    Accumulator a("derived_rates", "differences of the derived angles along qd", 1e-8);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec fd = directional([&](const Vec& x) { return derived(m_, x); }, q_[k], qd_[k], 1e-3);
      a.add(derived_rates(m_, q_[k], qd_[k]), fd, amax(qd_[k].cwiseQuotient(s_)));
    }
    r_.checks.push_back(a.done());
  }

  // Frames: rotations orthonormal and proper; the Jacobian frames' J qd and
  // their biases against first and second differences of their poses.
  void frame_checks() {
    const GeneratedModel& g = m_.generated();
    if (g.nframes > 0) {
      Accumulator a("frame_rotations", "orthonormal with determinant +1 (|R^T R - I|, |det R - 1|)", 1e-12);
      for (const Vec& q : q_) {
        const RowMatrix F = frames(m_, q);
        double worst = 0;
        for (int i = 0; i < F.rows(); ++i) {
          Eigen::Matrix3d R;
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) R(r, c) = F(i, 3 * r + c);
          worst = std::max({worst, amax(R.transpose() * R - Eigen::Matrix3d::Identity()), std::fabs(R.determinant() - 1)});
        }
        a.add_relative(worst);
      }
      r_.checks.push_back(a.done());
    }
    frames_by_products();
    if (g.njacobians == 0) return;
    std::vector<int> frame_of(g.njacobians, -1);
    for (int k = 0; k < g.njacobians; ++k)
      for (int i = 0; i < g.nframes; ++i)
        if (std::strcmp(g.jacobian_frames[k], g.frame_names[i]) == 0) frame_of[k] = i;
    Accumulator jac("frame_jacobians", "differences of the frames' poses along qd (angular velocity from dR R^T)", 1e-7);
    Accumulator bia("frame_biases", "second differences of the frames' poses along qd (their accelerations at qdd = 0)", 1e-7);
    for (std::size_t s = 0; s < q_.size(); ++s) {
      const Vec& q = q_[s];
      const Vec& qd = qd_[s];
      const RowMatrix J = frame_jacobians(m_, q);
      const Vec Jqd = J * qd;
      auto pose = [&](const Vec& x) {
        const RowMatrix F = frames(m_, x);
        Vec out(12 * g.njacobians);
        for (int k = 0; k < g.njacobians; ++k) out.segment<12>(12 * k) = F.row(frame_of[k]).transpose();
        return out;
      };
      // Along q + e qd (no acceleration): the velocity from the first
      // differences, omega from R' = [omega] R; the bias is the acceleration,
      // p'' for the origin and alpha from R'' = ([alpha] + [omega]^2) R.
      const Vec p0 = pose(q), dpose = directional(pose, q, qd, 1e-3), ddpose = second(pose, q, qd, 1e-3);
      auto vee = [](const Eigen::Matrix3d& S) {  // the vector of the skew part of S
        return Eigen::Vector3d(0.5 * (S(2, 1) - S(1, 2)), 0.5 * (S(0, 2) - S(2, 0)), 0.5 * (S(1, 0) - S(0, 1)));
      };
      Vec fd(6 * g.njacobians), bfd(6 * g.njacobians);
      for (int k = 0; k < g.njacobians; ++k) {
        Eigen::Matrix3d R, dR, ddR;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) {
            R(r, c) = p0[12 * k + 3 * r + c];
            dR(r, c) = dpose[12 * k + 3 * r + c];
            ddR(r, c) = ddpose[12 * k + 3 * r + c];
          }
        const Eigen::Matrix3d W = dR * R.transpose();  // [omega]x
        fd.segment<3>(6 * k) = vee(W);
        fd.segment<3>(6 * k + 3) = dpose.segment<3>(12 * k + 9);
        bfd.segment<3>(6 * k) = vee(ddR * R.transpose() - W * W);  // [alpha]x
        bfd.segment<3>(6 * k + 3) = ddpose.segment<3>(12 * k + 9);
      }
      // Angular rows in rad/s, linear rows in L/s.
      Vec w(6 * g.njacobians);
      for (int k = 0; k < g.njacobians; ++k) w.segment<6>(6 * k) << 1, 1, 1, 1 / r_.length_scale, 1 / r_.length_scale, 1 / r_.length_scale;
      jac.add(Jqd.cwiseProduct(w), fd.cwiseProduct(w));
      const RowMatrix B = frame_biases(m_, q, qd);
      Vec b(6 * g.njacobians);
      for (int k = 0; k < g.njacobians; ++k) b.segment<6>(6 * k) = B.row(k).transpose();
      const double terms = amax(normalize_columns(J).cwiseProduct(w.replicate(1, n_))) * std::pow(amax(qd.cwiseQuotient(s_)), 2);
      bia.add(b.cwiseProduct(w), bfd.cwiseProduct(w), terms);
    }
    r_.checks.push_back(jac.done());
    r_.checks.push_back(bia.done());
  }

  // The frames against the product of their own elementary transforms
  // (descriptor frame_parents, transform_kinds; amounts from
  // transform_amounts), multiplied out here in plain numbers, and the points
  // against R_F a + o_F from their frames and coordinates (point_offsets).
  void frames_by_products() {
    const GeneratedModel& g = m_.generated();
    if (g.nframes == 0 || g.transform_amounts == nullptr) return;
    Accumulator fa("frames", "the product of each frame's elementary transforms (the model file's tree)", 1e-12);
    Accumulator pa("points", "R a + o of their frames, a their coordinates in the frame", 1e-12);
    const std::vector<double>& p = m_.evaluation_parameters();
    for (const Vec& q : q_) {
      Vec amounts(std::max(1, g.ntransforms));
      g.transform_amounts(q.data(), nullptr, nullptr, p.data(), amounts.data());
      std::vector<Eigen::Isometry3d> T(g.nframes);
      std::vector<int> state(g.nframes, 0);  // 0 to do, 1 in progress, 2 done
      std::function<const Eigen::Isometry3d&(int)> pose = [&](int k) -> const Eigen::Isometry3d& {
        if (state[k] == 2) return T[k];
        if (state[k] == 1) throw std::runtime_error("verify: the frame tree has a cycle at '" + std::string(g.frame_names[k]) + "'");
        state[k] = 1;
        Eigen::Isometry3d t = g.frame_parents[k] < 0 ? Eigen::Isometry3d::Identity() : pose(g.frame_parents[k]);
        for (int i = g.frame_transform_offsets[k]; i < g.frame_transform_offsets[k + 1]; ++i) {
          const double a = amounts[i];
          const int kind = g.transform_kinds[i];
          if (kind < 3) t.rotate(Eigen::AngleAxisd(a, Eigen::Vector3d::Unit(kind)));
          else t.translate(a * Eigen::Vector3d::Unit(kind - 3));
        }
        T[k] = t;
        state[k] = 2;
        return T[k];
      };
      const RowMatrix F = frames(m_, q);
      Mat got(g.nframes, 12), want(g.nframes, 12);
      for (int k = 0; k < g.nframes; ++k) {
        const Eigen::Isometry3d& t = pose(k);
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) want(k, 3 * r + c) = t.linear()(r, c);
        want.block<1, 3>(k, 9) = t.translation().transpose() / r_.length_scale;
        got.row(k) = F.row(k);
        got.block<1, 3>(k, 9) /= r_.length_scale;
      }
      fa.add(got, want, 1.0);
      if (g.npoints > 0) {
        Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> o(g.npoints, 3);
        g.point_offsets(q.data(), nullptr, nullptr, p.data(), o.data());
        const RowMatrix P = points(m_, q);
        Mat pw(g.npoints, 3);
        for (int i = 0; i < g.npoints; ++i) {
          const int f = g.point_frames[i];
          const Eigen::Vector3d a = o.row(i).transpose();
          pw.row(i) = (f < 0 ? a : Eigen::Vector3d(pose(f) * a)).transpose();
        }
        pa.add(Mat(P) / r_.length_scale, pw / r_.length_scale, 1.0);
      }
    }
    r_.checks.push_back(fa.done());
    if (g.npoints > 0) r_.checks.push_back(pa.done());
  }

  // Q_f = -dF/dqd with F the Rayleigh function (half the dissipated power). The
  // model's friction coefficients are set to distinct positive values first,
  // so that the check sees every friction term even where the file has zeros.
  void friction_check() {
    const GeneratedModel& g = m_.generated();
    std::vector<std::pair<std::string, double>> values;
    for (int c = 0; c < g.nparameter_checks; ++c) {
      const ParameterCheck& pc = g.parameter_check_table[c];
      if (pc.kind != ParameterCheckKind::FrictionCoefficient) continue;
      for (int i = 0; i < pc.nparameters; ++i) {
        const int p = g.parameter_check_parameters[pc.first_parameter + i];
        values.emplace_back(g.parameter_names[p], 0.5 + 0.1 * static_cast<double>(values.size()));
      }
    }
    if (values.empty()) return;
    const Model f = m_.with_parameters(values, "verify (friction coefficients)");
    Accumulator a("friction_forces", "minus the qd-gradient of the Rayleigh function (half the dissipated power)", 1e-9);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      // F is half the dissipated power, quadratic in qd.
      const Vec grad = 0.5 * rate_gradient([&](const Vec& x) { return dissipation_power(f, q, x); }, qd_[k]);
      a.add(normalize(friction_forces(f, q, qd_[k])), normalize(-grad));
    }
    r_.checks.push_back(a.done());
  }

  // The force elements' springs and dampers: their part of the applied
  // forces (the generated spring_forces, which holds them whatever their
  // coefficients, literals included) against -dU_s/dq - dR/dqd, U_s the
  // springs' energy and R half the dampers' power, by differences. The other
  // elements (generalized forces, point forces, torques) are the file's own
  // expressions; applied_forces minus spring_forces is theirs.
  void forces_check() {
    if (!m_.has_forces()) return;
    const GeneratedModel& g = m_.generated();
    // The springs, and the parameters among their coefficients (for the second check below).
    bool springs = false;
    std::vector<std::pair<std::string, double>> zero;
    for (int c = 0; c < g.nparameter_checks; ++c) {
      const ParameterCheck& pc = g.parameter_check_table[c];
      if (pc.kind != ParameterCheckKind::SpringCoefficients) continue;
      springs = true;
      for (int i = 0; i < pc.nparameters; ++i)
        zero.emplace_back(g.parameter_names[g.parameter_check_parameters[pc.first_parameter + i]], 0.0);
    }
    if (!springs) return;
    Accumulator a("spring_forces",
                  "minus the q-gradient of the springs' energy and the qd-gradient of half the dampers' power", 1e-7);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      const Vec& qd = qd_[k];
      const Mat dU = jacobian_by_differences([&](const Vec& x) { return Vec::Constant(1, spring_energy(m_, x)); }, q, 1, 1e-3);
      // R is half the dampers' power, quadratic in qd.
      const Vec dR = 0.5 * rate_gradient([&](const Vec& x) { return damping_power(m_, q, x); }, qd);
      a.add(normalize(spring_forces(m_, q, qd)), normalize(Vec(-dU.row(0).transpose() - dR)));
    }
    r_.checks.push_back(a.done());
    // applied_forces (what the dynamics use) holds the springs: where their
    // coefficients are parameters, switching those off moves it as it moves
    // spring_forces (springs with literal coefficients stay in both).
    if (zero.empty()) return;
    const Model off = m_.with_parameters(zero, "verify (springs' coefficient parameters switched off)");
    Accumulator b("applied_forces_springs", "spring_forces, each with the springs' coefficient parameters switched off", 1e-12);
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      const Vec& qd = qd_[k];
      const double t = 0.1 * static_cast<double>(k);
      b.add(normalize(Vec(applied_forces(m_, q, qd, t) - applied_forces(off, q, qd, t))),
            normalize(Vec(spring_forces(m_, q, qd) - spring_forces(off, q, qd))));
    }
    r_.checks.push_back(b.done());
  }

  // The fused functions the runtime's inverse and forward dynamics call
  // (inverse_dynamics_terms, dynamics_terms) against the separate functions
  // the checks above verified: the same expressions, so equal to rounding.
  void fused_check() {
    Accumulator a("fused_terms", "the separate functions (tau and J, and M, h, g, J and Jdot qd)", 1e-13);
    const int nq = m_.nq(), nc = m_.nc();
    Vec id(inverse_dynamics_terms_size(m_)), all(dynamics_terms_size(m_));
    for (std::size_t k = 0; k < q_.size(); ++k) {
      const Vec& q = q_[k];
      const Vec& qd = qd_[k];
      inverse_dynamics_terms(m_, q, qd, qdd_[k], id);
      dynamics_terms(m_, q, qd, all);
      Vec separate_id(id.size()), separate_all(all.size());
      separate_id.head(nq) = inverse_dynamics_residual(m_, q, qd, qdd_[k]);
      const RowMatrix J = constraint_jacobian(m_, q), M = mass_matrix(m_, q);
      separate_id.tail(nc * nq) = Eigen::Map<const Vec>(J.data(), nc * nq);
      const DynamicsTermsLayout at = dynamics_terms_layout(m_);
      separate_all.segment(at.M, nq * nq) = Eigen::Map<const Vec>(M.data(), nq * nq);
      separate_all.segment(at.h, nq) = velocity_product(m_, q, qd);
      separate_all.segment(at.g, nq) = gravity(m_, q);
      separate_all.segment(at.J, nc * nq) = Eigen::Map<const Vec>(J.data(), nc * nq);
      separate_all.segment(at.bias, nc) = constraint_bias(m_, q, qd);
      Vec got(id.size() + all.size()), want(got.size());
      got << id, all;
      want << separate_id, separate_all;
      a.add(got, want);
    }
    r_.checks.push_back(a.done());
  }

  // The lane-wise forms the batches call (inverse_dynamics_terms_lanes and
  // dynamics_terms_lanes, kLanes samples per call) against
  // inverse_dynamics_terms and dynamics_terms: the same operations in each
  // lane, so equal bit for bit (tolerance 0).
  void lanes_check() {
    Accumulator a("lane_terms", "inverse_dynamics_terms and dynamics_terms, one sample at a time (bit for bit)", 0.0);
    const int nq = m_.nq();
    const Eigen::Index id_size = inverse_dynamics_terms_size(m_), fd_size = dynamics_terms_size(m_);
    std::vector<double> q(nq * kLanes), qd(nq * kLanes), qdd(nq * kLanes), out(id_size * kLanes);
    std::vector<double> fd_out(fd_size * kLanes);
    Vec id_one(id_size), fd_one(fd_size), one(id_size + fd_size), lane(id_size + fd_size);
    for (std::size_t k = 0; k < q_.size(); k += kLanes) {
      const double *qs[kLanes], *qds[kLanes], *qdds[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t s = std::min(k + l, q_.size() - 1);  // the last sample fills the lanes left over
        qs[l] = q_[s].data();
        qds[l] = qd_[s].data();
        qdds[l] = qdd_[s].data();
      }
      interleave(qs, nq, q.data());
      interleave(qds, nq, qd.data());
      interleave(qdds, nq, qdd.data());
      const double* p = m_.evaluation_parameters().data();
      m_.generated().inverse_dynamics_terms_lanes(q.data(), qd.data(), qdd.data(), p, out.data());
      m_.generated().dynamics_terms_lanes(q.data(), qd.data(), nullptr, p, fd_out.data());
      // Per sample: both functions' outputs one after the other.
      for (int l = 0; l < kLanes && k + l < q_.size(); ++l) {
        inverse_dynamics_terms(m_, q_[k + l], qd_[k + l], qdd_[k + l], id_one);
        dynamics_terms(m_, q_[k + l], qd_[k + l], fd_one);
        one << id_one, fd_one;
        for (Eigen::Index i = 0; i < id_size; ++i) lane[i] = out[i * kLanes + l];
        for (Eigen::Index i = 0; i < fd_size; ++i) lane[id_size + i] = fd_out[i * kLanes + l];
        a.add_bits(lane, one);
      }
    }
    r_.checks.push_back(a.done());
  }

  // Forward dynamics' KKT factorization, solve and refinement written out for
  // the model's sparsity (the generated kkt_factor_and_solve), only where the
  // generator wrote them, against the runtime's loops on the samples' KKT
  // systems with random efforts (WrittenKktComparison: the factors to
  // rounding, L exactly zero wherever the written code leaves it zero, the
  // same solution; a refusal by one and not the other, or an inconsistent
  // pattern, fails).
  void written_kkt_check() {
    if (!WrittenKktComparison::has_written_kkt(m_)) return;
    Accumulator a("written_kkt", "the runtime's loops on the same KKT systems (L's zeros exactly)", 1e-12);
    WrittenKktComparison compare(m_);
    ForwardDynamicsOptions o;
    o.max_condition = std::numeric_limits<double>::infinity();  // every sample, as far as it factors
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    Vec u(m_.nu());
    std::string why;  // the first sample's reason for an infinite error, said with the check
    if (!compare.pattern_consistent())
      why = "the written code's zeros are not consistent (with every input NaN it did not refuse, or left L and d L "
            "zero at different places, or has no lane-wise form)";
    for (std::size_t k = 0; k < q_.size(); ++k) {
      for (int i = 0; i < m_.nu(); ++i) u[i] = uniform(rng_);
      const WrittenKktDifference d = compare.compare(q_[k], qd_[k], u, o);
      std::string wrong;
      if (!d.same_outcome)
        wrong = d.refusal.empty() ? "the loops refused or used another solver where the written code solved"
                                  : "the written code refused where the loops solved: " + d.refusal;
      else if (d.zeros_violated > 0)
        wrong = "L is not zero at " + std::to_string(d.zeros_violated) + " of the written code's structural zeros";
      if (why.empty() && !wrong.empty()) why = "sample " + std::to_string(k + 1) + ": " + wrong;
      const bool fails = !compare.pattern_consistent() || !wrong.empty();
      a.add_relative(fails ? INFINITY : std::max(d.factors, d.solution));
    }
    if (!why.empty()) a.c.against += "; " + why;
    r_.checks.push_back(a.done());
  }

  const Model& m_;
  VerificationOptions o_;
  int n_;
  std::mt19937 rng_;
  Vec s_;
  std::vector<Vec> q_, qd_, qdd_;
  VerificationReport r_;
};

}  // namespace

VerificationReport verify(const Model& m, const VerificationOptions& options) { return Verifier(m, options).run(); }

std::string format_report(const VerificationReport& r) {
  std::ostringstream os;
  char line[512];
  std::snprintf(line, sizeof line, "verify %s: %d checks at random states near the reference pose (length scale L = %.4g m)\n",
                r.model.c_str(), static_cast<int>(r.checks.size()), r.length_scale);
  os << line;
  std::snprintf(line, sizeof line, "  %-26s %7s %12s %10s  %s\n", "check", "samples", "max error", "tolerance", "result");
  os << line;
  for (const auto& c : r.checks) {
    std::snprintf(line, sizeof line, "  %-26s %7d %12.3e %10.1e  %s  (against %s)\n", c.name.c_str(), c.samples,
                  c.max_error, c.tolerance, c.passed ? "pass" : "FAIL", c.against.c_str());
    os << line;
  }
  std::snprintf(line, sizeof line, "mobility %d (coordinates minus the rank of J), %d motors; %.3f s\n", r.mobility,
                r.motors, r.seconds);
  os << line;
  const auto failed = r.failed();
  if (failed.empty()) {
    os << "all " << r.checks.size() << " checks passed\n";
  } else {
    os << failed.size() << " of " << r.checks.size() << " checks FAILED:";
    for (const auto& f : failed) os << " " << f;
    os << "\n";
  }
  return os.str();
}

std::string format_report_json(const VerificationReport& r) {
  nlohmann::ordered_json j;
  j["model"] = r.model;
  j["checks"] = nlohmann::ordered_json::array();
  for (const auto& c : r.checks) {
    nlohmann::ordered_json e;
    e["name"] = c.name;
    e["against"] = c.against;
    e["samples"] = c.samples;
    e["max_error"] = std::isfinite(c.max_error) ? nlohmann::ordered_json(c.max_error) : nlohmann::ordered_json(nullptr);
    e["tolerance"] = c.tolerance;
    e["passed"] = c.passed;
    j["checks"].push_back(e);
  }
  j["mobility"] = r.mobility;
  j["motors"] = r.motors;
  j["length_scale"] = r.length_scale;
  j["seconds"] = r.seconds;
  j["passed"] = r.passed();
  return j.dump(2) + "\n";
}

int verification_main(const GeneratedModel& generated, int argc, char** argv) {
  VerificationOptions o;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto number = [&](const char* what) -> long {
      if (i + 1 >= argc) throw std::invalid_argument(std::string(what) + ": expected a value");
      const std::string v = argv[++i];
      std::size_t used = 0;
      long n = 0;
      try {
        n = std::stol(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < (std::strcmp(what, "--seed") == 0 ? 0 : 1))
        throw std::invalid_argument(std::string(what) + ": expected a whole number" +
                                    (std::strcmp(what, "--seed") == 0 ? " >= 0" : " >= 1") + ", got '" + v + "'");
      return n;
    };
    try {
      if (a == "--samples") o.samples = static_cast<int>(number("--samples"));
      else if (a == "--seed") o.seed = static_cast<unsigned>(number("--seed"));
      else if (a == "--json") json = true;
      else throw std::invalid_argument("unknown argument '" + a + "' (expected --samples N, --seed S, --json)");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
      return 2;
    }
  }
  try {
    const VerificationReport r = verify(Model(generated), o);
    std::fputs((json ? format_report_json(r) : format_report(r)).c_str(), stdout);
    return r.passed() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 1;
  }
}

}  // namespace hybridyn
