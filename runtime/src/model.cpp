#include "hybridyn/model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace hybridyn {

namespace {
int find(const char* const* names, int n, std::string_view name, const char* what) {
  for (int i = 0; i < n; ++i)
    if (name == names[i]) return i;
  std::string known;
  for (int i = 0; i < n; ++i) known += (i ? ", " : "") + std::string(names[i]);
  throw std::invalid_argument(std::string("unknown ") + what + " '" + std::string(name) + "' (known: " +
                              (known.empty() ? "none" : known) + ")");
}
}  // namespace

Model::Model(const GeneratedModel& generated)
    : g_(&generated), p_(generated.parameter_defaults, generated.parameter_defaults + generated.np) {
  update();
}

void Model::update() {
  // The friction forces are linear in the coefficients and the rates: with
  // every rate 1 at the reference pose they vanish only if every coefficient does.
  std::vector<double> qd(g_->nq, 1.0), out(g_->nq, 0.0);
  g_->friction_forces(g_->reference_pose, qd.data(), nullptr, p_.data(), out.data());
  has_friction_ = false;
  for (double v : out) has_friction_ = has_friction_ || v != 0.0;
}

Model Model::with_parameter(std::string_view name, double value) const {
  int i = parameter_index(name);
  if (!std::isfinite(value))
    throw std::invalid_argument("parameter '" + std::string(name) + "': expected a finite value, got " +
                                std::to_string(value));
  if (g_->parameters_baked)
    throw std::invalid_argument("model '" + this->name() +
                                "' was generated with --bake-parameters: regenerate to change '" + std::string(name) +
                                "'");
  Model m = *this;
  m.p_[i] = value;
  m.update();
  return m;
}

Model Model::with_parameters_from_file(const std::string& path) const {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read the model file: " + e.what());
  }
  const YAML::Node ps = root["parameters"];
  if (!ps || !ps.IsMap()) throw std::runtime_error(path + ": expected a 'parameters:' mapping");
  Model m = *this;
  for (const auto& kv : ps) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node v = kv.second.IsMap() ? kv.second["value"] : kv.second;
    double x = 0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path + ": parameters." + name + ": expected a number");
    }
    try {
      m = m.with_parameter(name, x);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ": parameters." + name + ": " + e.what());
    }
  }
  return m;
}

double Model::parameter(std::string_view name) const { return p_[parameter_index(name)]; }
int Model::coordinate_index(std::string_view n) const { return find(g_->coordinate_names, g_->nq, n, "coordinate"); }
int Model::parameter_index(std::string_view n) const { return find(g_->parameter_names, g_->np, n, "parameter"); }
int Model::point_index(std::string_view n) const { return find(g_->point_names, g_->npoints, n, "point"); }
int Model::frame_index(std::string_view n) const { return find(g_->frame_names, g_->nframes, n, "frame"); }
int Model::derived_index(std::string_view n) const { return find(g_->derived_names, g_->nderived, n, "derived angle"); }

}  // namespace hybridyn
