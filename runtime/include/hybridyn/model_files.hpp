// Any model file at run time: generate its code with hybridyn-gen, compile it
// with the system's C++ compiler into a shared library, cache the library
// under the user's cache folder ($XDG_CACHE_HOME/hybridyn, else
// ~/.cache/hybridyn) keyed by the file's content, hybridyn's version, the
// generator program's content (a rebuilt hybridyn-gen makes new entries), the
// compiler and the generated code's options, and load it. The next call with the same file loads the cached library.
// A URDF (ROBOT.urdf with options.closures) or a model file with a `urdf:`
// section is keyed by its native translation (hybridyn-gen --print-model),
// which holds everything the URDF and closure files say.
//
// Safe under concurrent use: each process builds in a folder of its own and
// renames the finished library into place (atomic), so several processes
// asking for the same new model end with one valid entry. An entry that does
// not load, or was built by another generator version or for another layout
// of GeneratedModel, is rebuilt, never used.
#pragma once

#include <cstdint>
#include <ctime>
#include <string>
#include <vector>

#include "hybridyn_generated_model.hpp"

namespace hybridyn {

struct ModelFileOptions {
  std::string generator;   // hybridyn-gen to run; "" = next to the running program, else on PATH
  std::string compiler;    // C++ compiler; "" = $CXX, else c++ on PATH
  std::string cache_dir;   // "" = $XDG_CACHE_HOME/hybridyn, else $HOME/.cache/hybridyn
  bool verbose = false;    // say on stderr what happens (cache hit, generation and compile times)
  std::string closures;    // with a URDF file (path ending in .urdf): its closure file (hybridyn-gen --closures)
};

struct LoadedModel {
  const GeneratedModel* model = nullptr;  // valid for the rest of the process
  std::string library;                    // the cached shared library
  bool from_cache = false;                // true: loaded as it was; false: generated and compiled now
  double build_seconds = 0;               // generation + compile time when built now
};

// Throws std::runtime_error naming what is missing (the file, hybridyn-gen,
// a compiler, with the Debian package to install) or what failed (the
// generator's message for a malformed model file, the compiler's output).
LoadedModel load_model_file(const std::string& path, const ModelFileOptions& options = {});

// The cache itself (`hybridyn cache`). An entry's modification time is its
// last use: a load from the cache sets it, and building a new entry removes
// those unused for 30 days (each edit of a model file makes a new entry).
struct ModelFileCacheEntry {
  std::string library;          // the shared library
  std::string model;            // the model's name ("" for an entry built before names were kept)
  std::string source;           // the file it was built from, as an absolute path then
  std::uintmax_t bytes = 0;     // the library's size
  std::time_t last_used = 0;    // its last load or its build
};
// The folder: options.cache_dir, else $XDG_CACHE_HOME/hybridyn, else $HOME/.cache/hybridyn.
std::string model_file_cache_folder(const ModelFileOptions& options = {});
// Its entries, the most recently used first (none when the folder does not exist).
std::vector<ModelFileCacheEntry> model_file_cache_entries(const ModelFileOptions& options = {});
// Removes every entry (a process that has one loaded keeps using it) and the
// folders of builds killed a day ago or more; returns the entries removed.
int clear_model_file_cache(const ModelFileOptions& options = {});

}  // namespace hybridyn
