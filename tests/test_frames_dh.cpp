// The generated frames and points of every shipped model against plain Eigen
// products of the model file's own rows (Craig's modified DH transform written
// out, elementary transforms), read with the generator's model reader.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "derive.hpp"
#include "model.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

class GeneratedFrames : public ::testing::TestWithParam<ModelCase> {
 protected:
  Model m{*GetParam().generated};
  Eigen::VectorXd q0 = reference(m);
  std::vector<Eigen::VectorXd> states() {
    return {q0, wiggle(q0, 1, 0.05), wiggle(q0, 2, 0.1), assemble(m, wiggle(q0, 3, 0.08))};
  }
};

Eigen::Matrix4d elementary(gen::Transform::Kind k, double a) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const double c = std::cos(a), s = std::sin(a);
  using K = gen::Transform::Kind;
  switch (k) {
    case K::RotX: T.block<3, 3>(0, 0) << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case K::RotY: T.block<3, 3>(0, 0) << c, 0, s, 0, 1, 0, -s, 0, c; break;
    case K::RotZ: T.block<3, 3>(0, 0) << c, -s, 0, s, c, 0, 0, 0, 1; break;
    case K::TransX: T(0, 3) = a; break;
    case K::TransY: T(1, 3) = a; break;
    case K::TransZ: T(2, 3) = a; break;
  }
  return T;
}

// Craig's modified DH transform written out (paper eq. 4).
Eigen::Matrix4d craig(double alpha, double a, double theta, double d) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d T;
  T << ct, -st, 0, a, st * ca, ct * ca, -sa, -d * sa, st * sa, ct * sa, ca, d * ca, 0, 0, 0, 1;
  return T;
}

TEST_P(GeneratedFrames, FramesMatchPlainDhProducts) {
  gen::Model file = gen::load_model(GetParam().yaml);
  gen::Evaluator eval(file);
  ASSERT_EQ(static_cast<int>(file.frames.size()), m.generated().nframes);
  for (const auto& q : states()) {
    std::vector<double> qv(q.data(), q.data() + q.size());
    std::map<std::string, Eigen::Matrix4d> T;
    T["world"] = Eigen::Matrix4d::Identity();
    RowMatrix F = frames(m, q);
    for (std::size_t k = 0; k < file.frames.size(); ++k) {
      const auto& f = file.frames[k];
      Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
      if (f.from_dh) {
        local = craig(eval(f.dh_alpha, qv), eval(f.dh_a, qv), eval(f.dh_theta, qv), eval(f.dh_d, qv));
      } else {
        for (const auto& op : f.ops) local = local * elementary(op.kind, eval(op.amount, qv));
      }
      T[f.name] = T.at(f.parent) * local;
      Eigen::Matrix4d got = Eigen::Matrix4d::Identity();
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) got(i, j) = F(k, 3 * i + j);
        got(i, 3) = F(k, 9 + i);
      }
      EXPECT_TRUE(near(got, T[f.name], 1e-13)) << "frame " << f.name;
    }
    // Points: their frame's pose applied to their coordinates in it.
    RowMatrix P = points(m, q);
    for (std::size_t k = 0; k < file.points.size(); ++k) {
      const auto& p = file.points[k];
      Eigen::Vector4d at(eval(p.at[0], qv), eval(p.at[1], qv), eval(p.at[2], qv), 1.0);
      Eigen::Vector3d want = (T.at(p.frame) * at).head<3>();
      EXPECT_TRUE(near(P.row(k).transpose(), want, 1e-13)) << "point " << p.name;
    }
  }
}

// Every compiled generated function against the generator's own tape
// evaluated numerically (every temporary computed from its definition, no
// parameter terms), at parameter values other than the model file's (zero ones included): the
// compiled code reads the parameter terms parameter_terms computed for those
// values as p[np + k], so a term emitted wrong, or read at the wrong index,
// shows here.
TEST_P(GeneratedFrames, EveryFunctionEqualsItsTapeAtOtherParameterValues) {
  const GeneratedModel& g = *GetParam().generated;
  const gen::Derivation d = gen::derive(gen::load_model(GetParam().yaml), gen::Options{});
  ASSERT_EQ(static_cast<int>(d.parameter_terms.size()), g.nparameter_terms);
  std::vector<double> p(g.np), pe(g.np + g.nparameter_terms + 1);
  // Relative and absolute steps: parameters that are zero in the model file (offsets, friction) move too.
  for (int i = 0; i < g.np; ++i)
    pe[i] = p[i] = g.parameter_defaults[i] * (1 + 0.02 * std::sin(1.3 * i + 0.5)) + 0.01 * std::sin(0.7 * i + 0.2);
  g.parameter_terms(nullptr, nullptr, nullptr, p.data(), pe.data() + g.np);
  const std::map<std::string, GeneratedFunction> plain = {
      {"constraints", g.constraints}, {"constraint_jacobian", g.constraint_jacobian},
      {"constraint_bias", g.constraint_bias}, {"mass_matrix", g.mass_matrix},
      {"velocity_product", g.velocity_product}, {"gravity", g.gravity}, {"inverse_dynamics", g.inverse_dynamics},
      {"inverse_dynamics_terms", g.inverse_dynamics_terms}, {"dynamics_terms", g.dynamics_terms},
      {"kinetic_energy", g.kinetic_energy}, {"potential_energy", g.potential_energy}, {"points", g.points},
      {"frames", g.frames}, {"derived", g.derived}, {"derived_rates", g.derived_rates},
      {"frame_jacobians", g.frame_jacobians}, {"frame_biases", g.frame_biases},
      {"transform_amounts", g.transform_amounts}, {"point_offsets", g.point_offsets},
      {"friction_forces", g.friction_forces}, {"parameter_checks", g.parameter_checks},
      {"parameter_terms", g.parameter_terms}};
  const std::map<std::string, GeneratedForceFunction> forces = {{"applied_forces", g.applied_forces},
                                                                {"spring_forces", g.spring_forces},
                                                                {"spring_energy", g.spring_energy},
                                                                {"damping_power", g.damping_power}};
  const Eigen::VectorXd q = wiggle(q0, 4, 0.1), qd = wiggle(Eigen::VectorXd::Zero(m.nq()), 5, 0.7),
                        qdd = wiggle(Eigen::VectorXd::Zero(m.nq()), 6, 1.1);
  const std::vector<double> vq(q.data(), q.data() + q.size()), vqd(qd.data(), qd.data() + qd.size()),
      vqdd(qdd.data(), qdd.data() + qdd.size());
  const double t = 0.3;
  const std::vector<double> temps = d.tape->evaluate(vq, vqd, vqdd, p, t);
  int checked = 0;
  for (const gen::Function& f : d.functions) {
    const int n = static_cast<int>(f.outputs.size());
    std::vector<double> got(n + 1, std::nan("")), want(n);
    // The checks and the terms themselves read the parameters alone.
    const double* pf = f.name == "parameter_checks" || f.name == "parameter_terms" ? p.data() : pe.data();
    if (f.force_signature) {
      ASSERT_TRUE(forces.count(f.name) && forces.at(f.name)) << f.name;
      forces.at(f.name)(q.data(), qd.data(), t, pf, got.data());
    } else {
      ASSERT_TRUE(plain.count(f.name) && plain.at(f.name)) << f.name;
      plain.at(f.name)(q.data(), qd.data(), qdd.data(), pf, got.data());
    }
    double scale = 1;
    for (int i = 0; i < n; ++i) {
      want[i] = d.tape->eval(f.outputs[i], temps, vq, vqd, vqdd, p, t);
      scale = std::max(scale, std::fabs(want[i]));
    }
    for (int i = 0; i < n; ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * scale) << f.name << "[" << i << "]";
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(plain.size() + (g.nforces > 0 ? forces.size() : 0)));
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, GeneratedFrames, ::testing::ValuesIn(model_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hybridyn::test
