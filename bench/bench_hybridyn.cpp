// hybridyn benchmarks (Google Benchmark). Run: build/bin/hybridyn_bench
// Each per-sample benchmark runs on a fixed state of the alpha case study;
// baselines are in the same run (Newton-Euler, inverse dynamics from M, h, g).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <thread>
#include <vector>

#include "derive.hpp"
#include "emit.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/batch_dynamics.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/prs3/forward_kinematics.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/models.hpp"
#include "hybridyn/prs3/newton_euler.hpp"
#include "hybridyn/small_inverse.hpp"
#include "hybridyn/small_inverse_lanes.hpp"
#include "hybridyn/written_kkt_comparison.hpp"

namespace {

using namespace hybridyn;

struct Fixture {
  Model m{models::prs3_rrp()};
  HybridStructure s = prs3_rrp_structure(m);
  CaseSample x = case_sample(m, s, CaseStudy::Alpha, 30.0);
  static Fixture& get() {
    static Fixture f;
    return f;
  }
};

// Every generated function, one call.
void GeneratedCall(benchmark::State& st, hybridyn::GeneratedFunction fn, int outputs) {
  Fixture& f = Fixture::get();
  std::vector<double> out(std::max(outputs, 1));
  const double* p = f.m.evaluation_parameters().data();
  for (auto _ : st) {
    fn(f.x.q.data(), f.x.qd.data(), f.x.qdd.data(), p, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void InverseDynamics(benchmark::State& st) {
  Fixture& f = Fixture::get();
  InverseDynamicsWorkspace ws(f.m);
  InverseDynamicsResult r;
  for (auto _ : st) {
    inverse_dynamics(f.m, f.x.q, f.x.qd, f.x.qdd, ws, r);
    benchmark::DoNotOptimize(r.efforts.data());
  }
}
BENCHMARK(InverseDynamics);

void InverseDynamicsNewtonEuler(benchmark::State& st) {
  Fixture& f = Fixture::get();
  for (auto _ : st) {
    NewtonEulerResult r = inverse_dynamics_newton_euler(f.m, f.x.q, f.x.qd, f.x.qdd);
    benchmark::DoNotOptimize(r.efforts.data());
  }
}
BENCHMARK(InverseDynamicsNewtonEuler);

// Baseline: tau assembled from the separately generated M, h and g, then the
// same solve for efforts and multipliers.
void InverseDynamicsFromMassMatrix(benchmark::State& st) {
  Fixture& f = Fixture::get();
  InverseDynamicsWorkspace ws(f.m);
  InverseDynamicsResult r;
  RowMatrix M(12, 12);
  Eigen::VectorXd h(12), g(12);
  for (auto _ : st) {
    mass_matrix(f.m, f.x.q, M);
    velocity_product(f.m, f.x.q, f.x.qd, h);
    gravity(f.m, f.x.q, g);
    ws.tau.noalias() = M * f.x.qdd;
    ws.tau += h + g;
    constraint_jacobian(f.m, f.x.q, ws.J);
    solve_efforts(f.m, ws, r);
    benchmark::DoNotOptimize(r.efforts.data());
  }
}
BENCHMARK(InverseDynamicsFromMassMatrix);

// The 6 x 6 inverse of inverse dynamics (small_inverse.hpp) on 64 random
// matrices in turn: the pivot rows change from call to call, as along a
// sweep, where InverseDynamics's one state lets a branch predictor learn them.
void SmallInverse6(benchmark::State& st) {
  std::vector<Eigen::Matrix<double, 6, 6>> A(64);
  std::srand(7);
  for (auto& a : A) a.setRandom();
  Eigen::Matrix<double, 6, 6> X;
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(small_inverse<6>(A[k], X));
    benchmark::ClobberMemory();
    k = (k + 1) % A.size();
  }
}
BENCHMARK(SmallInverse6);

// small_inverse_lanes on kLanes of the same 64 matrices at once (lane l the
// matrix after lane l - 1's: the lanes choose different pivot rows), per
// matrix: items_per_second against SmallInverse6's 1 / time.
void SmallInverse6Lanes(benchmark::State& st) {
  std::vector<Eigen::Matrix<double, 6, 6>> A(64);
  std::srand(7);
  for (auto& a : A) a.setRandom();
  std::vector<std::array<std::array<Lane, 6>, 6>> lanes(A.size());
  for (std::size_t k = 0; k < A.size(); ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int l = 0; l < kLanes; ++l) lanes[k][i][j][l] = A[(k + l) % A.size()](i, j);
  Lane a[6][6], X[6][6];
  std::size_t k = 0;
  for (auto _ : st) {
    std::memcpy(a, lanes[k].data(), sizeof a);
    benchmark::DoNotOptimize(small_inverse_lanes<6>(a, X));
    benchmark::ClobberMemory();
    k = (k + 1) % A.size();
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * kLanes);
}
BENCHMARK(SmallInverse6Lanes);

void forward_dynamics_rhs(benchmark::State& st, KktSolver solver) {
  Fixture& f = Fixture::get();
  ForwardDynamicsWorkspace ws(f.m);
  Eigen::VectorXd u = inverse_dynamics(f.m, f.x.q, f.x.qd, f.x.qdd).efforts, qdd(12), lambda(6);
  ForwardDynamicsOptions o;
  o.kkt_solver = solver;
  for (auto _ : st) {
    forward_dynamics(f.m, f.x.q, f.x.qd, u, ws, qdd, lambda, o);
    benchmark::DoNotOptimize(qdd.data());
  }
  if (ws.solved_by != solver) st.SkipWithError("the KKT solve fell back to another factorization");
}
void ForwardDynamicsRhs(benchmark::State& st) { forward_dynamics_rhs(st, KktSolver::Structured); }
// The same where the structured solve's condition bound does not prove the
// limit, so that the kappa_1 estimate runs (as near a singular configuration):
// the limit between the estimate and the bound at this state (their
// geometric mean).
void ForwardDynamicsRhsEstimated(benchmark::State& st) {
  Fixture& f = Fixture::get();
  ForwardDynamicsWorkspace ws(f.m);
  Eigen::VectorXd u = inverse_dynamics(f.m, f.x.q, f.x.qd, f.x.qdd).efforts, qdd(12), lambda(6);
  forward_dynamics(f.m, f.x.q, f.x.qd, u, ws, qdd, lambda);
  const double bound = ws.condition_bound;
  ForwardDynamicsOptions o;
  o.max_condition = 0.5;  // below every kappa_1: refused, with the estimate
  double estimate = NAN;
  try {
    forward_dynamics(f.m, f.x.q, f.x.qd, u, ws, qdd, lambda, o);
  } catch (const SingularConfigurationError& e) {
    estimate = e.condition();
  }
  if (!(estimate * 2 < bound)) {
    st.SkipWithError("no room between the estimate and the bound at this state");
    return;
  }
  o.max_condition = std::sqrt(estimate * bound);
  for (auto _ : st) {
    forward_dynamics(f.m, f.x.q, f.x.qd, u, ws, qdd, lambda, o);
    benchmark::DoNotOptimize(qdd.data());
  }
  if (!ws.condition_estimated) st.SkipWithError("the condition estimate did not run");
}
// Baseline: the same right-hand side with the general partial-pivot LU of K.
void ForwardDynamicsRhsLu(benchmark::State& st) { forward_dynamics_rhs(st, KktSolver::Lu); }
BENCHMARK(ForwardDynamicsRhs);
BENCHMARK(ForwardDynamicsRhsLu);
BENCHMARK(ForwardDynamicsRhsEstimated);

// A sketch, not a product path: a lower bound of what a
// coordinate-partitioning (null-space) forward dynamics would cost for this
// robot, the next step issue 14 considered for its 1 us target. The same
// dynamics_terms call and right-hand side as ForwardDynamicsRhs, then, with
// q = (q_i, q_d) split into the actuated coordinates and the others:
// partial-pivot LU of J_d (nc x nc), X = -J_d^-1 J_i (only for the
// independent coordinates the constraints depend on, loop_coordinates: J's
// other columns are structurally zero), the reduced mass matrix S^T M S
// (S = [I; X]), its LDL^T, qdd, and lambda from J_d^T lambda = (M qdd - f)_d.
// No equilibration, no refinement step, no condition bound, no checks, no
// fallback where J_d is singular: each would add to it. Its sizes are
// compile-time constants (the loops unroll), the product's are the model's at
// run time: part of any gap is that, not the algorithm. Counter
// qdd_difference: max |qdd - the product's qdd| over max |qdd| at the case
// state (the product's solve is refined; this one is not).
template <int NQ, int NC>
struct NullSpaceSketch {
  static constexpr int NI = NQ - NC;
  int independent[NI], dependent[NC];
  int loop_independent[NI], nloop = 0;  // loop: J's column not zero
  bool loop[NI];
  explicit NullSpaceSketch(const Model& m) {
    std::vector<bool> actuated(NQ, false);
    for (int i = 0; i < NI; ++i) actuated[independent[i] = m.generated().actuated_coordinates[i]] = true;
    for (int i = 0, k = 0; i < NQ; ++i)
      if (!actuated[i]) dependent[k++] = i;
    for (int k = 0; k < NI; ++k) {
      loop[k] = m.generated().loop_coordinates[independent[k]];
      if (loop[k]) loop_independent[nloop++] = k;
    }
  }
  // M (NQ x NQ) and J (NC x NQ) row-major, f the generalized forces (NQ), b = -Jdot qd (NC).
  void solve(const double* M, const double* J, const double* f, const double* b, double* qdd, double* lambda) const {
    double a[NC][NC], x[NI][NC], s[NC], inv[NC];  // a: J_d column-major, then its LU; x: the columns of X
    int perm[NC];
    for (int r = 0; r < NC; ++r) {
      perm[r] = r;
      for (int c = 0; c < NC; ++c) a[c][r] = J[r * NQ + dependent[c]];
      for (int k = 0; k < NI; ++k) x[k][r] = -J[r * NQ + independent[k]];
      s[r] = b[r];
    }
    for (int j = 0; j < NC; ++j) {
      int p = j;
      for (int r = j + 1; r < NC; ++r)
        if (std::abs(a[j][r]) > std::abs(a[j][p])) p = r;
      if (p != j) {
        for (int c = 0; c < NC; ++c) std::swap(a[c][j], a[c][p]);
        for (int k = 0; k < NI; ++k) std::swap(x[k][j], x[k][p]);
        std::swap(perm[j], perm[p]);
        std::swap(s[j], s[p]);
      }
      inv[j] = 1.0 / a[j][j];
      for (int r = j + 1; r < NC; ++r) {
        const double l = a[j][r] *= inv[j];
        for (int c = j + 1; c < NC; ++c) a[c][r] -= l * a[c][j];
        for (int q = 0; q < nloop; ++q) x[loop_independent[q]][r] -= l * x[loop_independent[q]][j];
        s[r] -= l * s[j];
      }
    }
    for (int r = NC - 1; r >= 0; --r) {
      for (int c = r + 1; c < NC; ++c) {
        for (int q = 0; q < nloop; ++q) x[loop_independent[q]][r] -= a[c][r] * x[loop_independent[q]][c];
        s[r] -= a[c][r] * s[c];
      }
      for (int q = 0; q < nloop; ++q) x[loop_independent[q]][r] *= inv[r];
      s[r] *= inv[r];
    }
    // M S by columns (a free coordinate's column of S is a unit vector), then S^T M S and S^T (f - M s).
    double MS[NI][NQ], Mr[NI][NI], fr[NI], g[NQ];
    for (int k = 0; k < NI; ++k)
      for (int i = 0; i < NQ; ++i) {
        double v = M[i * NQ + independent[k]];
        if (loop[k])
          for (int d = 0; d < NC; ++d) v += M[i * NQ + dependent[d]] * x[k][d];
        MS[k][i] = v;
      }
    for (int i = 0; i < NQ; ++i) {
      double v = f[i];
      for (int d = 0; d < NC; ++d) v -= M[i * NQ + dependent[d]] * s[d];
      g[i] = v;
    }
    for (int i = 0; i < NI; ++i) {
      for (int k = 0; k <= i; ++k) {
        double v = MS[k][independent[i]];
        for (int d = 0; d < NC; ++d) v += x[i][d] * MS[k][dependent[d]];
        Mr[i][k] = v;
      }
      double v = g[independent[i]];
      for (int d = 0; d < NC; ++d) v += x[i][d] * g[dependent[d]];
      fr[i] = v;
    }
    double dd[NI], id[NI], y[NI];
    for (int j = 0; j < NI; ++j) {
      double v = Mr[j][j];
      for (int k = 0; k < j; ++k) v -= Mr[j][k] * Mr[j][k] * dd[k];
      dd[j] = v;
      id[j] = 1.0 / v;
      for (int i = j + 1; i < NI; ++i) {
        double w = Mr[i][j];
        for (int k = 0; k < j; ++k) w -= Mr[i][k] * Mr[j][k] * dd[k];
        Mr[i][j] = w * id[j];
      }
    }
    for (int i = 0; i < NI; ++i) {
      double v = fr[i];
      for (int k = 0; k < i; ++k) v -= Mr[i][k] * y[k];
      y[i] = v;
    }
    for (int i = NI - 1; i >= 0; --i) {
      double v = y[i] * id[i];
      for (int k = i + 1; k < NI; ++k) v -= Mr[k][i] * y[k];
      y[i] = v;
    }
    for (int k = 0; k < NI; ++k) qdd[independent[k]] = y[k];
    for (int d = 0; d < NC; ++d) {
      double v = s[d];
      for (int k = 0; k < NI; ++k) v += x[k][d] * y[k];
      qdd[dependent[d]] = v;
    }
    // J_d = P^T L U: J_d^T lambda = r is U^T L^T (P lambda) = r.
    double r[NC];
    for (int c = 0; c < NC; ++c) {
      double v = -f[dependent[c]];
      for (int j = 0; j < NQ; ++j) v += M[dependent[c] * NQ + j] * qdd[j];
      r[c] = v;
    }
    for (int c = 0; c < NC; ++c) {
      double v = r[c];
      for (int k = 0; k < c; ++k) v -= a[c][k] * r[k];
      r[c] = v * inv[c];
    }
    for (int c = NC - 1; c >= 0; --c)
      for (int k = c + 1; k < NC; ++k) r[c] -= a[c][k] * r[k];
    for (int c = 0; c < NC; ++c) lambda[perm[c]] = r[c];
  }
};
void ForwardDynamicsRhsNullSpaceSketch(benchmark::State& st) {
  Fixture& f = Fixture::get();
  constexpr int nq = 12, nc = 6;
  if (f.m.nq() != nq || f.m.nc() != nc || f.m.nu() != nq - nc || f.m.has_friction() || f.m.has_forces()) {
    st.SkipWithError("the sketch is written for the 3PRS-RRP's sizes, without friction or force elements");
    return;
  }
  const NullSpaceSketch<nq, nc> sketch(f.m);
  const Eigen::VectorXd u = inverse_dynamics(f.m, f.x.q, f.x.qd, f.x.qdd).efforts;
  const DynamicsTermsLayout at = dynamics_terms_layout(f.m);
  Eigen::VectorXd terms(dynamics_terms_size(f.m));
  double rhs[nq], b[nc], qdd[nq], lambda[nc];
  auto call = [&] {
    dynamics_terms(f.m, f.x.q, f.x.qd, terms);
    const double* t = terms.data();
    for (int i = 0; i < nq; ++i) rhs[i] = -t[at.h + i] - t[at.g + i];
    for (int i = 0; i < nq - nc; ++i) rhs[f.m.generated().actuated_coordinates[i]] += u[i];
    for (int i = 0; i < nc; ++i) b[i] = -t[at.bias + i];
    sketch.solve(t + at.M, t + at.J, rhs, b, qdd, lambda);
  };
  call();
  const ForwardDynamicsResult product = forward_dynamics(f.m, f.x.q, f.x.qd, u);
  const Eigen::Map<const Eigen::VectorXd> mine(qdd, nq);
  st.counters["qdd_difference"] = (mine - product.qdd).cwiseAbs().maxCoeff() / product.qdd.cwiseAbs().maxCoeff();
  for (auto _ : st) {
    call();
    benchmark::DoNotOptimize(qdd);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(ForwardDynamicsRhsNullSpaceSketch);

// The KKT factorization, solve and refinement step the generator writes out
// for a model's sparsity (kkt_factor_and_solve) against the runtime's loops
// (the same descriptor without it): ForwardDynamicsKkt/<model>/written and
// /loops, on each shipped model whose factorization is written out, at a
// state near its reference pose (projected onto the constraints), at rest,
// every effort 0.3.
void ForwardDynamicsKkt(benchmark::State& st, const GeneratedModel* g, bool written) {
  const GeneratedModel loops = without_written_kkt(*g);
  const Model m(written ? *g : loops);
  Eigen::VectorXd q = m.reference_pose(), qd = Eigen::VectorXd::Zero(m.nq());
  for (int i = 0; i < q.size(); ++i) q[i] += 0.03 * std::sin(1.7 * i + 0.4);
  project_onto_constraints(m, q, qd);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(m.nu(), 0.3);
  ForwardDynamicsWorkspace ws(m);
  Eigen::VectorXd qdd(m.nq()), lambda(m.nc());
  for (auto _ : st) {
    forward_dynamics(m, q, qd, u, ws, qdd, lambda);
    benchmark::DoNotOptimize(qdd.data());
  }
  if (ws.solved_by != KktSolver::Structured) st.SkipWithError("the KKT solve fell back to the LU");
}

void IntegratorStep(benchmark::State& st) {
  namespace odeint = boost::numeric::odeint;
  Fixture& f = Fixture::get();
  ForwardDynamicsWorkspace ws(f.m);
  Eigen::VectorXd u = inverse_dynamics(f.m, f.x.q, f.x.qd, f.x.qdd).efforts, q(12), qd(12), qdd(12), lambda(6);
  using State = std::vector<double>;
  auto sys = [&](const State& x, State& dx, double) {
    q = Eigen::Map<const Eigen::VectorXd>(x.data(), 12);
    qd = Eigen::Map<const Eigen::VectorXd>(x.data() + 12, 12);
    forward_dynamics(f.m, q, qd, u, ws, qdd, lambda);
    for (int i = 0; i < 12; ++i) {
      dx[i] = qd[i];
      dx[12 + i] = qdd[i];
    }
  };
  odeint::runge_kutta_cash_karp54<State> stepper;
  State x0(24);
  for (int i = 0; i < 12; ++i) {
    x0[i] = f.x.q[i];
    x0[12 + i] = f.x.qd[i];
  }
  State x = x0;
  for (auto _ : st) {
    x = x0;
    stepper.do_step(sys, x, 0.0, 1e-3);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(IntegratorStep);

// From the previous sample's solution (0.1 s earlier on the sweep).
void ForwardKinematics(benchmark::State& st) {
  Fixture& f = Fixture::get();
  CaseSample prev = case_sample(f.m, f.s, CaseStudy::Alpha, 29.9);
  Eigen::VectorXd a(6);
  for (int i = 0; i < 6; ++i) a[i] = f.x.q[f.s.actuated[i]];
  for (auto _ : st) {
    ForwardKinematicsResult r = forward_kinematics(f.m, f.s, a, prev.q);
    benchmark::DoNotOptimize(r.q.data());
  }
}
BENCHMARK(ForwardKinematics);

// A whole alpha sweep (0.1 s step up to 51.8 deg): kinematics and inverse dynamics per sample.
void sweep(const Model& m, const HybridStructure& s, int from, int to, int stride, double& sink) {
  InverseDynamicsWorkspace ws(m);
  InverseDynamicsResult r;
  for (int k = from; k < to; k += stride) {
    CaseSample x = case_sample(m, s, CaseStudy::Alpha, 0.1 * k);
    inverse_dynamics(m, x.q, x.qd, x.qdd, ws, r);
    sink += r.efforts[0];
  }
}
void CaseSweepOneCore(benchmark::State& st) {
  Fixture& f = Fixture::get();
  double sink = 0;
  for (auto _ : st) sweep(f.m, f.s, 0, 519, 1, sink);
  benchmark::DoNotOptimize(sink);
  st.SetItemsProcessed(st.iterations() * 519);
}
BENCHMARK(CaseSweepOneCore)->Unit(benchmark::kMillisecond);
void CaseSweepAllCores(benchmark::State& st) {
  Fixture& f = Fixture::get();
  static WorkerPool pool;  // threads started once, outside the timed loop
  const int n = pool.size();
  std::vector<double> sinks(n);
  auto work = [&](int, int i) { sweep(f.m, f.s, i, 519, n, sinks[i]); };
  for (auto _ : st) pool.run(n, work);
  benchmark::DoNotOptimize(sinks.data());
  st.SetItemsProcessed(st.iterations() * 519);
  st.counters["threads"] = n;
}
BENCHMARK(CaseSweepAllCores)->Unit(benchmark::kMillisecond)->UseRealTime();

// One call of a 2-worker pool (the caller and one started thread), 8 items
// of busy work of item_us each (with 5 us, 20 us of wall time if both were
// always ready), its thread polling between calls (the default,
// kDefaultWorkerPoll) or sleeping at once (poll 0): what handing a call to a
// sleeping thread costs.
void WorkerPoolCall(benchmark::State& st) {
  static WorkerPool polling(2), sleeping(2, std::chrono::microseconds(0));
  WorkerPool& pool = st.range(0) ? polling : sleeping;
  const auto item = std::chrono::microseconds(st.range(1));
  auto work = [&](int, int) {
    const auto until = std::chrono::steady_clock::now() + item;
    while (std::chrono::steady_clock::now() < until) {
    }
  };
  for (auto _ : st) pool.run(8, work);
}
BENCHMARK(WorkerPoolCall)
    ->ArgNames({"polling", "item_us"})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 5})
    ->Args({0, 5})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// Batches of 518 states of the alpha sweep (one row each, t = 0.05 s, 0.15 s,
// ...: between the sweep's samples, so not at the home pose, where a
// coordinate has no inertia and forward dynamics refuses): throughput in
// samples per second (items_per_second), on the calling thread and on a
// worker pool started once.
constexpr int kBatch = 518;
struct BatchStates {
  RowMatrix q, qd, qdd, u;
  static BatchStates& get() {
    static BatchStates b = [] {
      Fixture& f = Fixture::get();
      BatchStates s{RowMatrix(kBatch, 12), RowMatrix(kBatch, 12), RowMatrix(kBatch, 12), RowMatrix(kBatch, 6)};
      for (int k = 0; k < kBatch; ++k) {
        CaseSample x = case_sample(f.m, f.s, CaseStudy::Alpha, 0.05 + 0.1 * k);
        s.q.row(k) = x.q.transpose();
        s.qd.row(k) = x.qd.transpose();
        s.qdd.row(k) = x.qdd.transpose();
        s.u.row(k) = inverse_dynamics(f.m, x.q, x.qd, x.qdd).efforts.transpose();
      }
      return s;
    }();
    return b;
  }
};
// One batch benchmark body: Workspace for the model and pool, an output of
// out_cols per row beside the multipliers, and call(model, states, ws, out,
// multipliers, pool) the batch function.
template <class Workspace, class Call>
void batch_bench(benchmark::State& st, WorkerPool* pool, int out_cols, Call call) {
  Fixture& f = Fixture::get();
  BatchStates& b = BatchStates::get();
  Workspace ws(f.m, pool);
  RowMatrix out(kBatch, out_cols), lambda(kBatch, 6);
  for (auto _ : st) {
    call(f.m, b, ws, out, lambda, pool);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * kBatch);
}
void inverse_dynamics_batch_bench(benchmark::State& st, WorkerPool* pool) {
  batch_bench<InverseDynamicsBatchWorkspace>(
      st, pool, 6, [](const Model& m, BatchStates& b, auto& ws, RowMatrix& efforts, RowMatrix& lambda, WorkerPool* p) {
        inverse_dynamics_batch(m, b.q, b.qd, b.qdd, ws, efforts, lambda, {}, p);
      });
}
void forward_dynamics_batch_bench(benchmark::State& st, WorkerPool* pool) {
  batch_bench<ForwardDynamicsBatchWorkspace>(
      st, pool, 12, [](const Model& m, BatchStates& b, auto& ws, RowMatrix& qdd, RowMatrix& lambda, WorkerPool* p) {
        forward_dynamics_batch(m, b.q, b.qd, b.u, ws, qdd, lambda, {}, p);
      });
}
WorkerPool& bench_pool() {
  static WorkerPool pool;
  return pool;
}
void InverseDynamicsBatch(benchmark::State& st) { inverse_dynamics_batch_bench(st, nullptr); }
void InverseDynamicsBatchAllCores(benchmark::State& st) { inverse_dynamics_batch_bench(st, &bench_pool()); }
void ForwardDynamicsRhsBatch(benchmark::State& st) { forward_dynamics_batch_bench(st, nullptr); }
void ForwardDynamicsRhsBatchAllCores(benchmark::State& st) { forward_dynamics_batch_bench(st, &bench_pool()); }
BENCHMARK(InverseDynamicsBatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(InverseDynamicsBatchAllCores)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(ForwardDynamicsRhsBatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(ForwardDynamicsRhsBatchAllCores)->Unit(benchmark::kMicrosecond)->UseRealTime();

void Generation(benchmark::State& st) {
  gen::Model model = gen::load_model(std::string(HYBRIDYN_SOURCE_DIR) + "/models/3prs_rrp.yaml");
  for (auto _ : st) {
    gen::Derivation d = gen::derive(model, gen::Options{});
    gen::FileSet files = gen::emit(d);
    benchmark::DoNotOptimize(files.size());
  }
}
BENCHMARK(Generation)->Unit(benchmark::kMillisecond)->Iterations(3);

// The library's own display reporter (so --benchmark_format=json|csv|console
// and the other standard flags behave as documented), and in addition, on
// standard error after the run, a table of medians with the ratios to the
// baselines of the same run.
class RatioReporter : public benchmark::BenchmarkReporter {
 public:
  explicit RatioReporter(benchmark::BenchmarkReporter* display) : display_(display) {}
  bool ReportContext(const Context& context) override { return display_->ReportContext(context); }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      const std::string name = r.benchmark_name();
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      const bool single = r.run_type == Run::RT_Iteration && r.repetitions <= 1;
      if (median || single) {
        std::string base = r.run_name.function_name;
        medians_[base] = r.GetAdjustedRealTime() * to_ns(r.time_unit);
        order_.push_back(base);
      }
    }
    display_->ReportRuns(runs);
  }
  void Finalize() override {
    display_->Finalize();
    auto get = [&](const std::string& n) { return medians_.count(n) ? medians_[n] : NAN; };
    std::fprintf(stderr, "\nmedians (ns) and ratios, same run:\n");
    // By name: with --benchmark_enable_random_interleaving the reports come in
    // a random order.
    std::vector<std::string> names = order_;
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const auto& n : names) std::fprintf(stderr, "  %-44s %14.1f\n", n.c_str(), get(n));
    const double id = get("InverseDynamics");
    std::fprintf(stderr, "  Newton-Euler / generated inverse dynamics:            %.1fx\n",
                 get("InverseDynamicsNewtonEuler") / id);
    std::fprintf(stderr, "  from M, h, g / generated tau inverse dynamics:        %.2fx\n",
                 get("InverseDynamicsFromMassMatrix") / id);
    const double separate = get("Generated/mass_matrix") + get("Generated/velocity_product") + get("Generated/gravity") +
                            get("Generated/constraint_jacobian") + get("Generated/constraint_bias");
    std::fprintf(stderr, "  generated M + h + g + J + Jdot qd (sum of calls):     %.1f ns\n", separate);
    std::fprintf(stderr, "  that sum / one dynamics_terms call:                   %.2fx\n", separate / get("Generated/dynamics_terms"));
    std::fprintf(stderr, "  tau + J (two calls) / one inverse_dynamics_terms call: %.2fx\n",
                 (get("Generated/inverse_dynamics") + get("Generated/constraint_jacobian")) /
                     get("Generated/inverse_dynamics_terms"));
    // Throughput of the batches against one call per sample (same run):
    // above 1 the batch (or its threads) pays.
    std::fprintf(stderr, "  inverse dynamics batch / single calls (throughput):  %.2fx (1 thread), %.2fx (all cores)\n",
                 id * kBatch / get("InverseDynamicsBatch"), id * kBatch / get("InverseDynamicsBatchAllCores"));
    const double fd = get("ForwardDynamicsRhs");
    std::fprintf(stderr, "  forward dynamics, LU of K / structured KKT solve:     %.2fx\n", get("ForwardDynamicsRhsLu") / fd);
    std::fprintf(stderr, "  forward dynamics, with the kappa_1 estimate / bound:  %.2fx\n",
                 get("ForwardDynamicsRhsEstimated") / fd);
    std::fprintf(stderr, "  forward dynamics batch / single calls (throughput):  %.2fx (1 thread), %.2fx (all cores)\n",
                 fd * kBatch / get("ForwardDynamicsRhsBatch"), fd * kBatch / get("ForwardDynamicsRhsBatchAllCores"));
    // The written KKT code against the runtime's loops, model by model.
    for (const models::ShippedModel& s : models::shipped()) {
      const std::string k = std::string("ForwardDynamicsKkt/") + s.name;
      if (medians_.count(k + "/written") && medians_.count(k + "/loops"))
        std::fprintf(stderr, "  forward dynamics of %s, loops / written KKT code:%*s%.2fx\n", s.name,
                     static_cast<int>(std::max<std::size_t>(1, 18 - std::strlen(s.name))), "",
                     get(k + "/loops") / get(k + "/written"));
    }
  }

 private:
  static double to_ns(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond: return 1;
      case benchmark::kMicrosecond: return 1e3;
      case benchmark::kMillisecond: return 1e6;
      default: return 1e9;
    }
  }
  benchmark::BenchmarkReporter* display_;  // the library's (static, not owned)
  std::map<std::string, double> medians_;
  std::vector<std::string> order_;
};

}  // namespace

int main(int argc, char** argv) {
  const GeneratedModel& g = models::prs3_rrp();
  const struct {
    const char* name;
    hybridyn::GeneratedFunction fn;
    int out;
  } fns[] = {{"Generated/inverse_dynamics", g.inverse_dynamics, g.nq},
             {"Generated/inverse_dynamics_terms", g.inverse_dynamics_terms, g.nq + g.nc * g.nq},
             {"Generated/dynamics_terms", g.dynamics_terms, g.nq * g.nq + 2 * g.nq + g.nc * g.nq + g.nc},
             {"Generated/mass_matrix", g.mass_matrix, g.nq * g.nq},
             {"Generated/velocity_product", g.velocity_product, g.nq},
             {"Generated/gravity", g.gravity, g.nq},
             {"Generated/constraint_jacobian", g.constraint_jacobian, g.nc * g.nq},
             {"Generated/constraint_bias", g.constraint_bias, g.nc},
             {"Generated/constraints", g.constraints, g.nc},
             {"Generated/points", g.points, 3 * g.npoints},
             {"Generated/frames", g.frames, 12 * g.nframes},
             {"Generated/derived", g.derived, g.nderived},
             {"Generated/frame_jacobians", g.frame_jacobians, 6 * g.njacobians * g.nq},
             {"Generated/friction_forces", g.friction_forces, g.nq}};
  for (const auto& f : fns) benchmark::RegisterBenchmark(f.name, GeneratedCall, f.fn, f.out);
  for (const models::ShippedModel& s : models::shipped()) {
    const GeneratedModel* m = &s.get();
    if (m->kkt_factor_and_solve && m->nc > 0)
      for (bool written : {true, false})
        benchmark::RegisterBenchmark(
            (std::string("ForwardDynamicsKkt/") + s.name + (written ? "/written" : "/loops")).c_str(),
            ForwardDynamicsKkt, m, written);
  }
  benchmark::AddCustomContext("model", std::string(g.name) + " (" + g.model_file + ", sha256 " + std::string(g.model_sha256).substr(0, 16) + ")");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(benchmark::CreateDefaultDisplayReporter());  // after Initialize: it reads the flags
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
