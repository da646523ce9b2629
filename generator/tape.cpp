#include "tape.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <stdexcept>

namespace hybridyn::gen {

using namespace GiNaC;

namespace {
void collect(const ex& e, std::vector<ex>& out, std::set<ex, ex_is_less>& seen) {
  if (is_a<symbol>(e)) {
    if (seen.insert(e).second) out.push_back(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect(e.op(i), out, seen);
}
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 33);
}
std::uint64_t text_hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}
}  // namespace

bool has_symbol(const ex& e) {
  if (is_a<symbol>(e)) return true;
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

std::vector<ex> symbols_of(const ex& e) {
  std::vector<ex> out;
  std::set<ex, ex_is_less> seen;
  collect(e, out, seen);
  return out;
}

Tape::Tape(int nq, int np) : nq_(nq), np_(np) {
  if (nq > kMaxCoordinates)
    throw std::invalid_argument("at most " + std::to_string(kMaxCoordinates) + " coordinates are supported, got " +
                                std::to_string(nq));
  for (int i = 0; i < nq; ++i) {
    q_.emplace_back("q" + std::to_string(i));
    qd_.emplace_back("qd" + std::to_string(i));
    qdd_.emplace_back("qdd" + std::to_string(i));
    info_[q_.back()] = {Kind::Q, i};
    info_[qd_.back()] = {Kind::QD, i};
    info_[qdd_.back()] = {Kind::QDD, i};
  }
  for (int i = 0; i < np; ++i) {
    p_.emplace_back("p" + std::to_string(i));
    info_[p_.back()] = {Kind::P, i};
  }
  info_[t_] = {Kind::T, 0};
}

const Tape::Info* Tape::info(const ex& sym) const {
  auto it = info_.find(sym);
  return it == info_.end() ? nullptr : &it->second;
}

Tape::Deps Tape::deps(const ex& e) const {
  Deps d;
  if (is_a<numeric>(e)) return d;
  if (is_a<symbol>(e)) {
    const Info* in = info(e);
    if (!in) throw std::logic_error("tape: unknown symbol " + ex_to<symbol>(e).get_name());
    switch (in->kind) {
      case Kind::Q: d.set(in->index); break;
      case Kind::QD: d.set(nq_ + in->index); break;
      case Kind::QDD: d.set(2 * nq_ + in->index); break;
      case Kind::P: break;
      case Kind::T: d.set(kTimeBit); break;
      case Kind::Temp: d = temps_[in->index].deps; break;
    }
    return d;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) d |= deps(e.op(i));
  return d;
}

ex Tape::intern(const ex& e) {
  if (is_a<numeric>(e) || is_a<symbol>(e)) return e;
  if (!has_symbol(e)) {
    // Constants stay exact (cos(-Pi/2) is 0, not 6e-17); they print as literals.
    ex v = e.evalf();
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
      throw std::domain_error("constant expression does not evaluate to a real number");
    return e;
  }
  struct : map_function {
    Tape* t;
    ex operator()(const ex& x) override { return t->intern(x); }
  } fn;
  fn.t = this;
  const ex mapped = e.map(fn);
  ex known;
  if (known_trigonometry(mapped, known)) return intern(known);
  ex work = mapped;
  if (combine_parameter_monomials(mapped, known)) {
    if (!is_a<mul>(known)) return known;  // a number, a parameter or a temporary
    work = known;  // a product: its other parameter-only factors may still split off
  }
  if (is_a<add>(work)) {
    // The terms of parameters alone (and constants) become one sum of their
    // own, so that it is a parameter term rather than part of every call:
    // m + t + I/12 is (m + I/12) + t.
    ex fixed = 0, varying = 0;
    int nfixed = 0, nsymbolic = 0;
    for (std::size_t i = 0; i < work.nops(); ++i) {
      const ex& term = work.op(i);
      if (deps(term).none()) {
        fixed += term;
        ++nfixed;
        nsymbolic += has_symbol(term);
      } else {
        varying += term;
      }
    }
    if (nfixed >= 2 && nsymbolic >= 1 && !varying.is_zero()) return atomize(atomize(fixed) + varying);
  }
  if (is_a<mul>(work)) {
    // The same for the factors: m l^2 qdd is (m l^2) qdd, c^2 qdd is (c^2) qdd.
    ex fixed = 1, varying = 1;
    int nfixed = 0;
    bool varies = false;
    for (std::size_t i = 0; i < work.nops(); ++i) {
      const ex& f = work.op(i);
      if (has_symbol(f) && deps(f).none()) {
        fixed *= f;
        ++nfixed;
      } else {
        varying *= f;
        varies = varies || has_symbol(f);
      }
    }
    if (varies && (nfixed >= 2 || (nfixed == 1 && !is_a<symbol>(fixed)))) return atomize(atomize(fixed) * varying);
  }
  return atomize(work);
}

bool Tape::monomial_factor(const ex& f, ex& m, bool& from_temp) const {
  from_temp = false;
  if (is_a<numeric>(f)) {
    m = f;
    return true;
  }
  auto of_atom = [&](const ex& a, ex& out) {
    if (!is_a<symbol>(a)) return false;
    const Info* in = info(a);
    if (!in) return false;
    if (in->kind == Kind::P) {
      out = a;
      return true;
    }
    if (in->kind != Kind::Temp) return false;
    const auto it = monomials_.find(in->index);
    if (it == monomials_.end()) return false;
    out = it->second;
    from_temp = true;
    return true;
  };
  if (is_a<power>(f)) {
    if (!is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_integer()) return false;
    ex base;
    if (!of_atom(f.op(0), base)) return false;
    m = pow(base, f.op(1));
    return true;
  }
  return of_atom(f, m);
}

// m: a number, a parameter, or a product of integer powers of parameters.
ex Tape::monomial_atom(const ex& m) {
  if (is_a<numeric>(m) || is_a<symbol>(m)) return m;
  if (is_a<power>(m)) return atomize(m);
  ex c = 1, atoms = 1;
  int count = 0;
  for (std::size_t i = 0; i < m.nops(); ++i) {
    const ex& f = m.op(i);
    if (is_a<numeric>(f)) {
      c *= f;
    } else {
      atoms *= is_a<power>(f) ? atomize(f) : f;
      ++count;
    }
  }
  return count > 1 ? c * atomize(atoms) : c * atoms;
}

bool Tape::combine_parameter_monomials(const ex& mapped, ex& out) {
  if (monomials_.empty() || !(is_a<mul>(mapped) || is_a<power>(mapped))) return false;
  ex combined = 1, rest = 1;
  int factors = 0, from_temps = 0, powers_of_temps = 0;
  auto take = [&](const ex& f) {
    ex m;
    bool temp = false;
    if (monomial_factor(f, m, temp)) {
      combined *= m;
      factors += !is_a<numeric>(f);
      from_temps += temp;
      powers_of_temps += temp && is_a<power>(f);  // 4 T^2 and -1/T too, not only a bare power
    } else {
      rest *= f;
    }
  };
  if (is_a<mul>(mapped)) {
    for (std::size_t i = 0; i < mapped.nops(); ++i) take(mapped.op(i));
  } else {
    take(mapped);
  }
  if (from_temps == 0 || !(factors >= 2 || powers_of_temps >= 1)) return false;
  const ex atom = monomial_atom(combined);
  out = rest.is_equal(1) ? atom : atom * rest;  // intern splits off what else rest holds of parameters alone
  return true;
}

void Tape::set_trigonometry(const ex& angle, const ex& c, const ex& s) {
  // An atom is a temporary T or a number times T.
  auto split = [&](const ex& atom, ex& factor) -> const Info* {
    ex t = atom;
    factor = 1;
    if (is_a<mul>(atom) && atom.nops() == 2) {
      for (int k = 0; k < 2; ++k)
        if (is_a<numeric>(atom.op(k))) factor = atom.op(k), t = atom.op(1 - k);
    }
    const Info* in = is_a<symbol>(t) ? info(t) : nullptr;
    return in && in->kind == Kind::Temp ? in : nullptr;
  };
  ex sign;
  const Info* a = split(angle, sign);
  if (!a || !(sign.is_equal(1) || sign.is_equal(-1)))
    throw std::logic_error("tape: trigonometry declared for a non-temporary angle");
  // cos(-x) = cos x, sin(-x) = -sin x: declare them for the temporary itself.
  trigonometry_[a->index] = {c, sign * s};
  ex fc, fs;
  const Info* tc = split(c, fc);
  const Info* ts = split(s, fs);
  if (tc && !rotation_rates_.count(tc->index)) rotation_rates_[tc->index] = {angle, -s / fc};
  if (ts && !rotation_rates_.count(ts->index)) rotation_rates_[ts->index] = {angle, c / fs};
}

bool Tape::known_trigonometry(const ex& call, ex& out) {
  if (trigonometry_.empty() || !is_a<function>(call)) return false;
  const bool is_cos = is_ex_the_function(call, cos);
  if (!is_cos && !is_ex_the_function(call, sin)) return false;
  // The argument as sign * angle + offset, offset free of symbols.
  const ex arg = call.op(0);
  ex angle, offset = 0;
  bool found = false;
  int sign = 1;
  auto as_angle = [&](const ex& term) {
    ex a = term;
    int sg = 1;
    if (is_a<mul>(term) && term.nops() == 2 && is_a<numeric>(term.op(1)) && term.op(1).is_equal(-1)) a = term.op(0), sg = -1;
    if (is_a<mul>(term) && term.nops() == 2 && is_a<numeric>(term.op(0)) && term.op(0).is_equal(-1)) a = term.op(1), sg = -1;
    const Info* in = is_a<symbol>(a) ? info(a) : nullptr;
    if (!in || in->kind != Kind::Temp || !trigonometry_.count(in->index)) return false;
    angle = a;
    sign = sg;
    found = true;
    return true;
  };
  if (is_a<add>(arg)) {
    for (std::size_t i = 0; i < arg.nops(); ++i) {
      if (!has_symbol(arg.op(i))) offset += arg.op(i);
      else if (found || !as_angle(arg.op(i))) return false;
    }
    if (!found) return false;
  } else if (!as_angle(arg)) {
    return false;
  }
  const auto& cs = trigonometry_.at(info(angle)->index);
  const ex c = cs.first, s = sign * cs.second;  // cos and sin of sign * angle
  // Exact for the offsets that occur (multiples of pi/2): cos(-pi/2) is 0.
  out = is_cos ? c * cos(offset) - s * sin(offset) : s * cos(offset) + c * sin(offset);
  return true;
}

ex Tape::atomize(const ex& e) {
  if (is_a<numeric>(e) || is_a<symbol>(e)) return e;
  if (!has_symbol(e)) return e;
  if (is_a<mul>(e)) {
    // Keep the numeric factor outside so that 2*a*b and a*b share a temporary.
    ex c = 1, rest = 1;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      if (is_a<numeric>(e.op(i))) c *= e.op(i);
      else rest *= e.op(i);
    }
    if (!c.is_equal(1)) return c * atomize(rest);
  }
  if (is_a<add>(e)) {
    // Canonical sign: a - b and b - a share one temporary. The sign is fixed by
    // the term with the smallest structural key (GiNaC's own order varies).
    std::uint64_t best = 0;
    bool have = false, neg = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex& term = e.op(i);
      ex c = 1, rest = 1;
      if (is_a<mul>(term)) {
        for (std::size_t j = 0; j < term.nops(); ++j) (is_a<numeric>(term.op(j)) ? c : rest) *= term.op(j);
      } else if (!has_symbol(term)) {
        c = term;
      } else {
        rest = term;
      }
      std::uint64_t k = has_symbol(rest) ? key(rest) : 0;
      if (!have || k < best) {
        best = k;
        have = true;
        neg = ex_to<numeric>(c.evalf()).is_negative();
      }
    }
    if (neg) return -atomize(-e);
  }
  auto it = table_.find(e);
  if (it != table_.end()) return temps_[it->second].sym;
  Temp t;
  t.sym = symbol("t" + std::to_string(temps_.size()));
  t.def = e;
  t.deps = deps(e);
  t.symbols = symbols_of(e);
  t.key = key(e);
  int idx = static_cast<int>(temps_.size());
  info_[t.sym] = {Kind::Temp, idx};
  table_.emplace(e, idx);
  temps_.push_back(t);
  if (t.deps.none() && (is_a<mul>(e) || is_a<power>(e))) {  // a product of powers of parameters?
    ex m = 1, f;
    bool all = true, temp = false;
    if (is_a<mul>(e)) {
      for (std::size_t i = 0; i < e.nops() && all; ++i) {
        all = monomial_factor(e.op(i), f, temp);
        if (all) m *= f;
      }
    } else {
      all = monomial_factor(e, m, temp);
    }
    if (all) monomials_[idx] = m;
  }
  return temps_.back().sym;
}

ex Tape::seed(const ex& sym, int which) const {
  const Info* in = info(sym);
  if (!in) throw std::logic_error("tape: unknown symbol in derivative");
  if (which >= 0) return (in->kind == Kind::Q && in->index == which) ? ex(1) : ex(0);
  switch (in->kind) {
    case Kind::Q: return qd_[in->index];
    case Kind::QD: return which == -1 ? ex(qdd_[in->index]) : ex(0);
    case Kind::QDD: throw std::logic_error("tape: time derivative of an acceleration");
    case Kind::T: return 1;
    default: return 0;
  }
}

ex Tape::derive(const ex& e, int which) {
  if (is_a<numeric>(e)) return 0;
  const Deps d = deps(e);
  if (which >= 0 && !d.test(which)) return 0;
  if (which < 0 && d.none()) return 0;
  if (is_a<symbol>(e)) {
    const Info* in = info(e);
    if (in->kind != Kind::Temp) return seed(e, which);
    // The qdd flag only matters where qd appears.
    int key = which;
    if (which == -1) {
      bool has_qd = false;
      for (int i = 0; i < nq_ && !has_qd; ++i) has_qd = d.test(nq_ + i);
      if (!has_qd) key = -2;
    }
    auto it = memo_.find({key, in->index});
    if (it != memo_.end()) return it->second;
    ex r = 0;
    auto rate = rotation_rates_.find(in->index);
    if (rate != rotation_rates_.end()) {
      // Copy: derive() may grow the maps.
      const ex angle = rate->second.first, g = rate->second.second;
      r = intern(g * derive(angle, key));
      memo_[{key, in->index}] = r;
      return r;
    }
    // Copy: derive() may grow temps_ and invalidate references.
    const ex def = temps_[in->index].def;
    const std::vector<ex> syms = temps_[in->index].symbols;
    for (const ex& s : syms) {
      ex ds = derive(s, key);
      if (!ds.is_zero()) r += def.diff(ex_to<symbol>(s)) * ds;
    }
    r = intern(r);
    memo_[{key, in->index}] = r;
    return r;
  }
  ex r = 0;
  for (const ex& s : symbols_of(e)) {
    ex ds = derive(s, which);
    if (!ds.is_zero()) r += e.diff(ex_to<symbol>(s)) * ds;
  }
  return intern(r);
}

ex Tape::partial(const ex& e, int j) { return derive(intern(e), j); }
ex Tape::dt(const ex& e, bool with_qdd) { return derive(intern(e), with_qdd ? -1 : -2); }

double Tape::eval(const ex& e, const std::vector<double>& tv, const std::vector<double>& q,
                  const std::vector<double>& qd, const std::vector<double>& qdd, const std::vector<double>& p,
                  double t) const {
  if (is_a<numeric>(e)) return ex_to<numeric>(e).to_double();
  if (!has_symbol(e)) return ex_to<numeric>(e.evalf()).to_double();
  if (is_a<symbol>(e)) {
    const Info* in = info(e);
    if (!in) throw std::logic_error("tape: unknown symbol in evaluation");
    switch (in->kind) {
      case Kind::Q: return q[in->index];
      case Kind::QD: return qd[in->index];
      case Kind::QDD: return qdd[in->index];
      case Kind::P: return p[in->index];
      case Kind::T: return t;
      case Kind::Temp: return tv[in->index];
    }
  }
  auto arg = [&](std::size_t i) { return eval(e.op(i), tv, q, qd, qdd, p, t); };
  if (is_a<add>(e) || is_a<mul>(e)) {
    // GiNaC's order of the terms varies from run to run; summing (multiplying)
    // the values in sorted order makes the result, and so the reference pose
    // written into model.hpp, the same in every run.
    std::vector<double> v(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) v[i] = arg(i);
    std::sort(v.begin(), v.end());
    double s = is_a<add>(e) ? 0.0 : 1.0;
    for (double x : v) s = is_a<add>(e) ? s + x : s * x;
    return s;
  }
  if (is_a<power>(e)) return std::pow(arg(0), arg(1));
  if (is_a<function>(e)) {
    const std::string n = ex_to<function>(e).get_name();
    if (n == "sin") return std::sin(arg(0));
    if (n == "cos") return std::cos(arg(0));
    if (n == "tan") return std::tan(arg(0));
    if (n == "atan2") return std::atan2(arg(0), arg(1));
    if (n == "atan") return std::atan(arg(0));
    if (n == "asin") return std::asin(arg(0));
    if (n == "acos") return std::acos(arg(0));
    if (n == "exp") return std::exp(arg(0));
    if (n == "log") return std::log(arg(0));
    if (n == "abs") return std::fabs(arg(0));
    throw std::domain_error("function '" + n + "' is not supported");
  }
  throw std::logic_error("tape: cannot evaluate expression");
}

std::vector<double> Tape::evaluate(const std::vector<double>& q, const std::vector<double>& qd,
                                   const std::vector<double>& qdd, const std::vector<double>& p, double t) const {
  std::vector<double> tv(temps_.size());
  for (std::size_t i = 0; i < temps_.size(); ++i) tv[i] = eval(temps_[i].def, tv, q, qd, qdd, p, t);
  return tv;
}

std::vector<double> Tape::evaluate_for(const std::vector<ex>& outputs, const std::vector<double>& q,
                                       const std::vector<double>& qd, const std::vector<double>& qdd,
                                       const std::vector<double>& p, double t) const {
  std::vector<double> tv(temps_.size(), 0.0);
  for (int i : reachable(outputs)) tv[i] = eval(temps_[i].def, tv, q, qd, qdd, p, t);  // increasing: topological
  return tv;
}

double Tape::ops(const ex& e) {
  if (is_a<numeric>(e) || is_a<symbol>(e) || !has_symbol(e)) return 0;
  double n = 0;
  for (std::size_t i = 0; i < e.nops(); ++i) n += ops(e.op(i));
  if (is_a<add>(e)) return n + static_cast<double>(e.nops()) - 1;
  if (is_a<mul>(e)) {
    double k = static_cast<double>(e.nops()) - 1;
    // A factor -1 is a subtraction folded into the parent, not a multiply.
    for (std::size_t i = 0; i < e.nops(); ++i)
      if (e.op(i).is_equal(-1)) k -= 1;
    return n + std::max(0.0, k);
  }
  if (is_a<power>(e)) {
    const ex& x = e.op(1);
    if (is_a<numeric>(x) && ex_to<numeric>(x).is_integer()) {
      double k = std::fabs(ex_to<numeric>(x).to_double());
      return n - ops(x) + (k - 1) + (ex_to<numeric>(x).is_negative() ? 1 : 0);
    }
    return n + 1;
  }
  return n + 1;  // function call
}

double Tape::tree_ops(const ex& e) {
  if (tree_ops_.size() < temps_.size()) tree_ops_.resize(temps_.size(), -1);
  double n = ops(e);
  for (const ex& s : symbols_of(e)) {
    const Info* in = info(s);
    if (!in || in->kind != Kind::Temp) continue;
    // How often s occurs in e, each occurrence carrying its whole tree.
    std::function<double(const ex&)> count = [&](const ex& x) -> double {
      if (x.is_equal(s)) return 1;
      double c = 0;
      for (std::size_t i = 0; i < x.nops(); ++i) c += count(x.op(i));
      return c;
    };
    double& memo = tree_ops_[in->index];
    if (memo < 0) memo = tree_ops(temps_[in->index].def);
    n += count(e) * memo;
  }
  return n;
}

std::vector<char> Tape::parameter_only() const {
  std::vector<char> r(temps_.size(), 0);
  for (std::size_t i = 0; i < temps_.size(); ++i) r[i] = temps_[i].deps.none();
  return r;
}

std::vector<int> Tape::reachable(const std::vector<ex>& outputs, const std::vector<char>* stop) const {
  std::vector<char> mark(temps_.size(), 0);
  if (stop) mark = *stop;  // flagged: as if visited
  std::vector<int> stack;
  auto push = [&](const ex& e) {
    for (const ex& s : symbols_of(e)) {
      const Info* in = info(s);
      if (in && in->kind == Kind::Temp && !mark[in->index]) {
        mark[in->index] = 1;
        stack.push_back(in->index);
      }
    }
  };
  for (const ex& o : outputs) push(o);
  while (!stack.empty()) {
    int t = stack.back();
    stack.pop_back();
    for (const ex& s : temps_[t].symbols) {
      const Info* in = info(s);
      if (in && in->kind == Kind::Temp && !mark[in->index]) {
        mark[in->index] = 1;
        stack.push_back(in->index);
      }
    }
  }
  std::vector<int> out;
  for (std::size_t i = 0; i < mark.size(); ++i)
    if (mark[i] && !(stop && (*stop)[i])) out.push_back(static_cast<int>(i));
  return out;
}

std::uint64_t Tape::key(const ex& e) const {
  if (!has_symbol(e)) {
    double v = ex_to<numeric>(e.evalf()).to_double();
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof v);
    std::memcpy(&bits, &v, sizeof v);
    return mix(1, bits);
  }
  if (is_a<symbol>(e)) {
    const Info* in = info(e);
    if (!in) throw std::logic_error("tape: unknown symbol in key");
    if (in->kind == Kind::Temp) return temps_[in->index].key;
    return mix(2 + static_cast<int>(in->kind), static_cast<std::uint64_t>(in->index));
  }
  std::vector<std::uint64_t> k;
  for (std::size_t i = 0; i < e.nops(); ++i) k.push_back(key(e.op(i)));
  std::uint64_t h;
  if (is_a<add>(e) || is_a<mul>(e)) {
    std::sort(k.begin(), k.end());  // commutative
    h = is_a<add>(e) ? 11 : 12;
  } else if (is_a<power>(e)) {
    h = 13;
  } else if (is_a<function>(e)) {
    h = text_hash(ex_to<function>(e).get_name());
  } else {
    throw std::logic_error("tape: unexpected expression type in key");
  }
  for (auto x : k) h = mix(h, x);
  return h;
}

std::vector<ex> Tape::sorted_operands(const ex& e) const {
  std::vector<std::pair<std::uint64_t, ex>> v;
  for (std::size_t i = 0; i < e.nops(); ++i) v.emplace_back(key(e.op(i)), e.op(i));
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ex> out;
  for (auto& x : v) out.push_back(x.second);
  return out;
}

std::vector<int> Tape::emission_order(const std::vector<ex>& outputs, const std::vector<char>* stop) const {
  std::vector<char> seen(temps_.size(), 0);
  if (stop) seen = *stop;  // flagged: as if emitted
  std::vector<int> order;
  // Post-order depth-first walk; iterative, generated expressions can be deep.
  std::function<void(const ex&)> visit_expr;
  auto visit_temp = [&](int root) {
    std::vector<std::pair<int, std::vector<int>>> stack;
    auto children = [&](int t) {
      std::vector<std::pair<std::uint64_t, int>> c;
      for (const ex& s : temps_[t].symbols) {
        const Info* in = info(s);
        if (in && in->kind == Kind::Temp && !seen[in->index]) c.emplace_back(temps_[in->index].key, in->index);
      }
      std::stable_sort(c.begin(), c.end());
      std::vector<int> r;
      for (auto it = c.rbegin(); it != c.rend(); ++it) r.push_back(it->second);
      return r;
    };
    if (seen[root]) return;
    seen[root] = 1;
    stack.emplace_back(root, children(root));
    while (!stack.empty()) {
      auto& top = stack.back();
      if (top.second.empty()) {
        order.push_back(top.first);
        stack.pop_back();
        continue;
      }
      int c = top.second.back();
      top.second.pop_back();
      if (seen[c]) continue;
      seen[c] = 1;
      stack.emplace_back(c, children(c));
    }
  };
  for (const ex& o : outputs) {
    std::vector<std::pair<std::uint64_t, int>> c;
    for (const ex& s : symbols_of(o)) {
      const Info* in = info(s);
      if (in && in->kind == Kind::Temp && !seen[in->index]) c.emplace_back(temps_[in->index].key, in->index);
    }
    std::stable_sort(c.begin(), c.end());
    for (auto& x : c) visit_temp(x.second);
  }
  return order;
}

}  // namespace hybridyn::gen
