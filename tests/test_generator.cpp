// The generator itself: it refuses inconsistent models with a clear message,
// it is deterministic, and CSE does what it says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <fstream>
#include <iterator>
#include <sstream>

#include "derive.hpp"
#include "emit.hpp"
#include "kkt.hpp"
#include "model.hpp"
#include "urdf.hpp"
#include "version.hpp"

namespace hybridyn::gen {
namespace {

std::string fourbar_text() {
  std::ifstream in(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replace(std::string s, const std::string& a, const std::string& b) {
  auto i = s.find(a);
  EXPECT_NE(i, std::string::npos) << "test setup: '" << a << "' not in the model";
  if (i != std::string::npos) s.replace(i, a.size(), b);
  return s;
}

// Runs the whole pipeline and returns the error message ("" when none).
std::string error_of(const std::string& text) {
  try {
    Model m = parse_model(text, "broken.yaml");
    Derivation d = derive(m, Options{});
    emit(d);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// The written KKT factorization's sparsity (kkt.hpp) on patterns small
// enough to count by hand, Q = [A + B^T B, B^T; B, 0] eliminated in order:
// the nonzeros of L below the diagonal and the multiplications of the column
// updates (for each column j and each row i >= j it keeps, one per k < j
// with L(j, k) and L(i, k) nonzero).
TEST(Generator, WrittenKktCountsTheFillOfHandMadePatterns) {
  const auto pattern = [](int nq, int nc, std::vector<std::pair<int, int>> m, std::vector<std::pair<int, int>> j) {
    KktPattern p;
    p.nq = nq;
    p.nc = nc;
    p.M.assign(nq * nq, false);
    p.J.assign(nc * nq, false);
    for (int i = 0; i < nq; ++i) p.M[i * nq + i] = true;
    for (auto [a, b] : m) p.M[a * nq + b] = p.M[b * nq + a] = true;
    for (auto [r, c] : j) p.J[r * nq + c] = true;
    return p;
  };
  // A diagonal M without constraints: nothing below the diagonal, no update.
  KktCode c = kkt_code(pattern(3, 0, {}, {}), "x");
  EXPECT_TRUE(c.written);
  EXPECT_EQ(c.nonzeros, 0);
  EXPECT_EQ(c.updates, 0);
  EXPECT_EQ(c.body.find("const T l"), std::string::npos);
  EXPECT_NE(c.body.find("Io::put(Q, 1, T{});"), std::string::npos);  // L(1, 0) = 0, written as such
  // Two blocks {0, 1}, {2, 3}: L(1, 0) and L(3, 2); one update each for the
  // diagonal of columns 1 and 3.
  c = kkt_code(pattern(4, 0, {{0, 1}, {2, 3}}, {}), "x");
  EXPECT_EQ(c.nonzeros, 2);
  EXPECT_EQ(c.updates, 2);
  // An arrow: 0 coupled with 1 and 2, which are not coupled: L(2, 1) fills
  // in; updates: column 1 rows 1 and 2 by k = 0, column 2 row 2 by k = 0, 1.
  c = kkt_code(pattern(3, 0, {{0, 1}, {0, 2}}, {}), "x");
  EXPECT_EQ(c.nonzeros, 3);
  EXPECT_EQ(c.updates, 4);
  // The other arrow (2 coupled with 0 and 1) has no fill: eliminating the
  // hub last keeps L(1, 0) zero.
  c = kkt_code(pattern(3, 0, {{2, 0}, {2, 1}}, {}), "x");
  EXPECT_EQ(c.nonzeros, 2);
  EXPECT_EQ(c.updates, 2);
  // A diagonal M and one constraint on both coordinates, J = [1 1]: B^T B
  // couples them (L(1, 0)), B gives L(2, 0) and L(2, 1); updates: column 1
  // rows 1 and 2 by k = 0, column 2 row 2 by k = 0, 1.
  c = kkt_code(pattern(2, 1, {}, {{0, 0}, {0, 1}}), "x");
  EXPECT_EQ(c.nonzeros, 3);
  EXPECT_EQ(c.updates, 4);
  // A coordinate without inertia seen by a constraint alone (M(1, 1) is
  // still read: a zero pivot then, and the runtime's LU decides), and a
  // constraint on coordinate 1 only: L(2, 1); nothing else couples them.
  KktPattern massless = pattern(2, 1, {}, {{0, 1}});
  massless.M[1 * 2 + 1] = false;
  c = kkt_code(massless, "x");
  EXPECT_EQ(c.nonzeros, 1);
  EXPECT_EQ(c.updates, 1);
  EXPECT_NE(c.body.find("Io::get(A, 3)"), std::string::npos);
  // Too large: a full M of 30 coordinates, 4,495 multiplications and 435
  // entries of L, past kLargestWrittenKkt: nothing written.
  std::vector<std::pair<int, int>> full;
  for (int a = 0; a < 30; ++a)
    for (int b = 0; b < a; ++b) full.emplace_back(a, b);
  c = kkt_code(pattern(30, 0, full, {}), "x");
  EXPECT_FALSE(c.written);
  EXPECT_EQ(c.updates, 4495);  // sum over j of j (30 - j)
  EXPECT_TRUE(c.body.empty());
  KktPattern wrong = pattern(2, 1, {}, {});
  wrong.J.pop_back();
  EXPECT_THROW(kkt_code(wrong, "x"), std::logic_error);
}

TEST(Generator, RefusesAModelWhoseMobilityDisagreesWithGruebler) {
  std::string e = error_of(replace(fourbar_text(), "components: [x, y]", "components: [x]"));
  EXPECT_NE(e.find("mobility mismatch"), std::string::npos) << e;
  EXPECT_NE(e.find("Gruebler"), std::string::npos) << e;
}

// Parameter and reference values may be expressions, evaluated when the file is
// read; the file's other values are unchanged by it.
TEST(Generator, ParameterAndReferenceValuesMayBeExpressions) {
  std::string text = replace(fourbar_text(), "l3: {value: 0.2,", "l3: {value: \"2*l1\",");
  text = replace(text, "m2: {value: 1.0, ", "m2: {value: \"-15*pi/180 + 15*pi/180 + m1*2\", ");
  text = replace(text, "reference: 1.5708,", "reference: \"pi/2\",");
  text = replace(text, "  c:  {value: 0,", "  c:  {value: \"sqrt(l0^2 + l1^2)\",");
  const Model m = parse_model(text, "expressions.yaml");
  const Model original = parse_model(fourbar_text(), "fourbar.yaml");
  ASSERT_EQ(m.parameters.size(), original.parameters.size());
  for (std::size_t i = 0; i < m.parameters.size(); ++i) {
    const std::string& n = m.parameters[i].name;
    const double want = n == "c" ? std::hypot(0.3, 0.1) : original.parameters[i].value;
    EXPECT_NEAR(m.parameters[i].value, want, 1e-16 * std::abs(want)) << n;
  }
  EXPECT_NEAR(m.coordinates[0].reference, M_PI / 2, 1e-16);
  // The whole pipeline accepts it.
  Derivation d = derive(m, Options{});
  EXPECT_FALSE(emit(d).empty());
}

// Limits are read (numbers or expressions of the parameters) and infinite where not given.
TEST(Generator, CoordinateLimitsAreReadAndInfiniteWhereNotGiven) {
  const Model m = parse_model(replace(fourbar_text(), "reference: 1.40}", "reference: 1.40, limits: {lower: -pi/2, upper: \"10*l1\", effort: 3}}"),
                              "limits.yaml");
  const Coordinate& c = m.coordinates[2];
  EXPECT_NEAR(c.lower, -M_PI / 2, 1e-15);
  EXPECT_NEAR(c.upper, 1.0, 1e-15);
  EXPECT_EQ(c.effort_limit, 3);
  EXPECT_TRUE(std::isinf(c.velocity_limit) && c.velocity_limit > 0);
  EXPECT_TRUE(std::isinf(m.coordinates[0].lower) && m.coordinates[0].lower < 0);
  EXPECT_TRUE(std::isinf(m.coordinates[0].upper) && m.coordinates[0].upper > 0);
}

TEST(Generator, RefusesRedundantConstraints) {
  std::ifstream in(std::string(HYBRIDYN_SOURCE_DIR) + "/models/3prs_rrp.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = replace(ss.str(), "\nconstraints:\n", "\nconstraints:\n  - {name: again, distance: {between: [B1, C1], value: a6}}\n");
  std::string e = error_of(text);
  EXPECT_NE(e.find("not independent"), std::string::npos) << e;
}

TEST(Generator, ErrorsNameTheFileLineKeyAndWhatWasExpected) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"mass: m2,", "mass: -m2,", "expected a mass >= 0 for body 'coupler_link'"},
      {"mass: m2,", "mass: m2 + nosuch,", "cannot read the expression 'm2 + nosuch'"},
      {"inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}", "inertia: {matrix: [[1, 2, 0], [0, 1, 0], [0, 0, 1]]}",
       "is not symmetric"},
      {"inertia: {diag: [0, m1*l1^2/12, m1*l1^2/12]}", "inertia: {diag: [1, 1, -1]}", "not positive semi-definite"},
      {"l0: {value: 0.3,", "l0: {value: .nan,", "expected a finite number"},
      {"reference: 1.40}", "reference: 1.40, colour: red}", "unknown key 'colour'"},
      {"frame: rocker, at:", "frame: rocket, at:", "unknown frame 'rocket'"},
      {"joints: {R: 4}", "joints: {R: four}", "expected a number, got 'four'"},
      {"mass: m3,", "mass: [m3],", "expected a scalar, got a list"},
      {"l2: {value: 0.35,", "l2: {value: 0.35 0.4,", "expected a number, or an expression"},
      {"dh: {alpha: 0, a: l1, theta: theta2, d: 0}", "dh: {alpha: 0, a: l1, theta: theta2}", "missing required key 'd'"},
      {"mass: m2,", "mass: m2 + theta1,", "must not depend on the coordinates"},
      {"mass: m2,", "mass: sinh(m2),", "uses the function 'sinh', which the generator does not emit"},
      {"mass: m2,", "mass: m2^m2,", "an exponent must be a whole number"},
      {"mass: m2,", "mass: 9^9^9,", "an exponent must be a whole number"},
      {"mass: m2,", "mass: 1e999999,", "out of range"},
      {"gravity: [0, -g, 0]", "gravity: [0, .nan, 0]", "gravity[1]: expected a finite number, got '.nan' (YAML's NaN or infinity)"},
      {"mass: m2,", "mass: -.Inf,", "expected a finite number, got '-.Inf' (YAML's NaN or infinity)"},
      {"joints: {R: 4}", "joints: {R: 4, Q: 1}", "unknown joint type 'Q'"},
      {"space: 3", "space: 4", "expected 3 (planar) or 6 (spatial)"},
      {"format: hybridyn-model 1", "format: hybridyn-model 2", "expected 'hybridyn-model 1'"},
      {"parent: crank,", "parent: rocker,", "unknown parent frame 'rocker'"},
      {"{name: theta3, unit: rad, reference: 1.40}", "{name: theta1, unit: rad, reference: 1.40}", "used twice"},
      // A point whose coordinate is the square root of a negative number at the file's values: the equation named.
      {"at: [l3, 0, 0]}", "at: [\"sqrt(l3 - 1)\", 0, 0]}",
       "the constraint equation loop_x is nan, its Jacobian row not finite, at the reference pose: an expression of a "
       "point or frame in it is not finite for these values"},
      // GiNaC's reader takes Euler, Catalan and I as its constants whatever the symbol table says.
      {"  m1: {value: 0.5,", "  Euler: {value: 0.5,",
       "parameters.Euler: the name 'Euler' is reserved: expressions read pi, Pi, Euler, Catalan and I as constants"},
      {"  m1: {value: 0.5,", "  Catalan: {value: 0.5,", "the name 'Catalan' is reserved"},
      {"  m1: {value: 0.5,", "  I: {value: 0.5,", "the name 'I' is reserved"},
      {"{name: theta3, unit: rad, reference: 1.40}", "{name: pi, unit: rad, reference: 1.40}", "the name 'pi' is reserved"},
      {"components: [x, y]", "components: [x, x]", "component listed twice"},
      {"reference: 1.40}", "reference: 1.40}\n  - {name: theta5, unit: rad, reference: 0}", "Gruebler"},
      // A coordinate is an angle or a length, in SI units; one name per effort.
      {"{name: theta3, unit: rad, reference: 1.40}", "{name: theta3, unit: deg, reference: 1.40}",
       "coordinates[2].unit: expected rad (an angle) or m (a length), in SI units as everywhere in the file, got 'deg'"},
      {"{name: theta3, unit: rad, reference: 1.40}", "{name: theta3, reference: 1.40}", "missing required key 'unit'"},
      // A derived angle toward two points that coincide once assembled (the loop's closing points) is undefined.
      {"toward: {frame: rocker, axis: x}", "toward: {from: coupler_end, to: rocker_end}",
       "derived angle 'theta4': the direction from point 'coupler_end' to 'rocker_end' has no length in the x-y plane "
       "of frame 'coupler' at the reference pose ("},
      // An effort's unit fits its coordinate: a torque on an angle, a force on a length.
      {"actuated: {effort: T1, unit: N*m}", "actuated: {effort: T1, unit: N}",
       "coordinates[0].actuated.unit: expected N*m (or N m, Nm, N.m, N-m, N\u00b7m: a torque, coordinate 'theta1' is an "
       "angle, rad), got 'N'"},
      {"actuated: {effort: T1, unit: N*m}", "actuated: {effort: T1, unit: kg}", "expected N*m (or N m,"},
      // A coordinate that moves nothing (the rocker's angle written as a number): the mobility count still
      // comes out at 1 (two loop equations in theta1, theta2), every forward-dynamics solve would be singular.
      {"dh: {alpha: 0, a: l0, theta: theta3, d: 0}", "dh: {alpha: 0, a: l0, theta: 1.4, d: 0}",
       "coordinates[2]: coordinate 'theta3' moves no frame, point or body and enters no constraint: it has no inertia "
       "and no constraint acts on it, so the dynamics would be singular; use it in a frame's transforms (or remove it)"},
      {"{name: theta3, unit: rad, reference: 1.40}",
       "{name: theta3, unit: rad, reference: 1.40, actuated: {effort: T1, unit: N*m}}",
       "coordinates[2].actuated.effort: the effort name 'T1' is used twice (coordinates theta1 and theta3)"},
      {"l1: {value: 0.1,", "l1: {value: -0.1,", "the value -0.1 is outside the parameter's range (0, inf)"},
      {"l1: {value: 0.1, range: \"(0, inf)\"", "l1: {value: 0.1, range: \"0 to 1\"", "expected an interval"},
      // A crank longer than the other three links together: the loop cannot close; its open equations are named.
      {"l1: {value: 0.1,", "l1: {value: 2.0,",
       "mobility: the reference pose cannot be brought onto the constraints (|Gamma| = "},
      {"l1: {value: 0.1,", "l1: {value: 2.0,", " at best after Gauss-Newton; open: loop_"},
      {"l1: {value: 0.1,", "l1: {value: 2.0,", ", angles modulo 2 pi): give reference values near an assembled pose, or "
                                               "check that the dimensions let the loops close"},
      {"l3: {value: 0.2, range: \"(0, inf)\"", "l3: {value: 0.2, range: \"(1, 0)\"", "the range '(1, 0)' is empty"},
      {"l3: {value: 0.2, range: \"(0, inf)\"", "l3: {value: 0.2, range: \"(0, x)\"", "expected a number, -inf or inf as a bound"},
      // Parameter values as expressions of numbers, pi and earlier parameters.
      {"l1: {value: 0.1,", "l1: {value: \"2*nosuch\",", "cannot read the expression '2*nosuch'"},
      {"l1: {value: 0.1,", "l1: {value: \"2*l3\",", "the parameters above it"},
      {"l1: {value: 0.1,", "l1: {value: \"sinh(1)\",", "uses the function 'sinh', which the generator does not emit"},
      {"l1: {value: 0.1,", "l1: {value: \"log(-1)\",", "'log(-1)' is not a finite real number"},
      {"l1: {value: 0.1,", "l1: {value: \"1/0\",", "cannot read the expression '1/0'"},
      {"l1: {value: 0.1,", "l1: {value: \"9^9^9\",", "an exponent must be a whole number"},
      {"l1: {value: 0.1,", "l1: {value: \"pi/50 - 1\",", "outside the parameter's range (0, inf)"},
      {"reference: 1.40}", "reference: \"l1 + theta1\"}", "cannot read the expression 'l1 + theta1'"},
      // Coordinate limits: lower <= upper, speeds and efforts >= 0, known keys only.
      {"reference: 1.40}", "reference: 1.40, limits: {lower: 1, upper: -1}}", "expected lower <= upper, got 1 > -1"},
      {"reference: 1.40}", "reference: 1.40, limits: {velocity: -2}}", "expected a velocity limit >= 0, got -2"},
      {"reference: 1.40}", "reference: 1.40, limits: {effort: -0.5}}", "expected an effort limit >= 0, got -0.5"},
      {"reference: 1.40}", "reference: 1.40, limits: {torque: 3}}", "unknown key 'torque'"},
      {"reference: 1.40}", "reference: 1.40, limits: {upper: .inf}}", "expected a finite number"},
      // A distance whose value depends on the coordinates must be positive at the reference pose.
      {"{name: loop, coincident: {points: [coupler_end, rocker_end], components: [x, y]}}",
       "{name: loop, distance: {between: [coupler_end, rocker_end], value: \"theta1 - 10\"}}",
       "the length of distance constraint 'loop' is -"},
  };
  for (const auto& c : cases) {
    std::string e = error_of(replace(fourbar_text(), c.from, c.to));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "for '" << c.to << "' got: " << e;
    EXPECT_EQ(e.rfind("broken.yaml:", 0), 0u) << e;
  }
  EXPECT_NE(error_of("").find("empty file"), std::string::npos);
  EXPECT_NE(error_of("format: [unclosed").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(error_of(std::string("\0\1\2binary", 9)).find("binary"), std::string::npos);
  std::string text = fourbar_text();
  std::string e = error_of(replace(text, "mass: m2,", "mass: -m2,"));
  EXPECT_NE(e.find("bodies[1].mass"), std::string::npos) << e;
  // The line the error names is the line of the mass in the file.
  const auto at = text.find("mass: m2,");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  EXPECT_NE(e.find("broken.yaml:" + std::to_string(line) + ":"), std::string::npos) << e;
}

// A spring between two points that coincide once assembled (the four-bar's
// loop-closing points) has no direction there: refused at its line.
TEST(Generator, ASpringBetweenPointsThatCoincideIsRefused) {
  std::ifstream in(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar_spring.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_EQ(error_of(text), "");
  const std::string e = error_of(replace(text, "between: [anchor, coupler_mid]", "between: [coupler_end, rocker_end]"));
  EXPECT_NE(e.find("spring 'spring': its points 'coupler_end' and 'rocker_end' coincide at the reference pose (length "),
            std::string::npos)
      << e;
  EXPECT_EQ(e.rfind("broken.yaml:", 0), 0u) << e;
}

// A coordinate that moves only a centre of mass (a ball rolling along a
// beam: s in the ball's com, no frame of its own) or only a point is not a
// coordinate that moves nothing: both generate. Refused, for the check of
// coordinates that move nothing, before it looked at points and bodies.
TEST(Generator, ACoordinateThatMovesOnlyACentreOfMassOrAPointIsKept) {
  const std::string ball = R"(format: hybridyn-model 1
name: ball_on_beam
title: a ball along a beam
parameters:
  m: {value: 0.1, unit: kg}
  mb: {value: 1.0, unit: kg}
  g: {value: 9.81, unit: m/s^2}
gravity: [0, -g, 0]
coordinates:
  - {name: theta, unit: rad, reference: 0.1, actuated: {effort: T, unit: N*m}}
  - {name: s, unit: m, reference: 0.3}
frames:
  - {name: beam, parent: world, transforms: [{rot_z: theta}]}
points:
  - {name: tip, frame: beam, at: [1, 0, 0]}
bodies:
  - {name: beam_b, frame: beam, mass: mb, com: [0.5, 0, 0], inertia: {diag: [0, 0.08, 0.08]}}
  - {name: ball, frame: beam, mass: m, com: [s, 0, 0], inertia: zero}
constraints: []
mobility:
  space: 3
  links: 3
  joints: {R: 1, P: 1}
)";
  EXPECT_EQ(error_of(ball), "");
  EXPECT_EQ(error_of(replace(replace(ball, "com: [s, 0, 0]", "com: [0.2, 0, 0]"), "at: [1, 0, 0]", "at: [s, 0, 0]")), "");
  // With neither, s moves nothing.
  EXPECT_NE(error_of(replace(ball, "com: [s, 0, 0]", "com: [0.2, 0, 0]")).find("coordinate 's' moves no frame"),
            std::string::npos);
}

// The fuzzers' crash regressions (fuzz/regressions/model) must still reach
// the check that once crashed, not stop at an earlier refusal (a key the
// format came to require), or their replay tests nothing.
TEST(Generator, FuzzRegressionsReachTheChecksTheyGuard) {
  const std::string dir = std::string(HYBRIDYN_SOURCE_DIR) + "/fuzz/regressions/model/";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"division_by_zero.yaml", "cannot read the expression 'q/0 + 1e999999': power::eval(): division by zero"},
      {"power_tower.yaml", "in 'q*9^9^9': an exponent must be a whole number from -64 to 64"},
  };
  for (const auto& [file, expect] : cases) {
    std::ifstream in(dir + file);
    ASSERT_TRUE(in) << dir + file;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string e = error_of(text);
    EXPECT_NE(e.find(expect), std::string::npos) << file << ": " << e;
  }
}

TEST(Generator, IsDeterministicAndSharesSubexpressions) {
  Model m = load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/3prs_rrp.yaml");
  Derivation a = derive(m, Options{}), b = derive(m, Options{});
  EXPECT_EQ(emit(a), emit(b));
  for (const auto& f : a.functions) {
    EXPECT_LE(f.ops_after_cse, f.ops_before_cse) << f.name;
    if (f.name == "mass_matrix" || f.name == "inverse_dynamics") {
      EXPECT_LT(f.ops_after_cse * 10, f.ops_before_cse) << f.name;
    }
  }
}

// A frame turned by a derived angle atan2(y, x) gets cos = x/r and sin = y/r,
// and their derivatives as a rotation's: no function that needs only the
// frames, their rates or the friction of derived joints calls atan2, sin or
// cos on it. (That the numbers are right is verify's frames, derived_rates and
// friction_forces checks, run on every shipped model by the generated-terms
// tests, against the numeric product of the elementary transforms and
// differences.)
TEST(Generator, DerivedAnglesTurnFramesWithoutTrigonometricCalls) {
  Model m = load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/3prs_rrp.yaml");
  ASSERT_FALSE(m.derived.empty());
  FileSet files = emit(derive(m, Options{}));
  auto count = [](const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  for (const char* f : {"frames.cpp", "derived_rates.cpp", "friction_forces.cpp"}) {
    const std::string& text = files.at(std::string("3prs_rrp/") + f);
    EXPECT_EQ(count(text, "std::atan2("), 0) << f;
    // The calls left are sin and cos of coordinates (the platform's angles),
    // fewer than two per derived angle.
    EXPECT_LT(count(text, "std::sin(") + count(text, "std::cos("), 2 * static_cast<int>(m.derived.size())) << f;
  }
  // The derived angles themselves are still atan2 (derived.cpp).
  EXPECT_EQ(count(files.at("3prs_rrp/derived.cpp"), "std::atan2("), static_cast<int>(m.derived.size()));
}

TEST(Generator, BakedParametersGiveTheSameNumbers) {
  Model m = load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar.yaml");
  Options baked;
  baked.bake_parameters = true;
  Derivation a = derive(m, Options{}), b = derive(m, baked);
  FileSet fb = emit(b);
  EXPECT_EQ(fb.at("fourbar/mass_matrix.cpp").find("p["), std::string::npos);
  std::vector<double> q = {1.2, -0.9, 1.5}, qd = {0.3, -0.2, 0.5}, qdd = {1, 2, 3}, p;
  for (const auto& par : m.parameters) p.push_back(par.value);
  auto ta = a.tape->evaluate(q, qd, qdd, p), tb = b.tape->evaluate(q, qd, qdd, p);
  ASSERT_EQ(a.functions.size(), b.functions.size());
  EXPECT_TRUE(b.parameter_terms.empty());  // nothing to hoist: the compiler folds the constants
  EXPECT_NE(fb.at("fourbar/model.hpp").find("inline constexpr int nparameter_terms = 0;"), std::string::npos);
  for (std::size_t f = 0; f < a.functions.size(); ++f)
    for (std::size_t i = 0; i < b.functions[f].outputs.size(); ++i)
      EXPECT_NEAR(a.tape->eval(a.functions[f].outputs[i], ta, q, qd, qdd, p),
                  b.tape->eval(b.functions[f].outputs[i], tb, q, qd, qdd, p), 1e-12)
          << a.functions[f].name << "[" << i << "]";
}

// The parameter-only subexpressions (cos(pi/2 - psi), 1/a6^2, m2 a6^2) are
// computed once, in parameter_terms, and read by the other functions: read
// from the emitted text, no temporary of a function but parameter_checks and
// parameter_terms depends on parameters alone, and each read term is one
// parameter_terms writes.
TEST(Generator, ParameterOnlyValuesAreComputedOnceInParameterTerms) {
  for (const char* name : {"3prs_rrp", "delta", "fourbar_spring", "puma560"}) {
    Model m = load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
    const Derivation d = derive(m, Options{});
    const FileSet files = emit(d);
    const int np = static_cast<int>(m.parameters.size()), nt = static_cast<int>(d.parameter_terms.size());
    if (std::string(name) == "3prs_rrp") {
      EXPECT_GT(nt, 20);
    }
    EXPECT_NE(files.at(std::string(name) + "/model.hpp").find("nparameter_terms = " + std::to_string(nt) + ";"),
              std::string::npos);
    EXPECT_NE(files.at(std::string(name) + "/parameter_terms.cpp").find("out[" + std::to_string(nt - 1) + "] = "),
              std::string::npos) << name;
    int read = 0;
    for (const Function& f : d.functions) {
      if (f.name == "parameter_checks" || f.name == "parameter_terms" || !f.calls.empty()) continue;
      std::istringstream in(files.at(std::string(name) + "/" + f.name + ".cpp"));
      std::map<std::string, bool> varies;  // temporary -> depends on q, qd, qdd or t
      for (std::string line; std::getline(in, line);) {
        const auto eq = line.find(" = ");
        if (line.rfind("  const double t", 0) != 0 && line.rfind("  out[", 0) != 0) continue;
        const std::string rhs = line.substr(eq + 3);
        bool v = false;  // any identifier q, qd, qdd, the time t, or a temporary that varies
        for (std::size_t at = 0; at < rhs.size();) {
          if (!std::isalpha(static_cast<unsigned char>(rhs[at])) && rhs[at] != '_') {
            ++at;
            continue;
          }
          std::size_t e = at;
          while (e < rhs.size() && (std::isalnum(static_cast<unsigned char>(rhs[e])) || rhs[e] == '_')) ++e;
          const std::string id = rhs.substr(at, e - at);
          if (id == "q" || id == "qd" || id == "qdd" || (id == "t" && f.force_signature)) v = true;
          if (id.size() > 1 && id[0] == 't' && std::isdigit(static_cast<unsigned char>(id[1]))) {
            EXPECT_TRUE(varies.count(id)) << name << " " << f.name << ": " << id << " before its definition";
            v = v || varies[id];
          }
          at = e;
        }
        for (std::size_t at = 0; (at = rhs.find("p[", at)) != std::string::npos; ++at) {
          const int k = std::stoi(rhs.substr(at + 2));
          EXPECT_LT(k, np + nt) << name << " " << f.name << ": " << line;
          read += k >= np;
        }
        if (line.rfind("  const double t", 0) == 0) {
          const std::string t = line.substr(15, line.find(' ', 15) - 15);
          varies[t] = v;
          EXPECT_TRUE(v) << name << " " << f.name << ": a temporary of parameters alone: " << line;
        }
      }
    }
    if (nt > 0) {
      EXPECT_GT(read, 0) << name;
    }
  }
}

// Products and powers of parameters cancel before they are interned (online
// CSE alone would keep 1/a^2, a^2, m a^2 and their product, which is m).
TEST(Generator, ProductsOfParametersCancelOnTheTape) {
  using GiNaC::ex;
  Tape t(1, 3);
  const ex a2 = t.intern(GiNaC::pow(t.p(0), 2)), inv_a2 = t.intern(GiNaC::pow(t.p(0), -2));
  const ex m_a2 = t.intern(t.p(1) * a2);
  EXPECT_TRUE(t.intern(inv_a2 * m_a2).is_equal(t.p(1)));
  EXPECT_TRUE(t.intern(a2 * inv_a2).is_equal(ex(1)));
  EXPECT_TRUE(t.intern(GiNaC::pow(m_a2, 2) * GiNaC::pow(inv_a2, 2)).is_equal(t.intern(GiNaC::pow(t.p(1), 2))));
  EXPECT_TRUE(t.intern(3 * inv_a2 * m_a2 * t.p(2)).is_equal(3 * t.intern(t.p(1) * t.p(2))));
  // With a coordinate the parameters' part is combined, the coordinate kept.
  const ex mixed = t.intern(inv_a2 * m_a2 * t.q(0));
  const Tape::Info* in = t.info(mixed);
  ASSERT_TRUE(in && in->kind == Tape::Kind::Temp);
  EXPECT_TRUE(t.def(in->index).is_equal(t.p(1) * t.q(0))) << t.def(in->index);
  // Numerically the same as the uncombined product of the three atoms.
  const std::vector<double> q = {0.4}, p = {0.37, 2.5, -1.25};
  const std::vector<double> temps = t.evaluate(q, {0.0}, {0.0}, p);
  auto value = [&](const ex& e) { return t.eval(e, temps, q, {0.0}, {0.0}, p); };
  EXPECT_NEAR(value(mixed), value(inv_a2) * value(m_a2) * 0.4, 1e-15);
  // The parameter-only part of a sum and of a product is a temporary of its own
  // (a parameter term), the coordinate outside it.
  for (ex e : {t.intern(t.p(0) + t.p(1) + t.q(0)), t.intern(t.p(0) * t.p(1) * t.q(0))}) {
    if (GiNaC::is_a<GiNaC::mul>(e))  // an atom may be a number times a temporary (a canonical sign)
      for (std::size_t i = 0; i < e.nops(); ++i)
        if (GiNaC::is_a<GiNaC::symbol>(e.op(i))) e = e.op(i);
    const Tape::Info* top = t.info(e);
    ASSERT_TRUE(top && top->kind == Tape::Kind::Temp) << e;
    int fixed = 0;
    for (const ex& s : t.def_symbols(top->index)) {
      const Tape::Info* in = t.info(s);
      ASSERT_TRUE(in) << s;
      EXPECT_NE(in->kind, Tape::Kind::P) << t.def(top->index) << ": a parameter outside the parameter-only temporary";
      fixed += in->kind == Tape::Kind::Temp && t.parameter_only()[in->index];
    }
    EXPECT_EQ(fixed, 1) << t.def(top->index);
  }
  // A power with a number in front (GiNaC makes (2 T)^2 the product 4 T^2, 1/(-T)
  // the product -T^-1) combines like the bare power: one temporary.
  EXPECT_TRUE(t.intern(GiNaC::pow(-m_a2, -1)).is_equal(-t.intern(GiNaC::pow(m_a2, -1))));
  EXPECT_TRUE(t.intern(GiNaC::pow(2 * m_a2, 2)).is_equal(4 * t.intern(GiNaC::pow(m_a2, 2))));
  // A power of a parameter-only temporary that is not a product of parameters
  // (cos p) also splits off a coordinate: (cos p)^2 q is (cos p)^2 times q.
  {
    ex e = t.intern(GiNaC::pow(t.intern(GiNaC::cos(t.p(2))), 2) * t.q(0));
    const Tape::Info* top = t.info(e);
    ASSERT_TRUE(top && top->kind == Tape::Kind::Temp) << e;
    for (const ex& s : t.def_symbols(top->index)) {
      const Tape::Info* in = t.info(s);
      EXPECT_TRUE(in && (in->kind == Tape::Kind::Q || (in->kind == Tape::Kind::Temp && t.parameter_only()[in->index])))
          << t.def(top->index);
    }
    EXPECT_FALSE(GiNaC::is_a<GiNaC::power>(t.def(top->index).op(0)) || GiNaC::is_a<GiNaC::power>(t.def(top->index).op(1)))
        << t.def(top->index);
  }
  // Derivatives go through combined temporaries: d/dq (1/a^2 m a^2 q^2) = 2 m q.
  const ex d = t.partial(t.intern(inv_a2 * m_a2 * t.q(0) * t.q(0)), 0);
  const std::vector<double> temps2 = t.evaluate(q, {0.0}, {0.0}, p);
  EXPECT_NEAR(t.eval(d, temps2, q, {0.0}, {0.0}, p), 2 * 2.5 * 0.4, 1e-15);
}

// A tree that exercises what the recursion must get right beyond a DH chain:
// steps along and about every axis, constant steps between joints, amounts
// that are expressions of several coordinates (the chain rule onto q), two
// branches on one frame, a body whose centre of mass moves in its frame and a
// rod (both projected, added to the recursion's sums), gravity off every axis.
const char* kOddTree = R"(format: hybridyn-model 1
name: oddtree
title: a tree for the recursive dynamics test
parameters:
  g: {value: 9.81, unit: m/s^2}
  m1: {value: 1.3, unit: kg}
gravity: [0.7, -1.1, -g]
coordinates:
  - {name: q1, unit: rad, reference: 0.3}
  - {name: q2, unit: rad, reference: -0.7}
  - {name: s, unit: m, reference: 0.2}
frames:
  - {name: f1, parent: world, transforms: [{rot_x: 0.4}, {trans_y: 0.1}, {rot_z: q1}]}
  - {name: f2, parent: f1, transforms: [{trans_x: 0.3}, {rot_y: "q1 + 2*q2"}, {trans_z: "2*s + 0.1"}, {rot_x: -0.2}]}
  - {name: f3, parent: f1, transforms: [{rot_z: "-q2"}, {trans_x: s}, {rot_y: "s*q1"}]}
points:
  - {name: A, frame: f2, at: [0.1, 0, 0]}
  - {name: B, frame: f3, at: [0, 0.2, 0]}
bodies:
  - {name: b1, frame: f1, mass: m1, com: [0.1, 0.02, -0.03], inertia: {matrix: [[0.02, 0.001, -0.002], [0.001, 0.03, 0.0015], [-0.002, 0.0015, 0.04]]}}
  - {name: b2, frame: f2, mass: 0.8, com: [0.05, -0.01, 0.02], inertia: {diag: [0.01, 0.02, 0.015]}}
  - {name: b3, frame: f3, mass: 0.5, com: ["0.1*s", 0, 0.01], inertia: {diag: [0.003, 0.004, 0.005]}}
  - {name: b4, frame: f3, mass: 0.25, com: [0, 0, 0], inertia: zero}
  - {name: rod, rod: {from: A, to: B, length: 0.3}, mass: 0.2, com_from_start: 0.1, inertia_perpendicular: 0.0015}
constraints: []
mobility:
  space: 6
  links: 4
  joints: {R: 2, P: 1}
)";

// The recursive derivation of tau, h, g (Newton-Euler over the frame tree), M
// (composite rigid bodies) and K (velocities carried along the tree) against
// the d'Alembert projection of every body's Jacobian, derived separately on
// another tape, on every shipped model, the URDF imports and the tree above,
// at states away from the reference (assembled or not: both are identities in
// q, qd, qdd).
TEST(Generator, RecursiveDynamicsEqualTheProjectionOnEveryModel) {
  std::vector<std::pair<std::string, Model>> models;
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(std::string(HYBRIDYN_SOURCE_DIR) + "/models"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  if (urdf_supported())
    for (const auto& e : fs::directory_iterator(std::string(HYBRIDYN_SOURCE_DIR) + "/tests/data/urdf"))
      if (e.path().filename().string().size() > 11 && e.path().string().find("_model.yaml") != std::string::npos)
        files.push_back(e.path());
  // Trees and loops written for the review of the recursion: branches, ball
  // joints as three revolutes, prismatic joints, derived angles turning
  // bodies, zero and parameter steps, gravity along x, 40 coordinates.
  for (const auto& e : fs::directory_iterator(std::string(HYBRIDYN_SOURCE_DIR) + "/tests/data/recursive"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) models.emplace_back(f.filename().string(), load_any_model(f.string(), ""));
  models.emplace_back("oddtree", parse_model(kOddTree, "oddtree.yaml"));
  ASSERT_GE(models.size(), 15u);
  Options projection;
  projection.dynamics = Options::Dynamics::Projection;
  std::uint64_t state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0 * 2 - 1;
  };
  for (const auto& [name, m] : models) {
    SCOPED_TRACE(name);
    Derivation r = derive(m, Options{}), d = derive(m, projection);
    std::vector<double> p;
    for (const auto& par : m.parameters) p.push_back(par.value);
    const std::size_t nq = m.coordinates.size();
    for (int sample = 0; sample < 3; ++sample) {
      std::vector<double> q(nq), qd(nq), qdd(nq);
      for (std::size_t i = 0; i < nq; ++i) {
        q[i] = m.coordinates[i].reference + 0.3 * uniform();
        qd[i] = 2 * uniform();
        qdd[i] = 5 * uniform();
      }
      const auto tr = r.tape->evaluate(q, qd, qdd, p), td = d.tape->evaluate(q, qd, qdd, p);
      // Rounding is relative to the size of the terms summed, not of the
      // result (h of the 650 t five-bar is 2e-5 from terms of 1e3): the
      // tolerance is relative to the largest entry of the five functions.
      std::map<std::string, std::pair<double, double>> found;  // name -> (largest entry, largest difference)
      for (std::size_t k = 0; k < r.functions.size(); ++k) {
        const Function& fr = r.functions[k];
        if (fr.name != "mass_matrix" && fr.name != "velocity_product" && fr.name != "gravity" &&
            fr.name != "inverse_dynamics" && fr.name != "kinetic_energy")
          continue;
        const Function& fd = d.functions[k];
        ASSERT_EQ(fr.name, fd.name);
        ASSERT_EQ(fr.outputs.size(), fd.outputs.size());
        auto& [scale, diff] = found[fr.name];
        for (std::size_t i = 0; i < fr.outputs.size(); ++i) {
          const double a = r.tape->eval(fr.outputs[i], tr, q, qd, qdd, p);
          const double b = d.tape->eval(fd.outputs[i], td, q, qd, qdd, p);
          ASSERT_TRUE(std::isfinite(a)) << fr.name << "[" << i << "]";
          scale = std::max(scale, std::fabs(b));
          diff = std::max(diff, std::fabs(a - b));
        }
      }
      ASSERT_EQ(found.size(), 5u);
      EXPECT_GT(found["mass_matrix"].first, 0);
      double scale = 0;
      for (const auto& [f, sd] : found) scale = std::max(scale, sd.first);
      for (const auto& [f, sd] : found)
        EXPECT_LE(sd.second, 1e-12 * scale) << f << " sample " << sample << ": largest entry " << sd.first;
    }
  }
}

// A 40-joint chain's tau written out without sharing has about 1e20
// operations, more than a long long holds: the generated files' comment must
// print the count as the report does, not a cast that overflows.
TEST(Generator, LongChainOperationCountsInTheFilesDoNotOverflow) {
  std::ostringstream m;
  m << "format: hybridyn-model 1\nname: chain40\nparameters:\n  g: 9.81\ngravity: [0, 0, -g]\ncoordinates:\n";
  for (int k = 0; k < 40; ++k) m << "  - {name: q" << k << ", unit: rad, reference: 0.1}\n";
  m << "frames:\n";
  for (int k = 0; k < 40; ++k)
    m << "  - {name: f" << k << ", parent: " << (k ? "f" + std::to_string(k - 1) : std::string("world"))
      << ", transforms: [{trans_x: 0.1}, {rot_" << "zyx"[k % 3] << ": q" << k << "}]}\n";
  std::string text = m.str();
  std::ostringstream b;
  b << "bodies:\n";
  for (int k = 0; k < 40; ++k)
    b << "  - {name: b" << k << ", frame: f" << k << ", mass: 1, com: [0.05, 0.01, 0], inertia: {diag: [0.001, 0.002, 0.002]}}\n";
  text += b.str() + "constraints: []\nmobility: {space: 6, links: 41, joints: {R: 40}}\n";
  const FileSet files = emit(derive(parse_model(text, "chain40.yaml"), Options{}));
  for (const char* f : {"inverse_dynamics.cpp", "velocity_product.cpp", "mass_matrix.cpp"}) {
    const std::string& code = files.at(std::string("chain40/") + f);
    const std::string line = code.substr(0, code.find("#include"));
    EXPECT_EQ(line.find("(-"), std::string::npos) << f << ": " << line;
    EXPECT_NE(line.find("e+"), std::string::npos) << f << ": " << line;
  }
}

// Files generated by the projection say so in their first line (and a plain
// --check of them then reports them stale); the default's say nothing.
TEST(Generator, ProjectionFilesNameTheirDerivation) {
  Model m = load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/pendulum.yaml");
  Options projection;
  projection.dynamics = Options::Dynamics::Projection;
  const FileSet a = emit(derive(m, Options{})), b = emit(derive(m, projection));
  const std::string& ta = a.at("pendulum/inverse_dynamics.cpp");
  const std::string& tb = b.at("pendulum/inverse_dynamics.cpp");
  EXPECT_EQ(ta.find("--dynamics"), std::string::npos);
  EXPECT_NE(tb.substr(0, tb.find('\n')).find("by hybridyn-gen " HYBRIDYN_GEN_VERSION " --dynamics projection. Do not edit"),
            std::string::npos)
      << tb.substr(0, tb.find('\n'));
}

std::string spring_text() {
  std::ifstream in(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar_spring.yaml");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every force-element error names the file, the line of the element, the key
// path, what was expected and what came.
TEST(Generator, ForceElementErrorsNameTheFileLineAndWhatWasExpected) {
  struct Case {
    std::string from, to, expect, path;
  };
  const std::vector<Case> cases = {
      {"between: [anchor, coupler_mid]", "between: [anchor, nowhere]", "unknown point 'nowhere'",
       "forces[0].spring.between[1]"},
      {"between: [anchor, coupler_mid]", "between: [anchor]", "expected two point names [A, B], got a list of 1",
       "forces[0].spring.between"},
      {"value: [Fx, Fy, 0], in: coupler", "value: [Fx, Fy], in: coupler",
       "expected a list of 3 expressions [x, y, z], got a list of 2", "forces[2].point_force.value"},
      {"value: [0, 0, Tr], in: world", "value: [0, 0, Tr, 1], in: world",
       "expected a list of 3 expressions [x, y, z], got a list of 4", "forces[3].body_torque.value"},
      {"value: T0 + Ta*sin(w*t)", "value: T0 + Ta*sin(w*time)", "cannot read the expression 'T0 + Ta*sin(w*time)'",
       "forces[1].generalized.value"},
      {"value: T0 + Ta*sin(w*t)", "value: T0 + theta9_dot", "cannot read the expression 'T0 + theta9_dot'",
       "forces[1].generalized.value"},
      {"stiffness: ks", "stiffness: -ks", "expected the stiffness of spring 'spring' >= 0, got -200",
       "forces[0].spring.stiffness"},
      {"stiffness: ks", "stiffness: ks*theta1", "must not depend on the coordinates", "forces[0].spring.stiffness"},
      {"damping: cs", "damping: cs*theta1_dot", "cannot read the expression 'cs*theta1_dot'", "forces[0].spring.damping"},
      {"coordinate: theta1", "coordinate: theta9", "unknown coordinate 'theta9'", "forces[1].generalized.coordinate"},
      {"in: coupler", "in: nowhere", "unknown frame 'nowhere'", "forces[2].point_force.in"},
      {"in: coupler", "inn: coupler", "unknown key 'inn'", "forces[2].point_force.inn"},
      {"{frame: rocker, value: [0, 0, Tr]", "{frame: world, value: [0, 0, Tr]", "expected a moving frame, got 'world'",
       "forces[3].body_torque.frame"},
      {"generalized: {coordinate", "spring: {between: [anchor, rocker_end], stiffness: 1, rest_length: 0}, generalized: {coordinate",
       "expected exactly one of spring, generalized, point_force, body_torque, got 2", "forces[1]"},
  };
  for (const auto& c : cases) {
    const std::string text = replace(spring_text(), c.from, c.to);
    const std::string e = error_of(text);
    const auto at = text.find(c.to);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    EXPECT_EQ(e.rfind("broken.yaml:" + std::to_string(line) + ":", 0), 0u) << "for '" << c.to << "' (line " << line << ") got: " << e;
    EXPECT_NE(e.find(": " + c.path + ": "), std::string::npos) << "for '" << c.to << "' got: " << e;
    EXPECT_NE(e.find(c.expect), std::string::npos) << "for '" << c.to << "' got: " << e;
  }
  // A parameter named like the time or a rate is refused where force expressions would see it.
  const std::string e = error_of(replace(spring_text(), "  w:  {value: 2,", "  t:  {value: 2,"));
  EXPECT_NE(e.find("the name 't' is taken, but force expressions use it for the time"), std::string::npos) << e;
}

// Rates and time in a force expression: a generalized force
// -b theta1_dot + a t + theta2 on the four-bar, evaluated on the tape, against
// the same formula by hand; and the model without forces has no force functions.
TEST(Generator, ForceExpressionsSeeRatesAndTime) {
  const std::string text = fourbar_text() + "forces:\n  - {name: push, generalized: {coordinate: theta2, value: -0.3*theta1_dot + 2*t + theta2}}\n";
  const Model m = parse_model(text, "push.yaml");
  const Derivation d = derive(m, Options{});
  const Function* Q = nullptr;
  for (const auto& f : d.functions)
    if (f.name == "applied_forces") Q = &f;
  ASSERT_NE(Q, nullptr);
  EXPECT_TRUE(Q->force_signature);
  std::vector<double> q = {1.2, -0.9, 1.5}, qd = {0.4, -0.2, 0.5}, qdd = {0, 0, 0}, p;
  for (const auto& par : m.parameters) p.push_back(par.value);
  const double t = 0.75;
  const auto tv = d.tape->evaluate(q, qd, qdd, p, t);
  ASSERT_EQ(Q->outputs.size(), 3u);
  EXPECT_EQ(d.tape->eval(Q->outputs[0], tv, q, qd, qdd, p, t), 0.0);
  EXPECT_NEAR(d.tape->eval(Q->outputs[1], tv, q, qd, qdd, p, t), -0.3 * 0.4 + 2 * t - 0.9, 1e-15);
  EXPECT_EQ(d.tape->eval(Q->outputs[2], tv, q, qd, qdd, p, t), 0.0);
  const FileSet files = emit(d);
  EXPECT_NE(files.at("fourbar/applied_forces.cpp").find("double t, const double* __restrict p, double* __restrict out) noexcept"),
            std::string::npos);
  const FileSet plain = emit(derive(load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar.yaml"), Options{}));
  EXPECT_EQ(plain.count("fourbar/applied_forces.cpp"), 0u);
  EXPECT_EQ(plain.count("fourbar/spring_forces.cpp"), 0u);
  // No spring: the springs' part is zero.
  const Function* S = nullptr;
  for (const auto& f : d.functions)
    if (f.name == "spring_forces") S = &f;
  ASSERT_NE(S, nullptr);
  ASSERT_EQ(S->outputs.size(), 3u);
  for (const auto& o : S->outputs) EXPECT_TRUE(o.is_zero());
  EXPECT_NE(plain.at("fourbar/model.cpp").find("0, nullptr, nullptr, nullptr, nullptr, nullptr,  // no force elements"),
            std::string::npos);
}

// The fused functions: code of their own where the model has constraints
// (the trigonometry shared with J), calls of the separate functions where it
// has none (they would share little and double the code).
TEST(Generator, FusedFunctionsAreCodeWithConstraintsAndCallsWithout) {
  const FileSet loop = emit(derive(load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/fourbar.yaml"), Options{}));
  EXPECT_NE(loop.at("fourbar/dynamics_terms.cpp").find("  const double t0 = "), std::string::npos);
  EXPECT_EQ(loop.at("fourbar/dynamics_terms.cpp").find("  mass_matrix(q, qd, qdd, p, out);"), std::string::npos);
  const Derivation d = derive(load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/puma560.yaml"), Options{});
  const FileSet open = emit(d);
  const std::string& all = open.at("puma560/dynamics_terms.cpp");
  EXPECT_EQ(all.find("const double t0"), std::string::npos) << all;
  const std::size_t M = all.find("  mass_matrix(q, qd, qdd, p, out);\n"), h = all.find("  velocity_product(q, qd, qdd, p, out + 36);\n"),
                    g = all.find("  gravity(q, qd, qdd, p, out + 42);\n");
  EXPECT_TRUE(M != std::string::npos && h != std::string::npos && g != std::string::npos && M < h && h < g) << all;
  EXPECT_EQ(all.find("constraint_jacobian("), std::string::npos) << all;  // nothing to write
  const std::string& id = open.at("puma560/inverse_dynamics_terms.cpp");
  EXPECT_NE(id.find("  inverse_dynamics(q, qd, qdd, p, out);\n"), std::string::npos) << id;
  for (const auto& f : d.functions)
    if (f.name == "dynamics_terms") {
      EXPECT_EQ(f.ops_after_cse, 0);  // no code of its own in the report
      EXPECT_EQ(f.outputs.size(), 36u + 6u + 6u);
    }
}

}  // namespace
}  // namespace hybridyn::gen
