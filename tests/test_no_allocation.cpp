// Proves that the per-sample calls allocate nothing: malloc, calloc, realloc
// and operator new are counted (glibc lets a program interpose malloc) while
// the calls run, after one warm-up call. Its own program, so that no test
// framework allocates inside the measured region.
#include <cstdio>
#include <cstdlib>
#include <new>

#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/batch_dynamics.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/prs3/forward_kinematics.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/grid_continuation.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/models.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

static long g_allocations = 0;
static bool g_counting = false;

extern "C" void* malloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, n);
}

namespace {
template <class Fn>
bool no_allocation(const char* what, Fn fn) {
  fn();  // warm up
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 100; ++i) fn();
  g_counting = false;
  std::printf("%-40s %ld heap allocations in 100 calls\n", what, g_allocations);
  return g_allocations == 0;
}
}  // namespace

int main() {
  using namespace hybridyn;
  Model m(models::prs3_rrp());
  HybridStructure s = prs3_rrp_structure(m);
  CaseSample x = case_sample(m, s, CaseStudy::Alpha, 30.0);
  // The counter must see an allocation, or the proof below proves nothing.
  if (no_allocation("self-check: allocating Eigen vectors", [&] {
        Eigen::VectorXd v = Eigen::VectorXd::Constant(100, 1.0);
        std::printf("%s", v.sum() > 0 ? "" : "?");
      })) {
    std::printf("the allocation counter does not work\n");
    return 1;
  }
  bool ok = true;
  {
    InverseDynamicsWorkspace ws(m);
    InverseDynamicsResult r;
    ok &= no_allocation("inverse_dynamics (workspace)", [&] { inverse_dynamics(m, x.q, x.qd, x.qdd, ws, r); });
    Model f = m.with_parameter("c_P", 3.0).with_parameter("c_S", 0.1);
    ok &= no_allocation("inverse_dynamics with friction", [&] { inverse_dynamics(f, x.q, x.qd, x.qdd, ws, r); });
  }
  {
    ForwardDynamicsWorkspace ws(m);
    Eigen::VectorXd u = inverse_dynamics(m, x.q, x.qd, x.qdd).efforts, qdd(m.nq()), lambda(m.nc());
    ok &= no_allocation("forward_dynamics right-hand side", [&] { forward_dynamics(m, x.q, x.qd, u, ws, qdd, lambda); });
    ForwardDynamicsOptions baumgarte;
    baumgarte.stabilization = Stabilization::Baumgarte;
    ok &= no_allocation("forward_dynamics, Baumgarte", [&] { forward_dynamics(m, x.q, x.qd, u, ws, qdd, lambda, baumgarte); });
    Model f = m.with_parameter("c_R", 0.2);
    ok &= no_allocation("forward_dynamics with friction", [&] { forward_dynamics(f, x.q, x.qd, u, ws, qdd, lambda); });
  }
  {
    ForwardKinematicsWorkspace ws(m, s);
    ForwardKinematicsResult r;
    CaseSample prev = case_sample(m, s, CaseStudy::Alpha, 29.9);
    Eigen::VectorXd a(s.actuated.size());
    for (std::size_t i = 0; i < s.actuated.size(); ++i) a[i] = x.q[s.actuated[i]];
    ok &= no_allocation("forward_kinematics from a seed", [&] { forward_kinematics(m, s, a, prev.q, ws, r); });
    CaseSampleWorkspace cw(m, s);
    CaseSample out;
    double t = 10.0;
    ok &= no_allocation("case_sample", [&] { case_sample(m, s, CaseStudy::Beta, t += 0.1, cw, out); });
    case_sample_with_efforts(m, s, CaseStudy::Beta, t, cw, out);  // sizes out's efforts once
    ok &= no_allocation("case_sample_with_efforts",
                        [&] { case_sample_with_efforts(m, s, CaseStudy::Beta, t += 0.1, cw, out); });
  }
  {
    // Batches of 64 rows, on the calling thread and on a pool of 2 threads.
    const int n = 64;
    RowMatrix q(n, m.nq()), qd(n, m.nq()), qdd(n, m.nq()), u(n, m.nu()), e(n, m.nu()), l(n, m.nc()), a(n, m.nq());
    for (int k = 0; k < n; ++k) {
      CaseSample y = case_sample(m, s, CaseStudy::Alpha, 0.05 + 0.5 * k);
      q.row(k) = y.q.transpose();
      qd.row(k) = y.qd.transpose();
      qdd.row(k) = y.qdd.transpose();
      u.row(k) = inverse_dynamics(m, y.q, y.qd, y.qdd).efforts.transpose();
    }
    WorkerPool pool(2);
    for (WorkerPool* p : {static_cast<WorkerPool*>(nullptr), &pool}) {
      InverseDynamicsBatchWorkspace iws(m, p);
      ForwardDynamicsBatchWorkspace fws(m, p);
      ok &= no_allocation(p ? "inverse_dynamics_batch, 2 threads" : "inverse_dynamics_batch",
                          [&] { inverse_dynamics_batch(m, q, qd, qdd, iws, e, l, {}, p); });
      ok &= no_allocation(p ? "forward_dynamics_batch, 2 threads" : "forward_dynamics_batch",
                          [&] { forward_dynamics_batch(m, q, qd, u, fws, a, l, {}, p); });
    }
  }
  {
    // One workspace-map sample: the prescribed-pose solve from a neighbour,
    // both blocks' SVD, the static efforts.
    const PrescribedPose p = prescribed_pose(m, {s.alpha, s.beta, s.qz});
    GridSampleWorkspace ws(m);
    GridSamplingOptions o;
    o.output_nullity = 0;  // the tool frame's inverse test too
    Eigen::VectorXd q = x.q, seed = x.q, efforts(m.nu());
    double fr = 0, ir = 0, res = 0, beta = 0, out = 0;
    for (bool position : {false, true}) {
      o.tool_position_only = position;
      ok &= no_allocation(position ? "workspace map sample, the tool's origin" : "workspace map sample", [&] {
        q = seed;
        q[s.beta] = beta += 1e-3;
        evaluate_grid_sample(m, p, q, ws, o, fr, ir, res, efforts, &out);
      });
      // The whole twist: regular with the platform tilted (its origin alone
      // leaves 3 generic null directions, not the 0 assumed here: ratio 0).
      if (!position && !(out > 0)) std::printf("workspace map sample: the tool's ratio %g, expected > 0\n", out), ok = false;
    }
    // A tall S (the delta: 3 loop rows and the platform's 6 over 6 coordinates).
    const Model d(models::delta());
    const CoordinateRoles dr = coordinate_roles(d);
    const PrescribedPose dp = prescribed_pose(d, dr.actuated);
    GridSampleWorkspace dws(d);
    GridSamplingOptions dop;
    dop.output_nullity = 0;
    Eigen::VectorXd dq = d.reference_pose(), dseed = dq, de(d.nu());
    double t1 = 0;
    ok &= no_allocation("workspace map sample, a tall [J; J_tool]", [&] {
      dq = dseed;
      dq[dr.actuated[0]] += t1 += 1e-4;
      evaluate_grid_sample(d, dp, dq, dws, dop, fr, ir, res, de, &out);
    });
    if (!(out > 0)) std::printf("workspace map sample: the delta's ratio %g, expected > 0\n", out), ok = false;
  }
  {
    RowMatrix M(m.nq(), m.nq()), J(m.nc(), m.nq());
    Eigen::VectorXd h(m.nq()), g(m.nq()), b(m.nc());
    ok &= no_allocation("generated terms through the Eigen layer", [&] {
      mass_matrix(m, x.q, M);
      velocity_product(m, x.q, x.qd, h);
      gravity(m, x.q, g);
      constraint_jacobian(m, x.q, J);
      constraint_bias(m, x.q, x.qd, b);
    });
  }
  {
    // Force elements (the spring-loaded four-bar, every element on) at a time t.
    Model f = Model(models::fourbar_spring()).with_parameter("Ta", 0.3).with_parameter("Fx", 1.0).with_parameter("Tr", 0.2);
    const Eigen::VectorXd q = f.reference_pose(), qd = Eigen::VectorXd::Zero(f.nq());
    Eigen::VectorXd qdd(f.nq()), lambda(f.nc()), u = Eigen::VectorXd::Constant(f.nu(), 0.1), Q(f.nq());
    ForwardDynamicsWorkspace fws(f);
    ForwardDynamicsOptions fo;
    fo.time = 0.7;
    ok &= no_allocation("forward_dynamics with force elements", [&] { forward_dynamics(f, q, qd, u, fws, qdd, lambda, fo); });
    InverseDynamicsWorkspace iws(f);
    InverseDynamicsResult r;
    InverseDynamicsOptions io;
    io.time = 0.7;
    ok &= no_allocation("inverse_dynamics with force elements", [&] { inverse_dynamics(f, q, qd, qdd, iws, r, io); });
    ok &= no_allocation("applied_forces, spring_forces, spring_energy, damping_power", [&] {
      applied_forces(f, q, qd, 0.7, Q);
      spring_forces(f, q, qd, Q);
      std::printf("%s", spring_energy(f, q) + damping_power(f, q, qd) >= 0 ? "" : "?");
    });
  }
  std::printf("%s\n", ok ? "no allocations" : "ALLOCATIONS FOUND");
  return ok ? 0 : 1;
}
