#include "kkt.hpp"

#include <sstream>
#include <stdexcept>

namespace hybridyn::gen {

namespace {
std::string at(const char* array, long i) { return "Io::get(" + std::string(array) + ", " + std::to_string(i) + ")"; }
std::string name(char c, int i, int j) { return std::string(1, c) + std::to_string(i) + "_" + std::to_string(j); }
std::string name(char c, int i) { return std::string(1, c) + std::to_string(i); }
}  // namespace

KktCode kkt_code(const KktPattern& p, const std::string& ns) {
  const int nq = p.nq, nc = p.nc, n = nq + nc;
  if (p.M.size() != static_cast<std::size_t>(nq) * nq || p.J.size() != static_cast<std::size_t>(nc) * nq)
    throw std::logic_error("kkt_code: the pattern's sizes differ from nq and nc");
  const auto m = [&](int i, int j) { return p.M[i * nq + j] || p.M[j * nq + i]; };  // M is symmetric
  const auto jac = [&](int r, int j) { return static_cast<bool>(p.J[r * nq + j]); };
  // L's structural nonzeros below the diagonal, in the runtime's order of
  // elimination (coordinates, then constraints): those of
  // Q = [A + B^T B, B^T; B, 0], then the fill, column by column (L(i, j) for
  // i > j is nonzero where Q(i, j) is or some k < j has L(i, k) and L(j, k)).
  std::vector<char> L(static_cast<std::size_t>(n) * n, 0);
  const auto l = [&](int i, int j) -> char& { return L[static_cast<std::size_t>(i) * n + j]; };
  for (int j = 0; j < nq; ++j) {
    for (int i = j + 1; i < nq; ++i) {
      bool nz = m(i, j);
      for (int r = 0; r < nc && !nz; ++r) nz = jac(r, i) && jac(r, j);
      l(i, j) = nz;
    }
    for (int r = 0; r < nc; ++r) l(nq + r, j) = jac(r, j);
  }
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i)
      for (int k = 0; k < j && !l(i, j); ++k)
        if (l(i, k) && l(j, k)) l(i, j) = 1;
  KktCode c;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      if (i > j && !l(i, j)) continue;
      if (i > j) ++c.nonzeros;
      for (int k = 0; k < j; ++k)
        if (l(j, k) && (i == j || l(i, k))) ++c.updates;
    }
  if (c.updates + static_cast<long>(n) * (n - 1) / 2 > kLargestWrittenKkt) return c;
  c.written = true;
  std::ostringstream os;
  os << "namespace " << ns << " {\n\nnamespace {\n\n";

  // The factorization: column j of Q less its projections on the earlier
  // columns, sum_k L(i, k) d_k L(j, k), its pivot d_j, then L(i, j) =
  // c_ij / d_j; c_ij (= d_j L(i, j)) is what Lt keeps.
  os << "// Q = [A + B^T B, B^T; B, 0] = L D L^T, in the runtime's storage (n = " << n
     << "): Q column-major, d_j on its diagonal and L(i, j) below;\n"
     << "// Lt row i holds d_k L(i, k), k < i; inverse_pivot 1 / d. Q's diagonal and strict lower triangle and Lt's strict\n"
     << "// lower triangle are written (zeros where L has none); their upper triangles are not touched.\n"
     << "// Every column is computed; the result says for which samples every pivot had its sign and was finite.\n"
     << "template <class T>\n"
     << "unsigned factor(const double* A, const double* B, double* Q, double* Lt, double* inverse_pivot) noexcept {\n"
     << "  using Io = hybridyn::kkt::Io<T>;\n  (void)A;\n  (void)B;\n  (void)Q;\n  (void)Lt;  // not all read or written by every model\n"
     << "  auto ok = Io::all();\n";
  for (int j = 0; j < n; ++j) {
    os << "  // column " << j << "\n";
    for (int i = j; i < n; ++i) {
      if (i > j && !l(i, j)) continue;
      std::string e;
      if (i < nq) {  // j <= i < nq: A + B^T B
        if (m(i, j) || i == j) e = at("A", static_cast<long>(j) * nq + i);
        for (int r = 0; r < nc; ++r)
          if (jac(r, i) && jac(r, j))
            e += (e.empty() ? "" : " + ") + at("B", static_cast<long>(r) * nq + i) + " * " +
                 at("B", static_cast<long>(r) * nq + j);
      } else if (j < nq && jac(i - nq, j)) {
        e = at("B", static_cast<long>(i - nq) * nq + j);
      }
      for (int k = 0; k < j; ++k) {
        if (!(l(j, k) && (i == j || l(i, k)))) continue;
        const std::string product = name('l', i, k) + " * " + name('c', j, k);
        e = e.empty() ? "-(" + product + ")" : e + " - " + product;
      }
      if (e.empty()) e = "T{}";
      os << "  const T " << name('c', i, j) << " = " << e << ";\n";
    }
    const std::string d = name('c', j, j), s = name('s', j);
    os << "  const T " << s << " = 1.0 / " << d << ";\n"
       << "  ok = ok & Io::good(" << d << ", " << s << ", " << (j < nq ? "true" : "false") << ");\n"
       << "  Io::put(inverse_pivot, " << j << ", " << s << ");\n"
       << "  Io::put(Q, " << static_cast<long>(j) * n + j << ", " << d << ");\n";
    for (int i = j + 1; i < n; ++i) {
      const long q = static_cast<long>(j) * n + i, t = static_cast<long>(i) * n + j;
      if (!l(i, j)) {
        os << "  Io::put(Q, " << q << ", T{});\n  Io::put(Lt, " << t << ", T{});\n";
        continue;
      }
      os << "  const T " << name('l', i, j) << " = " << name('c', i, j) << " * " << s << ";\n"
         << "  Io::put(Q, " << q << ", " << name('l', i, j) << ");\n"
         << "  Io::put(Lt, " << t << ", " << name('c', i, j) << ");\n";
    }
  }
  os << "  return Io::bits(ok);\n}\n\n";

  // The solve: K [y; mu] = v <=> Q [y; -mu] = [v_h + B^T v_t; v_t].
  os << "// x = K^-1 v for K = [A, -B^T; B, 0] from the factors above; v is read before x is written (x may be v).\n"
     << "template <class T>\n"
     << "void solve(const double* Q, const double* Lt, const double* B, const double* inverse_pivot, const double* v,\n"
     << "           double* x) noexcept {\n  using Io = hybridyn::kkt::Io<T>;\n  (void)Q;\n  (void)Lt;\n  (void)B;  // not all read by every model\n";
  for (int r = 0; r < nc; ++r) os << "  const T " << name('w', nq + r) << " = " << at("v", nq + r) << ";\n";
  for (int i = 0; i < nq; ++i) {
    std::string e = at("v", i);
    for (int r = 0; r < nc; ++r)
      if (jac(r, i)) e += " + " + at("B", static_cast<long>(r) * nq + i) + " * " + name('w', nq + r);
    os << "  const T " << name('w', i) << " = " << e << ";\n";
  }
  for (int i = 0; i < n; ++i) {  // L y = w
    std::string e = name('w', i);
    for (int j = 0; j < i; ++j)
      if (l(i, j)) e += " - " + at("Q", static_cast<long>(j) * n + i) + " * " + name('y', j);
    os << "  const T " << name('y', i) << " = " << e << ";\n";
  }
  for (int i = n - 1; i >= 0; --i) {  // D L^T z = y, Lt(k, i) = d_i L(k, i)
    std::string e = name('y', i);
    bool any = false;
    for (int k = n - 1; k > i; --k)
      if (l(k, i)) {
        e += " - " + at("Lt", static_cast<long>(k) * n + i) + " * " + name('z', k);
        any = true;
      }
    os << "  const T " << name('z', i) << " = " << (any ? "(" + e + ")" : e) << " * " << at("inverse_pivot", i)
       << ";\n";
  }
  for (int i = 0; i < n; ++i)
    os << "  Io::put(x, " << i << ", " << (i < nq ? "" : "-") << name('z', i) << ");\n";
  os << "}\n\n";

  // The refinement's residual r = v - K x, its sums in long double
  // (hybridyn::kkt::residual, in the descriptor header): the runtime's
  // kkt_residual in the same order, without the products with K's structural
  // zeros (which add nothing: the same sums). Loops over tables of the
  // nonzeros: written out as straight-line code, the compiler interleaves
  // the rows and spills the x87 stack (80-bit stores and loads), about 1.5
  // times as long. Per row: the entries it subtracts, then those it adds
  // (index into A or B, index into x), K = [A, -B^T; B, 0].
  std::vector<int> minus_start{0}, minus_entry, minus_x, plus_start{0}, plus_entry, plus_x;
  for (int i = 0; i < n; ++i) {
    if (i < nq) {
      for (int j = 0; j < nq; ++j)
        if (m(i, j) || i == j) {
          minus_entry.push_back(i * nq + j);
          minus_x.push_back(j);
        }
      for (int k = 0; k < nc; ++k)
        if (jac(k, i)) {
          plus_entry.push_back(k * nq + i);
          plus_x.push_back(nq + k);
        }
    } else {
      for (int j = 0; j < nq; ++j)
        if (jac(i - nq, j)) {
          minus_entry.push_back((i - nq) * nq + j);
          minus_x.push_back(j);
        }
    }
    minus_start.push_back(static_cast<int>(minus_entry.size()));
    plus_start.push_back(static_cast<int>(plus_entry.size()));
  }
  const auto table = [&](const char* what, const std::vector<int>& v) {
    os << "constexpr int " << what << "[] = {";
    for (std::size_t i = 0; i < v.size(); ++i) os << (i ? (i % 20 ? ", " : ",\n    ") : "") << v[i];
    if (v.empty()) os << "0";
    os << "};\n";
  };
  os << "// K's nonzeros by rows, for the residual: row i subtracts A or B (rows < " << nq
     << " A, after them B) entry minus_entry[p] times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]),\n"
     << "// and adds B entry plus_entry[p] times x[plus_x[p]].\n";
  table("minus_start", minus_start);
  table("minus_entry", minus_entry);
  table("minus_x", minus_x);
  table("plus_start", plus_start);
  table("plus_entry", plus_entry);
  table("plus_x", plus_x);
  os << "constexpr hybridyn::kkt::Tables tables = {" << n << ", " << nq
     << ", minus_start, minus_entry, minus_x, plus_start, plus_entry, plus_x};\n\n}  // namespace\n\n";
  const auto wrapper = [&](const char* suffix, const char* type, const char* lanes) {
    os << "unsigned kkt_factor_and_solve" << suffix
       << "(const double* A, const double* B, const double* rhs, double* Q,\n"
       << "    double* Lt, double* inverse_pivot, double* x) noexcept {\n"
       << "  return hybridyn::kkt::factor_and_solve<" << type << ", " << lanes << ", " << n << ">(\n"
       << "      [](auto... a) { return factor<" << type << ">(a...); },\n"
       << "      [](auto... a) { solve<" << type << ">(a...); }, tables, A, B, rhs, Q, Lt, inverse_pivot, x);\n}\n";
  };
  wrapper("", "double", "1");
  wrapper("_lanes", "hybridyn::Lane", "hybridyn::kLanes");
  os << "\n}  // namespace " << ns << "\n";
  c.body = os.str();
  return c;
}

}  // namespace hybridyn::gen
