// Generated from stewart_ups.yaml (sha256 2438a516e803ba1b4c17dd3b1123d379b580fc7f55bfa04793323e6bf24bce3d) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 809 of its
// 861 entries below the diagonal, 10627 multiplications in the column updates.
// Not written: more than 4000 multiplications and entries of L together (the runtime's loops factor this model).
#include "model.hpp"

