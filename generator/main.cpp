// hybridyn-gen MODEL.yaml --out DIR: derive a model symbolically and write
// flattened C++ into DIR (DIR/<model name>/ and DIR/hybridyn_generated_model.hpp).
// --only model / --only header writes one of the two, so that a build has one
// rule per output (the header is the same for every model and needs no model).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "derive.hpp"
#include "emit.hpp"
#include "model.hpp"
#include "urdf.hpp"
#include "version.hpp"

namespace fs = std::filesystem;
using namespace hybridyn::gen;

namespace {

std::string read_file(const fs::path& p, bool* ok) {
  std::ifstream in(p, std::ios::binary);
  *ok = static_cast<bool>(in);
  std::ostringstream ss;
  if (in) ss << in.rdbuf();
  return ss.str();
}

// Write to a temporary file beside the target, then rename: never a half-written file.
void write_atomically(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  fs::path tmp = p;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);
}

void report(const Derivation& d, std::ostream& os) {
  char line[256];
  os << "hybridyn-gen " << HYBRIDYN_GEN_VERSION << ": model '" << d.model.name << "' from " << d.model.file
     << " (sha256 " << d.model.sha256.substr(0, 16) << "...)\n";
  const auto& mo = d.mobility;
  if (mo.imported) {
    int motors = 0;
    for (const auto& q : d.model.coordinates) motors += q.actuated;
    os << "  imported from";
    for (const auto& f : d.model.inputs) os << " " << f;
    os << "\n  closures: " << mo.equations_before << " equations, " << mo.jacobian_rank
       << " independent at the assembled reference pose (assembly start " << mo.assembly_attempts
       << "; QR of J^T, smallest kept pivot " << mo.kept_pivot << ", largest dropped " << mo.dropped_pivot << ")";
    if (!mo.dropped.empty()) {
      os << "; dropped as dependent:";
      for (const auto& n : mo.dropped) os << " " << n;
    }
    os << "\n  mobility: " << mo.coordinates - mo.jacobian_rank << " = " << mo.coordinates << " coordinates - rank "
       << mo.jacobian_rank << " of J (|Gamma| = " << mo.residual;
    if (mo.constraint_equations > 0) os << ", sigma_min/sigma_max of J = " << mo.sigma_min / mo.sigma_max;
    os << "); " << motors << " motors"
       << (motors == mo.coordinates - mo.jacobian_rank ? " (fully actuated)"
           : motors < mo.coordinates - mo.jacobian_rank ? " (under-actuated: fewer motors than the mobility)"
                                                         : " (over-actuated: more motors than the mobility)")
       << "\n";
  } else {
  os << "  mobility: Gruebler (eq. 1) " << mo.gruebler << " = " << mo.coordinates << " coordinates - rank "
     << mo.jacobian_rank << " of J (" << mo.constraint_equations << " constraint equations) at the reference pose"
     << " (|Gamma| = " << mo.residual;
  // An open chain has no constraint Jacobian to condition (0/0 would print nan).
  if (mo.constraint_equations > 0)
    os << ", sigma_min/sigma_max of J = " << mo.sigma_min / mo.sigma_max;
  os << ")\n";
  // The file's reference values were brought onto the constraints: a large
  // change is a wrong value or another assembly mode, and should be seen.
  // Every coordinate moved by more than 1e-6 (m or rad), the largest first.
  std::vector<std::pair<double, size_t>> moved;
  for (size_t i = 0; i < mo.pose.size(); ++i) {
    const double change = std::fabs(mo.pose[i] - d.model.coordinates[i].reference);
    if (change > 1e-6) moved.push_back({change, i});
  }
  std::stable_sort(moved.begin(), moved.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  if (!moved.empty()) {
    os << "  reference pose: brought onto the constraints; moved by more than 1e-6:";
    for (size_t k = 0; k < moved.size(); ++k) {
      const auto& c = d.model.coordinates[moved[k].second];
      std::snprintf(line, sizeof line, "%.9g to %.9g", c.reference, mo.pose[moved[k].second]);
      os << (k ? ", " : " ") << c.name << " from " << line;
    }
    os << "\n";
  }
  }
  std::snprintf(line, sizeof line, "  %-22s %8s %16s %12s %10s\n", "function", "outputs", "ops before CSE",
                "ops after", "time ms");
  os << line;
  for (const auto& f : d.functions) {
    std::snprintf(line, sizeof line, "  %-22s %8d %16s %12.0f %10.1f\n", f.name.c_str(), f.rows * f.cols,
                  count_text(f.ops_before_cse).c_str(), f.ops_after_cse, 1e3 * f.seconds);
    os << line;
  }
  double before = 0, after = 0;
  const std::vector<std::string> set = {"mass_matrix", "velocity_product", "gravity", "constraint_jacobian",
                                        "constraint_bias"};
  for (const auto& f : d.functions)
    for (const auto& n : set)
      if (f.name == n) {
        before += f.ops_before_cse;
        after += f.ops_after_cse;
      }
  os << "  M, h, g, J, Jdot*qd: " << count_text(before) << " ops before CSE, "
     << static_cast<long long>(after) << " after (per function), " << static_cast<long long>(shared_ops(d, set))
     << " sharing temporaries across them\n";
  os << "  derivation " << 1e3 * d.seconds << " ms, " << d.tape->temp_count() << " temporaries on the tape\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hybridyn-gen: symbolic dynamics of a closed-loop robot model to allocation-free C++"};
  std::string model_path, out_dir, only;
  bool bake = false, check = false, quiet = false;
  app.add_option("model", model_path, "model file (YAML, see models/README.md); not needed with --only header");
  auto* out_option = app.add_option("--out", out_dir, "output folder; code goes to OUT/<model name>/");
  app.add_flag("--bake-parameters", bake, "print parameter values as constants (regenerate to change a number)");
  app.add_flag("--check", check, "write nothing; exit 1 if the files in OUT differ from a fresh generation");
  app.add_flag("--quiet", quiet, "print nothing but errors");
  std::string dynamics = "recursive";
  app.add_option("--dynamics", dynamics,
                 "how tau, h, g and M are derived: 'recursive' (Newton-Euler and composite rigid bodies over the "
                 "frame tree) or 'projection' (every body's Jacobian, the d'Alembert sum); the same numbers")
      ->check(CLI::IsMember({"recursive", "projection"}));
  std::string closures;
  bool print_model = false;
  app.add_option("--closures", closures,
                 "with a URDF file (ROBOT.urdf): the closure file (closed_loop, type, name_mot; models/README.md)");
  app.add_flag("--print-model", print_model,
               "print the model in the native format (a URDF's translation) and exit; writes nothing");
  bool print_files = false;
  app.add_flag("--print-files", print_files,
               "print the model's name, then the files --out writes for it below OUT/ (one per line; the header "
               "hybridyn_generated_model.hpp besides), and exit; writes nothing (for build systems)");
  app.add_option("--only", only,
                 "write (or --check) only 'model' (OUT/<model name>/) or only 'header' (OUT/hybridyn_generated_model.hpp)")
      ->check(CLI::IsMember({"model", "header"}));
  app.set_version_flag("--version", HYBRIDYN_GEN_VERSION);
  CLI11_PARSE(app, argc, argv);

  if (print_files) {
    try {
      const Model m = load_any_model(model_path, closures);
      std::cout << m.name << "\n";
      for (const auto& f : model_files(m)) std::cout << f << "\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "hybridyn-gen: error: " << e.what() << "\n";
      return 2;
    }
  }
  if (!print_model && out_option->count() == 0) {
    std::cerr << "hybridyn-gen: error: --out is required\n";
    return 2;
  }
  if (print_model) {
    try {
      std::cout << native_text(model_path, closures);
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "hybridyn-gen: error: " << e.what() << "\n";
      return 2;
    }
  }
  const Part part = only == "model" ? Part::Model : only == "header" ? Part::Header : Part::All;
  if (model_path.empty() && part != Part::Header) {
    std::cerr << "hybridyn-gen: error: expected a model file (only --only header needs none)\n";
    return 2;
  }
  try {
    FileSet files;
    std::string model_name;  // empty: no model folder is written or checked
    if (model_path.empty()) {
      files = emit_descriptor_header();
    } else {
      Model m = load_any_model(model_path, closures);
      Options o;
      o.bake_parameters = bake;
      o.dynamics = dynamics == "projection" ? Options::Dynamics::Projection : Options::Dynamics::Recursive;
      Derivation d = derive(m, o);
      files = emit(d, part);
      if (!quiet) report(d, std::cout);
      if (part != Part::Header) model_name = d.model.name;
    }
    if (check) {
      int stale = 0;
      for (const auto& [rel, text] : files) {
        bool ok = false;
        std::string have = read_file(fs::path(out_dir) / rel, &ok);
        if (!ok || have != text) {
          std::cerr << "hybridyn-gen: stale: " << (fs::path(out_dir) / rel).string()
                    << (ok ? " differs from a fresh generation" : " is missing") << "\n";
          ++stale;
        }
      }
      // A file the generator no longer writes is stale too.
      const fs::path dir = fs::path(out_dir) / model_name;
      if (!model_name.empty() && fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir)) {
          const std::string rel = model_name + "/" + e.path().filename().string();
          if (!files.count(rel)) {
            std::cerr << "hybridyn-gen: stale: " << e.path().string() << " is no longer generated\n";
            ++stale;
          }
        }
      if (stale) {
        std::cerr << "hybridyn-gen: " << stale << " of " << files.size() << " generated files are stale; regenerate with "
                  << "'hybridyn-gen " << (model_path.empty() ? "" : model_path + " ") << "--out " << out_dir
                  << (only.empty() ? "" : " --only " + only) << (bake ? " --bake-parameters" : "")
                  << (dynamics == "recursive" ? "" : " --dynamics " + dynamics) << "'\n";
        return 1;
      }
      if (!quiet) std::cout << "  " << files.size() << " files in " << out_dir << " match a fresh generation\n";
      return 0;
    }
    int written = 0;
    for (const auto& [rel, text] : files) {
      fs::path p = fs::path(out_dir) / rel;
      bool ok = false;
      if (read_file(p, &ok) == text && ok) continue;  // unchanged: keep the timestamp, no recompile
      write_atomically(p, text);
      ++written;
    }
    // Remove what an earlier generator version wrote and this one does not.
    if (!model_name.empty()) {
      const fs::path dir = fs::path(out_dir) / model_name;
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string rel = model_name + "/" + e.path().filename().string();
        const auto ext = e.path().extension();
        if (!files.count(rel) && (ext == ".cpp" || ext == ".hpp")) fs::remove(e.path());
      }
    }
    if (!quiet) std::cout << "  wrote " << written << " of " << files.size() << " files to " << out_dir << "\n";
    return 0;
  } catch (const ModelError& e) {
    std::cerr << "hybridyn-gen: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hybridyn-gen: error: " << model_path << ": " << e.what() << "\n";
    return 2;
  }
}
