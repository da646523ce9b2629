// Symbolic derivation of a model: frames, points, energies, mass matrix,
// velocity product, gravity, constraints and their derivatives, inverse
// dynamics residual, passive angles. All expressions live on one Tape.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model.hpp"
#include "tape.hpp"

namespace hybridyn::gen {

struct Options {
  bool bake_parameters = false;  // print parameter values as constants
  // How tau, h, g and M are formed.
  //  Recursive (the default): Newton-Euler over the frame tree for tau and h,
  //    composite rigid bodies for M, composite first moments for g, velocities
  //    along the tree for K; their cost grows with the number of bodies (M:
  //    with the number of joint pairs) rather than with bodies times
  //    coordinates.
  //  Projection: the d'Alembert sum of every body's Jacobian transposed times
  //    its inertial and gravity forces, M and K from the bodies' Jacobians;
  //    the tests keep it as the independent derivation.
  // Rods and bodies whose centre of mass moves in their frame are projected in
  // both.
  enum class Dynamics { Recursive, Projection };
  Dynamics dynamics = Dynamics::Recursive;
};

struct Function {
  std::string name;   // C++ name, e.g. "mass_matrix"
  std::string doc;    // one paragraph: what, size, storage order, inputs used
  int rows = 0, cols = 1;  // out has rows*cols entries, row-major
  // The force elements' functions take the time instead of qdd:
  // (q, qd, t, p, out) (GeneratedForceFunction).
  bool force_signature = false;
  std::vector<GiNaC::ex> outputs;
  // Non-empty: emitted as calls of these functions, their outputs one after
  // the other in out (outputs is then their concatenation), not as code of
  // its own.
  std::vector<std::string> calls;
  // Reads the parameter terms (Derivation::parameter_terms) from
  // p[np + k] instead of computing them on every call.
  bool reads_parameter_terms = false;
  double ops_before_cse = 0;  // expression tree written out without sharing
  double ops_after_cse = 0;   // the emitted single assignments
  int temporaries = 0;
  double seconds = 0;  // derivation time first spent for this function
};

struct MobilityReport {
  int gruebler = 0;
  int coordinates = 0;
  int constraint_equations = 0;
  int jacobian_rank = 0;
  double residual = 0;  // |Gamma| at the projected reference pose
  double sigma_min = 0, sigma_max = 0;
  std::vector<double> pose;  // the reference pose projected onto the constraints
  // A URDF import (Model::imported): the closure equations dropped as
  // dependent at the assembled pose, and the rank decision's margin (the
  // smallest kept over the largest dropped pivot of the QR of J^T, rows scaled
  // to unit norm; infinite when every dropped row is exactly zero).
  bool imported = false;
  int equations_before = 0;
  std::vector<std::string> dropped;
  double kept_pivot = 0, dropped_pivot = 0;
  int assembly_attempts = 0;
};

// One rule of the model-file checks that must also hold for the parameter
// values used at run time (the runtime evaluates it on parameter_checks' out).
struct ParameterCheck {
  enum class Kind { Mass, Inertia, Distance, RodLength, RodInertia, FrictionCoefficient, SpringCoefficients };
  Kind kind;
  std::string subject;          // body, rod or constraint name; the rate of a friction entry; a spring element
  int offset = 0, size = 0;     // into parameter_checks' out
  std::vector<int> parameters;  // indices into p of the parameters the values depend on
};

struct Derivation {
  Model model;
  Options options;
  std::shared_ptr<Tape> tape;
  std::vector<Function> functions;
  MobilityReport mobility;
  std::vector<std::string> frame_names, point_names, derived_names;
  std::vector<bool> loop_coordinates;      // the constraints depend on q_i
  std::vector<bool> constraint_dependence;  // nc x nq: Gamma_i depends on q_j
  std::vector<bool> constraint_parameters;  // np: Gamma depends on p_i
  std::vector<ParameterCheck> parameter_checks;  // over the function parameter_checks
  // The hoisted parameter terms: temporaries that depend on parameters only
  // (cos(pi/2 - psi), 1/a6^2, m2 a6^2) and that the other functions need.
  // The function parameter_terms computes them, in this order, once per
  // parameter set; every function with reads_parameter_terms reads term k as
  // p[np + k]. Empty with baked parameters (the compiler folds them there).
  std::vector<int> parameter_terms;
  double seconds = 0;
};

// Throws ModelError for a model that is inconsistent (unknown names, negative
// mass, inertia not symmetric positive semi-definite, mobility mismatch...).
Derivation derive(const Model& model, const Options& options);

// Numeric values of model expressions with the parameters at their values and
// given coordinates (tests use it to build independent references).
class Evaluator {
 public:
  explicit Evaluator(const Model& model);
  ~Evaluator();
  double operator()(const Expr& e, const std::vector<double>& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hybridyn::gen
