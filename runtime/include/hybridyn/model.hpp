// hybridyn::Model: an immutable robot model, the generated functions of one
// model file together with the values of its parameters. Copy it freely; two
// calls with the same inputs give the same results (no hidden state).
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "hybridyn_generated_model.hpp"

namespace hybridyn {

class Model {
 public:
  // The generated model with the parameter values of its model file.
  explicit Model(const GeneratedModel& generated);

  // A copy with one parameter changed (SI units). Throws std::invalid_argument
  // for an unknown name or a non-finite value, and for a value that breaks one
  // of the model file's rules (a mass or rod inertia < 0; an inertia tensor
  // not symmetric, not positive semi-definite or against the triangle
  // inequality; a distance or rod length <= 0; a friction coefficient, or a
  // spring's stiffness, rest length or damping, < 0) or
  // a geometry that does not assemble (see reference_pose()); the message
  // names the parameter, the body, rod, constraint or friction entry, and the rule.
  Model with_parameter(std::string_view name, double value) const;
  // A copy with several parameters changed together: the rules and the
  // assembly are applied once, to all new values (one at a time, a valid set
  // could pass through an invalid combination). Throws std::invalid_argument
  // as with_parameter, the message starting with `context` (for example the
  // file the values came from). Reading them from a parameter file:
  // with_parameters_from_file() in parameter_files.hpp.
  Model with_parameters(const std::vector<std::pair<std::string, double>>& values,
                        const std::string& context = "") const;

  // An assembled pose (|Gamma| < 1e-9, constraint Jacobian of full rank nc) for
  // the parameter values in use: the generated reference pose while every
  // parameter the constraints depend on has its model-file value, otherwise the
  // model file's reference values brought onto the constraints as hybridyn-gen
  // does (Gauss-Newton with minimum-norm steps). generated().reference_pose is
  // only valid for the model file's values.
  const Eigen::VectorXd& reference_pose() const { return reference_; }
  // The model's length scale L (m): the largest distance of a named point or
  // frame origin from the world origin, or of a length coordinate from 0, at
  // the reference pose; 1 where that is 0 (below 1e-9 m) or not finite. What
  // compares a length with an angle (a step of 0.05 is 0.05 rad or 0.05 L)
  // divides the length by it, so that a robot in millimetres is judged as one
  // in metres.
  double length_scale() const { return length_scale_; }

  const GeneratedModel& generated() const { return *g_; }
  std::string name() const { return g_->name; }
  int nq() const { return g_->nq; }  // generalized coordinates
  int nc() const { return g_->nc; }  // constraint equations
  int nu() const { return g_->nu; }  // actuated coordinates
  int np() const { return g_->np; }  // parameters
  const std::vector<double>& parameters() const { return p_; }
  // The p every generated function reads (but parameter_checks and
  // parameter_terms): the np parameters, then the generated parameter terms
  // (np + generated().nparameter_terms values: parameter-only subexpressions
  // such as cos(pi/2 - psi), evaluated once here instead of on every call).
  const std::vector<double>& evaluation_parameters() const { return pe_; }
  // Whether any friction coefficient is non-zero (then friction forces are
  // evaluated; otherwise they are known to vanish and skipped).
  bool has_friction() const { return has_friction_; }
  // Whether the model file has force elements (forces:); without them their
  // generalized forces, energy and power are zero and not evaluated.
  bool has_forces() const { return g_->nforces > 0 && g_->applied_forces != nullptr; }
  double parameter(std::string_view name) const;

  // Index lookups; each throws std::invalid_argument listing the known names.
  int coordinate_index(std::string_view name) const;
  int parameter_index(std::string_view name) const;
  int point_index(std::string_view name) const;
  int frame_index(std::string_view name) const;
  int derived_index(std::string_view name) const;

 private:
  // Applies the rules and assembles the reference pose for p_; `changed`
  // (parameter indices) and `context` name the change in error messages.
  void update(const std::vector<int>& changed, const std::string& context);
  void check_finite_dynamics(const std::string& who) const;  // M and g at the reference pose finite, else throws
  void set_length_scale();  // length_scale_ at reference_
  void set(std::string_view name, double value);
  const GeneratedModel* g_;
  std::vector<double> p_;
  std::vector<double> pe_;  // p_, then its parameter terms
  Eigen::VectorXd reference_;
  double length_scale_ = 1;
  bool has_friction_ = true;
};

}  // namespace hybridyn
