// Parameter values at run time obey the model file's rules (what hybridyn-gen
// checks in a model file) and keep the mechanism assemblable: absurd values are
// refused with a message naming the parameter, the body or constraint, and the
// rule; valid ones move the reference pose onto the new constraints.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "hybridyn/parameter_files.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

// The message of the std::invalid_argument that `f` throws ("" and a failure if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::invalid_argument, nothing was thrown";
  return "";
}

void expect_contains(const std::string& message, const std::vector<std::string>& parts) {
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

std::string write_parameters(const std::string& name, const std::string& yaml) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << yaml;
  return path;
}

struct Absurd {
  std::string name;
  double value;
  std::vector<std::string> message;
};

TEST(Parameters, AbsurdValuesAreRefused) {
  const Model m(models::prs3_rrp());
  const std::vector<Absurd> cases = {
      {"m3", -5, {"parameter m3 = -5: body 'platform_disc' needs a mass >= 0 (got -5)"}},
      {"m2", -1, {"parameter m2 = -1: body 'rod1' needs a mass >= 0 (got -1)", "body 'rod3'"}},
      {"m4", -1e-3, {"parameter m4 = -0.001: body 'link4' needs a mass >= 0 (got -0.001)"}},
      {"a6", 0, {"parameter a6 = 0: constraint 'rod_length1' needs a distance > 0 (got 0)", "rod 'rod1'"}},
      {"a6", -0.55, {"parameter a6 = -0.55: constraint 'rod_length1' needs a distance > 0 (got -0.55)"}},
      {"c_P", -2, {"parameter c_P = -2: the friction on 'd15' needs a coefficient >= 0 (got -2)"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name + " = " + std::to_string(c.value));
    expect_contains(refusal([&] { m.with_parameter(c.name, c.value); }), c.message);
  }
}

// Geometry that assembles but means nothing (a negative platform radius
// mirrors the S joints through the centre, a zero base radius puts every rail
// foot at the centre) is refused by the ranges the model file declares.
TEST(Parameters, DeclaredRangesAreEnforced) {
  Model m(models::prs3_rrp());
  expect_contains(refusal([&] { m.with_parameter("r2", -1.0); }),
                  {"parameter r2 = -1: outside its range (0, inf) (model file 3prs_rrp.yaml)"});
  expect_contains(refusal([&] { m.with_parameter("r1", 0.0); }), {"parameter r1 = 0: outside its range (0, inf)"});
  expect_contains(refusal([&] { m.with_parameter("psi", M_PI / 2); }), {"outside its range (0, 1.5707963267948966)"});
  EXPECT_NO_THROW(m.with_parameter("a5", 0.0));  // a closed bound: "[0, inf)"
  expect_contains(refusal([&] { m.with_parameter("a5", -1e-9); }), {"outside its range [0, inf)"});
  // From a file too, naming the file.
  const std::string path = write_parameters("negative_r2.yaml", "parameters:\n  r2: -0.2\n");
  try {
    with_parameters_from_file(m, path);
    ADD_FAILURE() << "a parameter file with r2 = -0.2 was accepted";
  } catch (const std::exception& e) {
    expect_contains(e.what(), {path + ": parameter r2 = -0.2: outside its range (0, inf)"});
  }
  // The descriptor carries the ranges as the model file writes them.
  const GeneratedModel& g = m.generated();
  EXPECT_STREQ(g.parameter_ranges[m.parameter_index("r2")], "(0, inf)");
  EXPECT_STREQ(g.parameter_ranges[m.parameter_index("g")], "");
  EXPECT_TRUE(std::isinf(g.parameter_upper[m.parameter_index("r2")]));
}

TEST(Parameters, ValidChangesAssembleTheReferencePose) {
  const Model m(models::prs3_rrp());
  const Eigen::VectorXd generated = reference(m);
  EXPECT_EQ(m.reference_pose(), generated);  // the model file's values: the generated pose

  const Model longer = m.with_parameter("a6", 0.6);
  EXPECT_GT(constraints(longer, generated).norm(), 1e-3);  // the generated pose no longer assembles
  EXPECT_LT(constraints(longer, longer.reference_pose()).norm(), 1e-12);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(constraint_jacobian(longer, longer.reference_pose())).rank(), m.nc());

  // Masses leave the constraints alone: the pose stays the generated one.
  const Model heavier = m.with_parameter("m3", 30.0);
  EXPECT_EQ(heavier.parameter("m3"), 30.0);
  EXPECT_EQ(heavier.reference_pose(), generated);
  EXPECT_LT(constraints(heavier, heavier.reference_pose()).norm(), 1e-12);

  // The pose is a function of the values, not of the history of changes.
  EXPECT_EQ(longer.with_parameter("a6", 0.55).reference_pose(), generated);
  EXPECT_EQ(m.with_parameter("r1", 0.41).with_parameter("a6", 0.6).reference_pose(),
            m.with_parameter("a6", 0.6).with_parameter("r1", 0.41).reference_pose());
}

TEST(Parameters, FromFileAppliesTheRulesToTheNewValues) {
  const Model m(models::prs3_rrp());
  const std::string good = write_parameters("good.yaml", "parameters:\n  a6: {value: 0.6, unit: m}\n  m3: 30\n");
  const Model g = with_parameters_from_file(m, good);
  EXPECT_EQ(g.parameter("a6"), 0.6);
  EXPECT_EQ(g.parameter("m3"), 30.0);
  EXPECT_LT(constraints(g, g.reference_pose()).norm(), 1e-12);

  const std::string bad = write_parameters("bad.yaml", "parameters:\n  a6: 0.6\n  m3: -5\n");
  expect_contains(refusal([&] { with_parameters_from_file(m, bad); }),
                  {bad + ": parameter m3 = -5: body 'platform_disc' needs a mass >= 0 (got -5)"});
}

TEST(Parameters, FourbarRulesAndAssembly) {
  const Model m(models::fourbar());
  expect_contains(refusal([&] { m.with_parameter("m2", -1); }),
                  {"parameter m2 = -1: body 'coupler_link' needs a mass >= 0 (got -1)"});
  expect_contains(refusal([&] { m.with_parameter("c", -0.1); }),
                  {"parameter c = -0.1: the friction on 'theta1' needs a coefficient >= 0 (got -0.1)"});
  // A coupler longer than the other three links together cannot close the loop.
  expect_contains(refusal([&] { m.with_parameter("l2", 1.0); }),
                  {"parameter l2 = 1: the mechanism does not assemble", "|Gamma| = "});
  const Model longer = m.with_parameter("l2", 0.37);
  EXPECT_GT(constraints(longer, reference(m)).norm(), 1e-3);
  EXPECT_LT(constraints(longer, longer.reference_pose()).norm(), 1e-12);
  const std::string file = write_parameters("fourbar.yaml", "parameters:\n  l2: 0.37\n  m2: 2\n");
  const Model f = with_parameters_from_file(m, file);
  EXPECT_EQ(f.reference_pose(), longer.reference_pose());
  EXPECT_EQ(f.parameter("m2"), 2.0);
  const std::string apart = write_parameters("fourbar-apart.yaml", "parameters:\n  l0: 0.3\n  l2: 1.0\n");
  expect_contains(refusal([&] { with_parameters_from_file(m, apart); }),
                  {apart + ": parameter l2 = 1: the mechanism does not assemble"});
}

// The inertia rules (no shipped model can break them without a negative mass
// first): the fourbar's descriptor with one check, on a tensor built from the
// masses m2 (p[5]) and m3 (p[6]), which the constraints do not depend on.
void asymmetric(const double*, const double*, const double*, const double* p, double* out) noexcept {
  const double I[9] = {1, p[5] - 1, 0, 0, 1, 0, 0, 0, p[6]};
  for (int i = 0; i < 9; ++i) out[i] = I[i];
}
void symmetric(const double*, const double*, const double*, const double* p, double* out) noexcept {
  const double I[9] = {1, p[5] - 1, 0, p[5] - 1, 1, 0, 0, 0, p[6]};
  for (int i = 0; i < 9; ++i) out[i] = I[i];
}

TEST(Parameters, InertiaRules) {
  static const int involved[] = {5, 6};
  static const ParameterCheck check[] = {{ParameterCheckKind::Inertia, "block", 0, 9, 0, 2}};
  GeneratedModel g = models::fourbar();
  g.nparameter_checks = 1;
  g.nparameter_check_values = 9;
  g.parameter_check_table = check;
  g.parameter_check_parameters = involved;
  g.parameter_checks = asymmetric;
  const Model a(g);  // m2 = 1: symmetric
  expect_contains(refusal([&] { a.with_parameter("m2", 1.5); }),
                  {"parameter m2 = 1.5: body 'block' needs a symmetric inertia tensor"});
  GeneratedModel h = g;
  h.parameter_checks = symmetric;
  const Model s(h);
  // Eigenvalues 1 -+ (m2 - 1) and m3.
  expect_contains(refusal([&] { s.with_parameter("m2", 2.2); }),
                  {"parameter m2 = 2.2: body 'block' needs a positive semi-definite inertia tensor "
                   "(smallest eigenvalue -0.2)"});
  expect_contains(refusal([&] { s.with_parameter("m3", 2.5); }),
                  {"parameter m3 = 2.5: body 'block' needs principal moments of inertia that satisfy the triangle "
                   "inequality (got 1 + 1 < 2.5)"});
  EXPECT_NO_THROW(s.with_parameter("m3", 2.0));  // on the bound: a thin disc
  EXPECT_NO_THROW(s.with_parameter("m2", 1.2));  // products of inertia: 0.8, 1.2, 0.8
}

}  // namespace
}  // namespace hybridyn::test
