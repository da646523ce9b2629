// C++ emission: one file per function, flat single assignments, a header with
// sizes, names and parameter order, and a descriptor for the runtime.
#pragma once

#include <map>
#include <string>

#include "derive.hpp"

namespace hybridyn::gen {

// Relative path (below the output folder) -> file contents.
using FileSet = std::map<std::string, std::string>;

FileSet emit(const Derivation& d);

// Operations of the listed functions together, each temporary counted once.
double shared_ops(const Derivation& d, const std::vector<std::string>& functions);

}  // namespace hybridyn::gen
