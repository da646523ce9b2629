// Batches: every row of inverse_dynamics_batch and forward_dynamics_batch is
// the single call's result, bit for bit, whatever the number of threads; the
// lowest failing row is reported with the single call's message; the worker
// pool runs every item exactly once and is reused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>


#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "hybridyn/batch_dynamics.hpp"
#include "hybridyn/lanes.hpp"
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

// Equal bit for bit (+0 and -0 differ; a NaN equals the same NaN).
template <class A, class B>
bool same_bits(const Eigen::DenseBase<A>& a, const Eigen::DenseBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      const double x = a(i, j), y = b(i, j);
      if (std::memcmp(&x, &y, sizeof x) != 0) return false;
    }
  return true;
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
      EXPECT_TRUE(same_bits(efforts, efforts0));
      EXPECT_TRUE(same_bits(lambda, lambda0));
      EXPECT_TRUE(same_bits(cond, cond0));
      ForwardDynamicsBatchWorkspace fws(m, pool);
      RowMatrix qdd(n, m.nq()), flambda(n, m.nc());
      forward_dynamics_batch(m, s.q, s.qd, s.u, fws, qdd, flambda, {}, pool);
      EXPECT_TRUE(same_bits(qdd, qdd0));
      EXPECT_TRUE(same_bits(flambda, flambda0));
      // The rows went kLanes at a time, all but the last n mod kLanes (the
      // threads' blocks are whole groups of kLanes rows), where the model allows.
      const bool id_lanes = InverseDynamicsWorkspace(m).square && m.nc() <= 6;
      const int in_lanes = n - n % kLanes;
      EXPECT_EQ(lane_rows_done(iws), id_lanes ? in_lanes : 0);
      EXPECT_EQ(lane_rows_done(fws), in_lanes);
    }
  }
}

// The lane-wise generated function against the scalar one, on every model
// (also those whose solve is not lane-wise): each lane bit for bit, at states
// that need not be consistent (random, large rates).
TEST(BatchDynamics, LaneWiseGeneratedTermsAreTheScalarOnesBitForBit) {
  for (const ModelCase& c : model_cases()) {
    SCOPED_TRACE(c.name);
    Model m(*c.generated);
    ASSERT_NE(m.generated().inverse_dynamics_terms_lanes, nullptr);
    ASSERT_NE(m.generated().dynamics_terms_lanes, nullptr);
    const int nq = m.nq(), id_size = static_cast<int>(inverse_dynamics_terms_size(m)),
              fd_size = dynamics_terms_size(m);
    for (int trial = 0; trial < 8; ++trial) {
      std::vector<double> q(nq * kLanes), qd(nq * kLanes), qdd(nq * kLanes), id(id_size * kLanes),
          fd(fd_size * kLanes);
      std::vector<Eigen::VectorXd> x(3 * kLanes);
      for (int l = 0; l < kLanes; ++l) {
        x[3 * l] = wiggle(reference(m), 31 * trial + l, 1.0);
        x[3 * l + 1] = wiggle(Eigen::VectorXd::Zero(nq), 31 * trial + l + 5, 3.0);
        x[3 * l + 2] = wiggle(Eigen::VectorXd::Zero(nq), 31 * trial + l + 11, 10.0);
        for (int i = 0; i < nq; ++i) {
          q[i * kLanes + l] = x[3 * l][i];
          qd[i * kLanes + l] = x[3 * l + 1][i];
          qdd[i * kLanes + l] = x[3 * l + 2][i];
        }
      }
      const double* p = m.evaluation_parameters().data();
      m.generated().inverse_dynamics_terms_lanes(q.data(), qd.data(), qdd.data(), p, id.data());
      m.generated().dynamics_terms_lanes(q.data(), qd.data(), nullptr, p, fd.data());
      for (int l = 0; l < kLanes; ++l) {
        Eigen::VectorXd id_one(id_size), fd_one(fd_size);
        inverse_dynamics_terms(m, x[3 * l], x[3 * l + 1], x[3 * l + 2], id_one);
        dynamics_terms(m, x[3 * l], x[3 * l + 1], fd_one);
        int differ = 0;
        for (int k = 0; k < id_size; ++k) differ += std::memcmp(&id_one[k], &id[k * kLanes + l], sizeof(double)) != 0;
        EXPECT_EQ(differ, 0) << "inverse_dynamics_terms_lanes, lane " << l << " trial " << trial;
        differ = 0;
        for (int k = 0; k < fd_size; ++k) differ += std::memcmp(&fd_one[k], &fd[k * kLanes + l], sizeof(double)) != 0;
        EXPECT_EQ(differ, 0) << "dynamics_terms_lanes, lane " << l << " trial " << trial;
      }
    }
  }
}

// Points the lane-wise calls' row arrays at rows 0 .. kLanes - 1 of the
// inputs (q, qd, and qdd or u) and of the outputs (efforts or qdd, and the
// multipliers).
void point_at_rows(const RowMatrix& q_rows, const RowMatrix& qd_rows, const RowMatrix& x_rows, RowMatrix& out_rows,
                   RowMatrix& multiplier_rows, const double* (&q)[kLanes], const double* (&qd)[kLanes],
                   const double* (&x)[kLanes], double* (&out)[kLanes], double* (&multipliers)[kLanes]) {
  for (int l = 0; l < kLanes; ++l) {
    q[l] = q_rows.row(l).data();
    qd[l] = qd_rows.row(l).data();
    x[l] = x_rows.row(l).data();
    out[l] = out_rows.row(l).data();
    multipliers[l] = multiplier_rows.row(l).data();
  }
}

// Bit l set where values[l] <= limit: the lanes a condition limit lets through.
unsigned lanes_at_most(const double (&values)[kLanes], double limit) {
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l) bits |= (values[l] <= limit ? 1u : 0u) << l;
  return bits;
}

// The models whose inverse dynamics is square with at most 6 constraints are
// solved lane-wise (every lane done, not left to the single call), and each
// lane is the single call, also without the condition check (max_condition
// infinite: NaN); a lane that fails (a NaN rate, a limit its condition
// exceeds) is left to the single call and its row untouched, the other lanes done.
TEST(BatchDynamics, SquareModelsAreSolvedLaneWiseAndAFailingLaneIsLeftToTheSingleCall) {
  int lane_wise = 0;
  for (const ModelCase& c : model_cases()) {
    SCOPED_TRACE(c.name);
    Model m(*c.generated);
    InverseDynamicsWorkspace ws(m);
    InverseDynamicsLanes lw(m);
    const States s = consistent_states(m, kLanes);
    const double* q[kLanes];
    const double* qd[kLanes];
    const double* qdd[kLanes];
    RowMatrix efforts(kLanes, m.nu()), lambda(kLanes, m.nc());
    double* e[kLanes];
    double* mu[kLanes];
    double cond[kLanes];
    point_at_rows(s.q, s.qd, s.qdd, efforts, lambda, q, qd, qdd, e, mu);
    const unsigned done = inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond);
    const bool expected = ws.square && m.nc() <= 6;
    EXPECT_EQ(done, expected ? kAllLanes : 0u);
    if (!expected) continue;
    ++lane_wise;
    // Each lane the single call, bit for bit, with these options.
    auto lanes_are_single_calls = [&](const InverseDynamicsOptions& o, unsigned lanes) {
      for (int l = 0; l < kLanes; ++l) {
        if (!(lanes >> l & 1)) continue;
        const InverseDynamicsResult r =
            inverse_dynamics(m, s.q.row(l).transpose(), s.qd.row(l).transpose(), s.qdd.row(l).transpose(), o);
        EXPECT_TRUE(same_bits(efforts.row(l), r.efforts.transpose())) << "lane " << l;
        EXPECT_TRUE(same_bits(lambda.row(l), r.multipliers.transpose())) << "lane " << l;
        EXPECT_TRUE(same_bits(Eigen::Matrix<double, 1, 1>(cond[l]), Eigen::Matrix<double, 1, 1>(r.condition)))
            << "lane " << l;
      }
    };
    lanes_are_single_calls({}, kAllLanes);
    // Friction and force elements on or off, at another time.
    for (int variant = 0; variant < 3; ++variant) {
      InverseDynamicsOptions o;
      o.time = 0.7;
      o.friction = variant != 1;
      o.forces = variant != 2;
      EXPECT_EQ(inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond, o), kAllLanes) << "variant " << variant;
      lanes_are_single_calls(o, kAllLanes);
    }
    EXPECT_EQ(inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond), kAllLanes);
    double conditions[kLanes];
    std::copy(cond, cond + kLanes, conditions);
    InverseDynamicsOptions unchecked;
    unchecked.max_condition = std::numeric_limits<double>::infinity();
    EXPECT_EQ(inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond, unchecked), kAllLanes);
    lanes_are_single_calls(unchecked, kAllLanes);
    for (int l = 0; l < kLanes; ++l) EXPECT_TRUE(std::isnan(cond[l])) << "lane " << l;
    // A NaN rate in lane 0: the other lanes alone are done, lane 0's rows untouched.
    RowMatrix qd_nan = s.qd;
    qd_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
    qd[0] = qd_nan.row(0).data();
    efforts.setConstant(-7.0);
    lambda.setConstant(-7.0);
    cond[0] = -7.0;
    EXPECT_EQ(inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond), kAllLanes & ~1u);
    EXPECT_TRUE((efforts.row(0).array() == -7.0).all());
    EXPECT_TRUE((lambda.row(0).array() == -7.0).all());
    EXPECT_EQ(cond[0], -7.0);
    qd[0] = s.qd.row(0).data();
    // A limit between the lanes' smallest and largest conditions: the lanes
    // below it alone are done (a model without constraints has kappa_1 = 1 in all).
    InverseDynamicsOptions o;
    const auto [c_min, c_max] = std::minmax_element(conditions, conditions + kLanes);
    if (*c_min != *c_max) {
      o.max_condition = std::sqrt(*c_min * *c_max);
      const unsigned below = lanes_at_most(conditions, o.max_condition);
      EXPECT_NE(below, 0u);
      EXPECT_NE(below, kAllLanes);
      EXPECT_EQ(inverse_dynamics_lanes(m, q, qd, qdd, ws, lw, e, mu, cond, o), below);
      lanes_are_single_calls(o, below);
    }
  }
  EXPECT_GE(lane_wise, 7);
  // Buffers made for another model are not used (the single call then
  // refuses them), in either direction.
  Model fourbar(models::fourbar()), fivebar(models::fivebar());
  for (const auto& [model, other] : {std::make_pair(&fourbar, &fivebar), std::make_pair(&fivebar, &fourbar)}) {
    const States s = consistent_states(*model, kLanes);
    InverseDynamicsWorkspace ws(*other);
    InverseDynamicsLanes lw(*other);
    const double *q[kLanes], *qd[kLanes], *qdd[kLanes];
    RowMatrix efforts(kLanes, model->nu()), lambda(kLanes, model->nc());
    double *e[kLanes], *mu[kLanes];
    double cond[kLanes];
    point_at_rows(s.q, s.qd, s.qdd, efforts, lambda, q, qd, qdd, e, mu);
    EXPECT_EQ(inverse_dynamics_lanes(*model, q, qd, qdd, ws, lw, e, mu, cond), 0u) << model->generated().name;
  }  // the 3PRS-RRP, its extension, the four-bar, the five-bar, the delta, the PUMA 560, ...
}

// forward_dynamics_lanes: on every shipped model, and on the four-bar with
// friction and the spring four-bar with a torque that changes with time, each
// lane is the single call bit for bit (accelerations and multipliers), with
// the default options, at another time, and unchecked; a lane the single call
// would treat otherwise (a NaN effort, a condition bound that does not prove
// the limit) is left untouched; Baumgarte stabilization, the LU solver and
// buffers of another model leave every lane to the single call.
TEST(BatchDynamics, ForwardDynamicsIsSolvedLaneWiseAndAFailingLaneIsLeftToTheSingleCall) {
  std::vector<Model> models;
  for (const ModelCase& c : model_cases()) models.emplace_back(*c.generated);
  models.push_back(Model(models::fourbar()).with_parameter("c", 0.7));  // viscous friction in every pivot
  models.push_back(Model(models::fourbar_spring()).with_parameter("Ta", 0.3));  // T0 + Ta sin(w t) on the crank
  int lane_wise = 0, split_by_limit = 0, with_friction = 0, time_dependent = 0;
  for (const Model& m : models) {
    SCOPED_TRACE(m.generated().name);
    ForwardDynamicsWorkspace ws(m);
    ForwardDynamicsLanes lw(m);
    const States s = consistent_states(m, kLanes);
    const double* q[kLanes];
    const double* qd[kLanes];
    const double* u[kLanes];
    RowMatrix qdd(kLanes, m.nq()), lambda(kLanes, m.nc());
    double* a[kLanes];
    double* mu[kLanes];
    point_at_rows(s.q, s.qd, s.u, qdd, lambda, q, qd, u, a, mu);
    // The single call's results and condition bounds, lane by lane; the lanes
    // not in `lanes` hold the marker -7.
    double bound[kLanes];
    auto lanes_are_single_calls = [&](const ForwardDynamicsOptions& o, unsigned lanes) {
      for (int l = 0; l < kLanes; ++l) {
        ForwardDynamicsWorkspace single(m);
        Eigen::VectorXd a1(m.nq()), l1(m.nc());
        forward_dynamics(m, s.q.row(l).transpose(), s.qd.row(l).transpose(), s.u.row(l).transpose(), single, a1, l1, o);
        bound[l] = single.condition_bound;
        if (!(lanes >> l & 1)) {
          EXPECT_TRUE((qdd.row(l).array() == -7.0).all()) << "lane " << l;
          EXPECT_TRUE((lambda.row(l).array() == -7.0).all()) << "lane " << l;
          continue;
        }
        EXPECT_EQ(single.solved_by, KktSolver::Structured) << "lane " << l;
        EXPECT_FALSE(single.condition_estimated) << "lane " << l;
        EXPECT_TRUE(same_bits(qdd.row(l), a1.transpose())) << "lane " << l;
        EXPECT_TRUE(same_bits(lambda.row(l), l1.transpose())) << "lane " << l;
      }
    };
    auto run = [&](const ForwardDynamicsOptions& o) {
      qdd.setConstant(-7.0);
      lambda.setConstant(-7.0);
      return forward_dynamics_lanes(m, q, qd, u, ws, lw, a, mu, o);
    };
    ASSERT_EQ(run({}), kAllLanes);
    ++lane_wise;
    lanes_are_single_calls({}, kAllLanes);
    const RowMatrix at_zero = qdd;
    ForwardDynamicsOptions later;
    later.time = 0.7;
    EXPECT_EQ(run(later), kAllLanes);
    lanes_are_single_calls(later, kAllLanes);
    time_dependent += !same_bits(qdd, at_zero);
    with_friction += m.has_friction();
    ForwardDynamicsOptions unchecked;
    unchecked.max_condition = std::numeric_limits<double>::infinity();
    EXPECT_EQ(run(unchecked), kAllLanes);
    lanes_are_single_calls(unchecked, kAllLanes);
    // A limit between the lanes' smallest and largest bounds: the lanes below
    // it alone (the others need the single call's estimate), the others untouched.
    lanes_are_single_calls({}, kAllLanes);  // their bounds
    const auto [b_min, b_max] = std::minmax_element(bound, bound + kLanes);
    if (*b_max > 1.001 * *b_min) {
      ForwardDynamicsOptions o;
      o.max_condition = std::sqrt(*b_min * *b_max);
      const unsigned below = lanes_at_most(bound, o.max_condition);
      EXPECT_NE(below, 0u);
      EXPECT_NE(below, kAllLanes);
      EXPECT_EQ(run(o), below);
      lanes_are_single_calls(o, below);
      ++split_by_limit;
    }
    // A NaN effort in lane 0 (or a NaN rate for a model without motors):
    // the other lanes alone, lane 0's rows untouched.
    RowMatrix u_nan = s.u, qd_nan = s.qd;
    if (m.nu() > 0) {
      u_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
      u[0] = u_nan.row(0).data();
    } else {
      qd_nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
      qd[0] = qd_nan.row(0).data();
    }
    EXPECT_EQ(run({}), kAllLanes & ~1u);
    u[0] = s.u.row(0).data();
    qd[0] = s.qd.row(0).data();
    lanes_are_single_calls({}, kAllLanes & ~1u);
    // Options the lanes do not take.
    ForwardDynamicsOptions baumgarte, lu;
    baumgarte.stabilization = Stabilization::Baumgarte;
    lu.kkt_solver = KktSolver::Lu;
    EXPECT_EQ(run(baumgarte), 0u);
    EXPECT_EQ(run(lu), 0u);
  }
  EXPECT_GE(lane_wise, 11);
  EXPECT_GE(split_by_limit, 3);
  EXPECT_GE(with_friction, 1);
  EXPECT_GE(time_dependent, 1);
  // Buffers made for another model are not used (the single call then
  // refuses them): nq apart (four-bar, five-bar), and the same nq with nc apart
  // (delta, PUMA 560: 6 coordinates, 3 and 0 constraints).
  Model fourbar(models::fourbar()), fivebar(models::fivebar()), delta(models::delta()), puma(models::puma560());
  for (const auto& [model, other] : {std::make_pair(&fourbar, &fivebar), std::make_pair(&fivebar, &fourbar),
                                     std::make_pair(&delta, &puma), std::make_pair(&puma, &delta)}) {
    const States s = consistent_states(*model, kLanes);
    ForwardDynamicsWorkspace ws(*other);
    ForwardDynamicsLanes lw(*other);
    const double *q[kLanes], *qd[kLanes], *u[kLanes];
    RowMatrix qdd(kLanes, model->nq()), lambda(kLanes, model->nc());
    double *a[kLanes], *mu[kLanes];
    point_at_rows(s.q, s.qd, s.u, qdd, lambda, q, qd, u, a, mu);
    EXPECT_EQ(forward_dynamics_lanes(*model, q, qd, u, ws, lw, a, mu), 0u) << model->generated().name;
  }
}

// A pair in which one lane's structured factorization breaks down: the
// 3PRS-RRP at its reference pose (theta13 = theta14 = s15 = 0), where the
// stated inertias leave theta13 without inertia and no constraint sees it
// (MODEL.md), so a pivot of A + B^T B is zero. That lane is left untouched
// to the single call, which falls back to the LU and refuses the singular
// matrix; the other lane is the single call bit for bit, in either place.
TEST(BatchDynamics, ALaneWhoseFactorizationBreaksDownIsLeftToTheSingleCall) {
  const Model m(models::prs3_rrp());
  const Eigen::VectorXd q_singular = reference(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nq()), u0 = Eigen::VectorXd::Zero(m.nu());
  {  // the single call: the structured factorization breaks down, the LU refuses
    ForwardDynamicsWorkspace single(m);
    Eigen::VectorXd a1(m.nq()), l1(m.nc());
    try {
      forward_dynamics(m, q_singular, zero, u0, single, a1, l1, {});
      ADD_FAILURE() << "the reference pose was solved";
    } catch (const SingularConfigurationError& e) {
      EXPECT_NE(std::string(e.what()).find("the KKT matrix is singular"), std::string::npos) << e.what();
    }
    EXPECT_EQ(single.solved_by, KktSolver::Lu);
  }
  const States s = consistent_states(m, 1);
  ForwardDynamicsWorkspace ws(m);
  ForwardDynamicsLanes lw(m);
  ForwardDynamicsWorkspace single(m);
  Eigen::VectorXd a1(m.nq()), l1(m.nc());
  forward_dynamics(m, s.q.row(0).transpose(), s.qd.row(0).transpose(), s.u.row(0).transpose(), single, a1, l1, {});
  ASSERT_EQ(single.solved_by, KktSolver::Structured);
  for (int regular = 0; regular < kLanes; ++regular) {
    SCOPED_TRACE("regular lane " + std::to_string(regular));
    const double* q[kLanes];
    const double* qd[kLanes];
    const double* u[kLanes];
    RowMatrix qdd(kLanes, m.nq()), lambda(kLanes, m.nc());
    qdd.setConstant(-7.0);
    lambda.setConstant(-7.0);
    double* a[kLanes];
    double* mu[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      const bool r = l == regular;
      q[l] = r ? s.q.row(0).data() : q_singular.data();
      qd[l] = r ? s.qd.row(0).data() : zero.data();
      u[l] = r ? s.u.row(0).data() : u0.data();
      a[l] = qdd.row(l).data();
      mu[l] = lambda.row(l).data();
    }
    EXPECT_EQ(forward_dynamics_lanes(m, q, qd, u, ws, lw, a, mu), 1u << regular);
    for (int l = 0; l < kLanes; ++l) {
      if (l == regular) {
        EXPECT_TRUE(same_bits(qdd.row(l), a1.transpose()));
        EXPECT_TRUE(same_bits(lambda.row(l), l1.transpose()));
      } else {
        EXPECT_TRUE((qdd.row(l).array() == -7.0).all()) << "lane " << l;
        EXPECT_TRUE((lambda.row(l).array() == -7.0).all()) << "lane " << l;
      }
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

// An option the force elements refuse (a time that is not a number) is
// reported for the first row as the single call reports it, also where the
// rows go two at a time.
TEST(BatchDynamics, ARefusedOptionIsReportedForTheFirstRow) {
  Model m(models::fourbar_spring());
  const int n = 4;
  const States s = consistent_states(m, n);
  InverseDynamicsOptions o;
  o.time = std::numeric_limits<double>::quiet_NaN();
  std::string single;
  try {
    inverse_dynamics(m, s.q.row(0).transpose(), s.qd.row(0).transpose(), s.qdd.row(0).transpose(), o);
  } catch (const std::invalid_argument& e) {
    single = e.what();
  }
  ASSERT_FALSE(single.empty()) << "a NaN time must be refused by the single call";
  InverseDynamicsBatchWorkspace ws(m);
  RowMatrix efforts(n, m.nu()), lambda(n, m.nc());
  try {
    inverse_dynamics_batch(m, s.q, s.qd, s.qdd, ws, efforts, lambda, o);
    FAIL() << "no error for a NaN time";
  } catch (const BatchSampleError& e) {
    EXPECT_EQ(e.sample(), 0);
    EXPECT_EQ(std::string(e.what()), "inverse_dynamics_batch: sample 0 of 4: " + single);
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

// A thread count past kMaxWorkerThreads (or negative) is refused before any
// thread starts, naming the count and the range.
// Rows at their own times (a trajectory through time-dependent force
// elements: the four-bar's crank drive Ta sin(w t)): each row is the single
// call at its time, bit for bit, on 1 and 2 threads; kLanes rows at one time
// go lane-wise, kLanes rows at different times row by row.
TEST(BatchDynamics, RowsAtTheirOwnTimesAreTheSingleCallsAtThoseTimes) {
  const Model m = Model(models::fourbar_spring()).with_parameter("Ta", 0.3);
  const int n = 3 * kLanes, nq = m.nq(), nu = m.nu(), nc = m.nc();
  const Eigen::VectorXd q = m.reference_pose();
  RowMatrix Q(n, nq), QD = RowMatrix::Zero(n, nq), QDD = RowMatrix::Zero(n, nq);
  for (int r = 0; r < n; ++r) Q.row(r) = q.transpose();
  // The first and the last kLanes rows share a time (0 and 1.3 s); each of the others has its own.
  std::vector<double> times(n);
  for (int r = 0; r < n; ++r) times[r] = r < kLanes ? 0.0 : r >= 2 * kLanes ? 1.3 : 0.4 + 0.5 * (r - kLanes);
  WorkerPool two(2);
  for (WorkerPool* pool : {static_cast<WorkerPool*>(nullptr), &two}) {
    InverseDynamicsBatchWorkspace iw(m, pool);
    RowMatrix efforts(n, nu), multipliers(n, nc);
    inverse_dynamics_batch(m, Q, QD, QDD, iw, efforts, multipliers, {}, pool, nullptr, times.data());
    ForwardDynamicsBatchWorkspace fw(m, pool);
    RowMatrix qdd(n, nq), lambda(n, nc);
    forward_dynamics_batch(m, Q, QD, efforts, fw, qdd, lambda, {}, pool, times.data());
    for (int r = 0; r < n; ++r) {
      InverseDynamicsOptions io;
      io.time = times[r];
      const InverseDynamicsResult id = inverse_dynamics(m, q, QD.row(r).transpose(), QDD.row(r).transpose(), io);
      EXPECT_EQ(Eigen::VectorXd(efforts.row(r).transpose()), id.efforts) << "row " << r;
      ForwardDynamicsOptions fo;
      fo.time = times[r];
      const ForwardDynamicsResult fd = forward_dynamics(m, q, QD.row(r).transpose(), id.efforts, fo);
      EXPECT_EQ(Eigen::VectorXd(qdd.row(r).transpose()), fd.qdd) << "row " << r;
      EXPECT_LT(fd.qdd.cwiseAbs().maxCoeff(), 1e-12);  // the efforts of rest hold it at rest
    }
    // The drive makes the times matter: the rows at 0.4 and 0.9 s differ from row 0.
    EXPECT_GT(std::abs(efforts(kLanes, 0) - efforts(0, 0)), 0.1);
    EXPECT_GT(std::abs(efforts(kLanes + 1, 0) - efforts(0, 0)), 0.1);
    if (!pool) {
      EXPECT_EQ(lane_rows_done(iw), 2 * kLanes);  // the first and the last kLanes rows
      EXPECT_EQ(lane_rows_done(fw), 2 * kLanes);
    }
  }
}

TEST(WorkerPool, AnAbsurdThreadCountIsRefused) {
  for (int n : {-1, kMaxWorkerThreads + 1, 1000000}) {
    try {
      WorkerPool pool(n);
      FAIL() << n << " threads accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "WorkerPool: " + std::to_string(n) + " threads, expected 0 (all cores) or 1 to 4096");
    }
  }
}

TEST(WorkerPool, APollTimeOutOfRangeIsRefused) {
  for (long us : {-1L, 1000001L}) {
    try {
      WorkerPool pool(2, std::chrono::microseconds(us));
      FAIL() << us << " us accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "WorkerPool: a poll of " + std::to_string(us) + " us, expected 0 (sleep at once) to 1000000 us");
    }
  }
}

// With the threads polling between calls (the default), sleeping at once
// (poll 0), and calls far apart (the threads asleep after their poll).
class WorkerPoolPolls : public ::testing::TestWithParam<long> {};
INSTANTIATE_TEST_SUITE_P(PollTimes, WorkerPoolPolls, ::testing::Values(200L, 0L, 50L));

TEST_P(WorkerPoolPolls, RunsEveryItemOnceAndIsReused) {
  WorkerPool pool(3, std::chrono::microseconds(GetParam()));
  EXPECT_EQ(pool.size(), 3);
  for (int round = 0; round < 200; ++round) {
    if (round % 50 == 49) std::this_thread::sleep_for(std::chrono::microseconds(2 * GetParam() + 100));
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

// Worker 0 is the calling thread and each other worker one started thread
// of its own: a pool of one starts none and runs every item on the caller,
// in item order (also in a child of fork(), where there is no thread to
// miss); with three, worker 0 is the caller and workers 1 and 2 two other
// threads, each the same thread in every call.
TEST(WorkerPool, WorkerZeroIsTheCaller) {
  const std::thread::id caller = std::this_thread::get_id();
  WorkerPool one(1);
  EXPECT_EQ(one.size(), 1);
  std::vector<int> order;
  bool elsewhere = false;
  auto record = [&](int worker, int item) {
    elsewhere = elsewhere || worker != 0 || std::this_thread::get_id() != caller;
    order.push_back(item);
  };
  one.run(5, record);
  EXPECT_FALSE(elsewhere);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  auto failing = [&](int, int item) {
    order.push_back(item);
    if (item == 1 || item == 3) throw std::runtime_error("item " + std::to_string(item) + " failed");
  };
  order.clear();
  try {
    one.run(5, failing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 1 failed");  // the first, after every item ran
  }
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);
    int hits = 0;
    one.run(3, [&](int, int) { ++hits; });
    _exit(hits == 3 ? 0 : 2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "a one-worker pool did not run its items in a child of fork()";

  WorkerPool three(3, std::chrono::microseconds(0));
  std::vector<std::vector<std::thread::id>> seen(3);  // slot w written by worker w alone
  for (int call = 0; call < 20; ++call)
    three.run(12, [&](int worker, int) {
      const std::thread::id id = std::this_thread::get_id();
      if (std::find(seen[worker].begin(), seen[worker].end(), id) == seen[worker].end()) seen[worker].push_back(id);
      std::this_thread::sleep_for(std::chrono::microseconds(100));  // slow items: the others wake and take some
    });
  EXPECT_EQ(seen[0], std::vector<std::thread::id>{caller});
  for (int w = 1; w < 3; ++w) {
    ASSERT_LE(seen[w].size(), 1u) << "worker " << w << " ran on more than one thread";
    if (!seen[w].empty()) {
      EXPECT_NE(seen[w][0], caller) << "worker " << w;
    }
  }
  if (!seen[1].empty() && !seen[2].empty()) {
    EXPECT_NE(seen[1][0], seen[2][0]);
  }
  EXPECT_FALSE(seen[1].empty() && seen[2].empty()) << "no started thread took an item in 20 calls of 12 x 100 us";
}

// Worker 0 (the caller) throwing in a pool of three: every item still runs
// once and its exception comes back. A call from one of the items, or from
// another thread during a call, is refused (before, the first would have
// dropped items and the second mixed two calls' items), and so is a count
// whose claims would overflow.
TEST(WorkerPool, OneCallAtATime) {
  WorkerPool pool(3);
  std::vector<std::atomic<int>> hits(30);
  try {
    pool.run(30, [&](int worker, int item) {
      ++hits[item];
      if (worker == 0) throw std::runtime_error("worker 0 failed");
    });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "worker 0 failed");
  }
  for (int i = 0; i < 30; ++i) EXPECT_EQ(hits[i].load(), 1) << "item " << i;

  const std::string refusal =
      "WorkerPool: run() called while the pool runs a call (from one of its items, or from another thread at the same "
      "time); a pool runs one call at a time";
  std::atomic<int> outer{0};
  try {
    pool.run(4, [&](int, int item) {
      ++outer;
      if (item == 0) pool.run(2, [](int, int) {});
    });
    FAIL() << "the nested call was not refused";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), refusal);
  }
  EXPECT_EQ(outer.load(), 4);

  std::atomic<bool> inside{false}, tried{false};
  std::string other;
  std::thread second([&] {
    while (!inside) std::this_thread::yield();
    try {
      pool.run(1, [](int, int) {});
      other = "no error";
    } catch (const std::logic_error& e) {
      other = e.what();
    }
    tried = true;
  });
  pool.run(1, [&](int, int) {
    inside = true;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!tried && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  });
  second.join();
  EXPECT_EQ(other, refusal);
  std::atomic<int> after{0};
  pool.run(5, [&](int, int) { ++after; });  // refused calls leave the pool working
  EXPECT_EQ(after.load(), 5);

  for (int workers : {1, 3}) {
    WorkerPool p(workers);
    const int most = std::numeric_limits<int>::max() - workers;
    try {
      p.run(most + 1, [](int, int) {});
      FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "WorkerPool: " + std::to_string(most + 1) + " items, expected at most " + std::to_string(most));
    }
  }
}

// A pool copied into a child of fork() has no threads there: run() says so
// (before, it waited forever), the destructor leaves it alone, and a new pool
// made in the child works. The child reports by its exit status; an alarm
// ends it if anything waits.
TEST(WorkerPool, InAChildOfForkItSaysToMakeANewPool) {
  WorkerPool pool(2);
  std::atomic<int> hits{0};
  auto count = [&](int, int) { ++hits; };
  pool.run(4, count);  // the threads are running when the process forks
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);
    int status = 0;
    try {
      pool.run(4, count);
      status = 2;  // no error
    } catch (const std::logic_error& e) {
      if (std::string(e.what()) !=
          "WorkerPool: used in a child of fork(), where its 1 started thread does not exist (it runs in the parent "
          "process); make a new WorkerPool in the child")
        status = 3;
    }
    {
      WorkerPool fresh(2);
      hits = 0;
      fresh.run(6, count);
      if (hits.load() != 6) status = 4;
    }
    pool.~WorkerPool();  // leaves the parent's threads alone and returns (_exit runs no destructor again)
    _exit(status);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child did not exit (signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0)
                                 << ": it waited until the alarm)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: no error, 3: another message, 4: a new pool in the child failed";
  hits = 0;
  pool.run(5, count);  // the parent's pool is untouched
  EXPECT_EQ(hits.load(), 5);
}

}  // namespace
}  // namespace hybridyn::test
