// Inverse and forward dynamics of many samples in one call, for sweeps,
// design studies and trajectory checks: sample k is row k of the inputs and
// outputs (row-major, so that a row is one contiguous state), each row the
// same computation as one inverse_dynamics or forward_dynamics call, bit for
// bit. With a WorkerPool the rows are spread over its threads in contiguous
// blocks, each thread with its own workspace; without one they run on the
// calling thread. Nothing is allocated per call once the workspace exists.
// Inverse dynamics runs kLanes rows at once where the model allows
// (inverse_dynamics_lanes: the generated inverse_dynamics_terms_lanes and the
// lane-wise solve, each lane the single call's operations), forward dynamics
// too (forward_dynamics_lanes: the lane-wise KKT solve); a row they leave
// goes to the single call.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "forward_dynamics.hpp"
#include "generated_terms.hpp"
#include "inverse_dynamics.hpp"
#include "model.hpp"
#include "worker_pool.hpp"

namespace hybridyn {

// A sample of a batch could not be computed. sample() is the lowest failing
// row (the same whatever the number of threads); what() is
// "inverse_dynamics_batch: sample K of N: " (or forward_dynamics_batch's)
// followed by the single call's message; cause() holds the
// single call's exception (SingularConfigurationError, InconsistentMotionError,
// std::invalid_argument, ...) for std::rethrow_exception.
class BatchSampleError : public std::runtime_error {
 public:
  BatchSampleError(const std::string& what, int sample, std::exception_ptr cause)
      : std::runtime_error(what), sample_(sample), cause_(std::move(cause)) {}
  int sample() const { return sample_; }
  std::exception_ptr cause() const { return cause_; }

 private:
  int sample_;
  std::exception_ptr cause_;
};

// One workspace per thread of the pool the batch runs on (1 without a pool).
struct InverseDynamicsBatchWorkspace {
  InverseDynamicsBatchWorkspace(const Model& m, const WorkerPool* pool = nullptr);
  std::vector<InverseDynamicsWorkspace> workspaces;
  std::vector<InverseDynamicsLanes> lanes;  // kLanes rows at once (inverse_dynamics_lanes)
  std::vector<int> lane_rows;  // per worker: rows the last call did lane-wise (lane_rows_done)
  std::vector<InverseDynamicsResult> results;
  std::vector<int> first_failure;  // per worker: lowest failing row, or -1
  std::vector<std::exception_ptr> failure;
};

struct ForwardDynamicsBatchWorkspace {
  ForwardDynamicsBatchWorkspace(const Model& m, const WorkerPool* pool = nullptr);
  std::vector<ForwardDynamicsWorkspace> workspaces;
  std::vector<ForwardDynamicsLanes> lanes;  // kLanes rows at once (forward_dynamics_lanes)
  std::vector<int> lane_rows;  // per worker: rows the last call did lane-wise (lane_rows_done)
  std::vector<int> first_failure;
  std::vector<std::exception_ptr> failure;
};

// How many rows of the last batch call with this workspace went kLanes at a
// time (the others, one at a time, are the single call's): whether a model
// and its options take the lane-wise path.
template <class BatchWorkspace>
int lane_rows_done(const BatchWorkspace& ws) {
  int n = 0;
  for (int r : ws.lane_rows) n += r;
  return n;
}

// q, qd, qdd: N x nq; efforts: N x nu; multipliers: N x nc (outputs sized by
// the caller); condition: null, or N entries for each row's kappa_1 estimate
// (InverseDynamicsResult::condition). Every row is
// computed even when one fails; then the lowest failing row is thrown as a
// BatchSampleError (the other rows hold their results; a failing row's
// outputs are left as they were).
void inverse_dynamics_batch(const Model& m, const Eigen::Ref<const RowMatrix>& q, const Eigen::Ref<const RowMatrix>& qd,
                            const Eigen::Ref<const RowMatrix>& qdd, InverseDynamicsBatchWorkspace& ws,
                            Eigen::Ref<RowMatrix> efforts, Eigen::Ref<RowMatrix> multipliers,
                            const InverseDynamicsOptions& options = {}, WorkerPool* pool = nullptr,
                            double* condition = nullptr, const double* times = nullptr);

// q, qd: N x nq; u: N x nu; qdd: N x nq; lambda: N x nc.
// times (both batches): null, every row at options.time; or N entries, s,
// row i at times[i] (the force elements' t, a trajectory's rows), each row
// then the single call with options.time = times[i].
void forward_dynamics_batch(const Model& m, const Eigen::Ref<const RowMatrix>& q, const Eigen::Ref<const RowMatrix>& qd,
                            const Eigen::Ref<const RowMatrix>& u, ForwardDynamicsBatchWorkspace& ws,
                            Eigen::Ref<RowMatrix> qdd, Eigen::Ref<RowMatrix> lambda,
                            const ForwardDynamicsOptions& options = {}, WorkerPool* pool = nullptr,
                            const double* times = nullptr);

}  // namespace hybridyn
