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

}  // namespace hybridyn
