// Generated from 3prs_rrp_extended.yaml (sha256 bb407316c0201723b7050af9276ec3571095ffa9ddacef5a37e7530d8fb205d8) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 768 of its
// 861 entries below the diagonal, 9988 multiplications in the column updates.
// Not written: more than 4000 multiplications and entries of L together (the runtime's loops factor this model).
#include "model.hpp"

