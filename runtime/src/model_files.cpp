#include "hybridyn/model_files.hpp"
#include "hybridyn/process.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#ifndef HYBRIDYN_VERSION
#define HYBRIDYN_VERSION "unknown"
#endif

namespace hybridyn {

namespace fs = std::filesystem;

namespace {

// what: what the file is, for the message.
std::string read_file(const fs::path& p, const char* what = "the model file") {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot open " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// FNV-1a, 64 bit: a cache key, not a security measure.
std::string fnv(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// The generator program's content, hashed once per process: a library is
// what that generator made of the file, and a rebuilt or upgraded generator
// (new rules, other code) makes another.
std::string generator_fingerprint(const std::string& gen) {
  // Hashed again when the program at that path changes (a rebuild during a long session).
  std::error_code ec;
  const auto size = fs::file_size(gen, ec);
  const auto when = fs::last_write_time(gen, ec).time_since_epoch().count();
  const std::string id = gen + '\0' + std::to_string(size) + '\0' + std::to_string(when);
  static std::map<std::string, std::string> known;  // load_model_file's lock guards it
  if (auto it = known.find(id); it != known.end()) return it->second;
  return known[id] = fnv(read_file(gen, "the generator program (to key the model cache)"));
}

std::string find_on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir.empty() ? "." : dir) / name;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

std::string generator_program(const ModelFileOptions& o) {
  if (!o.generator.empty()) {
    const std::string g = find_on_path(o.generator);
    if (g.empty()) throw std::runtime_error("the generator '" + o.generator + "' cannot be run");
    return g;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = self.parent_path() / "hybridyn-gen";
    if (access(beside.c_str(), X_OK) == 0) return beside.string();
  }
  const std::string g = find_on_path("hybridyn-gen");
  if (g.empty())
    throw std::runtime_error("hybridyn-gen is not installed (it needs GiNaC: apt-get install libginac-dev, then "
                             "build hybridyn with the generator); a model file cannot be compiled without it");
  return g;
}

// The compiler asked for: the option, else $CXX, else c++.
std::string compiler_name(const ModelFileOptions& o) {
  if (!o.compiler.empty()) return o.compiler;
  const char* env = std::getenv("CXX");
  return env && *env ? env : "c++";
}

std::string compiler_program(const ModelFileOptions& o) {
  const std::string c = compiler_name(o);
  const std::string p = find_on_path(c);
  if (p.empty())
    throw std::runtime_error("no C++ compiler '" + c + "' to compile the model's generated code (apt-get install g++)");
  return p;
}

// Runs argv, output appended to log; the exit status (127: could not start).
int run(const std::vector<std::string>& args, const fs::path& log) {
  const ProcessResult r = run_process(args, log.string());
  if (r.spawn_error != 0) return 127;
  return r.exit_status < 0 ? 128 : r.exit_status;
}

// "exited with status N", or that it could not be started (run's 127).
std::string exit_text(int status) {
  if (status == 127) return "could not be run (exit status 127: not found, or not a program)";
  if (status == 128) return "was killed by a signal";
  return "exited with status " + std::to_string(status);
}

std::string tail_of(const fs::path& log) {
  std::string t;
  try {
    t = read_file(log);
  } catch (...) {
  }
  if (t.size() > 4000) t = "..." + t.substr(t.size() - 4000);
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}

using Descriptor = const GeneratedModel* (*)();
using Layout = unsigned long (*)();
using Version = const char* (*)();

// Whether the file holds all that its ELF headers say it has: dlopen maps a
// truncated library's segments beyond the end of the file, and the process
// dies of SIGBUS when the loader touches them. A cache entry can be cut short
// (a full disk, a copy that stopped); such an entry is rebuilt instead.
bool complete_elf(const fs::path& lib, std::string& why) {
  // ElfW: this process's ELF class (64-bit here, 32-bit on i386 or armhf).
  constexpr unsigned char host_class = sizeof(ElfW(Addr)) == 8 ? ELFCLASS64 : ELFCLASS32;
  std::ifstream f(lib, std::ios::binary);
  std::error_code ec;
  const auto size = fs::file_size(lib, ec);
  ElfW(Ehdr) eh{};
  f.read(reinterpret_cast<char*>(&eh), sizeof eh);
  const std::size_t got = f ? sizeof eh : static_cast<std::size_t>(std::max<std::streamsize>(f.gcount(), 0));
  const bool magic = got >= SELFMAG && std::memcmp(eh.e_ident, ELFMAG, SELFMAG) == 0;
  if (ec || !magic) {
    why = "not an ELF library";
    return false;
  }
  if (got < sizeof eh) {
    why = "truncated (" + std::to_string(size) + " bytes; shorter than its ELF header)";
    return false;
  }
  if (eh.e_ident[EI_CLASS] != host_class || eh.e_phentsize != sizeof(ElfW(Phdr))) {
    why = "an ELF library of another class than this program's";
    return false;
  }
  const auto beyond = [&](std::uint64_t offset, std::uint64_t length) { return offset > size || length > size - offset; };
  if (beyond(eh.e_phoff, std::uint64_t(eh.e_phnum) * eh.e_phentsize) ||
      beyond(eh.e_shoff, std::uint64_t(eh.e_shnum) * eh.e_shentsize)) {
    why = "truncated (" + std::to_string(size) + " bytes; its headers reach beyond)";
    return false;
  }
  for (int i = 0; i < eh.e_phnum; ++i) {
    ElfW(Phdr) ph{};
    f.seekg(static_cast<std::streamoff>(eh.e_phoff + std::uint64_t(i) * eh.e_phentsize));
    if (!f.read(reinterpret_cast<char*>(&ph), sizeof ph) || beyond(ph.p_offset, ph.p_filesz)) {
      why = "truncated (" + std::to_string(size) + " bytes; segment " + std::to_string(i) + " reaches beyond)";
      return false;
    }
  }
  return true;
}

// The library's model, or nullptr with why when it must not be used.
const GeneratedModel* open_library(const fs::path& lib, std::string& why) {
  if (!complete_elf(lib, why)) return nullptr;
  void* h = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    why = dlerror();
    return nullptr;
  }
  auto d = reinterpret_cast<Descriptor>(dlsym(h, "hybridyn_model_descriptor"));
  auto l = reinterpret_cast<Layout>(dlsym(h, "hybridyn_model_layout"));
  auto v = reinterpret_cast<Version>(dlsym(h, "hybridyn_model_runtime_version"));
  if (!d || !l || !v) {
    why = "not a hybridyn model library";
  } else if (l() != sizeof(GeneratedModel)) {
    why = "built for another layout of GeneratedModel";
  } else if (std::string(v()) != HYBRIDYN_VERSION) {
    why = std::string("built by hybridyn ") + v() + ", this is " + HYBRIDYN_VERSION;
  } else {
    return d();  // kept open for the rest of the process
  }
  dlclose(h);
  return nullptr;
}

// f(entry) for each entry of the folder root; the error where it cannot be
// read. An entry that vanishes meanwhile (a clear or a build elsewhere) is
// f's to skip.
template <class F>
std::error_code for_each_entry(const fs::path& root, F&& f) {
  std::error_code ec;
  for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) f(*it);
  return ec;
}

// Build folders of processes killed while compiling (a build takes minutes):
// removed once a day old. A build in progress elsewhere is younger.
void remove_abandoned_builds(const fs::path& root) {
  const auto day_ago = fs::file_time_type::clock::now() - std::chrono::hours(24);
  for_each_entry(root, [&](const fs::directory_entry& entry) {
    const fs::path& p = entry.path();
    std::error_code ec;
    if (p.filename().string().rfind("build.", 0) != 0 || !entry.is_directory(ec)) return;
    const auto when = fs::last_write_time(p, ec);
    if (!ec && when < day_ago) fs::remove_all(p, ec);
  });
}

// An entry's description beside it (KEY.txt): the model's name and the file
// it was built from, for `hybridyn cache`.
fs::path description_of(const fs::path& lib) {
  fs::path d = lib;
  return d.replace_extension(".txt");
}

// A name this cache gave: the key (fnv, 16 hex digits) and .so or .txt. The
// folder may be shared (a cache_dir given to Python): nothing else in it is
// listed, aged or removed.
bool entry_name(const fs::path& p, const char* extension) {
  const std::string stem = p.stem().string();
  return p.extension() == extension && stem.size() == 16 &&
         stem.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// Entries unused for this long are removed when a new one is built: every
// edit of a model file makes a new entry, and the old ones would otherwise
// stay for ever. An entry's modification time is its last use (a load from
// the cache sets it).
constexpr auto kUnusedEntryLifetime = std::chrono::hours(24 * 30);

void remove_unused_entries(const fs::path& root) {
  const auto limit = fs::file_time_type::clock::now() - kUnusedEntryLifetime;
  for_each_entry(root, [&](const fs::directory_entry& entry) {
    const fs::path& p = entry.path();
    std::error_code e;
    if (!entry_name(p, ".so") || !entry.is_regular_file(e)) return;
    const auto when = fs::last_write_time(p, e);
    // A process that has it loaded keeps its mapping: unlinking is safe.
    if (!e && when < limit) fs::remove(p, e), fs::remove(description_of(p), e);
  });
}

}  // namespace

std::string model_file_cache_folder(const ModelFileOptions& o) {
  if (!o.cache_dir.empty()) return o.cache_dir;
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return (fs::path(xdg) / "hybridyn").string();
  const char* home = std::getenv("HOME");
  if (!home || !*home) throw std::runtime_error("no cache folder: neither XDG_CACHE_HOME nor HOME is set");
  return (fs::path(home) / ".cache" / "hybridyn").string();
}

std::vector<ModelFileCacheEntry> model_file_cache_entries(const ModelFileOptions& o) {
  std::vector<ModelFileCacheEntry> entries;
  const fs::path root = model_file_cache_folder(o);
  std::error_code ec;
  if (!fs::exists(root, ec)) return entries;  // nothing cached yet
  const std::error_code unread = for_each_entry(root, [&](const fs::directory_entry& it) {
    const fs::path& p = it.path();
    std::error_code e;
    if (!entry_name(p, ".so") || !it.is_regular_file(e)) return;
    ModelFileCacheEntry entry;
    entry.library = p.string();
    entry.bytes = fs::file_size(p, e);
    if (e) return;  // removed while listed (a clear or a build elsewhere)
    const auto when = fs::last_write_time(p, e);
    if (e) return;
    // file_time_type's clock to the system clock (C++17 has no clock_cast): through now on both.
    entry.last_used = std::chrono::system_clock::to_time_t(
        std::chrono::system_clock::now() +
        std::chrono::duration_cast<std::chrono::system_clock::duration>(when - fs::file_time_type::clock::now()));
    std::ifstream in(description_of(p));
    std::getline(in, entry.model);
    std::getline(in, entry.source);
    entries.push_back(entry);
  });
  if (unread) throw std::runtime_error("cannot read the cache folder " + root.string() + ": " + unread.message());
  std::sort(entries.begin(), entries.end(),
            [](const ModelFileCacheEntry& a, const ModelFileCacheEntry& b) { return a.last_used > b.last_used; });
  return entries;
}

int clear_model_file_cache(const ModelFileOptions& o) {
  int removed = 0;
  for (const ModelFileCacheEntry& e : model_file_cache_entries(o)) {
    std::error_code ec;
    if (fs::remove(e.library, ec)) ++removed;
    fs::remove(description_of(e.library), ec);
  }
  // Descriptions left without their library (a build that died between its two renames).
  const fs::path root = model_file_cache_folder(o);
  std::vector<fs::path> orphans;
  for_each_entry(root, [&](const fs::directory_entry& it) {
    std::error_code e;
    fs::path so = it.path();
    if (entry_name(it.path(), ".txt") && !fs::exists(so.replace_extension(".so"), e)) orphans.push_back(it.path());
  });
  std::error_code ec;
  for (const fs::path& p : orphans) fs::remove(p, ec);
  remove_abandoned_builds(root);
  return removed;
}

LoadedModel load_model_file(const std::string& path, const ModelFileOptions& o) {
  static std::mutex mutex;  // one process: one load at a time
  static std::map<std::string, LoadedModel> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (path.empty()) throw std::runtime_error("expected the path of a model file (ROBOT.yaml or ROBOT.urdf), got an empty one");
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such model file");
  if (fs::is_directory(path)) throw std::runtime_error(path + ": a folder, not a model file (ROBOT.yaml or ROBOT.urdf)");
  const auto ends_with = [&](const std::string& s) {
    return path.size() > s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  const bool urdf = ends_with(".urdf") || ends_with(".URDF");
  if (urdf && o.closures.empty())
    throw std::runtime_error(path + ": a URDF needs its closure file (--closures CLOSURES.yaml with closed_loop, type and name_mot; an open tree: name_mot alone, e.g. 'name_mot: [joint1, joint2]'; every joint passive: an empty file)");
  if (!urdf && !o.closures.empty())
    throw std::runtime_error(path + ": --closures goes with a URDF file (ROBOT.urdf), not with a model file");
  std::string text = read_file(path);
  const std::string gen = generator_program(o);
  // An import reads other files: its key is the translation, which holds all they say.
  const bool imported = urdf || text.find("urdf") != std::string::npos;
  std::vector<std::string> gen_args = {gen, path};
  if (urdf) gen_args.insert(gen_args.end(), {"--closures", o.closures});
  if (imported) {
    const fs::path log = fs::temp_directory_path() / ("hybridyn-translation." + std::to_string(getpid()));
    std::vector<std::string> print = gen_args;
    print.push_back("--print-model");
    const ProcessResult pr = run_process(print, log.string());
    std::string translation;
    try {
      translation = read_file(log);
    } catch (...) {
    }
    fs::remove(log);
    if (pr.spawn_error != 0 || pr.exit_status != 0) {
      const std::string prefix = "hybridyn-gen: error: ";
      std::string msg = translation;
      if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
      while (!msg.empty() && msg.back() == '\n') msg.pop_back();
      throw std::runtime_error(msg.empty() ? path + ": hybridyn-gen --print-model failed" : msg);
    }
    text += '\0' + translation;
  }
  // "hidden": libraries built with hidden symbols (below); entries from before are rebuilt.
  // "fp-contract=off": from before, libraries were compiled with contraction where the CPU has FMA.
  std::string build = std::string(HYBRIDYN_VERSION) + '\0' + std::to_string(sizeof(GeneratedModel)) + '\0' + "hidden" +
                      '\0' + "fp-contract=off";
  // From before, libraries had the vectorizer's FMAs.
  if (*HYBRIDYN_GENERATED_CODE_OPTIONS) build += std::string(1, '\0') + HYBRIDYN_GENERATED_CODE_OPTIONS;
  build += std::string("\0lanes=", 7) + std::to_string(kLanes);  // the lane-wise functions' width (below)
#ifdef HYBRIDYN_ARCH
  build += std::string("\0-march=", 8) + HYBRIDYN_ARCH;  // a runtime built with HYBRIDYN_ARCH: its models too
#endif
  // Another compiler (CXX=clang++) builds another library. Its name, not its
  // path: a cached library is found without a compiler installed.
  build += '\0' + compiler_name(o);
  build += std::string("\0generator=", 11) + generator_fingerprint(gen);
  const std::string key = fnv(text + '\0' + build);
  if (auto it = loaded.find(key); it != loaded.end()) return it->second;
  const fs::path root = model_file_cache_folder(o);
  fs::create_directories(root);
  const fs::path lib = root / (key + ".so");
  LoadedModel r;
  r.library = lib.string();
  std::string why;
  if (fs::exists(lib)) {
    if ((r.model = open_library(lib, why))) {
      r.from_cache = true;
      std::error_code ec;  // its last use, for remove_unused_entries (a read-only cache keeps its times)
      fs::last_write_time(lib, fs::file_time_type::clock::now(), ec);
      if (o.verbose) std::fprintf(stderr, "hybridyn: %s: cached library %s\n", path.c_str(), lib.c_str());
      return loaded[key] = r;
    }
    if (o.verbose) std::fprintf(stderr, "hybridyn: %s: cached library unusable (%s), rebuilding\n", path.c_str(), why.c_str());
  }
  const auto t0 = std::chrono::steady_clock::now();
  remove_abandoned_builds(root);
  remove_unused_entries(root);
  char tmpl[] = "build.XXXXXX";
  const fs::path work_template = root / tmpl;
  std::string wt = work_template.string();
  if (!mkdtemp(wt.data())) throw std::runtime_error("cannot make a build folder in " + root.string());
  const fs::path work(wt);
  const fs::path log = work / "build.log";
  // The model file is copied in: its content is what the key names.
  const fs::path copy = work / fs::path(path).filename();
  std::ofstream(copy, std::ios::binary) << text;
  // An import is generated from its own files (their paths are relative to the model file).
  std::vector<std::string> args = imported ? gen_args : std::vector<std::string>{gen, copy.string()};
  args.insert(args.end(), {"--out", (work / "gen").string(), "--quiet"});
  if (const int status = run(args, log); status != 0) {
    // The generator's message, about the user's file rather than the copy.
    std::string msg = tail_of(log);
    for (std::size_t at; (at = msg.find(copy.string())) != std::string::npos;) msg.replace(at, copy.string().size(), path);
    const std::string prefix = "hybridyn-gen: error: ";
    const bool own = msg.rfind(prefix, 0) == 0;  // hybridyn-gen's own refusal: its message says it all
    if (own) msg = msg.substr(prefix.size());
    fs::remove_all(work);
    throw std::runtime_error(own ? msg : path + ": the generator " + gen + " " + exit_text(status) +
                                             (msg.empty() ? " and printed nothing" : ":\n" + msg));
  }
  // The generated folder and its namespace (hybridyn_<name>).
  fs::path model_dir;
  for (const auto& e : fs::directory_iterator(work / "gen"))
    if (e.is_directory()) model_dir = e.path();
  std::string ns;
  {
    std::istringstream in(read_file(model_dir / "model.hpp"));
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("namespace ", 0) == 0) {
        ns = line.substr(10, line.find(' ', 10) - 10);
        break;
      }
  }
  // Only these three are exported: every other symbol is hidden. The generated
  // headers' inline arrays (names, parameter defaults) would otherwise be
  // STB_GNU_UNIQUE, which the dynamic linker binds process-wide by name even
  // under RTLD_LOCAL: a second model file of the same name, or a process that
  // exports a shipped model of that name (a Python extension), would lend
  // this library its arrays.
  const char* exported = "extern \"C\" __attribute__((visibility(\"default\"))) ";
  std::ofstream(work / "export.cpp") << "#include \"" << model_dir.filename().string() << "/model.hpp\"\n"
                                     << exported << "const hybridyn::GeneratedModel* hybridyn_model_descriptor() { return &"
                                     << ns << "::model; }\n"
                                     << exported << "unsigned long hybridyn_model_layout() { return sizeof(hybridyn::GeneratedModel); }\n"
                                     << exported << "const char* hybridyn_model_runtime_version() { return \"" << HYBRIDYN_VERSION << "\"; }\n";
  std::vector<std::string> cmd = {compiler_program(o), "-std=c++17", "-O2", "-fPIC", "-shared", "-w",
                                  "-fvisibility=hidden", "-I" + (work / "gen").string()};
  cmd.push_back("-ffp-contract=off");  // as the project's own code (CMakeLists.txt says why)
#ifdef HYBRIDYN_ARCH
  cmd.push_back("-march=" HYBRIDYN_ARCH);
#endif
#if (defined(__x86_64__) || defined(__i386__)) && !defined(HYBRIDYN_ARCH)
  // The runtime's lane width (kLanes: 4 with AVX), also where it has AVX from
  // flags of its own (CXXFLAGS) or the compiler's default: the runtime
  // refuses a descriptor of another width.
  cmd.push_back(kLanes == 4 ? "-mavx" : "-mno-avx");
#endif
  // After -march: as the project's generated code (CMakeLists.txt says why).
  std::istringstream generated_code_options(HYBRIDYN_GENERATED_CODE_OPTIONS);
  for (std::string option; generated_code_options >> option;) cmd.push_back(option);
  for (const auto& e : fs::directory_iterator(model_dir))
    if (e.path().extension() == ".cpp") cmd.push_back(e.path().string());
  cmd.push_back((work / "export.cpp").string());
  cmd.push_back("-o");
  cmd.push_back((work / "model.so").string());
  if (const int status = run(cmd, log); status != 0) {
    const std::string msg = tail_of(log);
    fs::remove_all(work);
    throw std::runtime_error(path + ": compiling the generated code failed: the compiler " + cmd.front() + " " +
                             exit_text(status) + (msg.empty() ? " and printed nothing" : ":\n" + msg));
  }
  {
    // Its description first: an entry has one from the moment it exists.
    std::ofstream(work / "model.txt") << model_dir.filename().string() << "\n" << fs::absolute(path).string() << "\n";
    fs::rename(work / "model.txt", description_of(lib));
  }
  // Loaded before it is renamed into place: a `hybridyn cache --clear`
  // elsewhere between the rename and a load would leave nothing to load (the
  // mapping outlives the rename and the build folder's removal).
  if (!(r.model = open_library(work / "model.so", why))) {
    fs::remove_all(work);
    throw std::runtime_error(lib.string() + ": the library just built does not load: " + why);
  }
  fs::rename(work / "model.so", lib);  // atomic: a reader sees the old entry or the whole new one
  fs::remove_all(work);
  r.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (o.verbose)
    std::fprintf(stderr, "hybridyn: %s: generated and compiled in %.2f s into %s\n", path.c_str(), r.build_seconds,
                 lib.c_str());
  return loaded[key] = r;
}

}  // namespace hybridyn
