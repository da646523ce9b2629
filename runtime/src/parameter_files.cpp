#include "hybridyn/parameter_files.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <utility>
#include <vector>

namespace hybridyn {

Model with_parameters_from_file(const Model& m, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot read the parameter file: " + e.what());
  }
  const YAML::Node ps = root["parameters"];
  if (!ps || !ps.IsMap()) throw std::runtime_error(path + ": expected a 'parameters:' mapping");
  std::vector<std::pair<std::string, double>> values;
  for (const auto& kv : ps) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node v = kv.second.IsMap() ? kv.second["value"] : kv.second;
    try {
      values.emplace_back(name, v.as<double>());
    } catch (const YAML::Exception&) {
      throw std::runtime_error(path + ":" + std::to_string(v.Mark().line + 1) + ": parameters." + name +
                               ": expected a number");
    }
  }
  return m.with_parameters(values, path + ": ");
}

}  // namespace hybridyn
