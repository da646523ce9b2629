// The Python module hybridyn: the runtime's Model and algorithms for NumPy.
// Python passes arrays, the generated C++ does the work. Arrays are float64,
// C order (others are converted); vectors 1-D, matrices 2-D, SI units. Every
// input is checked here, at the boundary: a wrong shape or a non-finite value
// raises ValueError saying what was expected and what came, before C++ sees it.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <dlfcn.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <atomic>
#include <map>
#include <mutex>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hybridyn/assembly.hpp"
#include "hybridyn/batch_dynamics.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/model.hpp"
#include "hybridyn/model_files.hpp"
#include "hybridyn/models.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/prs3/hybrid_structure.hpp"
#include "hybridyn/singularity_analysis.hpp"
#include "hybridyn/tool_kinematics.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace pybind11::literals;

namespace {

using CArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using hybridyn::RowMatrix;
using ConstMap = Eigen::Map<const Eigen::VectorXd>;
using ConstRowMap = Eigen::Map<const RowMatrix>;

// ---- the boundary: conversion and checks -------------------------------------------------------

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

std::string block_repr(const hybridyn::BlockConditioning& b) {
  return "BlockConditioning(sigma_min=" + number(b.sigma_min) + ", sigma_max=" + number(b.sigma_max) + ")";
}

CArray to_array(const py::handle& obj, const std::string& name) {
  if (obj.is_none()) throw py::type_error(name + ": expected an array of float64, got None");
  CArray a = CArray::ensure(obj);
  if (!a)
    throw py::type_error(name + ": expected an array of float64 (or numbers convertible to it), got " +
                         std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  return a;
}

// The first non-finite entry, as an error naming it (names: one per entry, or null).
// first_row: the row data[0] is in (for a block of rows of a larger array).
void check_finite(const double* data, py::ssize_t n, const std::string& name, const char* const* names = nullptr,
                  py::ssize_t row_length = 0, py::ssize_t first_row = 0) {
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i])) {
      std::string where;
      if (row_length > 0)
        where = "[" + std::to_string(first_row + i / row_length) + ", " + std::to_string(i % row_length) + "]";
      else
        where = "[" + std::to_string(i) + "]";
      const py::ssize_t k = row_length > 0 ? i % row_length : i;
      throw py::value_error(name + ": expected finite values, got " + number(data[i]) + " at " + name + where +
                            (names ? std::string(" (") + names[k] + ")" : std::string()));
    }
}

// A vector argument of n entries (what: what n is, "nq"); the map points into the array it keeps.
struct VectorArg {
  CArray array;
  ConstMap v{nullptr, 0};
};
VectorArg vector_arg(const py::handle& obj, const std::string& name, py::ssize_t n, const char* what,
                     const char* const* names = nullptr) {
  VectorArg r{to_array(obj, name)};
  if (r.array.ndim() != 1 || r.array.shape(0) != n)
    throw py::value_error(name + ": expected a 1-D array of " + std::to_string(n) + " values (" + what +
                          "), got an array of shape " + shape_of(r.array));
  check_finite(r.array.data(), n, name, names);
  new (&r.v) ConstMap(r.array.data(), n);
  return r;
}

// An (N, n) matrix argument; N = -1 takes any number of rows.
// finite: false where the caller checks the values itself (rows_finite).
CArray rows_arg(const py::handle& obj, const std::string& name, py::ssize_t N, py::ssize_t n, const char* what,
                const char* const* names = nullptr, bool finite = true) {
  CArray a = to_array(obj, name);
  if (a.ndim() != 2 || a.shape(1) != n || (N >= 0 && a.shape(0) != N))
    throw py::value_error(name + ": expected a 2-D array of shape (" + (N >= 0 ? std::to_string(N) : "N") + ", " +
                          std::to_string(n) + ") (" + what + " per row), got an array of shape " + shape_of(a));
  if (finite) check_finite(a.data(), a.size(), name, names, n);
  return a;
}

// Row by row across several arrays of N rows (each with its own columns and
// their names): the first value that is not finite in the lowest such row is
// named, as a batch names the lowest failing row.
struct RowsOf {
  const CArray* array;
  const char* name;
  const char* const* names;
};
void rows_finite(std::initializer_list<RowsOf> arrays) {
  if (arrays.size() == 0) return;
  const py::ssize_t N = arrays.begin()->array->shape(0);
  for (py::ssize_t r = 0; r < N; ++r)
    for (const RowsOf& a : arrays) {
      const py::ssize_t n = a.array->shape(1);
      check_finite(a.array->data() + r * n, n, a.name, a.names, n, r);
    }
}

// A batch's time: a number (every row at it) or an (N,) array, one per row
// (s). times is null for a number (o_time set), else the array's data.
struct BatchTimes {
  double time = 0;
  bool given_per_row = false;
  CArray per_row;  // with given_per_row
  const double* data() const { return given_per_row ? per_row.data() : nullptr; }
};

double finite_scalar(double x, const char* name);

BatchTimes batch_times(const py::object& time, py::ssize_t N) {
  BatchTimes t;
  if (py::isinstance<py::float_>(time) || py::isinstance<py::int_>(time)) {
    t.time = finite_scalar(time.cast<double>(), "time");
    return t;
  }
  const CArray a = to_array(time, "time");
  if (a.ndim() == 0) {
    t.time = finite_scalar(*a.data(), "time");
    return t;
  }
  t.per_row = vector_arg(time, "time", N, "N: one per row, or a number for every row").array;
  t.given_per_row = true;
  return t;
}

double finite_scalar(double x, const char* name) {
  if (!std::isfinite(x)) throw py::value_error(std::string(name) + ": expected a finite number, got " + number(x));
  return x;
}

py::array_t<double> vector_out(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}
py::array_t<double> matrix_out(const RowMatrix& M) {
  py::array_t<double> a({M.rows(), M.cols()});
  std::copy(M.data(), M.data() + M.size(), a.mutable_data());
  return a;
}
py::array_t<double> matrix_out(const Eigen::Matrix3d& M) {
  py::array_t<double> a({3, 3});
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) a.mutable_at(i, k) = M(i, k);
  return a;
}

std::vector<std::string> names(const char* const* n, int count) { return std::vector<std::string>(n, n + count); }

// ---- where hybridyn-gen is, for Model.from_file ----------------------------------------------------

// The folder of this extension module (dladdr of one of its functions).
fs::path module_folder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&module_folder), &info) && info.dli_fname)
    return fs::absolute(fs::path(info.dli_fname)).parent_path();
  return {};
}

// $HYBRIDYN_GEN, else beside the module in the build tree (build/python ->
// build/bin) or the installed prefix (lib/python3.X/dist-packages -> bin),
// else "" (load_model_file then looks on PATH and names the package to install).
std::string default_generator() {
  if (const char* env = std::getenv("HYBRIDYN_GEN"); env && *env) return env;
  const fs::path here = module_folder();
  if (here.empty()) return "";
  for (const char* rel : {HYBRIDYN_PY_BUILD_GEN, HYBRIDYN_PY_INSTALL_GEN}) {
    const fs::path p = (here / rel).lexically_normal();
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the model file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- the Model -------------------------------------------------------------------------------------

// An immutable hybridyn::Model with where it came from (for pickling) and the
// workspace of the scalar calls (used with the GIL held only).
struct PyModel {
  hybridyn::Model model;
  std::string shipped;  // the shipped name, or ""
  std::string file;     // the model file (absolute), or ""
  std::string text;     // its content when it was loaded (pickles carry it)
  std::string closures, closures_text;  // a bare URDF's closure file (absolute) and its content, or ""
  std::shared_ptr<hybridyn::InverseDynamicsWorkspace> id_ws;
  std::shared_ptr<hybridyn::ForwardDynamicsWorkspace> fd_ws;
  std::shared_ptr<hybridyn::InverseDynamicsResult> id_out;
  std::vector<const char*> actuated_names;  // the actuated coordinates' names, in effort order

  PyModel(hybridyn::Model m, std::string shipped_name, std::string file_path, std::string file_text)
      : model(std::move(m)), shipped(std::move(shipped_name)), file(std::move(file_path)), text(std::move(file_text)),
        id_ws(std::make_shared<hybridyn::InverseDynamicsWorkspace>(model)),
        fd_ws(std::make_shared<hybridyn::ForwardDynamicsWorkspace>(model)),
        id_out(std::make_shared<hybridyn::InverseDynamicsResult>()) {
    for (int i = 0; i < model.nu(); ++i)
      actuated_names.push_back(model.generated().coordinate_names[model.generated().actuated_coordinates[i]]);
  }
  PyModel with(hybridyn::Model m) const {
    PyModel r(std::move(m), shipped, file, text);
    r.closures = closures;
    r.closures_text = closures_text;
    return r;
  }

  int nq() const { return model.nq(); }
  int nc() const { return model.nc(); }
  int nu() const { return model.nu(); }
  const hybridyn::GeneratedModel& g() const { return model.generated(); }

  VectorArg q(const py::handle& o, const char* name = "q") const {
    return vector_arg(o, name, nq(), "nq", g().coordinate_names);
  }
};

hybridyn::ModelFileOptions file_options(std::optional<std::string> generator, std::optional<std::string> compiler,
                                        std::optional<std::string> cache_dir, bool verbose) {
  hybridyn::ModelFileOptions o;
  o.generator = generator ? *generator : default_generator();
  if (compiler) o.compiler = *compiler;
  if (cache_dir) o.cache_dir = *cache_dir;
  o.verbose = verbose;
  return o;
}

// o.closures: a bare URDF's closure file ("" otherwise), as --closures.
PyModel model_from_file(const std::string& path, hybridyn::ModelFileOptions o) {
  // An empty path goes through as it is: load_model_file refuses it by name
  // (fs::absolute of "" would throw a message about paths).
  const std::string abs = path.empty() ? path : fs::absolute(path).lexically_normal().string();
  if (!o.closures.empty()) o.closures = fs::absolute(o.closures).lexically_normal().string();
  const hybridyn::GeneratedModel* g = nullptr;
  std::string text, closures_text;
  {
    py::gil_scoped_release release;  // generation and compilation take seconds
    const hybridyn::LoadedModel loaded = hybridyn::load_model_file(abs, o);
    g = loaded.model;
    text = read_text(abs);
    if (!o.closures.empty()) closures_text = read_text(o.closures);
  }
  PyModel m(hybridyn::Model(*g), "", abs, std::move(text));
  m.closures = o.closures;
  m.closures_text = std::move(closures_text);
  return m;
}

PyModel model_from_name(const std::string& name_or_file, const hybridyn::ModelFileOptions& o) {
  if (const hybridyn::GeneratedModel* g = hybridyn::models::find_shipped(name_or_file))
    return PyModel(hybridyn::Model(*g), name_or_file, "", "");
  // Not shipped: the command line's rule decides whether it is a file (and the message if neither).
  const hybridyn::models::ResolvedModel r = [&] {
    py::gil_scoped_release release;
    return hybridyn::models::resolve(name_or_file, o);
  }();
  const std::string abs = fs::absolute(r.file).lexically_normal().string();
  return PyModel(hybridyn::Model(*r.model), "", abs, read_text(abs));
}

std::vector<std::pair<std::string, double>> changed_parameters(const hybridyn::Model& m) {
  std::vector<std::pair<std::string, double>> out;
  const auto& g = m.generated();
  for (int i = 0; i < g.np; ++i)
    if (m.parameters()[i] != g.parameter_defaults[i] ||
        std::signbit(m.parameters()[i]) != std::signbit(g.parameter_defaults[i]))
      out.emplace_back(g.parameter_names[i], m.parameters()[i]);
  return out;
}

// A pickle: (version, shipped name, file, file text, changed parameters,
// closure file, closure file text); version 1 had the first five.
py::tuple model_getstate(const PyModel& m) {
  py::list params;
  for (const auto& [name, value] : changed_parameters(m.model)) params.append(py::make_tuple(name, value));
  return py::make_tuple(2, m.shipped, m.file, py::bytes(m.text), params, m.closures, py::bytes(m.closures_text));
}

PyModel model_setstate(const py::tuple& t) {
  const int version = t.size() ? t[0].cast<int>() : 0;
  if (!((version == 1 && t.size() == 5) || (version == 2 && t.size() == 7)))
    throw py::value_error("hybridyn.Model pickle: expected version 1 with 5 fields or 2 with 7, got another layout");
  const auto shipped = t[1].cast<std::string>();
  const auto file = t[2].cast<std::string>();
  const auto text = t[3].cast<std::string>();
  const auto params = t[4].cast<std::vector<std::pair<std::string, double>>>();
  const std::string closures = version == 2 ? t[5].cast<std::string>() : "";
  const std::string closures_text = version == 2 ? t[6].cast<std::string>() : "";
  hybridyn::ModelFileOptions o = file_options({}, {}, {}, false);
  std::optional<PyModel> m;
  if (!shipped.empty()) {
    m.emplace(model_from_name(shipped, o));
  } else {
    // The file as it was pickled: the same path where it still holds that
    // text (another process on this machine), else the text written anew
    // (another machine); either way the cache key is the text.
    std::error_code ec;
    const bool same_closures = closures.empty() || (fs::exists(closures, ec) && read_text(closures) == closures_text);
    if (fs::exists(file, ec) && read_text(file) == text && same_closures) {
      o.closures = closures;
      m.emplace(model_from_file(file, o));
    } else {
      char tmpl[] = "/tmp/hybridyn-pickle.XXXXXX";
      const char* dir = mkdtemp(tmpl);
      if (!dir) throw std::runtime_error("hybridyn.Model pickle: cannot make a temporary folder for " + file);
      const fs::path copy = fs::path(dir) / fs::path(file).filename();
      std::ofstream(copy, std::ios::binary) << text;
      if (!closures.empty()) {
        // Beside the URDF under its own name (or another, should the two names be the same).
        fs::path c = fs::path(dir) / fs::path(closures).filename();
        if (c == copy) c += ".closures.yaml";
        std::ofstream(c, std::ios::binary) << closures_text;
        o.closures = c.string();
      }
      try {
        PyModel loaded = model_from_file(copy.string(), o);
        PyModel kept(loaded.model, "", file, text);
        kept.closures = closures;
        kept.closures_text = closures_text;
        m.emplace(std::move(kept));
      } catch (...) {
        fs::remove_all(dir, ec);
        throw;
      }
      fs::remove_all(dir, ec);
    }
  }
  if (params.empty()) return std::move(*m);
  return m->with(m->model.with_parameters(params, "hybridyn.Model pickle"));
}

// ---- results ---------------------------------------------------------------------------------------

struct PyInverseDynamics {
  py::array_t<double> efforts, multipliers;
  py::object condition;  // float (one state) or array (a batch)
  py::object passive_modes = py::none();  // (nq, k) for one state; None for a batch
};
struct PyForwardDynamics {
  py::array_t<double> qdd, multipliers;
};
struct PyTrajectory {
  py::array_t<double> t, q, qd, kinetic, potential, input_work, dissipated_work, spring_energy, force_work,
      damping_work, position_drift, velocity_drift;
  long long accepted_steps = 0, rejected_steps = 0;
};
struct PyToolIK {
  py::array_t<double> q;
  double error = 0;
  int iterations = 0, undetermined = 0;
};

hybridyn::InverseDynamicsOptions id_options(bool friction, bool forces, double time, double max_condition) {
  hybridyn::InverseDynamicsOptions o;
  o.friction = friction;
  o.forces = forces;
  o.time = finite_scalar(time, "time");
  if (!(max_condition > 0)) throw py::value_error("max_condition: expected a number > 0, got " + number(max_condition));
  o.max_condition = max_condition;
  return o;
}

hybridyn::Stabilization stabilization_of(const std::string& s) {
  if (s == "projection") return hybridyn::Stabilization::Projection;
  if (s == "baumgarte") return hybridyn::Stabilization::Baumgarte;
  if (s == "none") return hybridyn::Stabilization::None;
  throw py::value_error("stabilization: expected 'projection', 'baumgarte' or 'none', got '" + s + "'");
}

// A state that is no motion of the mechanism gives efforts or accelerations
// that mean nothing: refused (ValueError) unless the caller asks for them.
void refuse_inconsistent(const std::string& who, const hybridyn::MotionInconsistency& c) {
  if (c.what != hybridyn::MotionInconsistency::What::None)
    throw py::value_error(who + ": " + c.message +
                          "; no motion of the mechanism has this state (allow_inconsistent=True computes it anyway)");
}

// Row i of (Q, QD, QDD) (N x nq, row-major; QDD null: of (Q, QD)) against
// the motions of the mechanism (motion_inconsistency).
hybridyn::MotionInconsistency row_inconsistency(const hybridyn::Model& m, const double* q, const double* qd,
                                                const double* qdd, py::ssize_t i) {
  using Row = Eigen::Map<const Eigen::VectorXd>;
  const int nq = m.nq();
  const Row qi(q + i * nq, nq), qdi(qd + i * nq, nq);
  return qdd ? hybridyn::motion_inconsistency(m, qi, qdi, Row(qdd + i * nq, nq))
             : hybridyn::motion_inconsistency(m, qi, qdi);
}

// The lowest row i < N of (Q, QD, QDD) (N x nq, row-major; QDD null: of
// (Q, QD)) that is no motion of the mechanism (motion_inconsistency), or N:
// every row checked, in
// contiguous blocks over the pool's threads (on this thread without one).
py::ssize_t first_inconsistent_row(const hybridyn::Model& m, const double* q, const double* qd, const double* qdd,
                                   py::ssize_t N, hybridyn::WorkerPool* pool) {
  if (N == 0 || m.nc() == 0) return N;
  std::atomic<py::ssize_t> lowest{N};
  const int blocks = static_cast<int>(std::min<py::ssize_t>(N, pool ? 8 * pool->size() : 1));
  auto block = [&](int, int b) {
    const py::ssize_t from = N * b / blocks, to = N * (b + 1) / blocks;
    for (py::ssize_t i = from; i < to && i < lowest.load(std::memory_order_relaxed); ++i) {
      if (row_inconsistency(m, q, qd, qdd, i).what == hybridyn::MotionInconsistency::What::None) continue;
      py::ssize_t seen = lowest.load();
      while (i < seen && !lowest.compare_exchange_weak(seen, i)) {
      }
      return;  // later rows of this block are higher
    }
  };
  if (pool)
    pool->run(blocks, block);
  else
    block(0, 0);
  return lowest.load();
}

// The same exception with "row i: " in front (the batch says where it failed).
[[noreturn]] void rethrow_at_row(py::ssize_t i) {
  const std::string at = "row " + std::to_string(i) + ": ";
  try {
    throw;
  } catch (const hybridyn::SingularConfigurationError& e) {
    throw hybridyn::SingularConfigurationError(at + e.what(), e.condition());
  } catch (const hybridyn::InconsistentMotionError& e) {
    throw hybridyn::InconsistentMotionError(at + e.what(), e.residual());
  } catch (const hybridyn::KinematicsError& e) {
    throw hybridyn::KinematicsError(at + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(at + e.what());
  } catch (const std::domain_error& e) {
    throw std::domain_error(at + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(at + e.what());
  }
}

// The worker pools of the last kKeptPools thread counts used, each started on
// first use and kept while it is among them (its threads only wait between
// calls): a sweep over thread counts does not keep a pool for every count. A
// pool runs one batch at a time, so a call holds its lock; a call that is
// using a pool when it leaves the list keeps it (shared ownership) until it
// returns, and the pool's threads are joined then.
struct SharedPool {
  std::mutex busy;
  hybridyn::WorkerPool pool;
  explicit SharedPool(int threads) : pool(threads) {}
};
constexpr std::size_t kKeptPools = 4;
struct SharedPools {
  std::mutex mutex;
  std::vector<std::pair<int, std::shared_ptr<SharedPool>>> list;  // most recently used first
};
// Never destroyed (no join at interpreter exit). A child of fork() starts
// with a new, empty list: the pools it inherits have no threads there (only
// the forking thread is copied), so using or joining one would wait forever,
// and the list's mutex may have been held by another thread; they are left
// alone (leaked).
SharedPools* shared_pools_now = nullptr;
void fresh_shared_pools_in_child() { shared_pools_now = new SharedPools; }
SharedPools& shared_pools() {
  static const bool started = [] {
    shared_pools_now = new SharedPools;
    pthread_atfork(nullptr, nullptr, fresh_shared_pools_in_child);
    return true;
  }();
  (void)started;
  return *shared_pools_now;
}
std::shared_ptr<SharedPool> shared_pool(int threads) {
  SharedPools& pools = shared_pools();
  std::shared_ptr<SharedPool> evicted;  // joined after the lock is released
  std::lock_guard<std::mutex> lock(pools.mutex);
  auto& list = pools.list;
  auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == threads; });
  std::pair<int, std::shared_ptr<SharedPool>> entry =
      it != list.end() ? std::move(*it) : std::make_pair(threads, std::make_shared<SharedPool>(threads));
  if (it != list.end()) list.erase(it);
  list.insert(list.begin(), entry);
  if (list.size() > kKeptPools) {
    evicted = std::move(list.back().second);
    list.pop_back();
  }
  return entry.second;
}

// A batch of N rows: the thread count checked, then without the GIL (other
// Python threads may run; the inputs are read in place, so one that writes
// them meanwhile races, as with any numpy call that releases it) on the
// shared pool of that count: the rows' consistency unless allowed (the lowest
// row that is no motion named in who's words; qdd null: positions and rates
// only), then body(pool), a BatchSampleError raised as the lowest failing
// row's own exception with "row i: " in front.
template <class Body>
void run_batch(const hybridyn::Model& m, const char* who, int threads, bool allow_inconsistent, const double* q,
               const double* qd, const double* qdd, py::ssize_t N, Body&& body) {
  // A count in the millions would take the machine's last thread ids.
  if (threads < 0 || threads > hybridyn::kMaxWorkerThreads)
    throw py::value_error("threads: expected 0 (all cores) or 1 to " + std::to_string(hybridyn::kMaxWorkerThreads) +
                          " worker threads, got " + std::to_string(threads));
  py::gil_scoped_release release;
  const std::shared_ptr<SharedPool> shared = threads == 1 ? nullptr : shared_pool(threads);
  std::unique_lock<std::mutex> lock;
  if (shared) lock = std::unique_lock<std::mutex>(shared->busy);
  hybridyn::WorkerPool* pool = shared ? &shared->pool : nullptr;
  if (!allow_inconsistent) {
    const py::ssize_t bad = first_inconsistent_row(m, q, qd, qdd, N, pool);
    if (bad < N) refuse_inconsistent("row " + std::to_string(bad) + ": " + who, row_inconsistency(m, q, qd, qdd, bad));
  }
  try {
    body(pool);
  } catch (const hybridyn::BatchSampleError& e) {
    try {
      std::rethrow_exception(e.cause());
    } catch (...) {
      rethrow_at_row(e.sample());
    }
  }
}

const char* const kStateDoc =
    "q: coordinates (nq,) in the model's units (m, rad); qd: their rates (nq,) (m/s, rad/s)";

}  // namespace

PYBIND11_MODULE(hybridyn, mod) {
  mod.doc() =
      "hybridyn: kinematics and dynamics of closed-loop and hybrid robots from generated C++.\n\n"
      "Model(name) is a shipped model (hybridyn.shipped_models()); Model.from_file(path) any model file,\n"
      "generated, compiled and cached on first use. Arrays are NumPy float64 (1-D vectors, 2-D matrices),\n"
      "SI units: coordinates q in m and rad (Model.coordinate_units), efforts in N and N m.\n"
      "Errors: ValueError for wrong shapes and non-finite input, SingularConfigurationError and\n"
      "KinematicsError (subclasses of RuntimeError) with the C++ runtime's message.";
  mod.attr("__version__") = HYBRIDYN_PY_VERSION;
  // The batches' lane width (hybridyn::kLanes): rows go lane-wise this many at a time.
  mod.attr("LANES") = hybridyn::kLanes;

  static py::exception<hybridyn::SingularConfigurationError> singular_exc(mod, "SingularConfigurationError",
                                                                          PyExc_RuntimeError);
  singular_exc.doc() =
      "A matrix to be solved is too ill-conditioned for meaningful results (a singular configuration).\n"
      "args[0] is the C++ message; .condition the kappa_1 condition number (estimated; exact for an inverse dynamics J_p of at most 6 x 6; inf when exactly singular).";
  static py::exception<hybridyn::KinematicsError> kinematics_exc(mod, "KinematicsError", PyExc_RuntimeError);
  kinematics_exc.doc() = "A kinematic failure: no convergence, an unreachable pose. args[0] is the C++ message.";
  static py::exception<hybridyn::SimulationError> simulation_exc(mod, "SimulationError", PyExc_RuntimeError);
  simulation_exc.doc() = "The integration cannot go on (step size underflow, the state cannot be projected back).";
  static py::exception<hybridyn::InconsistentMotionError> inconsistent_exc(mod, "InconsistentMotionError",
                                                                           PyExc_ValueError);
  inconsistent_exc.doc() =
      "The motion needs forces neither the actuators nor the constraints can supply (fewer motors than\n"
      "mobility). A ValueError; .residual is the largest unmatched generalized force.";
  // Most derived first: KinematicsError and SingularConfigurationError are runtime_errors.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hybridyn::SingularConfigurationError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(singular_exc.ptr())(e.what());
      exc.attr("condition") = e.condition();
      PyErr_SetObject(singular_exc.ptr(), exc.ptr());
    } catch (const hybridyn::InconsistentMotionError& e) {
      py::object exc = py::reinterpret_borrow<py::object>(inconsistent_exc.ptr())(e.what());
      exc.attr("residual") = e.residual();
      PyErr_SetObject(inconsistent_exc.ptr(), exc.ptr());
    } catch (const hybridyn::KinematicsError& e) {
      PyErr_SetString(kinematics_exc.ptr(), e.what());
    } catch (const hybridyn::SimulationError& e) {
      PyErr_SetString(simulation_exc.ptr(), e.what());
    }
  });

  mod.def(
      "shipped_models", [] {
        std::vector<std::string> out;
        for (const auto& s : hybridyn::models::shipped()) out.push_back(s.name);
        return out;
      },
      "The names of the models shipped with hybridyn (list of str), each a valid Model(name).");

  py::class_<PyInverseDynamics>(mod, "InverseDynamicsResult",
                                "Efforts and constraint multipliers of inverse dynamics.")
      .def_readonly("efforts", &PyInverseDynamics::efforts,
                    "Actuator efforts (nu,) in effort order (Model.effort_names), N or N m; (N, nu) for a batch.")
      .def_readonly("multipliers", &PyInverseDynamics::multipliers,
                    "Constraint multipliers lambda (nc,) in constraint order (Model.constraint_names), in the "
                    "constraints' force units (N for length constraints); (N, nc) for a batch.")
      .def_readonly("condition", &PyInverseDynamics::condition,
                    "Square systems (nc + nu = nq): kappa_1 of J_p, the larger of its values equilibrated and in the model's units\n"
                    "(exact for nc <= 6, else estimated), NaN when not\n"
                    "checked; otherwise sigma_max / sigma_rank of [J^T B]. float; (N,) array for a batch.")
      .def_readonly("passive_modes", &PyInverseDynamics::passive_modes,
                    "The passive modes at q (nq, k): the motions with every motor still, one column each, in\n"
                    "reduced echelon form (each has a coordinate of its own with entry 1); k = 0 when the motors\n"
                    "drive every motion. With k > 0 the efforts are determined because the motion is consistent\n"
                    "with these modes' own dynamics (else InconsistentMotionError). None for a batch.")
      .def("__repr__", [](const PyInverseDynamics& r) {
        return "InverseDynamicsResult(efforts=" + std::string(py::repr(r.efforts)) +
               ", multipliers=" + std::string(py::repr(r.multipliers)) + ")";
      });
  py::class_<PyForwardDynamics>(mod, "ForwardDynamicsResult", "Accelerations and multipliers of forward dynamics.")
      .def_readonly("qdd", &PyForwardDynamics::qdd, "Accelerations (nq,), m/s^2 and rad/s^2; (N, nq) for a batch.")
      .def_readonly("multipliers", &PyForwardDynamics::multipliers,
                    "Constraint multipliers lambda (nc,), as in InverseDynamicsResult; (N, nc) for a batch.")
      .def("__repr__", [](const PyForwardDynamics& r) {
        return "ForwardDynamicsResult(qdd=" + std::string(py::repr(r.qdd)) +
               ", multipliers=" + std::string(py::repr(r.multipliers)) + ")";
      });
  py::class_<PyTrajectory>(mod, "Trajectory", "A simulated motion: one row per recorded sample (N samples).")
      .def_readonly("t", &PyTrajectory::t, "Times (N,), s (absolute: start_time + elapsed).")
      .def_readonly("q", &PyTrajectory::q, "Coordinates (N, nq).")
      .def_readonly("qd", &PyTrajectory::qd, "Rates (N, nq).")
      .def_readonly("kinetic", &PyTrajectory::kinetic, "Kinetic energy K (N,), J.")
      .def_readonly("potential", &PyTrajectory::potential, "Potential energy U of gravity (N,), J.")
      .def_readonly("input_work", &PyTrajectory::input_work, "Work of the efforts since the start (N,), J.")
      .def_readonly("dissipated_work", &PyTrajectory::dissipated_work, "Work dissipated by friction (N,), J.")
      .def_readonly("spring_energy", &PyTrajectory::spring_energy, "Energy in the force elements' springs (N,), J.")
      .def_readonly("force_work", &PyTrajectory::force_work, "Work of all force elements (N,), J.")
      .def_readonly("damping_work", &PyTrajectory::damping_work, "Work dissipated by the springs' dampers (N,), J.")
      .def_readonly("position_drift", &PyTrajectory::position_drift, "max |Gamma_i| per sample (N,), m.")
      .def_readonly("velocity_drift", &PyTrajectory::velocity_drift, "max |(J qd)_i| per sample (N,), m/s.")
      .def_readonly("accepted_steps", &PyTrajectory::accepted_steps, "Integrator steps accepted.")
      .def_readonly("rejected_steps", &PyTrajectory::rejected_steps, "Integrator steps rejected.");
  py::class_<hybridyn::BlockConditioning>(mod, "BlockConditioning",
                                          "Singular values of a block of the constraint Jacobian.")
      .def_readonly("sigma_min", &hybridyn::BlockConditioning::sigma_min, "Smallest singular value.")
      .def_readonly("sigma_max", &hybridyn::BlockConditioning::sigma_max, "Largest singular value.")
      .def_readonly("condition", &hybridyn::BlockConditioning::condition, "sigma_max / sigma_min (inf when singular).")
      .def_property_readonly("ratio", &hybridyn::BlockConditioning::ratio, "sigma_min / sigma_max (0 when singular).")
      .def("__repr__", &block_repr);
  py::class_<hybridyn::OutputConditioning>(mod, "OutputConditioning",
                                           "The output's inverse test: S = [J; J_tool] (loops stacked with the tool\n"
                                           "frame's twist; length coordinates in units of length_scale).")
      .def_readonly("available", &hybridyn::OutputConditioning::available,
                    "False for a model without a tool frame (or where it was not asked for).")
      .def_readonly("nullity", &hybridyn::OutputConditioning::nullity,
                    "S's null directions at generic poses assumed (0: the tool fixes every rate; a redundant robot's\n"
                    "self-motions otherwise).")
      .def_readonly("motor_rank", &hybridyn::OutputConditioning::motor_rank,
                    "The rank with which the generic null directions move the motors (less than nullity where one\n"
                    "moves no motor: a passive joint beyond the tool).")
      .def_readonly("sigma_1", &hybridyn::OutputConditioning::sigma_1, "S's largest singular value.")
      .def_readonly("sigma", &hybridyn::OutputConditioning::sigma,
                    "S's (nullity + 1)-th smallest singular value: 0 at an inverse (type I) singularity.")
      .def_readonly("motor_share", &hybridyn::OutputConditioning::motor_share,
                    "How much the enlarged null space's new direction moves the motors: the (motor_rank + 1)-th\n"
                    "singular value of its motors' rows (0 to 1; near 0: a passive motion the tool does not see,\n"
                    "J_p's rank loss).")
      .def_property_readonly("ratio", &hybridyn::OutputConditioning::ratio, "sigma / sigma_1.")
      .def("__repr__", [](const hybridyn::OutputConditioning& o) {
        if (!o.available) return std::string("OutputConditioning(available=False)");
        return "OutputConditioning(nullity=" + std::to_string(o.nullity) + ", sigma=" + number(o.sigma) +
               ", sigma_1=" + number(o.sigma_1) + ", motor_share=" + number(o.motor_share) + ")";
      });
  py::class_<hybridyn::SingularityMeasures>(mod, "SingularityMeasures",
                                            "Closeness to the forward (type II) and inverse (type I) singularities.")
      .def_readonly("forward", &hybridyn::SingularityMeasures::forward,
                    "BlockConditioning (sigma_min, sigma_max) of J_p, the block of the passive loop coordinates:\n"
                    "rank loss = forward (type II) singularity.")
      .def_readonly("inverse", &hybridyn::SingularityMeasures::inverse,
                    "BlockConditioning (sigma_min, sigma_max) of J_a, the block of the actuated loop coordinates:\n"
                    "rank loss = inverse (type I) singularity where the passive coordinates are the output's; with passive\n"
                    "joints between motor and output kept as coordinates (a 3-RRR's elbows, a five-bar's), it misses a\n"
                    "stretched leg and flags poses that are not singular (singularity_analysis.hpp); with a tool frame\n"
                    "the output's test (.output) sees them.")
      .def_readonly("forward_determinant", &hybridyn::SingularityMeasures::forward_determinant,
                    "det J_p when square (NaN otherwise); changes sign through a forward singularity.")
      .def_readonly("inverse_determinant", &hybridyn::SingularityMeasures::inverse_determinant,
                    "det J_a when square (NaN otherwise).")
      .def_readonly("output", &hybridyn::SingularityMeasures::output,
                    "OutputConditioning of S = [J; J_tool] (available with a tool frame and output_nullity >= 0).")
      .def("__repr__", [](const hybridyn::SingularityMeasures& s) {
        return "SingularityMeasures(forward=" + block_repr(s.forward) + ", inverse=" + block_repr(s.inverse) +
               ", forward_determinant=" + number(s.forward_determinant) +
               ", inverse_determinant=" + number(s.inverse_determinant) +
               (s.output.available ? ", output_ratio=" + number(s.output.ratio()) : std::string()) + ")";
      });
  py::class_<PyToolIK>(mod, "ToolInverseKinematicsResult", "Inverse kinematics of the tool frame.")
      .def_readonly("q", &PyToolIK::q, "Every coordinate (nq,), angles wrapped into (-pi, pi].")
      .def_readonly("error", &PyToolIK::error, "Largest remaining error (m, rad).")
      .def_readonly("iterations", &PyToolIK::iterations, "Levenberg-Marquardt iterations.")
      .def_readonly("undetermined", &PyToolIK::undetermined,
                    "Directions of q that move neither tool nor loops (0: a determined pose; otherwise the solution "
                    "is the one reached from the seed).");
  py::class_<hybridyn::PathSingularity>(mod, "PathSingularity", "A singular point located along a path q(t).")
      .def_readonly("t", &hybridyn::PathSingularity::t, "The path parameter there.")
      .def_readonly("t_low", &hybridyn::PathSingularity::t_low,
                    "The bracket [t_low, t_high] that holds the sign change: narrower than t_tolerance, unless\n"
                    "the path had no pose at a midpoint of the bisection (t is then t_low).")
      .def_readonly("t_high", &hybridyn::PathSingularity::t_high, "See t_low.")
      .def_property_readonly("q", [](const hybridyn::PathSingularity& p) { return vector_out(p.q); },
                             "The pose there (nq,).")
      .def_readonly("kind", &hybridyn::PathSingularity::kind, "'forward (type II)' or 'inverse (type I)'.")
      .def_readonly("measures", &hybridyn::PathSingularity::measures, "SingularityMeasures there.")
      .def_readonly("jump", &hybridyn::PathSingularity::jump,
                    "0, or the largest coordinate change across the bracket where the path hops between two\n"
                    "branches that meet at the singular pose (m or rad).")
      .def_readonly("gap", &hybridyn::PathSingularity::gap,
                    "True: only bracketed, the bisection ended where the path has no pose inside the bracket.")
      .def_readonly("clearance", &hybridyn::PathSingularity::clearance,
                    "With a gap: the smaller sigma_min/sigma_max of the block at the bracket's ends (>= 1e-2: as\n"
                    "likely a jump of the pose across the gap); 0 otherwise.")
      .def_readonly("end", &hybridyn::PathSingularity::end,
                    "The path's last pose (none past t_high: it leaves the workspace at its edge, or the assembly\n"
                    "cannot follow it through a branch point), with J_p within 1e-3 of singular and ten times nearer\n"
                    "than at the walk's step before; forward, t = t_low.");
  using hybridyn::PathDiscontinuity;
  py::class_<PathDiscontinuity>(mod, "PathDiscontinuity",
                                "A sign change of det J_p or det J_a across which the path jumps (another assembly\n"
                                "mode), far from singular on both sides (sigma_min/sigma_max >= 1e-2): no singular point.")
      .def_readonly("t_low", &PathDiscontinuity::t_low, "The bracket [t_low, t_high] of the jump.")
      .def_readonly("t_high", &PathDiscontinuity::t_high, "See t_low.")
      .def_readonly("step_low", &PathDiscontinuity::step_low, "The walk's samples [step_low, step_high] it lay between.")
      .def_readonly("step_high", &PathDiscontinuity::step_high, "See step_low.")
      .def_property_readonly("q_low", [](const PathDiscontinuity& d) { return vector_out(d.q_low); },
                             "The pose at t_low (nq,).")
      .def_property_readonly("q_high", [](const PathDiscontinuity& d) { return vector_out(d.q_high); },
                             "The pose at t_high (nq,).")
      .def_readonly("kind", &PathDiscontinuity::kind, "Whose determinant changed sign, as PathSingularity.kind.")
      .def_readonly("coordinate", &PathDiscontinuity::coordinate,
                    "The index of the coordinate that changed most (angles modulo 2 pi).")
      .def_readonly("jump", &PathDiscontinuity::jump, "By how much it changed (m or rad).")
      .def("__repr__", [](const PathDiscontinuity& d) {
        return "PathDiscontinuity(t_low=" + number(d.t_low) + ", t_high=" + number(d.t_high) + ", kind=" +
               std::string(py::repr(py::str(d.kind))) + ", coordinate=" + std::to_string(d.coordinate) +
               ", jump=" + number(d.jump) + ")";
      });
  using hybridyn::PathSingularities;
  py::class_<PathSingularities>(mod, "PathSingularities",
                                "What locate_path_singularities found along a path: a sequence of PathSingularity\n"
                                "(len, iteration, indexing and slicing; .points is the list), how far the walk went\n"
                                "and how near it came.")
      .def_readonly("points", &PathSingularities::points, "The singular points, a list of PathSingularity.")
      .def_readonly("discontinuities", &PathSingularities::discontinuities,
                    "The sign changes across a jump of the path, a list of PathDiscontinuity (not singular points).")
      .def_readonly("reached", &PathSingularities::reached,
                    "The last t the walk evaluated: t1 when it went the whole way (NaN: no pose at t0).")
      .def_readonly("stopped", &PathSingularities::stopped,
                    "'' or why the walk stopped before t1: the message of the path's KinematicsError.")
      .def_readonly("smallest_forward_ratio", &PathSingularities::smallest_forward_ratio,
                    "The smallest sigma_min/sigma_max of J_p at the poses visited (NaN, once met, is kept).")
      .def_readonly("smallest_forward_t", &PathSingularities::smallest_forward_t, "Its t (NaN: no pose visited).")
      .def_readonly("smallest_inverse_ratio", &PathSingularities::smallest_inverse_ratio,
                    "The smallest sigma_min/sigma_max of J_a at the poses visited.")
      .def_readonly("smallest_inverse_t", &PathSingularities::smallest_inverse_t, "Its t.")
      .def_readonly("inverse_from_output", &PathSingularities::inverse_from_output,
                    "True: the inverse points are the output's (the tool frame still while a motor moves: S =\n"
                    "[J; J_tool] gains a null direction); False: det J_a's sign changes.")
      .def_readonly("output_nullity", &PathSingularities::output_nullity,
                    "S's null directions at generic poses, counted at the path's start (-1: no tool frame).")
      .def_readonly("output_motor_rank", &PathSingularities::output_motor_rank,
                    "The rank with which those directions move the motors (-1: no tool frame).")
      .def_property_readonly(
          "output_singular_stretches",
          [](const PathSingularities& r) {
            py::list l;
            for (const auto& st : r.output_singular_stretches) l.append(py::make_tuple(st.t_from, st.t_to, st.samples));
            return l;
          },
          "Where S is singular at two or more of the walk's steps in a row: a list of (t_from, t_to, steps).")
      .def_readonly("smallest_output_ratio", &PathSingularities::smallest_output_ratio,
                    "The smallest OutputConditioning.ratio at the poses visited (inf without a tool).")
      .def_readonly("smallest_output_t", &PathSingularities::smallest_output_t, "Its t.")
      .def("__len__", [](const PathSingularities& r) { return r.points.size(); })
      .def("__getitem__",
           [](const PathSingularities& r, py::ssize_t i) {
             const auto n = static_cast<py::ssize_t>(r.points.size());
             if (i < 0) i += n;
             if (i < 0 || i >= n) throw py::index_error("PathSingularities: index out of range");
             return r.points[static_cast<size_t>(i)];
           })
      .def("__getitem__",
           [](const PathSingularities& r, const py::slice& slice) {
             return py::object(py::cast(r.points)[slice]);  // a list, as the points' list would give
           })
      .def("__repr__",
           [](const PathSingularities& r) {
             return "PathSingularities(" + std::to_string(r.points.size()) + " points, " +
                    (r.discontinuities.empty() ? std::string()
                                               : std::to_string(r.discontinuities.size()) + " discontinuities, ") +
                    "reached=" + number(r.reached) +
                    (r.stopped.empty() ? std::string() : ", stopped=" + std::string(py::repr(py::str(r.stopped)))) +
                    ")";
           })
      .def(
          "__iter__", [](const PathSingularities& r) { return py::make_iterator(r.points.begin(), r.points.end()); },
          py::keep_alive<0, 1>());

  py::class_<PyModel> model(mod, "Model",
                            "An immutable robot model: the generated functions of one model file with parameter\n"
                            "values. Copy-on-change (with_parameter); two calls with the same inputs give the same\n"
                            "results. Picklable (by shipped name or model file text, and the changed parameters).");
  model
      .def(py::init([](const std::string& name) { return model_from_name(name, file_options({}, {}, {}, false)); }),
           "name"_a,
           "Model(name): a shipped model (hybridyn.shipped_models()), or, as on the command line's --model,\n"
           "the path of a model file (then as Model.from_file). ValueError for an unknown name, listing the\n"
           "shipped ones.")
      .def_static(
          "from_file",
          [](const std::string& path, std::optional<std::string> closures, std::optional<std::string> generator,
             std::optional<std::string> compiler, std::optional<std::string> cache_dir, bool verbose) {
            hybridyn::ModelFileOptions o = file_options(generator, compiler, cache_dir, verbose);
            if (closures) o.closures = *closures;
            return model_from_file(path, o);
          },
          "path"_a, "closures"_a = py::none(), "generator"_a = py::none(), "compiler"_a = py::none(),
          "cache_dir"_a = py::none(), "verbose"_a = false,
          "Model.from_file(path): any model file (YAML), as the command line's --model FILE: generated by\n"
          "hybridyn-gen, compiled by the system's C++ compiler into a shared library, cached under\n"
          "$XDG_CACHE_HOME/hybridyn (else ~/.cache/hybridyn) by the file's content, and loaded; the next\n"
          "call with the same content loads the cached library (milliseconds instead of seconds).\n"
          "A URDF (path ending in .urdf) needs its closure file: closures='CLOSURES.yaml' (closed_loop, type,\n"
          "name_mot; as the command line's --closures; an open tree: an empty file); a model file with a\n"
          "urdf: section names its own, and closures is then refused.\n"
          "generator: hybridyn-gen to run (default $HYBRIDYN_GEN, else the one of this build or install,\n"
          "else PATH); compiler: default $CXX, else c++; cache_dir: default as above; verbose: say on stderr\n"
          "what happens. RuntimeError naming what is missing (hybridyn-gen, a compiler) or what failed\n"
          "(the generator's message for a malformed file, the compiler's output).")
      .def(py::pickle(&model_getstate, &model_setstate))
      .def_property_readonly("name", [](const PyModel& m) { return m.model.name(); }, "The model's name (str).")
      .def_property_readonly("file", [](const PyModel& m) { return m.file.empty() ? py::object(py::none()) : py::object(py::str(m.file)); },
                             "The model file (absolute path) for Model.from_file, None for a shipped model.")
      .def_property_readonly("nq", &PyModel::nq, "Number of generalized coordinates.")
      .def_property_readonly("nc", &PyModel::nc, "Number of constraint equations.")
      .def_property_readonly("nu", &PyModel::nu, "Number of actuated coordinates (efforts).")
      .def_property_readonly("np", [](const PyModel& m) { return m.model.np(); }, "Number of parameters.")
      .def_property_readonly("coordinate_names", [](const PyModel& m) { return names(m.g().coordinate_names, m.nq()); },
                             "Names of the coordinates q (list of nq str).")
      .def_property_readonly(
          "coordinate_limits",
          [](const PyModel& m) {
            py::dict d;
            for (int i = 0; i < m.nq(); ++i) {
              py::dict l;
              l["lower"] = m.g().coordinate_lower[i];
              l["upper"] = m.g().coordinate_upper[i];
              l["velocity"] = m.g().velocity_limits[i];
              l["effort"] = m.g().effort_limits[i];
              d[m.g().coordinate_names[i]] = l;
            }
            return d;
          },
          "Each coordinate's limits from the model file (a URDF joint's <limit>): {name: {'lower', 'upper',\n"
          "'velocity', 'effort'}} (m or rad, m/s or rad/s, N or N m), inf (-inf for lower) where none is given.")
      .def_property_readonly("coordinate_units", [](const PyModel& m) { return names(m.g().coordinate_units, m.nq()); },
                             "Units of the coordinates ('m', 'rad'; list of nq str).")
      .def_property_readonly("effort_names", [](const PyModel& m) { return names(m.g().effort_names, m.nu()); },
                             "Names of the efforts (list of nu str), in effort order.")
      .def_property_readonly("actuated_coordinates",
                             [](const PyModel& m) {
                               return std::vector<int>(m.g().actuated_coordinates, m.g().actuated_coordinates + m.nu());
                             },
                             "Index into q of each effort's coordinate (list of nu int).")
      .def_property_readonly("constraint_names", [](const PyModel& m) { return names(m.g().constraint_names, m.nc()); },
                             "Names of the constraint equations (list of nc str).")
      .def_property_readonly("parameter_names", [](const PyModel& m) { return names(m.g().parameter_names, m.model.np()); },
                             "Names of the parameters (list of np str).")
      .def_property_readonly("parameter_units", [](const PyModel& m) { return names(m.g().parameter_units, m.model.np()); },
                             "Units of the parameters (list of np str).")
      .def_property_readonly("point_names", [](const PyModel& m) { return names(m.g().point_names, m.g().npoints); },
                             "Names of the model's points (rows of points()).")
      .def_property_readonly("frame_names", [](const PyModel& m) { return names(m.g().frame_names, m.g().nframes); },
                             "Names of the model's frames (rows of frames()).")
      .def_property_readonly("jacobian_frames", [](const PyModel& m) { return names(m.g().jacobian_frames, m.g().njacobians); },
                             "Frames with generated Jacobians (blocks of frame_jacobians()).")
      .def_property_readonly("derived_names", [](const PyModel& m) { return names(m.g().derived_names, m.g().nderived); },
                             "Names of the derived (passive joint) angles.")
      .def_property_readonly("force_names",
                             [](const PyModel& m) { return names(m.g().force_names, m.model.has_forces() ? m.g().nforces : 0); },
                             "Names of the force elements (forces: in the model file; empty without).")
      .def_property_readonly("parameters",
                             [](const PyModel& m) {
                               py::dict d;
                               for (int i = 0; i < m.model.np(); ++i) d[m.g().parameter_names[i]] = m.model.parameters()[i];
                               return d;
                             },
                             "The parameter values in use, {name: value} in SI units (a new dict each time).")
      .def("parameter", [](const PyModel& m, const std::string& n) { return m.model.parameter(n); }, "name"_a,
           "The value of one parameter (SI). ValueError for an unknown name, listing the known ones.")
      .def_property_readonly("reference_pose", [](const PyModel& m) { return vector_out(m.model.reference_pose()); },
                             "An assembled pose (nq,) for the parameter values in use.")
      .def_property_readonly("length_scale", [](const PyModel& m) { return m.model.length_scale(); },
                             "The model's length scale L (m): the farthest named point or frame origin from the "
                             "world origin (or length coordinate from 0) at the reference pose; 1 where that is below 1e-9 m. "
                             "What compares lengths with angles (verify, the assembly's steps) divides by it.")
      .def_property_readonly("has_friction", [](const PyModel& m) { return m.model.has_friction(); },
                             "Whether any friction coefficient is non-zero.")
      .def_property_readonly("has_forces", [](const PyModel& m) { return m.model.has_forces(); },
                             "Whether the model file has force elements.")
      .def(
          "with_parameter",
          [](const PyModel& m, const std::string& n, double v) { return m.with(m.model.with_parameter(n, v)); },
          "name"_a, "value"_a,
          "A copy with one parameter changed (SI units); the original is unchanged. ValueError for an unknown\n"
          "name, a non-finite value, a value against the model file's rules (a mass < 0, a length <= 0, ...)\n"
          "or a geometry that does not assemble; the message names the parameter and the rule.")
      .def(
          "with_parameters",
          [](const PyModel& m, const std::map<std::string, double>& values) {
            return m.with(m.model.with_parameters({values.begin(), values.end()}));
          },
          "values"_a,
          "A copy with several parameters changed together ({name: value}, SI): rules and assembly are\n"
          "applied once to all new values. Errors as with_parameter.")
      .def("coordinate_index", [](const PyModel& m, const std::string& n) { return m.model.coordinate_index(n); },
           "name"_a, "Index of a coordinate in q. ValueError for an unknown name.")
      .def("parameter_index", [](const PyModel& m, const std::string& n) { return m.model.parameter_index(n); },
           "name"_a, "Index of a parameter. ValueError for an unknown name.")
      .def("__repr__", [](const PyModel& m) {
        return "hybridyn.Model(" + std::string(py::repr(py::str(m.shipped.empty() ? m.file : m.shipped))) + ", nq=" +
               std::to_string(m.nq()) + ", nc=" + std::to_string(m.nc()) + ", nu=" + std::to_string(m.nu()) +
               (changed_parameters(m.model).empty() ? "" : ", parameters changed") + ")";
      });

  // ---- dynamics
  model.def(
      "inverse_dynamics",
      [](PyModel& m, const py::object& q, const py::object& qd, const py::object& qdd, bool friction, bool forces,
         double time, double max_condition, bool allow_inconsistent) {
        const auto o = id_options(friction, forces, time, max_condition);
        const VectorArg Q = m.q(q), QD = m.q(qd, "qd"), QDD = m.q(qdd, "qdd");
        if (!allow_inconsistent)
          refuse_inconsistent("inverse_dynamics", hybridyn::motion_inconsistency(m.model, Q.v, QD.v, QDD.v));
        hybridyn::inverse_dynamics(m.model, Q.v, QD.v, QDD.v, *m.id_ws, *m.id_out, o);
        PyInverseDynamics r{vector_out(m.id_out->efforts), vector_out(m.id_out->multipliers),
                            py::float_(m.id_out->condition)};
        r.passive_modes = matrix_out(RowMatrix(m.id_out->passive_modes));
        return r;
      },
      "q"_a, "qd"_a, "qdd"_a, py::kw_only(), "friction"_a = true, "forces"_a = true, "time"_a = 0.0,
      "max_condition"_a = hybridyn::kMaxCondition, "allow_inconsistent"_a = false,
      "Inverse dynamics (Lagrange's equations with multipliers): the efforts u and multipliers lambda with\n"
      "M qdd + h + g - Q_friction - Q_forces = J^T lambda + B u.\n\n"
      "q (nq,): coordinates, m and rad; qd (nq,): rates, m/s and rad/s; qdd (nq,): accelerations, m/s^2 and\n"
      "rad/s^2: a consistent state (as the command line's --state: max |Gamma| <= 1e-9, the rates' and the\n"
      "accelerations' residuals within 1e-9 relative to |J| |qd| and |J| (|qdd| + |qd|^2)); another raises\n"
      "ValueError naming the residual, unless allow_inconsistent.\n"
      "friction / forces: include the model's viscous friction / force elements (at `time`, s).\n"
      "max_condition: refuse beyond this kappa_1 of J_p (default 1e10; square systems; exact for nc <= 6).\n"
      "Returns InverseDynamicsResult: efforts (nu,) N or N m, multipliers (nc,), condition (float).\n"
      "Raises ValueError (wrong shape, non-finite input), SingularConfigurationError (J_p too\n"
      "ill-conditioned), InconsistentMotionError (fewer motors than mobility and an impossible motion).");
  model.def(
      "inverse_dynamics_batch",
      [](const PyModel& m, const py::object& Q, const py::object& QD, const py::object& QDD, bool friction,
         bool forces, const py::object& time, double max_condition, int threads, bool allow_inconsistent) {
        const CArray q = rows_arg(Q, "Q", -1, m.nq(), "nq", m.g().coordinate_names, false);
        const py::ssize_t N = q.shape(0);
        const BatchTimes times = batch_times(time, N);
        const auto o = id_options(friction, forces, times.time, max_condition);
        const CArray qd = rows_arg(QD, "QD", N, m.nq(), "nq", m.g().coordinate_names, false);
        const CArray qdd = rows_arg(QDD, "QDD", N, m.nq(), "nq", m.g().coordinate_names, false);
        const char* const* names = m.g().coordinate_names;
        rows_finite({{&q, "Q", names}, {&qd, "QD", names}, {&qdd, "QDD", names}});
        py::array_t<double> U({N, static_cast<py::ssize_t>(m.nu())}), L({N, static_cast<py::ssize_t>(m.nc())});
        py::array_t<double> C(N);
        const double *pq = q.data(), *pqd = qd.data(), *pqdd = qdd.data();
        double *pu = U.mutable_data(), *pl = L.mutable_data(), *pc = C.mutable_data();
        const int nq = m.nq(), nu = m.nu(), nc = m.nc();
        run_batch(m.model, "inverse_dynamics", threads, allow_inconsistent, pq, pqd, pqdd, N, [&](hybridyn::WorkerPool* pool) {
          using In = Eigen::Map<const hybridyn::RowMatrix>;
          using Out = Eigen::Map<hybridyn::RowMatrix>;
          hybridyn::InverseDynamicsBatchWorkspace ws(m.model, pool);
          hybridyn::inverse_dynamics_batch(m.model, In(pq, N, nq), In(pqd, N, nq), In(pqdd, N, nq), ws, Out(pu, N, nu),
                                           Out(pl, N, nc), o, pool, pc, times.data());
        });
        return PyInverseDynamics{U, L, C};
      },
      "Q"_a, "QD"_a, "QDD"_a, py::kw_only(), "friction"_a = true, "forces"_a = true, "time"_a = 0.0,
      "max_condition"_a = hybridyn::kMaxCondition, "threads"_a = 1, "allow_inconsistent"_a = false,
      "Inverse dynamics at N states in one call, looping in C++ without the GIL.\n\n"
      "Q, QD, QDD: (N, nq) arrays, one state per row (units as inverse_dynamics), finite (a ValueError\n"
      "names the lowest row with a value that is not) and each a consistent state (checked before the\n"
      "dynamics, on the same threads, naming the lowest row that is not, even where a lower row would\n"
      "fail in the dynamics, say at a singular pose; allow_inconsistent=True skips the check).\n"
      "threads: 1 (this thread), 0 (all cores) or a number of worker threads (at most 4096), started\n"
      "on first use and reused (the pools of the last four counts are kept); every row is the same as\n"
      "inverse_dynamics's, whatever the count. time: the force elements' t (s), a number for every row\n"
      "or an (N,) array, one per row (a trajectory's times); each row is then inverse_dynamics at its t.\n"
      "Returns InverseDynamicsResult with efforts (N, nu), multipliers (N, nc), condition (N,) (NaN with\n"
      "max_condition=inf, as inverse_dynamics). Rows are computed hybridyn.LANES at a time where the model allows (2, or 4 in a build for AVX).\n"
      "An error raises, for the lowest failing row, the same exception type as inverse_dynamics, its\n"
      "message starting 'row i: ' (the other rows are computed).");
  model.def(
      "forward_dynamics",
      [](PyModel& m, const py::object& q, const py::object& qd, const py::object& u, double time,
         double max_condition, bool allow_inconsistent) {
        hybridyn::ForwardDynamicsOptions o;
        o.time = finite_scalar(time, "time");
        if (!(max_condition > 0)) throw py::value_error("max_condition: expected a number > 0, got " + number(max_condition));
        o.max_condition = max_condition;
        o.stabilization = hybridyn::Stabilization::None;
        const VectorArg Q = m.q(q), QD = m.q(qd, "qd");
        const VectorArg U = vector_arg(u, "efforts", m.nu(), "nu", m.g().effort_names);
        if (!allow_inconsistent) refuse_inconsistent("forward_dynamics", hybridyn::motion_inconsistency(m.model, Q.v, QD.v));
        py::array_t<double> qdd(m.nq()), lambda(m.nc());
        Eigen::Map<Eigen::VectorXd> a(qdd.mutable_data(), m.nq()), l(lambda.mutable_data(), m.nc());
        hybridyn::forward_dynamics(m.model, Q.v, QD.v, U.v, *m.fd_ws, a, l, o);
        return PyForwardDynamics{qdd, lambda};
      },
      "q"_a, "qd"_a, "efforts"_a, py::kw_only(), "time"_a = 0.0, "max_condition"_a = hybridyn::kMaxCondition,
      "allow_inconsistent"_a = false,
      "Forward dynamics: the accelerations qdd and multipliers lambda of the constrained system\n"
      "[M -J^T; J 0] [qdd; lambda] = [B u + Q_friction + Q_forces - h - g; -Jdot qd] (no stabilization term).\n\n"
      "q, qd (nq,): a consistent state (m, rad; m/s, rad/s; checked as in inverse_dynamics, unless\n"
      "allow_inconsistent); efforts (nu,): N or N m in effort order;\n"
      "time (s): what the force elements see. Returns ForwardDynamicsResult: qdd (nq,), multipliers (nc,).\n"
      "Raises ValueError (shapes, NaN), SingularConfigurationError (KKT matrix too ill-conditioned, or a\n"
      "constraint row of J that is rounding noise, naming the constraint: a type II singularity; any finite\n"
      "max_condition keeps that check, inf skips it).");
  model.def(
      "forward_dynamics_batch",
      [](const PyModel& m, const py::object& Q, const py::object& QD, const py::object& Ueff, const py::object& time,
         double max_condition, int threads, bool allow_inconsistent) {
        hybridyn::ForwardDynamicsOptions o;
        if (!(max_condition > 0)) throw py::value_error("max_condition: expected a number > 0, got " + number(max_condition));
        o.max_condition = max_condition;
        o.stabilization = hybridyn::Stabilization::None;
        const char* const* names = m.g().coordinate_names;
        const CArray q = rows_arg(Q, "Q", -1, m.nq(), "nq", names, false);
        const py::ssize_t N = q.shape(0);
        const CArray qd = rows_arg(QD, "QD", N, m.nq(), "nq", names, false);
        const CArray u = rows_arg(Ueff, "U", N, m.nu(), "nu", m.g().effort_names, false);
        const BatchTimes times = batch_times(time, N);
        o.time = times.time;
        rows_finite({{&q, "Q", names}, {&qd, "QD", names}, {&u, "U", m.g().effort_names}});
        py::array_t<double> A({N, static_cast<py::ssize_t>(m.nq())}), L({N, static_cast<py::ssize_t>(m.nc())});
        const double *pq = q.data(), *pqd = qd.data(), *pu = u.data();
        double *pa = A.mutable_data(), *pl = L.mutable_data();
        const int nq = m.nq(), nu = m.nu(), nc = m.nc();
        run_batch(m.model, "forward_dynamics", threads, allow_inconsistent, pq, pqd, nullptr, N, [&](hybridyn::WorkerPool* pool) {
          using In = Eigen::Map<const hybridyn::RowMatrix>;
          using Out = Eigen::Map<hybridyn::RowMatrix>;
          hybridyn::ForwardDynamicsBatchWorkspace ws(m.model, pool);
          hybridyn::forward_dynamics_batch(m.model, In(pq, N, nq), In(pqd, N, nq), In(pu, N, nu), ws, Out(pa, N, nq),
                                           Out(pl, N, nc), o, pool, times.data());
        });
        return PyForwardDynamics{A, L};
      },
      "Q"_a, "QD"_a, "U"_a, py::kw_only(), "time"_a = 0.0, "max_condition"_a = hybridyn::kMaxCondition,
      "threads"_a = 1, "allow_inconsistent"_a = false,
      "Forward dynamics at N states in one call, looping in C++ without the GIL.\n\n"
      "Q, QD: (N, nq) arrays, one state per row, and U: (N, nu) efforts (units as forward_dynamics),\n"
      "finite (a ValueError names the lowest row with a value that is not) and each a consistent state\n"
      "(checked first, on the same threads, naming the lowest row that is not; allow_inconsistent=True\n"
      "skips the check). threads and time (a number, or one per row) as in inverse_dynamics_batch; every row\n"
      "is the same as forward_dynamics's, whatever the count. Returns ForwardDynamicsResult with qdd (N, nq) and\n"
      "multipliers (N, nc). Rows are computed hybridyn.LANES at a time where they allow (2, or 4 in a build for AVX; see the README's Batches).\n"
      "An error raises, for the lowest failing row, the same exception type as forward_dynamics, its\n"
      "message starting 'row i: ' (the other rows are computed).");
  model.def(
      "simulate",
      [](PyModel& m, const py::object& q0, const py::object& qd0, double t_end, const py::object& efforts,
         double rtol, double atol, const std::string& stabilization, double output_step, double max_step,
         double start_time, double baumgarte_omega, bool allow_inconsistent, long long max_steps) {
        hybridyn::ForwardDynamicsOptions o;
        o.max_steps = max_steps;
        o.allow_inconsistent_start = allow_inconsistent;
        o.relative_tolerance = rtol;
        o.absolute_tolerance = atol;
        // rtol, atol: simulate() refuses what its error control cannot use (one rule for C++, the CLI and Python).
        finite_scalar(t_end, "t_end");
        if (t_end < 0) throw py::value_error("t_end: expected a duration >= 0 s, got " + number(t_end));
        if (!(output_step > 0) || !(max_step > 0) || !std::isfinite(output_step) || !std::isfinite(max_step))
          throw py::value_error("output_step, max_step: expected finite numbers > 0 s, got " + number(output_step) +
                                ", " + number(max_step));
        o.stabilization = stabilization_of(stabilization);
        o.output_step = output_step;
        o.max_step = max_step;
        o.start_time = finite_scalar(start_time, "start_time");
        o.baumgarte_omega = finite_scalar(baumgarte_omega, "baumgarte_omega");
        const VectorArg Q = m.q(q0, "q0"), QD = m.q(qd0, "qd0");
        const Eigen::VectorXd q = Q.v, qd = QD.v;
        hybridyn::SimulationResult r;
        const int nu = m.nu();
        if (efforts.is_none() || !PyCallable_Check(efforts.ptr())) {
          const Eigen::VectorXd u0 = efforts.is_none() ? Eigen::VectorXd::Zero(nu)
                                                       : Eigen::VectorXd(vector_arg(efforts, "efforts", nu, "nu",
                                                                                    m.g().effort_names).v);
          // Without the GIL, and no Python code runs: Ctrl-C is looked at every
          // 1000 right-hand sides (a few ms), so that a run that turned stiff
          // (efforts in the wrong units) can be stopped.
          struct Interrupted {};
          bool interrupted = false;
          {
            py::gil_scoped_release release;
            int calls = 0;
            try {
              r = hybridyn::simulate(m.model, q, qd, t_end, [&](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                                Eigen::VectorXd& u) {
                u = u0;
                if (++calls % 1000 == 0) {
                  py::gil_scoped_acquire gil;
                  if (PyErr_CheckSignals() != 0) throw Interrupted{};  // the error (KeyboardInterrupt) stays set
                }
              }, o);
            } catch (const Interrupted&) {
              interrupted = true;
            }
          }
          if (interrupted) throw py::error_already_set();
        } else {
          // A Python function of (t, q, qd): called with the GIL held, its result checked like any input.
          auto f = [&](double t, const Eigen::VectorXd& qq, const Eigen::VectorXd& qqd, Eigen::VectorXd& u) {
            py::object out = efforts(t, vector_out(qq), vector_out(qqd));
            // "efforts[0] (T1)" names the entry; the time comes after, not inside the name.
            // The same exception type, with where the values came from.
            auto returned = [&](const auto& e) {
              return std::decay_t<decltype(e)>(std::string(e.what()) + ", returned by efforts(t, q, qd) at t = " +
                                               number(t) + " s");
            };
            try {
              const VectorArg U = vector_arg(out, "efforts", nu, "nu", m.g().effort_names);
              u = U.v;
            } catch (const py::value_error& e) {
              throw returned(e);
            } catch (const py::type_error& e) {
              throw returned(e);
            }
          };
          r = hybridyn::simulate(m.model, q, qd, t_end, f, o);
        }
        const py::ssize_t N = static_cast<py::ssize_t>(r.samples.size()), nq = m.nq();
        PyTrajectory out;
        out.q = py::array_t<double>({N, nq});
        out.qd = py::array_t<double>({N, nq});
        py::array_t<double>* columns[] = {&out.t, &out.kinetic, &out.potential, &out.input_work, &out.dissipated_work,
                                          &out.spring_energy, &out.force_work, &out.damping_work, &out.position_drift,
                                          &out.velocity_drift};
        for (auto* c : columns) *c = py::array_t<double>(N);
        for (py::ssize_t i = 0; i < N; ++i) {
          const auto& s = r.samples[i];
          const double values[] = {s.t, s.kinetic, s.potential, s.input_work, s.dissipated_work, s.spring_energy,
                                   s.force_work, s.damping_work, s.position_drift, s.velocity_drift};
          for (int k = 0; k < 10; ++k) columns[k]->mutable_data()[i] = values[k];
          std::copy(s.q.data(), s.q.data() + nq, out.q.mutable_data() + i * nq);
          std::copy(s.qd.data(), s.qd.data() + nq, out.qd.mutable_data() + i * nq);
        }
        out.accepted_steps = r.accepted_steps;
        out.rejected_steps = r.rejected_steps;
        return out;
      },
      "q0"_a, "qd0"_a, "t_end"_a, "efforts"_a = py::none(), py::kw_only(), "rtol"_a = 1e-10, "atol"_a = 1e-10,
      "stabilization"_a = "projection", "output_step"_a = 0.01, "max_step"_a = 0.01, "start_time"_a = 0.0,
      "baumgarte_omega"_a = 20.0, "allow_inconsistent"_a = false, "max_steps"_a = hybridyn::ForwardDynamicsOptions{}.max_steps,
      "Integrates the forward dynamics from a consistent state (q0, qd0) (nq,) each, for t_end seconds\n"
      "(adaptive Cash-Karp 5(4), error control rtol/atol, constraint stabilization 'projection',\n"
      "'baumgarte' (omega baumgarte_omega 1/s) or 'none').\n\n"
      "efforts: None (zero), a constant (nu,) array (N, N m), or a function efforts(t, q, qd) -> (nu,)\n"
      "called by the integrator (t absolute, s). Samples every output_step s, steps at most max_step s.\n"
      "Returns Trajectory: t (N,), q (N, nq), qd (N, nq), energies and work (N,) in J, position_drift\n"
      "and velocity_drift (N,).\n"
      "A consistent start: q0 from forward_kinematics, qd0 from consistent_rates; another is refused\n"
      "(ValueError naming max |Gamma| or max |J qd| and its tolerance) unless allow_inconsistent (to go on\n"
      "from the last sample of a run that drifted, say).\n"
      "max_steps: the most integrator steps shorter than 1e-4 of max_step (states or efforts far beyond the\n"
      "model's scale); past it SimulationError names the time reached. More than 1e7 samples (t_end /\n"
      "output_step) or 1e11 steps of max_step: ValueError.\n"
      "Raises ValueError, SingularConfigurationError, SimulationError (with the time).");

  // ---- the terms of the equations of motion
  model.def("mass_matrix", [](const PyModel& m, const py::object& q) { return matrix_out(hybridyn::mass_matrix(m.model, m.q(q).v)); },
            "q"_a, "The mass matrix M(q) (nq, nq), symmetric positive definite; kg, kg m, kg m^2 by coordinate units.");
  model.def(
      "velocity_product",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return vector_out(hybridyn::velocity_product(m.model, m.q(q).v, m.q(qd, "qd").v));
      },
      "q"_a, "qd"_a, "h(q, qd) (nq,): the Coriolis and centrifugal generalized forces, N or N m.");
  model.def("gravity", [](const PyModel& m, const py::object& q) { return vector_out(hybridyn::gravity(m.model, m.q(q).v)); },
            "q"_a, "g(q) = dU/dq (nq,): the generalized gravity forces, N or N m.");
  model.def(
      "inverse_dynamics_residual",
      [](const PyModel& m, const py::object& q, const py::object& qd, const py::object& qdd) {
        return vector_out(hybridyn::inverse_dynamics_residual(m.model, m.q(q).v, m.q(qd, "qd").v, m.q(qdd, "qdd").v));
      },
      "q"_a, "qd"_a, "qdd"_a,
      "tau = M qdd + h + g (nq,): the generalized forces the motion needs, N or N m, before the constraint\n"
      "forces and efforts are separated (friction and force elements not included).");
  model.def("constraints", [](const PyModel& m, const py::object& q) { return vector_out(hybridyn::constraints(m.model, m.q(q).v)); },
            "q"_a, "Gamma(q) (nc,): zero on the assembled mechanism, in the constraints' units (m for lengths).");
  model.def(
      "constraint_jacobian",
      [](const PyModel& m, const py::object& q) { return matrix_out(hybridyn::constraint_jacobian(m.model, m.q(q).v)); },
      "q"_a, "J = dGamma/dq (nc, nq).");
  model.def(
      "constraint_bias",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return vector_out(hybridyn::constraint_bias(m.model, m.q(q).v, m.q(qd, "qd").v));
      },
      "q"_a, "qd"_a, "Jdot qd (nc,): d^2 Gamma/dt^2 = J qdd + Jdot qd.");
  model.def(
      "kinetic_energy",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return hybridyn::kinetic_energy(m.model, m.q(q).v, m.q(qd, "qd").v);
      },
      "q"_a, "qd"_a, "Kinetic energy K(q, qd), J.");
  model.def("potential_energy", [](const PyModel& m, const py::object& q) { return hybridyn::potential_energy(m.model, m.q(q).v); },
            "q"_a, "Potential energy of gravity U(q), J.");
  model.def(
      "friction_forces",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return vector_out(hybridyn::friction_forces(m.model, m.q(q).v, m.q(qd, "qd").v));
      },
      "q"_a, "qd"_a, "Viscous friction generalized forces Q_f (nq,), N or N m.");
  model.def(
      "applied_forces",
      [](const PyModel& m, const py::object& q, const py::object& qd, double t) {
        const Eigen::VectorXd Q = hybridyn::applied_forces(m.model, m.q(q).v, m.q(qd, "qd").v, finite_scalar(t, "t"));
        hybridyn::check_applied_forces(m.model, Q, "applied_forces");  // NaN at a spring of zero length: a ValueError
        return vector_out(Q);
      },
      "q"_a, "qd"_a, "t"_a = 0.0,
      "The force elements' generalized forces Q_e(q, qd, t) (nq,), N or N m (zero without); ValueError where they "
      "are not finite (a spring of zero length).");
  model.def(
      "spring_forces",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        const Eigen::VectorXd Q = hybridyn::spring_forces(m.model, m.q(q).v, m.q(qd, "qd").v);
        hybridyn::check_applied_forces(m.model, Q, "spring_forces");
        return vector_out(Q);
      },
      "q"_a, "qd"_a,
      "The springs' and their dampers' part of applied_forces (nq,), N or N m (zero without); ValueError where it is "
      "not finite (a spring of zero length).");
  model.def("spring_energy", [](const PyModel& m, const py::object& q) { return hybridyn::spring_energy(m.model, m.q(q).v); },
            "q"_a, "Potential energy of the force elements' springs, J.");
  model.def(
      "points", [](const PyModel& m, const py::object& q) { return matrix_out(hybridyn::points(m.model, m.q(q).v)); },
      "q"_a, "The model's named points in world coordinates (npoints, 3), m (rows: point_names).");
  model.def(
      "frames", [](const PyModel& m, const py::object& q) { return matrix_out(hybridyn::frames(m.model, m.q(q).v)); },
      "q"_a, "Frame poses (nframes, 12): rotation R_WF row-major (9) then origin (3, m) (rows: frame_names).");
  model.def(
      "frame_jacobians",
      [](const PyModel& m, const py::object& q) { return matrix_out(hybridyn::frame_jacobians(m.model, m.q(q).v)); },
      "q"_a,
      "World Jacobians of the Jacobian frames (6 njacobians, nq): for frame k rows 6k..6k+2 angular velocity\n"
      "(rad/s per rate), 6k+3..6k+5 velocity of its origin (m/s per rate).");
  model.def(
      "frame_biases",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return matrix_out(hybridyn::frame_biases(m.model, m.q(q).v, m.q(qd, "qd").v));
      },
      "q"_a, "qd"_a, "The Jacobian frames' acceleration biases Jdot qd (njacobians, 6): angular then linear.");
  model.def("derived", [](const PyModel& m, const py::object& q) { return vector_out(hybridyn::derived(m.model, m.q(q).v)); },
            "q"_a, "The derived (passive joint) angles (nderived,), rad.");

  // ---- kinematics of the general runtime
  model.def(
      "forward_kinematics",
      [](const PyModel& m, const py::object& actuated, const py::object& seed) {
        const VectorArg a = vector_arg(actuated, "actuated", m.nu(), "nu", m.actuated_names.data());
        if (seed.is_none()) {
          const hybridyn::FollowedAssembly f = hybridyn::assemble_from(m.model, a.v, m.model.reference_pose());
          if (!f.followed) {
            const std::string w = "forward_kinematics: not followed from the reference pose (" + f.why +
                                  "); the pose may be of another assembly mode than the reference pose's";
            if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
          }
          return vector_out(f.pose.q);
        }
        const VectorArg s = m.q(seed, "seed");
        return vector_out(hybridyn::assemble(m.model, a.v, s.v).q);
      },
      "actuated"_a, "seed"_a = py::none(),
      "Forward kinematics (assembly): every coordinate q (nq,) with the actuated coordinates set to\n"
      "`actuated` (nu,), in effort order, m and rad, and the constraints solved (|Gamma| <= 1e-13) by damped\n"
      "Newton from seed (nq,): the seed picks the assembly mode. Without a seed, the reference pose's\n"
      "mode: the actuated values are moved there from the reference pose's (an angle the short way round)\n"
      "in steps of at most 0.05 rad, or 0.05 length_scale of a length, each pose seeding the next; where that line meets a singularity, one solve from the\n"
      "reference pose, with a RuntimeWarning saying so.\n"
      "Raises KinematicsError when it does not converge or a Newton step meets a singular J_p,\n"
      "ValueError for shapes/NaN. A seed already on the constraints is returned as it is, also at a\n"
      "singular pose (singularity_measures tells).");
  model.def(
      "consistent_rates",
      [](const PyModel& m, const py::object& q, const py::object& qd) {
        return vector_out(hybridyn::consistent_rates(m.model, m.q(q).v, m.q(qd, "qd").v));
      },
      "q"_a, "qd"_a,
      "Rates (nq,) that keep the loops closed: the entries of qd that are not loop-passive as given, the\n"
      "loop-passive ones solving J qd = 0. Where J_p is singular (a forward, type II, singularity, or\n"
      "within 1e-10 of one) they are not determined: qd is returned as given if it already satisfies\n"
      "J qd = 0 (at rest, say), else KinematicsError. KinematicsError too where q is not assembled\n"
      "(max |Gamma| > 1e-9).");
  model.def(
      "consistent_accelerations",
      [](const PyModel& m, const py::object& q, const py::object& qd, const py::object& qdd) {
        return vector_out(hybridyn::consistent_accelerations(m.model, m.q(q).v, m.q(qd, "qd").v, m.q(qdd, "qdd").v));
      },
      "q"_a, "qd"_a, "qdd"_a, "Accelerations (nq,) likewise from J qdd + Jdot qd = 0, with the same rule where J_p\n"
      "is singular; KinematicsError where q is not assembled or qd is not consistent (consistent_rates).");
  model.def(
      "coordinate_roles",
      [](const PyModel& m) {
        const auto r = hybridyn::coordinate_roles(m.model);
        return py::dict("actuated"_a = r.actuated, "loop_passive"_a = r.loop_passive,
                        "loop_actuated"_a = r.loop_actuated, "free_passive"_a = r.free_passive);
      },
      "The coordinates by role, {role: [index into q]}: actuated (effort order), loop_passive (solved by\n"
      "assembly), loop_actuated, free_passive (outside the loops, not actuated).");
  model.def(
      "tool_pose",
      [](const PyModel& m, const py::object& q) {
        const auto p = hybridyn::tool_pose(m.model, m.q(q).v);
        return py::make_tuple(matrix_out(p.rotation), vector_out(p.position));
      },
      "q"_a, "The tool frame's pose at q: (R_WT (3, 3), p_WT (3,) in m). ValueError for a model without a tool.");
  model.def(
      "tool_inverse_kinematics",
      [](const PyModel& m, const py::object& position, const py::object& rotation, const py::object& seed,
         double tolerance, int max_iterations) {
        const VectorArg p = vector_arg(position, "position", 3, "x, y, z in m");
        std::optional<Eigen::Matrix3d> R;
        if (!rotation.is_none()) {
          const CArray r = rows_arg(rotation, "rotation", 3, 3, "3");
          R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
        }
        hybridyn::ToolInverseKinematicsOptions o;
        if (!(tolerance > 0)) throw py::value_error("tolerance: expected a number > 0, got " + number(tolerance));
        if (max_iterations < 1) throw py::value_error("max_iterations: expected >= 1, got " + std::to_string(max_iterations));
        o.tolerance = tolerance;
        o.max_iterations = max_iterations;
        const Eigen::VectorXd s = seed.is_none() ? m.model.reference_pose() : Eigen::VectorXd(m.q(seed, "seed").v);
        const auto r = hybridyn::tool_inverse_kinematics(m.model, R, p.v, s, o);
        return PyToolIK{vector_out(r.q), r.error, r.iterations, r.undetermined};
      },
      "position"_a, "rotation"_a = py::none(), "seed"_a = py::none(), py::kw_only(), "tolerance"_a = 1e-11,
      "max_iterations"_a = 100,
      "Inverse kinematics of the tool frame: every coordinate such that the loops close and the tool\n"
      "reaches position (3,), m, and rotation R_WT (3, 3) (None: position only), from seed (nq,; default\n"
      "the reference pose). Returns ToolInverseKinematicsResult (q, error, iterations, undetermined).\n"
      "Raises KinematicsError when out of reach, ValueError for a model without a tool, bad shapes, NaN\n"
      "or a matrix that is not a rotation.");

  // ---- singularities
  model.def(
      "singularity_measures",
      [](const PyModel& m, const py::object& q, int output_nullity, bool tool_position_only, int output_motor_rank) {
        hybridyn::OutputTest test;
        test.nullity = output_nullity;
        test.position_only = tool_position_only;
        test.motor_rank = output_motor_rank;
        return hybridyn::singularity_measures(m.model, m.q(q).v, test);
      },
      "q"_a, "output_nullity"_a = -1, "tool_position_only"_a = false, "output_motor_rank"_a = -1,
      "Closeness to a singularity at q (nq,): sigma_min, sigma_max of J_p (forward, type II) and J_a\n"
      "(inverse, type I) from their SVD, and their determinants when square; with output_nullity >= 0\n"
      "(output_generic_nullity) and a tool frame, also .output, the output's inverse test (tool_position_only:\n"
      "on the tool origin's velocity alone; output_motor_rank: the generic null directions' rank in the motors,\n"
      "-1 for output_nullity). Never refuses.");
  model.def(
      "output_generic_nullity",
      [](const PyModel& m, const py::object& q, bool tool_position_only) {
        return hybridyn::output_generic_nullity(m.model, m.q(q).v, tool_position_only);
      },
      "q"_a, "tool_position_only"_a = false,
      "The null directions of S = [J; J_tool] at generic poses near the assembled pose q: the fewest at q and\n"
      "at poses assembled from q's actuated values moved by up to 0.05 rad or 0.05 length_scale (-1 without a\n"
      "tool frame).");
  model.def(
      "locate_path_singularities",
      [](const PyModel& m, const py::function& path, double t0, double t1, double dt, double t_tolerance,
         bool tool_position_only) {
        finite_scalar(t0, "t0");
        finite_scalar(t1, "t1");
        if (!(dt > 0) || !std::isfinite(dt)) throw py::value_error("dt: expected a finite step > 0, got " + number(dt));
        if (!(t_tolerance > 0)) throw py::value_error("t_tolerance: expected a number > 0, got " + number(t_tolerance));
        auto f = [&](double t) -> Eigen::VectorXd {
          py::object q;
          try {
            q = path(t);
          } catch (py::error_already_set& e) {
            // A KinematicsError of the path (it left the workspace) ends the walk, as in C++.
            if (e.matches(kinematics_exc)) throw hybridyn::KinematicsError(py::str(e.value()));
            throw;
          }
          return m.q(q, ("path(" + number(t) + ")").c_str()).v;
        };
        return hybridyn::locate_path_singularities(m.model, f, t0, t1, dt, t_tolerance, tool_position_only);
      },
      "path"_a, "t0"_a, "t1"_a, "dt"_a, "t_tolerance"_a = 1e-10, "tool_position_only"_a = false,
      "Walks path(t) -> q (nq,) from t0 to t1 in steps dt and bisects each sign change of det J_p and det J_a\n"
      "to t_tolerance (with a tool frame, the inverse points are instead the minima of the output's ratio\n"
      "that reach 0: the tool still while a motor moves; inverse_from_output says which). Returns PathSingularities: the PathSingularity points (t, q, kind, measures) as a\n"
      "sequence, the discontinuities (sign changes across a jump of the pose, as a path assembled from a\n"
      "fixed seed gives: seed each pose from the previous one to follow one assembly mode), and reached,\n"
      "stopped and the smallest sigma_min/sigma_max of J_p and J_a met. A minimum of either ratio below 0.5\n"
      "at a step is searched between its neighbouring steps (golden section), so that a path that folds\n"
      "back at a singularity comes within the search's resolution of it. path is therefore asked for t\n"
      "up to two steps behind the latest (bisections and searches), then for the latest step's t again\n"
      "before the walk goes on. The walk stops where path raises\n"
      "KinematicsError (the path left the workspace): stopped says so. Raises ValueError for a pose of\n"
      "the path that is not assembled (max |Gamma| > 1e-9), naming its t.");

  // ---- the paper's case studies (3PRS-RRP family)
  mod.def(
      "case_sample",
      [](const PyModel& m, const std::string& study, double t) {
        const hybridyn::CaseStudy c = hybridyn::case_study_from_name(study);
        finite_scalar(t, "t");
        const hybridyn::HybridStructure s = hybridyn::prs3_rrp_structure(m.model);
        const hybridyn::CaseSample x = hybridyn::case_sample(m.model, s, c, t);
        return py::make_tuple(vector_out(x.q), vector_out(x.qd), vector_out(x.qdd));
      },
      "model"_a, "study"_a, "t"_a,
      "The paper's case studies on a 3PRS-RRP model: the complete state (q, qd, qdd), each (nq,), at time t\n"
      "(s; the angle in deg, 1 deg/s) of study 'alpha' (platform turning about v) or 'beta' (about u).\n"
      "ValueError for another model or study; KinematicsError where a leg cannot reach.");
}
