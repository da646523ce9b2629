// URDF import: a URDF tree (read by urdfdom) plus a closure file in the LAAS
// example-parallel-robots convention
//   closed_loop: [[frame_A, frame_B], ...]   type: ['6d' | '3d', ...]   name_mot: [joint, ...]
// translated into the native model format (models/README.md) as text, which
// the native reader then parses, so that every check of that format applies.
#pragma once

#include <string>

#include "model.hpp"

namespace hybridyn::gen {

struct UrdfImport {
  std::string urdf;      // the URDF file
  std::string closures;  // the closure file ("" = an open tree)
  std::string name;      // the model name ("" = the URDF robot's name)
  // Sections of a model file that add to or replace the translation's
  // (parameters, gravity, outputs, friction, forces, title, source) and
  // reference values of joints (urdf.reference), as YAML text ("" = none).
  std::string overrides;
  std::string overrides_file;  // the model file they come from, for messages
};

// The native model text of an import (what hybridyn-gen --print-model shows).
// Throws ModelError naming the URDF or closure file and the reason.
std::string translate_urdf(const UrdfImport& in);

// Translates and reads the result (Model::imported set).
Model import_urdf(const UrdfImport& in);

// A model file: native, or one with a `urdf: {file, closures, reference}`
// section (paths relative to the model file) beside the overriding sections.
// A path ending in .urdf is imported with `closures`.
Model load_any_model(const std::string& path, const std::string& closures);

// The native text of load_any_model's model (--print-model).
std::string native_text(const std::string& path, const std::string& closures);

// Whether this build can import URDF (urdfdom was found).
bool urdf_supported();

}  // namespace hybridyn::gen
