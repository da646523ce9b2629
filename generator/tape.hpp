// The tape: every subexpression the derivation forms is replaced by a named
// temporary as soon as it is built (online common-subexpression elimination,
// as ROBOTRAN and lib_3d_mec_ginac do), so expressions never swell. Partial and
// time derivatives are taken through the temporaries by the chain rule and are
// memoized, so each derivative of each temporary is formed once.
#pragma once

#include <ginac/ginac.h>

#include <bitset>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace hybridyn::gen {

class Tape {
 public:
  static constexpr int kMaxCoordinates = 128;
  // Bits [0, nq): q, [nq, 2nq): qd, [2nq, 3nq): qdd; bit kTimeBit: the time t
  // (force elements only).
  static constexpr int kTimeBit = 3 * kMaxCoordinates;
  using Deps = std::bitset<3 * kMaxCoordinates + 1>;
  enum class Kind { Q, QD, QDD, P, Temp, T };
  struct Info {
    Kind kind;
    int index;
  };

  Tape(int nq, int np);

  const GiNaC::symbol& q(int i) const { return q_[i]; }
  const GiNaC::symbol& qd(int i) const { return qd_[i]; }
  const GiNaC::symbol& qdd(int i) const { return qdd_[i]; }
  const GiNaC::symbol& p(int i) const { return p_[i]; }
  const GiNaC::symbol& time() const { return t_; }  // dt(t) = 1
  int nq() const { return nq_; }
  int np() const { return np_; }

  // Returns an atom (number, symbol, or number * symbol) equal to e, creating
  // temporaries for e and its subexpressions where they are not known yet.
  GiNaC::ex intern(const GiNaC::ex& e);
  // Declares the atoms c and s to be cos(angle) and sin(angle) of an interned
  // angle (a temporary or its negative). Interning cos or sin of
  // +-angle + constant then gives an expression in c and s instead of a call,
  // and c and s are differentiated as a rotation (dc = -s d angle,
  // ds = c d angle) rather than through their own definitions. For an angle
  // atan2(y, x), c = x/r and s = y/r cost a square root and two divisions
  // where sin and cos of the atan2 cost three calls.
  void set_trigonometry(const GiNaC::ex& angle, const GiNaC::ex& c, const GiNaC::ex& s);
  // d e / d q_j (q, qd, qdd independent), interned.
  GiNaC::ex partial(const GiNaC::ex& e, int j);
  // Total time derivative: q' = qd, qd' = qdd (or 0 when !with_qdd), interned.
  GiNaC::ex dt(const GiNaC::ex& e, bool with_qdd);

  const Info* info(const GiNaC::ex& sym) const;
  Deps deps(const GiNaC::ex& e) const;
  int temp_count() const { return static_cast<int>(temps_.size()); }
  const GiNaC::ex& def(int t) const { return temps_[t].def; }
  const std::vector<GiNaC::ex>& def_symbols(int t) const { return temps_[t].symbols; }

  // Numeric evaluation of every temporary, in creation order (a topological order).
  std::vector<double> evaluate(const std::vector<double>& q, const std::vector<double>& qd,
                               const std::vector<double>& qdd, const std::vector<double>& p, double t = 0) const;
  // The same for only the temporaries the outputs need (the others are 0):
  // what the derivation's checks use, so that their cost does not grow with
  // the whole tape.
  std::vector<double> evaluate_for(const std::vector<GiNaC::ex>& outputs, const std::vector<double>& q,
                                   const std::vector<double>& qd, const std::vector<double>& qdd,
                                   const std::vector<double>& p, double t = 0) const;
  // Evaluates an expression over atoms given the values of the temporaries.
  double eval(const GiNaC::ex& e, const std::vector<double>& temps, const std::vector<double>& q,
              const std::vector<double>& qd, const std::vector<double>& qdd, const std::vector<double>& p,
              double t = 0) const;

  // Arithmetic operations in an expression over atoms (add, mul, div, function call).
  static double ops(const GiNaC::ex& e);
  // Operations of e with every temporary written out in full, without sharing:
  // the size of the expression tree a derivation without CSE would print.
  double tree_ops(const GiNaC::ex& e);
  // The temporaries e needs, directly or not, in increasing (topological) order.
  // With `stop` (one flag per temporary), flagged temporaries are neither
  // listed nor descended into: they are read, not computed (the hoisted
  // parameter terms).
  std::vector<int> reachable(const std::vector<GiNaC::ex>& outputs, const std::vector<char>* stop = nullptr) const;
  // The same temporaries in an order that depends only on the expressions'
  // structure (depth-first from the outputs, operands by structural key), not on
  // creation order or GiNaC's hash values, which vary from run to run (GiNaC
  // seeds them with addresses). Emission uses it so output is byte-identical.
  std::vector<int> emission_order(const std::vector<GiNaC::ex>& outputs, const std::vector<char>* stop = nullptr) const;
  // One flag per temporary: whether it depends on parameters and constants
  // only (no q, qd, qdd or t), so that it can be evaluated once per
  // parameter set instead of on every call.
  std::vector<char> parameter_only() const;
  const GiNaC::symbol& temp_symbol(int t) const { return temps_[t].sym; }
  // A structural hash of an expression over atoms, stable across runs.
  std::uint64_t key(const GiNaC::ex& e) const;
  // The operands of an add or mul in structural order.
  std::vector<GiNaC::ex> sorted_operands(const GiNaC::ex& e) const;

 private:
  struct Temp {
    GiNaC::symbol sym;
    GiNaC::ex def;
    Deps deps;
    std::vector<GiNaC::ex> symbols;  // the symbols def refers to
    std::uint64_t key = 0;
  };
  struct Hash {
    std::size_t operator()(const GiNaC::ex& e) const { return e.gethash(); }
  };
  GiNaC::ex atomize(const GiNaC::ex& e);
  // Products and powers of parameters are combined before they are interned,
  // so that what cancels does (1/a6^2 times m2 a6^2 is m2): a temporary that
  // is a product of integer powers of parameters keeps that product
  // (monomials_), and a product with two or more such factors, or a power of
  // one, is formed from the combined product (out: the combined atom times
  // the other factors, not yet interned). False: nothing to combine.
  // A parameter raised to a negative power is taken to be non-zero: at zero the
  // combined form gives the limit (p^2 p^-2 is 1) where the uncombined
  // product would give NaN.
  bool combine_parameter_monomials(const GiNaC::ex& mapped, GiNaC::ex& out);
  bool monomial_factor(const GiNaC::ex& f, GiNaC::ex& m, bool& from_temp) const;
  GiNaC::ex monomial_atom(const GiNaC::ex& m);
  // cos or sin of an argument +-angle + constant with declared trigonometry,
  // in terms of the angle's c and s (false: not such a call).
  bool known_trigonometry(const GiNaC::ex& call, GiNaC::ex& out);
  GiNaC::ex derive(const GiNaC::ex& e, int which);  // which: j >= 0 partial, -1 dt(qdd), -2 dt(no qdd)
  GiNaC::ex seed(const GiNaC::ex& sym, int which) const;

  int nq_, np_;
  std::vector<GiNaC::symbol> q_, qd_, qdd_, p_;
  GiNaC::symbol t_{"time"};
  std::vector<Temp> temps_;
  std::map<GiNaC::ex, Info, GiNaC::ex_is_less> info_;
  std::unordered_map<GiNaC::ex, int, Hash, GiNaC::ex_is_equal> table_;
  std::map<std::pair<int, int>, GiNaC::ex> memo_;  // (which, temp) -> derivative
  std::map<int, std::pair<GiNaC::ex, GiNaC::ex>> trigonometry_;  // angle temp -> (cos, sin)
  // temp T -> (angle, g): dT = g * d angle (T is the temp of a declared cos or sin).
  std::map<int, std::pair<GiNaC::ex, GiNaC::ex>> rotation_rates_;
  std::vector<double> tree_ops_;
  std::unordered_map<int, GiNaC::ex> monomials_;  // temp -> product of integer powers of parameters (and a number)
};

// All symbols in e, each once.
std::vector<GiNaC::ex> symbols_of(const GiNaC::ex& e);
// Whether e contains a symbol (false for numbers and constants such as Pi).
bool has_symbol(const GiNaC::ex& e);

}  // namespace hybridyn::gen
