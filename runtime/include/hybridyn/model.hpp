// hybridyn::Model: an immutable robot model, the generated functions of one
// model file together with the values of its parameters. Copy it freely; two
// calls with the same inputs give the same results (no hidden state).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hybridyn_generated_model.hpp"

namespace hybridyn {

class Model {
 public:
  // The generated model with the parameter values of its model file.
  explicit Model(const GeneratedModel& generated);

  // A copy with one parameter changed (SI units). Throws std::invalid_argument
  // for an unknown name or a non-finite value.
  Model with_parameter(std::string_view name, double value) const;
  // A copy with the parameter values of a model file (the `parameters:` section),
  // so a changed number needs no regeneration. Throws std::runtime_error naming
  // the file and the parameter when a name is unknown or a value is not a number.
  Model with_parameters_from_file(const std::string& path) const;

  const GeneratedModel& generated() const { return *g_; }
  std::string name() const { return g_->name; }
  int nq() const { return g_->nq; }  // generalized coordinates
  int nc() const { return g_->nc; }  // constraint equations
  int nu() const { return g_->nu; }  // actuated coordinates
  int np() const { return g_->np; }  // parameters
  const std::vector<double>& parameters() const { return p_; }
  // Whether any friction coefficient is non-zero (then friction forces are
  // evaluated; otherwise they are known to vanish and skipped).
  bool has_friction() const { return has_friction_; }
  double parameter(std::string_view name) const;

  // Index lookups; each throws std::invalid_argument listing the known names.
  int coordinate_index(std::string_view name) const;
  int parameter_index(std::string_view name) const;
  int point_index(std::string_view name) const;
  int frame_index(std::string_view name) const;
  int derived_index(std::string_view name) const;

 private:
  void update();
  const GeneratedModel* g_;
  std::vector<double> p_;
  bool has_friction_ = true;
};

}  // namespace hybridyn
