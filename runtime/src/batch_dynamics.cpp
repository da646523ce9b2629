#include "hybridyn/batch_dynamics.hpp"

#include <algorithm>
#include <type_traits>

namespace hybridyn {

namespace {

int worker_count(const WorkerPool* pool) { return pool ? pool->size() : 1; }

void check_rows(const char* fn, const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index n,
                Eigen::Index expected_cols) {
  if (rows != n || cols != expected_cols)
    throw std::invalid_argument(std::string(fn) + ": " + what + " is " + std::to_string(rows) + " x " +
                                std::to_string(cols) + ", expected " + std::to_string(n) + " x " +
                                std::to_string(expected_cols) + " (one row per sample)");
}

// Runs sample(worker, row) for every row, in contiguous blocks (a few per
// thread, so that an uneven block does not leave a thread idle), records the
// lowest failing row per worker, and throws the lowest overall. ws: a batch
// workspace (one thread workspace per worker, first_failure, failure).
// lanes: null, or lanes(worker, row) computes rows row .. row + kLanes - 1 at
// once and returns those it did (bit l: row + l); sample does the others.
template <class BatchWorkspace, class Sample, class Lanes = std::nullptr_t>
void for_each_row(const char* fn, int n, WorkerPool* pool, BatchWorkspace& ws, Sample& sample,
                  Lanes* lanes = nullptr) {
  if (static_cast<int>(ws.workspaces.size()) < worker_count(pool))
    throw std::invalid_argument(std::string(fn) + ": the workspace has " + std::to_string(ws.workspaces.size()) +
                                " thread workspaces, the pool " + std::to_string(worker_count(pool)) +
                                " threads (make the workspace with the same pool)");
  std::vector<int>& first_failure = ws.first_failure;
  std::vector<std::exception_ptr>& failure = ws.failure;
  std::fill(first_failure.begin(), first_failure.end(), -1);
  std::fill(ws.lane_rows.begin(), ws.lane_rows.end(), 0);
  auto one = [&](int worker, int row) {
    try {
      sample(worker, row);
    } catch (...) {
      if (first_failure[worker] < 0 || row < first_failure[worker]) {
        first_failure[worker] = row;
        failure[worker] = std::current_exception();
      }
    }
  };
  auto block = [&](int worker, int begin, int end) {
    int row = begin;
    if constexpr (!std::is_same_v<Lanes, std::nullptr_t>) {
      // Counted here and added once: the workers' counters share a cache
      // line, and a write per row made it travel between the cores.
      int lane_rows = 0;
      if (lanes)
        for (; row + kLanes <= end; row += kLanes) {
          unsigned done = 0;
          try {
            done = (*lanes)(worker, row);
          } catch (...) {  // each row then goes to the single call, which reports its own error
            done = 0;
          }
          for (int l = 0; l < kLanes; ++l) {
            if (done >> l & 1) ++lane_rows;
            else one(worker, row + l);
          }
        }
      ws.lane_rows[worker] += lane_rows;
    }
    for (; row < end; ++row) one(worker, row);
  };
  if (!pool || n < 2 * pool->size()) {
    block(0, 0, n);
  } else {
    // Blocks of whole groups of kLanes rows, so that only the last block has
    // rows the lanes cannot take (n mod kLanes).
    const int groups = (n + kLanes - 1) / kLanes, blocks = std::min(groups, 4 * pool->size());
    const auto start = [&](int b) {
      return static_cast<int>(std::min<long>(n, static_cast<long>(kLanes) * (static_cast<long>(groups) * b / blocks)));
    };
    auto work = [&](int worker, int b) { block(worker, start(b), start(b + 1)); };
    pool->run(blocks, work);
  }
  int worst = -1;
  for (std::size_t w = 0; w < first_failure.size(); ++w)
    if (first_failure[w] >= 0 && (worst < 0 || first_failure[w] < first_failure[worst])) worst = static_cast<int>(w);
  if (worst < 0) return;
  std::exception_ptr cause = failure[worst];
  std::string message;
  try {
    std::rethrow_exception(cause);
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = "unknown error";
  }
  for (auto& f : failure) f = nullptr;
  throw BatchSampleError(std::string(fn) + ": sample " + std::to_string(first_failure[worst]) + " of " +
                             std::to_string(n) + ": " + message,
                         first_failure[worst], cause);
}

}  // namespace

InverseDynamicsBatchWorkspace::InverseDynamicsBatchWorkspace(const Model& m, const WorkerPool* pool)
    : workspaces(worker_count(pool), InverseDynamicsWorkspace(m)), lanes(worker_count(pool), InverseDynamicsLanes(m)),
      lane_rows(worker_count(pool), 0), results(worker_count(pool)),
      first_failure(worker_count(pool), -1), failure(worker_count(pool)) {
  for (auto& r : results) {
    r.efforts.resize(m.nu());
    r.multipliers.resize(m.nc());
  }
}

ForwardDynamicsBatchWorkspace::ForwardDynamicsBatchWorkspace(const Model& m, const WorkerPool* pool)
    : workspaces(worker_count(pool), ForwardDynamicsWorkspace(m)), lanes(worker_count(pool), ForwardDynamicsLanes(m)),
      lane_rows(worker_count(pool), 0), first_failure(worker_count(pool), -1), failure(worker_count(pool)) {}

namespace {
// The options of row `row`: at times[row] where times are given.
template <class Options>
Options at_time(const Options& o, const double* times, int row) {
  Options r = o;
  if (times) r.time = times[row];
  return r;
}
// Rows row .. row + kLanes - 1 share one time (the lane-wise path takes one),
// or the time does not matter (a model without force elements).
bool same_time(const Model& m, const double* times, int row) {
  if (!times || !m.has_forces()) return true;
  for (int l = 1; l < kLanes; ++l)
    if (!(times[row + l] == times[row])) return false;
  return true;
}
}  // namespace

void inverse_dynamics_batch(const Model& m, const Eigen::Ref<const RowMatrix>& q, const Eigen::Ref<const RowMatrix>& qd,
                            const Eigen::Ref<const RowMatrix>& qdd, InverseDynamicsBatchWorkspace& ws,
                            Eigen::Ref<RowMatrix> efforts, Eigen::Ref<RowMatrix> multipliers,
                            const InverseDynamicsOptions& options, WorkerPool* pool, double* condition,
                            const double* times) {
  const char* fn = "inverse_dynamics_batch";
  const Eigen::Index n = q.rows();
  check_rows(fn, "q", q.rows(), q.cols(), n, m.nq());
  check_rows(fn, "qd", qd.rows(), qd.cols(), n, m.nq());
  check_rows(fn, "qdd", qdd.rows(), qdd.cols(), n, m.nq());
  check_rows(fn, "efforts", efforts.rows(), efforts.cols(), n, m.nu());
  check_rows(fn, "multipliers", multipliers.rows(), multipliers.cols(), n, m.nc());
  const int nq = m.nq();
  auto sample = [&](int worker, int row) {
    const InverseDynamicsOptions o = at_time(options, times, row);
    InverseDynamicsResult& r = ws.results[worker];
    inverse_dynamics(m, Eigen::Map<const Eigen::VectorXd>(q.row(row).data(), nq),
                     Eigen::Map<const Eigen::VectorXd>(qd.row(row).data(), nq),
                     Eigen::Map<const Eigen::VectorXd>(qdd.row(row).data(), nq), ws.workspaces[worker], r, o);
    efforts.row(row) = r.efforts.transpose();
    multipliers.row(row) = r.multipliers.transpose();
    if (condition) condition[row] = r.condition;
  };
  // kLanes rows at a time where the model allows (lanes.hpp), each the single call's result.
  auto lanes = [&](int worker, int row) -> unsigned {
    const double* qs[kLanes];
    const double* qds[kLanes];
    const double* qdds[kLanes];
    double* e[kLanes];
    double* mu[kLanes];
    double cond[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      qs[l] = q.row(row + l).data();
      qds[l] = qd.row(row + l).data();
      qdds[l] = qdd.row(row + l).data();
      e[l] = efforts.row(row + l).data();
      mu[l] = multipliers.row(row + l).data();
    }
    if (!same_time(m, times, row)) return 0u;  // the single calls, each at its time
    const InverseDynamicsOptions o = at_time(options, times, row);
    const unsigned done =
        inverse_dynamics_lanes(m, qs, qds, qdds, ws.workspaces[worker], ws.lanes[worker], e, mu, cond, o);
    if (condition)
      for (int l = 0; l < kLanes; ++l)
        if (done >> l & 1) condition[row + l] = cond[l];
    return done;
  };
  for_each_row(fn, static_cast<int>(n), pool, ws, sample, &lanes);
}

void forward_dynamics_batch(const Model& m, const Eigen::Ref<const RowMatrix>& q, const Eigen::Ref<const RowMatrix>& qd,
                            const Eigen::Ref<const RowMatrix>& u, ForwardDynamicsBatchWorkspace& ws,
                            Eigen::Ref<RowMatrix> qdd, Eigen::Ref<RowMatrix> lambda,
                            const ForwardDynamicsOptions& options, WorkerPool* pool, const double* times) {
  const char* fn = "forward_dynamics_batch";
  const Eigen::Index n = q.rows();
  check_rows(fn, "q", q.rows(), q.cols(), n, m.nq());
  check_rows(fn, "qd", qd.rows(), qd.cols(), n, m.nq());
  check_rows(fn, "u", u.rows(), u.cols(), n, m.nu());
  check_rows(fn, "qdd", qdd.rows(), qdd.cols(), n, m.nq());
  check_rows(fn, "lambda", lambda.rows(), lambda.cols(), n, m.nc());
  const int nq = m.nq(), nu = m.nu(), nc = m.nc();
  auto sample = [&](int worker, int row) {
    const ForwardDynamicsOptions o = at_time(options, times, row);
    Eigen::Map<Eigen::VectorXd> a(qdd.row(row).data(), nq), l(lambda.row(row).data(), nc);
    forward_dynamics(m, Eigen::Map<const Eigen::VectorXd>(q.row(row).data(), nq),
                     Eigen::Map<const Eigen::VectorXd>(qd.row(row).data(), nq),
                     Eigen::Map<const Eigen::VectorXd>(u.row(row).data(), nu), ws.workspaces[worker], a, l, o);
  };
  auto lanes = [&](int worker, int row) -> unsigned {
    const double* qs[kLanes];
    const double* qds[kLanes];
    const double* us[kLanes];
    double* a[kLanes];
    double* l[kLanes];
    for (int k = 0; k < kLanes; ++k) {
      qs[k] = q.row(row + k).data();
      qds[k] = qd.row(row + k).data();
      us[k] = u.row(row + k).data();
      a[k] = qdd.row(row + k).data();
      l[k] = lambda.row(row + k).data();
    }
    if (!same_time(m, times, row)) return 0u;  // the single calls, each at its time
    return forward_dynamics_lanes(m, qs, qds, us, ws.workspaces[worker], ws.lanes[worker], a, l,
                                  at_time(options, times, row));
  };
  for_each_row(fn, static_cast<int>(n), pool, ws, sample, &lanes);
}

}  // namespace hybridyn
