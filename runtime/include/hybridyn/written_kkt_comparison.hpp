// The check of a model's written KKT solve (the generator's
// kkt_factor_and_solve, where it wrote one for the model's sparsity) against
// the runtime's loops, which factor the same equilibrated system with every
// entry: one comparison, used by verify's written_kkt check (a user's own
// model) and by the tests (every shipped model).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "forward_dynamics.hpp"
#include "model.hpp"

namespace hybridyn {

// A copy of descriptor g without its written KKT code: forward dynamics on
// it runs the runtime's loops.
GeneratedModel without_written_kkt(const GeneratedModel& g);

// Of one state: the written code's result against the loops'.
struct WrittenKktDifference {
  // Both solved by the same solver, or both refused (refusal: the written
  // model's message, empty when it solved).
  bool same_outcome = true;
  std::string refusal;
  // Both solved by the structured factorization, so that the factors were compared.
  bool compared = false;
  // The factors to rounding: d and 1 / d against d, L against 1, d L against d.
  double factors = 0;
  // |x_written - x_loops|_2 / |x_loops|_2 of x = [qdd; lambda].
  double solution = 0;
  // L's structural zeros (those of the written code) compared, and how many
  // of them are not zero in either factorization.
  int zeros = 0, zeros_violated = 0;
};

class WrittenKktComparison {
 public:
  // m: a model whose descriptor has the written code (has_written_kkt);
  // std::invalid_argument otherwise. The loops run on a copy of its
  // descriptor without it, with m's parameters.
  // m is kept by reference: it must outlive the comparison (a temporary is refused).
  explicit WrittenKktComparison(const Model& m);
  explicit WrittenKktComparison(Model&&) = delete;
  WrittenKktComparison(const WrittenKktComparison&) = delete;  // loops_ points into loops_descriptor_
  WrittenKktComparison& operator=(const WrittenKktComparison&) = delete;

  static bool has_written_kkt(const Model& m) { return m.generated().kkt_factor_and_solve != nullptr; }

  // The structural zeros of L: what the written code leaves 0 when every
  // entry of A and B it reads is NaN (an entry of M or J it wrongly took for
  // a structural zero then shows as a zero of L the loops fill, or in the
  // factors). Consistent: that call refused (returned 0), the lane-wise
  // function exists too (the generator writes both or neither), and it left
  // L and d L zero at the same places and NaN elsewhere.
  bool pattern_consistent() const { return consistent_; }
  int structural_zeros() const;

  // Forward dynamics at (q, qd, u) with options o by both; a refusal is
  // caught and compared, not thrown.
  WrittenKktDifference compare(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                               const Eigen::Ref<const Eigen::VectorXd>& u, const ForwardDynamicsOptions& o);

 private:
  const Model& m_;
  GeneratedModel loops_descriptor_;
  Model loops_;
  int n_;
  std::vector<char> zero_;  // L(i, j), i > j, at i * n + j
  bool consistent_ = true;
  ForwardDynamicsWorkspace written_ws_, loops_ws_;
};

}  // namespace hybridyn
