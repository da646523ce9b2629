// Batches: every row of inverse_dynamics_batch and forward_dynamics_batch is
// the single call's result, bit for bit, whatever the number of threads; the
// lowest failing row is reported with the single call's message; the worker
// pool runs every item exactly once and is reused.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "hybridyn/batch_dynamics.hpp"
#include "support.hpp"

namespace hybridyn::test {
namespace {

struct States {
  RowMatrix q, qd, u, qdd;
};

// n states near the reference pose: assembled positions, rates in the null
// space of J, efforts u, and the accelerations forward dynamics gives them
// (consistent also for a model with fewer motors than mobility).
States consistent_states(const Model& m, int n) {
  States s{RowMatrix(n, m.nq()), RowMatrix(n, m.nq()), RowMatrix(n, m.nu()), RowMatrix(n, m.nq())};
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd q = assemble(m, wiggle(reference(m), k, 0.02));
    const Eigen::MatrixXd N = null_space(constraint_jacobian(m, q));
    const Eigen::VectorXd qd = N * wiggle(Eigen::VectorXd::Zero(N.cols()), k, 0.3);
    const Eigen::VectorXd u = wiggle(Eigen::VectorXd::Zero(m.nu()), k + 7, 2.0);
    s.q.row(k) = q.transpose();
    s.qd.row(k) = qd.transpose();
    s.u.row(k) = u.transpose();
    s.qdd.row(k) = forward_dynamics(m, q, qd, u).qdd.transpose();
  }
  return s;
}

TEST(BatchDynamics, RowsAreTheSingleCallsWhateverTheNumberOfThreads) {
  WorkerPool one(1), three(3);
  for (const ModelCase& c : model_cases()) {
    SCOPED_TRACE(c.name);
    Model m(*c.generated);
    const int n = 37;
    const States s = consistent_states(m, n);
    RowMatrix efforts0(n, m.nu()), lambda0(n, m.nc()), qdd0(n, m.nq()), flambda0(n, m.nc());
    Eigen::VectorXd cond0(n);
    for (int k = 0; k < n; ++k) {
      InverseDynamicsResult r = inverse_dynamics(m, s.q.row(k).transpose(), s.qd.row(k).transpose(), s.qdd.row(k).transpose());
      efforts0.row(k) = r.efforts.transpose();
      lambda0.row(k) = r.multipliers.transpose();
      cond0[k] = r.condition;
      ForwardDynamicsResult f = forward_dynamics(m, s.q.row(k).transpose(), s.qd.row(k).transpose(), s.u.row(k).transpose());
      qdd0.row(k) = f.qdd.transpose();
      flambda0.row(k) = f.multipliers.transpose();
    }
    // The round trip: inverse dynamics of forward dynamics' accelerations
    // gives back the efforts.
    EXPECT_TRUE(near(efforts0, s.u, 1e-8));
    for (WorkerPool* pool : {static_cast<WorkerPool*>(nullptr), &one, &three}) {
      SCOPED_TRACE(pool ? pool->size() : 0);
      InverseDynamicsBatchWorkspace iws(m, pool);
      RowMatrix efforts(n, m.nu()), lambda(n, m.nc());
      Eigen::VectorXd cond(n);
      inverse_dynamics_batch(m, s.q, s.qd, s.qdd, iws, efforts, lambda, {}, pool, cond.data());
      EXPECT_TRUE(efforts == efforts0);
      EXPECT_TRUE(lambda == lambda0);
      EXPECT_TRUE(cond.cwiseEqual(cond0).all() || (cond.array().isNaN() == cond0.array().isNaN()).all());
      ForwardDynamicsBatchWorkspace fws(m, pool);
      RowMatrix qdd(n, m.nq()), flambda(n, m.nc());
      forward_dynamics_batch(m, s.q, s.qd, s.u, fws, qdd, flambda, {}, pool);
      EXPECT_TRUE(qdd == qdd0);
      EXPECT_TRUE(flambda == flambda0);
    }
  }
}

TEST(BatchDynamics, TheLowestFailingRowIsReportedWithTheSingleCallsMessage) {
  Model m(models::prs3_rrp());
  const int n = 40;
  States s = consistent_states(m, n);
  s.qd(23, 4) = std::numeric_limits<double>::quiet_NaN();
  s.qd(9, 2) = std::numeric_limits<double>::quiet_NaN();
  std::string single;
  try {
    inverse_dynamics(m, s.q.row(9).transpose(), s.qd.row(9).transpose(), s.qdd.row(9).transpose());
  } catch (const std::invalid_argument& e) {
    single = e.what();
  }
  ASSERT_FALSE(single.empty()) << "a NaN rate must be refused by the single call";
  WorkerPool pool(2);
  for (WorkerPool* p : {static_cast<WorkerPool*>(nullptr), &pool}) {
    InverseDynamicsBatchWorkspace ws(m, p);
    RowMatrix efforts = RowMatrix::Zero(n, m.nu()), lambda(n, m.nc());
    try {
      inverse_dynamics_batch(m, s.q, s.qd, s.qdd, ws, efforts, lambda, {}, p);
      FAIL() << "no error for NaN rates";
    } catch (const BatchSampleError& e) {
      EXPECT_EQ(e.sample(), 9);
      EXPECT_EQ(std::string(e.what()), "inverse_dynamics_batch: sample 9 of 40: " + single);
      EXPECT_THROW(std::rethrow_exception(e.cause()), std::invalid_argument);
    }
    // The other rows were computed.
    const InverseDynamicsResult r10 =
        inverse_dynamics(m, s.q.row(10).transpose(), s.qd.row(10).transpose(), s.qdd.row(10).transpose());
    EXPECT_TRUE(efforts.row(10) == r10.efforts.transpose());
  }
}

TEST(BatchDynamics, WrongSizesNameTheArgumentAndTheExpectedShape) {
  Model m(models::fourbar());
  InverseDynamicsBatchWorkspace ws(m);
  RowMatrix q(5, m.nq()), qd(5, m.nq()), qdd(4, m.nq()), e(5, m.nu()), l(5, m.nc());
  try {
    inverse_dynamics_batch(m, q, qd, qdd, ws, e, l);
    FAIL() << "no error";
  } catch (const std::invalid_argument& x) {
    EXPECT_EQ(std::string(x.what()), "inverse_dynamics_batch: qdd is 4 x " + std::to_string(m.nq()) + ", expected 5 x " +
                                         std::to_string(m.nq()) + " (one row per sample)");
  }
  WorkerPool pool(3);
  qdd.resize(5, m.nq());
  try {
    inverse_dynamics_batch(m, q, qd, qdd, ws, e, l, {}, &pool);
    FAIL() << "no error";
  } catch (const std::invalid_argument& x) {
    EXPECT_EQ(std::string(x.what()), "inverse_dynamics_batch: the workspace has 1 thread workspaces, the pool 3 threads "
                                     "(make the workspace with the same pool)");
  }
}

TEST(WorkerPool, RunsEveryItemOnceAndIsReused) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.size(), 3);
  for (int round = 0; round < 200; ++round) {
    const int count = round % 17;
    std::vector<std::atomic<int>> hits(count);
    std::atomic<int> bad_worker{0};
    auto work = [&](int worker, int item) {
      if (worker < 0 || worker >= 3) ++bad_worker;
      ++hits[item];
    };
    pool.run(count, work);
    for (int i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "round " << round << " item " << i;
    ASSERT_EQ(bad_worker.load(), 0);
  }
  auto failing = [](int, int item) {
    if (item == 5) throw std::runtime_error("item 5 failed");
  };
  try {
    pool.run(10, failing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 5 failed");
  }
  std::atomic<int> after{0};
  auto count = [&](int, int) { ++after; };
  pool.run(4, count);  // still works after an error
  EXPECT_EQ(after.load(), 4);
}

}  // namespace
}  // namespace hybridyn::test
