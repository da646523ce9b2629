// C++ emission: one file per function, flat single assignments, a header with
// sizes, names and parameter order, and a descriptor for the runtime.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "derive.hpp"

namespace hybridyn::gen {

// Relative path (below the output folder) -> file contents.
using FileSet = std::map<std::string, std::string>;

// What to write: the descriptor header hybridyn_generated_model.hpp (the same
// for every model), the model's folder <name>/, or both.
enum class Part { All, Header, Model };

FileSet emit(const Derivation& d, Part part = Part::All);
// Only the descriptor header; needs no model.
FileSet emit_descriptor_header();
// The generated functions, in descriptor order.
const std::vector<std::string>& function_names();
// The force elements' functions (GeneratedForceFunction), present only for a
// model with a forces: section, before parameter_checks in its derivation.
const std::vector<std::string>& force_function_names();
// The functions also emitted in a lane-wise form, <name>_lanes (kLanes
// samples per call, the batches'), after them in the descriptor.
const std::vector<std::string>& lane_function_names();
// The functions a model's derivation has, in descriptor order: function_names()
// with force_function_names() before parameter_checks when it has force elements.
std::vector<std::string> model_function_names(const Model& m);
// The files emit(d, Part::Model) writes for model m, below the output folder
// (<name>/model.hpp, <name>/model.cpp, <name>/<function>.cpp, ...), from the
// model alone (no derivation): what a build system compiles
// (hybridyn-gen --print-files, HybridynGenerate.cmake).
std::vector<std::string> model_files(const Model& m);

// An operation count: exact below 1e15, else in powers of ten (a long chain's
// tree written out without sharing has more operations than a long long holds).
std::string count_text(double n);

// Operations of the listed functions together, each temporary counted once.
double shared_ops(const Derivation& d, const std::vector<std::string>& functions);

}  // namespace hybridyn::gen
