// Generated from spring_mass.yaml (sha256 9a4bb1c502c3d2234723688d641c69792d0ebb19fa3b2840668eac16d1b8f51f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of
// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has 0 of its
// 0 entries below the diagonal, 0 multiplications in the column updates.
#include "model.hpp"

namespace hybridyn_spring_mass {

namespace {

// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = 1): Q column-major, d_j on its diagonal and L(i, j) below;
// Lt row i holds d_k L(i, k), k < i; inverse_pivot 1 / d. Q's diagonal and strict lower triangle and Lt's strict
// lower triangle are written (zeros where L has none); their upper triangles are not touched.
// Every column is computed; the result says for which samples every pivot had its sign and was finite.
template <class T>
unsigned factor(const double* A, const double* B, double* Q, double* Lt, double* inverse_pivot) noexcept {
  using Io = hybridyn::kkt::Io<T>;
  (void)A;
  (void)B;
  (void)Q;
  (void)Lt;  // not all read or written by every model
  auto ok = Io::all();
  // column 0
  const T c0_0 = Io::get(A, 0);
  const T s0 = 1.0 / c0_0;
  ok = ok & Io::good(c0_0, s0, true);
  Io::put(inverse_pivot, 0, s0);
  Io::put(Q, 0, c0_0);
  return Io::bits(ok);
}

// x = K^-1 v for K = [A, -B^T; B, 0] from the factors above; v is read before x is written (x may be v).
template <class T>
void solve(const double* Q, const double* Lt, const double* B, const double* inverse_pivot, const double* v,
           double* x) noexcept {
  using Io = hybridyn::kkt::Io<T>;
  (void)Q;
  (void)Lt;
  (void)B;  // not all read by every model
  const T w0 = Io::get(v, 0);
  const T y0 = w0;
  const T z0 = y0 * Io::get(inverse_pivot, 0);
  Io::put(x, 0, z0);
}

// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < 1 A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),
// and adds B entry plus_entry[p] times x[plus_x[p]].
constexpr int minus_start[] = {0, 1};
constexpr int minus_entry[] = {0};
constexpr int minus_x[] = {0};
constexpr int plus_start[] = {0, 0};
constexpr int plus_entry[] = {0};
constexpr int plus_x[] = {0};
constexpr hybridyn::kkt::Tables tables = {1, 1, minus_start, minus_entry, minus_x, plus_start, plus_entry, plus_x};

}  // namespace

unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<double, 1, 1>(
      [](auto... a) { return factor<double>(a...); },
      [](auto... a) { solve<double>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q,
    double* Lt, double* inverse_pivot, double* x) noexcept {
  return hybridyn::kkt::factor_and_solve<hybridyn::Lane, hybridyn::kLanes, 1>(
      [](auto... a) { return factor<hybridyn::Lane>(a...); },
      [](auto... a) { solve<hybridyn::Lane>(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);
}

}  // namespace hybridyn_spring_mass
