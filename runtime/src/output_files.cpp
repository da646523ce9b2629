#include "hybridyn/output_files.hpp"

#include <fstream>
#include <stdexcept>

namespace hybridyn {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

namespace {
// Makes folder; the reason it cannot be, or "" when it is there.
std::string make_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return ec.message();
  return std::filesystem::is_directory(folder) ? "" : "not a folder";
}
}  // namespace

void prepare_output_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path))
    throw std::runtime_error("cannot write " + path.string() + ": it is a folder (expected a file name)");
  const std::filesystem::path folder = path.parent_path();
  if (folder.empty()) return;
  const std::string why = make_folder(folder);
  if (!why.empty())
    throw std::runtime_error("cannot write " + path.string() + ": cannot make its folder " + folder.string() + " (" +
                             why + ")");
}

void prepare_output_folder(const std::filesystem::path& folder) {
  const std::string why = make_folder(folder);
  if (!why.empty()) throw std::runtime_error("cannot write into " + folder.string() + ": cannot make it (" + why + ")");
}

}  // namespace hybridyn
