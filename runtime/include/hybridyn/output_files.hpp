// Result files written whole or not at all: the text goes to PATH.tmp, which
// is renamed onto PATH only when every byte was written, so a reader (or a
// second run) never sees a half-written CSV, script or report.
#pragma once

#include <filesystem>
#include <string>

namespace hybridyn {

// Throws std::runtime_error "cannot write PATH.tmp" when the file cannot be
// written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Makes PATH's folder (and the folders above it) where missing, before the
// work whose result goes there (a simulation, a sweep), so that a mistyped
// path is found at once, not after the run; every command's output file is
// treated alike. Throws std::runtime_error "cannot write PATH: ..." naming
// the folder that cannot be made (a file in the way, no permission).
// Also refuses a PATH that is itself a folder, and one whose file cannot be
// created there ("cannot write PATH: cannot create PATH.tmp (reason)").
void prepare_output_file(const std::filesystem::path& path);

// The same for an output folder (cases --out, workspace --out): made where
// missing; "cannot write into FOLDER: ..." where it cannot be.
void prepare_output_folder(const std::filesystem::path& folder);

// Removes the folders the two above made in this process that are still
// empty, deepest first: a command that fails after preparing its output
// leaves no empty folders behind (the command line's error exit calls it).
// Another process that took such a folder for its output in the meantime and
// has not written into it yet loses it (and then cannot write there).
void remove_empty_prepared_folders();

}  // namespace hybridyn
