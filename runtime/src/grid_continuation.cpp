#include "hybridyn/grid_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hybridyn/singularity_analysis.hpp"
#include "hybridyn/tool_kinematics.hpp"

namespace hybridyn {

PrescribedPose prescribed_pose(const Model& m, const std::vector<int>& prescribed) {
  const GeneratedModel& g = m.generated();
  PrescribedPose p;
  p.prescribed = prescribed;
  std::vector<bool> held(g.nq, false);
  for (int i : prescribed) {
    if (i < 0 || i >= g.nq) throw std::invalid_argument("prescribed pose: coordinate index " + std::to_string(i) + " out of range");
    if (held[i]) throw std::invalid_argument(std::string("prescribed pose: coordinate '") + g.coordinate_names[i] + "' given twice");
    held[i] = true;
  }
  for (int i = 0; i < g.nq; ++i)
    if (g.loop_coordinates[i] && !held[i]) p.unknowns.push_back(i);
  if (static_cast<int>(p.unknowns.size()) != g.nc) {
    std::string names;
    for (int i : p.unknowns) names += (names.empty() ? "" : ", ") + std::string(g.coordinate_names[i]);
    throw std::invalid_argument("prescribed pose: the constraints (" + std::to_string(g.nc) +
                                ") must determine the loop coordinates left free, expected " + std::to_string(g.nc) +
                                " of them, got " + std::to_string(p.unknowns.size()) + " (" +
                                (names.empty() ? "none" : names) + "); fix more or fewer coordinates");
  }
  if (g.nc > kMaxConstraints)
    throw std::invalid_argument("prescribed pose: at most " + std::to_string(kMaxConstraints) + " constraints");
  return p;
}

PrescribedPoseWorkspace::PrescribedPoseWorkspace(const Model& m)
    : G(m.nc()), J(m.nc(), m.nq()), A(m.nc(), m.nc()), dq(m.nc()), x(m.nc()), y(m.nc()), z(m.nc()), lu(m.nc()) {}

bool solve_prescribed_pose(const Model& m, const PrescribedPose& p, Eigen::Ref<Eigen::VectorXd> q,
                           PrescribedPoseWorkspace& ws, const PrescribedPoseOptions& o, double* residual) {
  const int n = static_cast<int>(p.unknowns.size());
  double err = std::numeric_limits<double>::infinity();
  bool polished = false;  // one step after reaching the tolerance brings Gamma to rounding level
  for (int it = 0;; ++it) {
    constraints(m, q, ws.G);
    err = n ? ws.G.cwiseAbs().maxCoeff() : 0.0;
    if (!std::isfinite(err)) return false;
    if (err <= 1e-16 || (err <= o.tolerance && polished) || it >= o.max_iterations) break;
    polished = err <= o.tolerance;
    constraint_jacobian(m, q, ws.J);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) ws.A(i, j) = ws.J(i, p.unknowns[j]);
    ws.lu.compute(ws.A);
    if (!(condition_for_limit(ws.lu, ws.A, o.max_condition, ws.x, ws.y, ws.z) <= o.max_condition)) return false;
    ws.dq = ws.lu.solve(ws.G);
    const double big = ws.dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(big)) return false;
    const double scale = big > o.max_step ? o.max_step / big : 1.0;
    for (int j = 0; j < n; ++j) q[p.unknowns[j]] -= scale * ws.dq[j];
  }
  if (residual) *residual = err;
  return err <= o.tolerance;
}

GridSampleWorkspace::GridSampleWorkspace(const Model& m)
    : solve(m), roles(coordinate_roles(m)), block(m.nc(), m.nc()), svd(m.nc(), m.nc()), zero(Eigen::VectorXd::Zero(m.nq())),
      dynamics(m) {
  held.efforts.resize(m.nu());
  held.multipliers.resize(m.nc());
  if (has_tool(m)) {
    const int nq = m.nq(), nc = m.nc();
    frames.resize(6 * m.generated().njacobians, nq);
    output_pose.resize(nc + 6, nq);
    output_position.resize(nc + 3, nq);
    output_pose_svd = Eigen::JacobiSVD<Eigen::MatrixXd>(nc + 6, nq);
    output_position_svd = Eigen::JacobiSVD<Eigen::MatrixXd>(nc + 3, nq);
  }
}

double block_sigma_ratio(const RowMatrix& J, const std::vector<int>& cols, GridSampleWorkspace& ws) {
  const int r = static_cast<int>(J.rows()), c = static_cast<int>(cols.size());
  if (r == 0 || c == 0) return 1.0;
  ws.block.resize(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) ws.block(i, j) = J(i, cols[j]);
  return block_conditioning(ws.block, ws.svd).ratio();
}

bool evaluate_grid_sample(const Model& m, const PrescribedPose& p, Eigen::Ref<Eigen::VectorXd> q,
                          GridSampleWorkspace& ws, const GridSamplingOptions& o, double& forward_ratio,
                          double& inverse_ratio, double& residual, Eigen::Ref<Eigen::VectorXd> efforts,
                          double* output_ratio) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  forward_ratio = inverse_ratio = residual = nan;
  if (output_ratio) *output_ratio = nan;
  efforts.setConstant(nan);
  if (!solve_prescribed_pose(m, p, q, ws.solve, o.solve, &residual)) return false;
  if (o.complete) {
    if (!o.complete(q, ws.worker)) return false;
    constraints(m, q, ws.solve.G);
    residual = ws.solve.G.size() ? ws.solve.G.cwiseAbs().maxCoeff() : 0.0;
  }
  constraint_jacobian(m, q, ws.solve.J);  // at the solution
  forward_ratio = block_sigma_ratio(ws.solve.J, ws.roles.loop_passive, ws);
  inverse_ratio = block_sigma_ratio(ws.solve.J, ws.roles.loop_actuated, ws);
  if (output_ratio && o.output_nullity >= 0 && ws.frames.size()) {
    frame_jacobians(m, q, ws.frames);
    Eigen::MatrixXd& S = o.tool_position_only ? ws.output_position : ws.output_pose;
    Eigen::JacobiSVD<Eigen::MatrixXd>& svd = o.tool_position_only ? ws.output_position_svd : ws.output_pose_svd;
    output_jacobian(m, ws.solve.J, ws.frames, o.tool_position_only, S);
    if (S.allFinite()) {  // else NaN: Eigen's SVD leaves its values unset
      svd.compute(S);
      *output_ratio = hybridyn::output_ratio(svd.singularValues(), m.nq(), o.output_nullity);
    }
  }
  if (o.static_efforts) {
    try {
      inverse_dynamics(m, q, ws.zero, ws.zero, ws.dynamics, ws.held);
      efforts = ws.held.efforts;
    } catch (const SingularConfigurationError&) {
      // no finite efforts hold a forward-singular pose: left NaN
    } catch (const std::domain_error&) {
    }
  }
  return true;
}

GridSamples sample_grid(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& start, const GridAxis& a1,
                        const GridAxis& a2, const std::vector<int>& fixed, WorkerPool& pool,
                        const GridSamplingOptions& o) {
  if (start.size() != m.nq())
    throw std::invalid_argument("sample_grid: start pose: expected " + std::to_string(m.nq()) + " values, got " +
                                std::to_string(start.size()));
  if (a1.count < 1 || a2.count < 1) throw std::invalid_argument("sample_grid: each axis needs at least one value");
  if (a1.coordinate < 0 || (a2.coordinate < 0 && a2.count != 1))
    throw std::invalid_argument("sample_grid: axis 1 needs a coordinate, axis 2 one or a single value");
  if (a1.coordinate == a2.coordinate) throw std::invalid_argument("sample_grid: the two axes are the same coordinate");
  std::vector<int> held = {a1.coordinate};
  if (a2.coordinate >= 0) held.push_back(a2.coordinate);  // else a sweep along axis 1 alone
  held.insert(held.end(), fixed.begin(), fixed.end());
  const PrescribedPose p = prescribed_pose(m, held);
  GridSamples r;
  r.axis1 = a1;
  r.axis2 = a2;
  r.fixed = fixed;
  const int N = r.samples(), nq = m.nq();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.reachable.assign(N, 0);
  r.q = Eigen::MatrixXd::Constant(nq, N, nan);
  r.forward_ratio.assign(N, nan);
  r.inverse_ratio.assign(N, nan);
  r.output_ratio.assign(N, nan);
  r.residual.assign(N, nan);
  r.efforts = Eigen::MatrixXd::Constant(m.nu(), N, nan);

  // The sample nearest the start pose, where continuation begins.
  auto nearest = [&](const GridAxis& a) {
    int best = 0;
    for (int i = 1; i < a.count; ++i)
      if (std::fabs(a.value(i) - start[a.coordinate]) < std::fabs(a.value(best) - start[a.coordinate])) best = i;
    return best;
  };
  const int i0 = nearest(a1), j0 = a2.coordinate >= 0 ? nearest(a2) : 0;
  std::vector<GridSampleWorkspace> ws;
  ws.reserve(pool.size());
  for (int w = 0; w < pool.size(); ++w) {
    ws.emplace_back(m);
    ws.back().worker = w;
  }
  Eigen::VectorXd seed = start;
  {
    PrescribedPoseWorkspace s0(m);
    if (!solve_prescribed_pose(m, p, seed, s0, o.solve))
      throw KinematicsError("sample_grid: the start pose does not assemble with the fixed coordinates' values (" +
                            coordinate_listing(m, fixed, seed) + ")");
  }
  // The output's generic null directions, at the start pose.
  GridSamplingOptions with_output;
  const GridSamplingOptions* options = &o;
  if (has_tool(m)) {
    with_output = o;
    with_output.output_nullity = r.output_nullity = output_generic_nullity(m, seed, o.tool_position_only);
    options = &with_output;
  }
  // One sample, seeded by the column `from` of r.q (or the start pose):
  // returns whether it assembled.
  auto sample = [&](GridSampleWorkspace& w, int i, int j, const Eigen::VectorXd* seed_pose, int from) {
    const int k = r.index(i, j);
    auto q = r.q.col(k);
    if (seed_pose) q = *seed_pose;
    else q = r.q.col(from);
    q[a1.coordinate] = a1.value(i);
    if (a2.coordinate >= 0) q[a2.coordinate] = a2.value(j);
    r.reachable[k] = evaluate_grid_sample(m, p, q, w, *options, r.forward_ratio[k], r.inverse_ratio[k],
                                          r.residual[k], r.efforts.col(k), &r.output_ratio[k]);
    if (!r.reachable[k]) q.setConstant(nan);
    return r.reachable[k] != 0;
  };
  // The spine, outward from (i0, j0); each row's seed is its nearest reachable
  // spine sample toward i0 (or the start pose).
  std::vector<int> row_seed(a1.count, -1);
  for (int dir : {-1, 1}) {
    int last = -1;
    for (int i = dir < 0 ? i0 : i0 + 1; i >= 0 && i < a1.count; i += dir) {
      if (i == i0 && dir > 0) continue;
      const int good = last >= 0 ? last : (dir > 0 && row_seed[i0] >= 0 ? r.index(i0, j0) : -1);
      row_seed[i] = good;
      if (sample(ws[0], i, j0, good < 0 ? &seed : nullptr, good)) last = r.index(i, j0);
    }
    if (dir < 0) row_seed[i0] = r.reachable[r.index(i0, j0)] ? r.index(i0, j0) : -1;
  }
  // The rows, outward from the spine, in parallel.
  std::mutex progress_mutex;
  int rows_done = 0;
  pool.run(a1.count, [&](int worker, int i) {
    GridSampleWorkspace& w = ws[worker];
    for (int dir : {-1, 1}) {
      int last = r.reachable[r.index(i, j0)] ? r.index(i, j0) : row_seed[i];
      for (int j = j0 + dir; j >= 0 && j < a2.count; j += dir)
        if (sample(w, i, j, last < 0 ? &seed : nullptr, last)) last = r.index(i, j);
    }
    if (o.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      o.progress(++rows_done, a1.count);
    }
  });
  return r;
}

}  // namespace hybridyn
