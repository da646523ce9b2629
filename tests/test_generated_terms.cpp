// Every generated function of every shipped model against an independent
// numeric computation, through hybridyn::verify (the checks a user runs with
// hybridyn verify); the frames against plain DH products read from the model
// file are in test_frames_dh.cpp, which needs the generator's model reader.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hybridyn/verification.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

class GeneratedTerms : public ::testing::TestWithParam<ModelCase> {
 protected:
  Model m{*GetParam().generated};
  Eigen::VectorXd q0 = reference(m);
  std::vector<Eigen::VectorXd> states() {
    return {q0, wiggle(q0, 1, 0.05), wiggle(q0, 2, 0.1), assemble(m, wiggle(q0, 3, 0.08))};
  }
};

// The checks of hybridyn verify (verification.hpp), one implementation: J
// against differences of Gamma, Jdot qd against second differences, M against
// the Hessian of K, g = dU/dq, tau and h against Euler-Lagrange by
// differences, derived rates, frame Jacobians and biases against differences
// of the poses, friction against the Rayleigh function, springs against their
// energy and dampers' power. Every check the model has must be there and pass.
TEST_P(GeneratedTerms, EveryVerificationCheckPasses) {
  VerificationOptions o;
  o.samples = 6;
  const VerificationReport r = verify(m, o);
  std::vector<std::string> expected = {"reference_pose", "constraints_independent", "mass_matrix_symmetric",
                                       "mass_matrix_positive", "mass_matrix_hessian", "kinetic_energy_quadratic",
                                       "gravity", "inverse_dynamics", "velocity_product", "frame_rotations",
                                       "fused_terms", "lane_terms"};
  const GeneratedModel& g = m.generated();
  if (m.nc() > 0) expected.insert(expected.end(), {"constraint_jacobian", "constraint_bias"});
  if (g.kkt_factor_and_solve) expected.push_back("written_kkt");
  if (g.nderived > 0) expected.push_back("derived_rates");
  if (g.nframes > 0) expected.push_back("frames");
  if (g.npoints > 0) expected.push_back("points");
  if (g.njacobians > 0) expected.insert(expected.end(), {"frame_jacobians", "frame_biases"});
  for (int c = 0; c < g.nparameter_checks; ++c) {
    if (g.parameter_check_table[c].kind == ParameterCheckKind::FrictionCoefficient) expected.push_back("friction_forces");
    if (g.parameter_check_table[c].kind == ParameterCheckKind::SpringCoefficients) {
      expected.push_back("spring_forces");
      if (g.parameter_check_table[c].nparameters > 0) expected.push_back("applied_forces_springs");
    }
  }
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  std::vector<std::string> got;
  for (const auto& c : r.checks) {
    got.push_back(c.name);
    EXPECT_EQ(c.samples, c.name == "reference_pose" ? 1 : o.samples) << c.name;
    EXPECT_TRUE(c.passed) << c.name << ": error " << c.max_error << " (tolerance " << c.tolerance << ") against "
                          << c.against;
    RecordProperty(c.name + "_max_error", std::to_string(c.max_error));
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  EXPECT_EQ(r.mobility, m.nq() - m.nc());
  EXPECT_TRUE(r.passed());
}

// On the motions the constraints allow (N spans the null space of J) M is
// definite away from the reference pose. Coordinates without inertia of their
// own (the S joint angles of the extended formulation, the legs' lengths of
// stewart_distances) make M itself only semi-definite (verify checks that).
// At the 3PRS-RRP reference pose (theta14 = 0) every arm mass lies on the
// theta13 axis with no axial inertia, so even the constrained inertia is only
// semi-definite there; away from it it is definite.
TEST_P(GeneratedTerms, ConstrainedInertiaIsDefiniteAwayFromTheReferencePose) {
  for (int s = 1; s < 3; ++s) {
    const Eigen::VectorXd q = states()[s];
    const RowMatrix M = mass_matrix(m, q);
    const Eigen::MatrixXd N = null_space(constraint_jacobian(m, q));
    const Eigen::MatrixXd Mc = N.transpose() * M * N;
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(Mc).info(), Eigen::Success) << "state " << s;
  }
}

TEST_P(GeneratedTerms, ReferencePoseIsAssembledAndRegular) {
  EXPECT_LT(constraints(m, q0).norm(), 1e-12);
  RowMatrix J = constraint_jacobian(m, q0);
  ASSERT_EQ(J.rows(), m.nc());
  // No constraints (an open chain): rank nc = 0 holds trivially, and there is no smallest singular value.
  if (m.nc() == 0) return;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  EXPECT_GT(svd.singularValues().minCoeff(), 1e-3);
}

// The fused functions (one call for what a sample of inverse or forward
// dynamics needs) give the separate functions' values: the same expressions,
// so the same numbers to the bit (no reassociation: the build has no
// -ffast-math).
TEST_P(GeneratedTerms, FusedFunctionsGiveTheSeparateFunctionsValues) {
  const int nq = m.nq(), nc = m.nc();
  for (int s = 0; s < 4; ++s) {
    const Eigen::VectorXd q = states()[s], qd = wiggle(Eigen::VectorXd::Zero(nq), s + 1, 0.7),
                          qdd = wiggle(Eigen::VectorXd::Zero(nq), s + 5, 1.3);
    Eigen::VectorXd id(inverse_dynamics_terms_size(m)), all(dynamics_terms_size(m));
    inverse_dynamics_terms(m, q, qd, qdd, id);
    dynamics_terms(m, q, qd, all);
    const RowMatrix J = constraint_jacobian(m, q), M = mass_matrix(m, q);
    EXPECT_EQ(id.head(nq), inverse_dynamics_residual(m, q, qd, qdd)) << "state " << s;
    EXPECT_EQ(RowMatrix(Eigen::Map<const RowMatrix>(id.data() + nq, nc, nq)), J) << "state " << s;
    EXPECT_EQ(RowMatrix(Eigen::Map<const RowMatrix>(all.data(), nq, nq)), M) << "state " << s;
    EXPECT_EQ(all.segment(nq * nq, nq), velocity_product(m, q, qd)) << "state " << s;
    EXPECT_EQ(all.segment(nq * nq + nq, nq), gravity(m, q)) << "state " << s;
    EXPECT_EQ(RowMatrix(Eigen::Map<const RowMatrix>(all.data() + nq * nq + 2 * nq, nc, nq)), J) << "state " << s;
    EXPECT_EQ(all.tail(nc), constraint_bias(m, q, qd)) << "state " << s;
  }
  // Wrong sizes and non-finite input are refused like the separate functions'.
  Eigen::VectorXd wrong(dynamics_terms_size(m) + 1), wrong_id(inverse_dynamics_terms_size(m) + 1);
  EXPECT_THROW(dynamics_terms(m, q0, q0, wrong), std::invalid_argument);
  EXPECT_THROW(inverse_dynamics_terms(m, q0, q0, q0, wrong_id), std::invalid_argument);
  Eigen::VectorXd id(inverse_dynamics_terms_size(m)), all(dynamics_terms_size(m));
  for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    Eigen::VectorXd bad = q0;
    bad[bad.size() - 1] = v;
    const std::string entry = "qd[" + std::to_string(bad.size() - 1) + "]";
    try {
      inverse_dynamics_terms(m, q0, bad, q0, id);
      ADD_FAILURE() << "a rate " << v << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("inverse_dynamics_terms: " + entry), std::string::npos) << e.what();
    }
    try {
      dynamics_terms(m, q0, bad, all);
      ADD_FAILURE() << "a rate " << v << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("dynamics_terms: " + entry), std::string::npos) << e.what();
    }
  }
}

// The generated code assumes that its output shares no storage with its
// inputs (__restrict): the wrappers refuse such a call with a message.
TEST_P(GeneratedTerms, AnOutputSharingStorageWithAnInputIsRefused) {
  const int nq = m.nq();
  Eigen::VectorXd buf(2 * nq);
  buf.head(nq) = q0;
  Eigen::Map<Eigen::VectorXd> q(buf.data(), nq), overlapping(buf.data() + nq - 1, nq), apart(buf.data() + nq, nq);
  try {
    gravity(m, q, overlapping);
    ADD_FAILURE() << "an output overlapping q was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gravity: the output shares storage with an input"), std::string::npos)
        << e.what();
  }
  gravity(m, q, apart);
  EXPECT_EQ(Eigen::VectorXd(apart), gravity(m, q0));
  // A matrix output (RowMatrixRef) over q's storage.
  Eigen::VectorXd big(nq * nq + nq);
  big.head(nq) = q0;
  Eigen::Map<Eigen::VectorXd> qb(big.data(), nq);
  Eigen::Map<RowMatrix> over(big.data() + nq - 1, nq, nq);
  try {
    mass_matrix(m, qb, over);
    ADD_FAILURE() << "a mass matrix over q was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass_matrix: the output shares storage with an input"), std::string::npos)
        << e.what();
  }
  // A model without force elements refuses the overlap too (it would zero q).
  Eigen::Map<Eigen::VectorXd> forces_over(buf.data() + nq - 1, nq);
  EXPECT_THROW(applied_forces(m, q, q, 0.0, forces_over), std::invalid_argument);
}

// The layout the generated functions read (the parameters, then
// nparameter_terms finite terms, as the descriptor says) on every shipped model.
TEST_P(GeneratedTerms, EvaluationParametersAreTheParametersAndTheirTerms) {
  const GeneratedModel& g = m.generated();
  const std::vector<double>& pe = m.evaluation_parameters();
  ASSERT_EQ(static_cast<int>(pe.size()), g.np + g.nparameter_terms);
  EXPECT_TRUE(std::equal(m.parameters().begin(), m.parameters().end(), pe.begin()));
  std::vector<double> terms(std::max(1, g.nparameter_terms), std::nan(""));
  g.parameter_terms(nullptr, nullptr, nullptr, m.parameters().data(), terms.data());
  for (int k = 0; k < g.nparameter_terms; ++k) {
    EXPECT_EQ(pe[g.np + k], terms[k]) << "term " << k;
    EXPECT_TRUE(std::isfinite(pe[g.np + k])) << "term " << k;
  }
}

// Changing parameters recomputes their terms (a stale term would fail the
// comparison with parameter_terms of the new values): the rail angle psi and
// the rod length a6 of the 3PRS-RRP (cos(pi/2 - psi) and m2 a6^2 are terms);
// and every verify check passes at the new values. Against a computation that
// does not read the terms at all: GeneratedFrames.EveryFunctionEqualsItsTapeAtOtherParameterValues.
TEST(ParameterTerms, FollowTheParameterValuesIntoEveryFunction) {
  const Model m(models::prs3_rrp());
  ASSERT_GT(m.generated().nparameter_terms, 0);
  const Model changed = m.with_parameters({{"psi", 0.6}, {"a6", 1.1 * m.parameter("a6")}});
  const int np = m.np(), nt = m.generated().nparameter_terms;
  std::vector<double> terms(nt);
  m.generated().parameter_terms(nullptr, nullptr, nullptr, changed.parameters().data(), terms.data());
  int moved = 0;
  for (int k = 0; k < nt; ++k) {
    EXPECT_EQ(changed.evaluation_parameters()[np + k], terms[k]) << "term " << k;
    moved += changed.evaluation_parameters()[np + k] != m.evaluation_parameters()[np + k];
  }
  EXPECT_GT(moved, 0);
  VerificationOptions o;
  o.samples = 4;
  const VerificationReport r = verify(changed, o);
  for (const auto& c : r.checks)
    EXPECT_TRUE(c.passed) << c.name << ": error " << c.max_error << " (tolerance " << c.tolerance << ")";
  EXPECT_TRUE(r.passed());
}

// A term that is NaN fails the checks that read it: before, a comparison of
// NaN with NaN read as a difference of 0 (maxCoeff and std::max drop NaN) and
// passed. Here the four-bar's potential energy is NaN (M and g, which the
// model itself checks, are not): "gravity" (g against dU/dq) must fail, and
// the report with it.
void nan_energy(const double*, const double*, const double*, const double*, double* out) noexcept {
  out[0] = std::numeric_limits<double>::quiet_NaN();
}
TEST(Verification, ATermThatIsNotANumberFailsItsCheck) {
  GeneratedModel broken = models::fourbar();
  broken.potential_energy = nan_energy;
  const Model m(broken);
  VerificationOptions o;
  o.samples = 2;
  const VerificationReport r = verify(m, o);
  bool seen = false;
  for (const auto& c : r.checks)
    if (c.name == "gravity") {
      seen = true;
      EXPECT_FALSE(c.passed);
      EXPECT_TRUE(std::isinf(c.max_error)) << c.max_error;
    }
  EXPECT_TRUE(seen);
  EXPECT_FALSE(r.passed());
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, GeneratedTerms, ::testing::ValuesIn(model_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace hybridyn::test
