// Forward dynamics' structured KKT factorization, solve and refinement step
// written out for one model's sparsity (the generated file kkt.cpp): the
// runtime's factor_and_solve_structured (runtime/src/forward_dynamics.cpp)
// as straight-line code that neither reads nor multiplies the entries of M,
// J and L that are zero for every q.
#pragma once

#include <string>
#include <vector>

namespace hybridyn::gen {

// Which entries of M (nq x nq, row-major) and J (nc x nq, row-major) can be
// nonzero: those whose generated expression is not identically 0.
struct KktPattern {
  int nq = 0, nc = 0;
  std::vector<bool> M, J;
};

// Above this size, the multiplications of the factorization's updates plus
// the n (n - 1) / 2 entries of L it writes, the code is not written (the
// runtime's loops factor such a model): the code grows with both, and past a
// few thousand compiling it costs more than the loops lose (the 32-joint
// chain, M full: 5,456 + 496; the 3PRS-RRP: 630 + 153).
constexpr long kLargestWrittenKkt = 4000;

struct KktCode {
  bool written = false;  // false: too large (kLargestWrittenKkt), no functions defined
  long updates = 0;      // multiplications of the factorization's column updates
  long nonzeros = 0;     // structural nonzeros of L below the diagonal, of n (n - 1) / 2
  std::string body;      // the definitions of kkt_factor_and_solve and its _lanes form, in namespace ns
};

KktCode kkt_code(const KktPattern& p, const std::string& ns);

}  // namespace hybridyn::gen
