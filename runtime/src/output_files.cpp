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

void prepare_output_file(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.parent_path();
  if (folder.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw std::runtime_error("cannot write " + path.string() + ": cannot make its folder " + folder.string() + " (" +
                             (ec ? ec.message() : std::string("not a folder")) + ")");
}

}  // namespace hybridyn
