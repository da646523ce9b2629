// Parameter values from a file: the `parameters:` section of a model file (or
// of any YAML file with one), so that a changed number needs no regeneration.
// In its own library (hybridyn::parameter_files, needs yaml-cpp) so that a
// program linking only the runtime does not depend on a YAML parser.
#pragma once

#include <string>

#include "hybridyn/model.hpp"

namespace hybridyn {

// A copy of m with the values of the file's `parameters:` section (each a
// number or a mapping with `value:`), applied together (Model::with_parameters).
// Throws std::runtime_error naming the file when it cannot be read or a value
// is not a number, std::invalid_argument naming the file and the parameter when
// a name is unknown or the new values break a rule or do not assemble.
Model with_parameters_from_file(const Model& m, const std::string& path);

}  // namespace hybridyn
