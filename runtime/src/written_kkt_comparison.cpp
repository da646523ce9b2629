#include "hybridyn/written_kkt_comparison.hpp"

#include "hybridyn/conditioning.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hybridyn {

namespace {

const Model& with_written_kkt(const Model& m) {
  if (!WrittenKktComparison::has_written_kkt(m))
    throw std::invalid_argument("written KKT comparison: model '" + std::string(m.generated().name) +
                                "' has no written KKT solve (the generator writes none above its size limit)");
  return m;
}

// m's parameters where they differ from the descriptor's defaults.
Model with_parameters_of(const Model& m, const GeneratedModel& loops) {
  std::vector<std::pair<std::string, double>> changed;
  for (int i = 0; i < loops.np; ++i)
    if (m.parameters()[i] != loops.parameter_defaults[i]) changed.emplace_back(loops.parameter_names[i], m.parameters()[i]);
  return changed.empty() ? Model(loops) : Model(loops).with_parameters(changed, "the written KKT comparison");
}

}  // namespace

GeneratedModel without_written_kkt(const GeneratedModel& g) {
  GeneratedModel loops = g;
  loops.kkt_factor_and_solve = loops.kkt_factor_and_solve_lanes = nullptr;
  return loops;
}

WrittenKktComparison::WrittenKktComparison(const Model& m)
    : m_(with_written_kkt(m)), loops_descriptor_(without_written_kkt(m.generated())),
      loops_(with_parameters_of(m, loops_descriptor_)), n_(m.nq() + m.nc()),
      zero_(static_cast<std::size_t>(n_) * n_, 0), written_ws_(m), loops_ws_(loops_) {
  const int nq = m.nq(), nc = m.nc(), n = n_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> A(nq * nq, nan), B(nc * nq, nan), rhs(n, nan), Q(n * n, nan), Lt(n * n, nan), inv(n, nan),
      x(n, nan);
  const GeneratedModel& g = m.generated();
  consistent_ = g.kkt_factor_and_solve_lanes != nullptr &&
                g.kkt_factor_and_solve(A.data(), B.data(), rhs.data(), Q.data(), Lt.data(), inv.data(), x.data()) == 0;
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) {
      // Q holds L by columns, Lt d L by rows.
      const double l = Q[j * n + i], dl = Lt[i * n + j];
      zero_[i * n + j] = l == 0;
      consistent_ = consistent_ && (l == 0) == (dl == 0) && (l == 0 || std::isnan(l));
    }
}

int WrittenKktComparison::structural_zeros() const {
  int count = 0;
  for (char z : zero_) count += z;
  return count;
}

WrittenKktDifference WrittenKktComparison::compare(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qd,
                                                   const Eigen::Ref<const Eigen::VectorXd>& u,
                                                   const ForwardDynamicsOptions& o) {
  const int nq = m_.nq(), nc = m_.nc(), n = n_;
  WrittenKktDifference r;
  Eigen::VectorXd qdd_a(nq), qdd_b(nq), lambda_a(nc), lambda_b(nc), xa(n), xb(n);
  bool solved_a = true, solved_b = true;
  try {
    forward_dynamics(m_, q, qd, u, written_ws_, qdd_a, lambda_a, o);
  } catch (const std::exception& e) {
    solved_a = false;
    r.refusal = e.what();
  }
  try {
    forward_dynamics(loops_, q, qd, u, loops_ws_, qdd_b, lambda_b, o);
  } catch (const std::exception&) {
    solved_b = false;
  }
  const ForwardDynamicsWorkspace &wa = written_ws_, &wb = loops_ws_;
  r.same_outcome = solved_a == solved_b && (!solved_a || wa.solved_by == wb.solved_by);
  if (!r.same_outcome || !solved_a) return r;
  xa << qdd_a, lambda_a;
  xb << qdd_b, lambda_b;
  r.solution = (xa - xb).norm() / std::max(xb.norm(), 1e-300);
  // A pivot broke down in both: the LU decided, and there are no factors.
  if (wa.solved_by != KktSolver::Structured) return r;
  r.compared = true;
  for (int j = 0; j < n; ++j) {
    const double d = std::fabs(wb.Q(j, j));
    // max_keeping_nan: a NaN in either factorization is a difference, not dropped.
    r.factors = max_keeping_nan(r.factors, std::fabs(wa.Q(j, j) - wb.Q(j, j)) / d);
    r.factors = max_keeping_nan(r.factors, std::fabs(wa.inverse_pivot[j] - wb.inverse_pivot[j]) * d);
    for (int i = j + 1; i < n; ++i) {
      // Lt's row i is its storage's column i (data()[i * n ...]): Lt(j, i) here.
      if (zero_[i * n + j]) {
        ++r.zeros;
        if (wa.Q(i, j) != 0 || wb.Q(i, j) != 0 || wb.Lt(j, i) != 0) ++r.zeros_violated;
      }
      // L's entries against 1 (its columns are scaled by the pivots), d L against the pivots' scale.
      r.factors = max_keeping_nan(r.factors, std::fabs(wa.Q(i, j) - wb.Q(i, j)) / std::max(1.0, std::fabs(wb.Q(i, j))));
      r.factors = max_keeping_nan(r.factors, std::fabs(wa.Lt(j, i) - wb.Lt(j, i)) / std::max(d, std::fabs(wb.Lt(j, i))));
    }
  }
  if (std::isnan(r.factors)) r.factors = std::numeric_limits<double>::infinity();
  if (std::isnan(r.solution)) r.solution = std::numeric_limits<double>::infinity();
  return r;
}

}  // namespace hybridyn
