#include "hybridyn/output_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <vector>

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
// The folders make_folder made, in the order made (each below the one before).
std::vector<std::filesystem::path>& made_folders() {
  static std::vector<std::filesystem::path> made;
  return made;
}
std::mutex made_mutex;

// Makes folder; the reason it cannot be, or "" when it is there.
std::string make_folder(const std::filesystem::path& folder) {
  // The missing ones, outermost first: those this call makes.
  std::vector<std::filesystem::path> missing;
  std::error_code ec;
  for (std::filesystem::path p = folder; !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  std::filesystem::create_directories(folder, ec);
  if (ec) return ec.message();
  {
    const std::lock_guard<std::mutex> lock(made_mutex);
    for (const auto& p : missing)
      if (std::filesystem::is_directory(p, ec)) made_folders().push_back(p);
  }
  return std::filesystem::is_directory(folder) ? "" : "not a folder";
}
}  // namespace

void remove_empty_prepared_folders() {
  const std::lock_guard<std::mutex> lock(made_mutex);
  auto& made = made_folders();
  std::error_code ec;
  for (auto it = made.rbegin(); it != made.rend(); ++it)
    if (std::filesystem::is_directory(*it, ec) && std::filesystem::is_empty(*it, ec)) std::filesystem::remove(*it, ec);
  made.clear();
}

void prepare_output_file(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path))
    throw std::runtime_error("cannot write " + path.string() + ": it is a folder (expected a file name)");
  const std::filesystem::path folder = path.parent_path();
  if (!folder.empty()) {
    const std::string why = make_folder(folder);
    if (!why.empty())
      throw std::runtime_error("cannot write " + path.string() + ": cannot make its folder " + folder.string() + " (" +
                               why + ")");
  }
  // The file write_file_atomically will write, tried now: a folder without
  // permission (or a read-only file system) is found before the run, not after.
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const bool existed = std::filesystem::exists(tmp);
  errno = 0;
  std::FILE* probe = std::fopen(tmp.c_str(), "a");
  if (!probe)
    throw std::runtime_error("cannot write " + path.string() + ": cannot create " + tmp.string() + " (" +
                             std::strerror(errno) + ")");
  std::fclose(probe);
  if (!existed) std::filesystem::remove(tmp);
}

void prepare_output_folder(const std::filesystem::path& folder) {
  const std::string why = make_folder(folder);
  if (!why.empty()) throw std::runtime_error("cannot write into " + folder.string() + ": cannot make it (" + why + ")");
}

}  // namespace hybridyn
