#include "emit.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "kkt.hpp"
#include "version.hpp"

namespace hybridyn::gen {

using namespace GiNaC;

namespace {

std::string literal(double v) {
  if (!std::isfinite(v)) throw std::domain_error("non-finite constant in generated code");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

// Prints an expression over atoms as C++ (precedence: 0 sum, 1 product, 2 atom).
class Printer {
 public:
  // hoisted: temporary -> k, read as p[np + k] (the parameter terms).
  // lanes: the lane-wise form (lanes_file): q, qd, qdd read kLanes samples at
  // once, the functions are hybridyn::lanes' overloads.
  Printer(const Tape& t, const std::map<int, int>& renumber, const std::map<int, int>& hoisted, const Derivation& d,
          bool lanes = false)
      : tape_(t), renumber_(renumber), hoisted_(hoisted), d_(d), lanes_(lanes) {}

  std::string operator()(const ex& e, int prec = 0) const {
    if (is_a<numeric>(e) || !has_symbol(e)) {
      double v = ex_to<numeric>(e.evalf()).to_double();
      std::string s = literal(v);
      return (v < 0 && prec > 0) ? "(" + s + ")" : s;
    }
    if (is_a<symbol>(e)) return name(e);
    if (is_a<add>(e)) {
      std::string s;
      const std::vector<ex> ops = tape_.sorted_operands(e);
      for (std::size_t i = 0; i < ops.size(); ++i) {
        ex term = ops[i];
        bool neg = negative(term);
        std::string body = (*this)(neg ? ex(-term) : term, 1);
        if (i == 0) s = neg ? "-" + body : body;
        else s += (neg ? " - " : " + ") + body;
      }
      return prec > 0 ? "(" + s + ")" : s;
    }
    if (is_a<mul>(e)) {
      if (negative(e)) {
        std::string s = "-" + (*this)(-e, 2);
        return prec > 0 ? "(" + s + ")" : s;
      }
      std::vector<std::string> num, den;
      for (const ex& f : tape_.sorted_operands(e)) {
        if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer() &&
            ex_to<numeric>(f.op(1)).is_negative()) {
          den.push_back((*this)(pow(f.op(0), -f.op(1)), 2));
        } else {
          num.push_back((*this)(f, 2));
        }
      }
      std::string s;
      for (std::size_t i = 0; i < num.size(); ++i) s += (i ? "*" : "") + num[i];
      if (num.empty()) s = "1.0";
      if (!den.empty()) {
        std::string dd;
        for (std::size_t i = 0; i < den.size(); ++i) dd += (i ? "*" : "") + den[i];
        s += "/" + (den.size() > 1 ? "(" + dd + ")" : dd);
      }
      return prec > 1 ? "(" + s + ")" : s;
    }
    if (is_a<power>(e)) {
      const ex& b = e.op(0);
      const ex& x = e.op(1);
      if (is_a<numeric>(x)) {
        const numeric n = ex_to<numeric>(x);
        if (n.is_integer()) {
          long k = n.to_long();
          if (k < 0) {
            std::string s = "1.0/" + (*this)(pow(b, -k), 2);
            return prec > 0 ? "(" + s + ")" : s;
          }
          std::string bb = (*this)(b, 2);
          std::string s;
          if (k <= 4) {
            for (long i = 0; i < k; ++i) s += (i ? "*" : "") + bb;
          } else {
            s = fn("pow") + (*this)(b) + ", " + literal(static_cast<double>(k)) + ")";
          }
          return (prec > 1 && k > 1 && k <= 4) ? "(" + s + ")" : s;
        }
        if (n.is_equal(numeric(1, 2))) return fn("sqrt") + (*this)(b) + ")";
        if (n.is_equal(numeric(-1, 2))) {
          std::string s = "1.0/" + fn("sqrt") + (*this)(b) + ")";
          return prec > 0 ? "(" + s + ")" : s;
        }
      }
      return fn("pow") + (*this)(b) + ", " + (*this)(x) + ")";
    }
    if (is_a<function>(e)) {
      std::string n = ex_to<function>(e).get_name();
      if (n == "abs") n = "fabs";
      std::string s = (lanes_ ? "hybridyn::lanes::" : "std::") + n + "(";
      for (std::size_t i = 0; i < e.nops(); ++i) s += (i ? ", " : "") + (*this)(e.op(i));
      return s + ")";
    }
    throw std::logic_error("emit: unexpected expression type");
  }

 private:
  static bool negative(const ex& e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_negative();
    if (!has_symbol(e)) return ex_to<numeric>(e.evalf()).is_negative();
    if (is_a<mul>(e))
      for (std::size_t i = 0; i < e.nops(); ++i)
        if (is_a<numeric>(e.op(i))) return ex_to<numeric>(e.op(i)).is_negative();
    return false;
  }
  std::string name(const ex& s) const {
    const Tape::Info* in = tape_.info(s);
    if (!in) throw std::logic_error("emit: unknown symbol");
    switch (in->kind) {
      case Tape::Kind::Q: return input("q", in->index);
      case Tape::Kind::QD: return input("qd", in->index);
      case Tape::Kind::QDD: return input("qdd", in->index);
      case Tape::Kind::P:
        if (d_.options.bake_parameters) return literal(d_.model.parameters[in->index].value);
        return "p[" + std::to_string(in->index) + "]";
      case Tape::Kind::Temp: {
        const auto h = hoisted_.find(in->index);
        if (h != hoisted_.end()) return "p[" + std::to_string(d_.model.parameters.size() + h->second) + "]";
        return "t" + std::to_string(renumber_.at(in->index));
      }
      case Tape::Kind::T: return "t";
    }
    return "";
  }
  std::string fn(const char* f) const { return std::string(lanes_ ? "hybridyn::lanes::" : "std::") + f + "("; }
  // Lane-wise, the inputs are loaded once, into q3, qd3, ... (lanes_file).
  std::string input(const char* array, int i) const {
    if (!lanes_) return std::string(array) + "[" + std::to_string(i) + "]";
    std::string name = array + std::to_string(i);
    inputs_.emplace(array, i);
    return name;
  }
  const Tape& tape_;
  const std::map<int, int>& renumber_;
  const std::map<int, int>& hoisted_;
  const Derivation& d_;
  bool lanes_;

 public:
  mutable std::set<std::pair<std::string, int>> inputs_;  // the inputs read, lane-wise
};

std::string stamp(const Derivation& d) {
  // The default derivation says nothing, so that its files stay as they were.
  const std::string how = d.options.dynamics == Options::Dynamics::Projection ? " --dynamics projection" : "";
  return "// Generated from " + d.model.file_basename + " (sha256 " + d.model.sha256 + ") by hybridyn-gen " +
         HYBRIDYN_GEN_VERSION + how + ". Do not edit: change the model file or the generator and regenerate.\n";
}

std::string ns(const Derivation& d) { return "hybridyn_" + d.model.name; }

const char* kSignature = "(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept";
// The force elements' functions: the time t (s) in place of qdd.
const char* kForceSignature = "(const double* q, const double* qd, double t, const double* p, double* out) noexcept";
const char* signature(const Function& f) { return f.force_signature ? kForceSignature : kSignature; }
// Forward dynamics' KKT factorization and solve (kkt.hpp).
const char* kKktSignature =
    "(const double* A, const double* B, const double* rhs, double* Q, double* Lt, double* inverse_pivot, double* x) "
    "noexcept";
// The definitions say that out overlaps no input (top-level qualifiers: the
// function type is the declared one), so that the compiler may read p after
// writing out without reloading.
const char* definition_signature(const Function& f) {
  return f.force_signature ? "(const double* __restrict q, const double* __restrict qd, double t, const double* __restrict p, "
                             "double* __restrict out) noexcept"
                           : "(const double* __restrict q, const double* __restrict qd, const double* __restrict qdd, "
                             "const double* __restrict p, double* __restrict out) noexcept";
}

// A function made of calls of others (Function::calls), each writing its
// outputs after the previous one's.
std::string calls_file(const Derivation& d, const Function& f) {
  std::ostringstream os;
  os << stamp(d);
  os << "// " << f.name << ": " << f.doc << "\n";
  os << "// Calls of the separate functions: the model has no constraints, so they share little.\n";
  os << "#include \"model.hpp\"\n\nnamespace " << ns(d) << " {\n\n";
  os << "void " << f.name << signature(f) << " {\n";
  long long offset = 0;
  for (const std::string& c : f.calls) {
    const Function* part = nullptr;
    for (const auto& g : d.functions)
      if (g.name == c) part = &g;
    if (!part) throw std::logic_error("emit: " + f.name + " calls " + c + ", which is not generated");
    if (part->outputs.empty()) continue;  // J and Jdot qd of a model without constraints
    os << "  " << c << "(q, qd, qdd, p, out" << (offset ? " + " + std::to_string(offset) : std::string()) << ");\n";
    offset += static_cast<long long>(part->outputs.size());
  }
  os << "}\n\n}  // namespace " << ns(d) << "\n";
  return os.str();
}

// What a function's code is printed from: the temporaries in emission
// order, their numbers there, and the parameter terms it reads as
// p[np + k] (hoisted: temporary -> k) where reads_terms.
struct Emission {
  std::map<int, int> hoisted, renumber;
  std::vector<int> temps;
};
Emission emission(const Derivation& d, const std::vector<ex>& outputs, bool reads_terms) {
  Emission e;
  const std::vector<char> parameter_only = d.tape->parameter_only();
  if (reads_terms)
    for (std::size_t k = 0; k < d.parameter_terms.size(); ++k) e.hoisted[d.parameter_terms[k]] = static_cast<int>(k);
  e.temps = d.tape->emission_order(outputs, reads_terms ? &parameter_only : nullptr);
  for (std::size_t i = 0; i < e.temps.size(); ++i) e.renumber[e.temps[i]] = static_cast<int>(i);
  return e;
}

std::string function_file(const Derivation& d, const Function& f) {
  if (!f.calls.empty()) return calls_file(d, f);
  const Tape& tape = *d.tape;
  const Emission em = emission(d, f.outputs, f.reads_parameter_terms);
  const std::vector<int>& temps = em.temps;
  const std::map<int, int>& renumber = em.renumber;
  Printer print(tape, renumber, em.hoisted, d);
  std::ostringstream os;
  os << stamp(d);
  os << "// " << f.name << ": " << f.doc << "\n";
  os << "// " << static_cast<long long>(f.ops_after_cse) << " operations after CSE ("
     << count_text(f.ops_before_cse) << " written out without sharing), " << temps.size()
     << " temporaries" << (f.reads_parameter_terms && !d.parameter_terms.empty() ? "; reads the parameter terms p[np + k]" : "")
     << ".\n";
  os << "#include \"model.hpp\"\n\n#include <cmath>\n\nnamespace " << ns(d) << " {\n\n";
  os << "void " << f.name << definition_signature(f) << " {\n";
  os << "  (void)q;\n  (void)qd;\n  " << (f.force_signature ? "(void)t" : "(void)qdd") << ";\n  (void)p;\n";
  for (int t : temps) os << "  const double t" << renumber.at(t) << " = " << print(tape.def(t)) << ";\n";
  for (std::size_t i = 0; i < f.outputs.size(); ++i) os << "  out[" << i << "] = " << print(f.outputs[i]) << ";\n";
  if (f.outputs.empty()) os << "  (void)out;\n";
  os << "}\n\n}  // namespace " << ns(d) << "\n";
  return os.str();
}

// The lane-wise form of f (lane_function_names(), for batches): the same
// temporaries in the same order, each operation on a hybridyn::Lane of
// kLanes samples, so that every lane computes what one call computes, bit
// for bit (the same IEEE operations; no contraction, -ffp-contract=off). A
// temporary of parameters only stays a double (broadcast where a lane
// meets it); sin and cos of one argument are evaluated together, as the
// compiler fuses them in the scalar code (GCC makes them one sincos call per
// lane; where another compiler calls sin and cos apart, glibc's sin, cos and
// sincos give the same values).
std::string lanes_file(const Derivation& d, const Function& f) {
  // dynamics_terms of a model without constraints is calls of mass_matrix,
  // velocity_product and gravity; written out lane-wise, M's n^2 code would
  // be compiled twice (the n = 32 chain's generated code: 34 s instead of
  // 16). Its lane-wise form calls the one-sample function lane by lane.
  if (!f.calls.empty() && f.name == "dynamics_terms") {
    const int nq = static_cast<int>(d.model.coordinates.size()), size = f.rows * f.cols;
    std::ostringstream os;
    os << stamp(d);
    os << "// " << f.name << "_lanes: " << f.name << " for hybridyn::kLanes samples at once, each array interleaved by lane:\n"
       << "// q[i * kLanes + l] is q_i of sample l (qd, out alike); p as for one sample. Lane by lane, through " << f.name
       << "\n// (a model without constraints: its terms share little, and its lane-wise code would double the compile time).\n";
    os << "#include \"model.hpp\"\n\nnamespace " << ns(d) << " {\n\n";
    os << "void " << f.name << "_lanes" << definition_signature(f) << " {\n";
    os << "  (void)qdd;\n  double ql[" << nq << "], qdl[" << nq << "], o[" << size << "];\n"
       << "  for (int l = 0; l < hybridyn::kLanes; ++l) {\n"
       << "    for (int i = 0; i < " << nq << "; ++i) {\n"
       << "      ql[i] = q[i * hybridyn::kLanes + l];\n      qdl[i] = qd[i * hybridyn::kLanes + l];\n    }\n"
       << "    " << f.name << "(ql, qdl, nullptr, p, o);\n"
       << "    for (int i = 0; i < " << size << "; ++i) out[i * hybridyn::kLanes + l] = o[i];\n  }\n}\n\n}  // namespace "
       << ns(d) << "\n";
    return os.str();
  }
  const Tape& tape = *d.tape;
  // A function made of calls (no constraints) reads the parameter terms in
  // the functions it calls: so does its lane-wise form.
  const bool reads_terms = f.reads_parameter_terms || (!f.calls.empty() && !d.options.bake_parameters);
  const Emission em = emission(d, f.outputs, reads_terms);
  const std::vector<int>& temps = em.temps;
  const std::map<int, int>& renumber = em.renumber;
  Printer print(tape, renumber, em.hoisted, d, true);
  std::set<int> varying;  // temporaries that differ from sample to sample
  auto varies = [&](const ex& e) {
    for (const_preorder_iterator i = e.preorder_begin(); i != e.preorder_end(); ++i) {
      if (!is_a<symbol>(*i)) continue;
      const Tape::Info* in = tape.info(*i);
      if (!in) continue;
      if (in->kind == Tape::Kind::Q || in->kind == Tape::Kind::QD || in->kind == Tape::Kind::QDD) return true;
      if (in->kind == Tape::Kind::Temp && varying.count(in->index)) return true;
    }
    return false;
  };
  // sin and cos of the same argument: the second is defined with the first.
  std::map<std::string, std::pair<int, int>> trig;  // argument -> (sin temp, cos temp), -1 where absent
  for (int t : temps) {
    const ex& e = tape.def(t);
    if (!is_a<function>(e) || e.nops() != 1) continue;
    const std::string n = ex_to<function>(e).get_name();
    if (n != "sin" && n != "cos") continue;
    auto& pair = trig.emplace(print(e.op(0)), std::make_pair(-1, -1)).first->second;
    (n == "sin" ? pair.first : pair.second) = t;
  }
  std::set<int> defined_with_partner;
  std::ostringstream os, body;
  os << stamp(d);
  os << "// " << f.name << "_lanes: " << f.name << " for hybridyn::kLanes samples at once, each array interleaved by lane:\n"
     << "// q[i * kLanes + l] is q_i of sample l (qd, qdd, out alike); p as for one sample. Lane l holds, bit for bit,\n"
     << "// what " << f.name << " gives for sample l.\n";
  for (int t : temps) {
    const ex& e = tape.def(t);
    const bool lane = varies(e);
    if (lane) varying.insert(t);
    if (defined_with_partner.count(t)) continue;
    if (lane && is_a<function>(e) && e.nops() == 1) {
      const auto it = trig.find(print(e.op(0)));
      // t itself the sin or the cos (tan or exp of the same argument are not).
      if (it != trig.end() && it->second.first >= 0 && it->second.second >= 0 &&
          (t == it->second.first || t == it->second.second)) {
        const int ts = it->second.first, tc = it->second.second;
        body << "  hybridyn::Lane t" << renumber.at(ts) << ", t" << renumber.at(tc) << ";\n"
           << "  hybridyn::lanes::sincos(" << it->first << ", t" << renumber.at(ts) << ", t" << renumber.at(tc) << ");\n";
        defined_with_partner.insert(t == ts ? tc : ts);
        varying.insert(t == ts ? tc : ts);
        continue;
      }
    }
    body << "  const " << (lane ? "hybridyn::Lane" : "double") << " t" << renumber.at(t) << " = " << print(e) << ";\n";
  }
  for (std::size_t i = 0; i < f.outputs.size(); ++i)
    body << "  hybridyn::lanes::store(out + " << i << " * hybridyn::kLanes, " << print(f.outputs[i]) << ");\n";
  if (f.outputs.empty()) body << "  (void)out;\n";
  os << "#include \"model.hpp\"\n\n#include <cmath>\n\nnamespace " << ns(d) << " {\n\n";
  os << "void " << f.name << "_lanes" << definition_signature(f) << " {\n";
  os << "  (void)q;\n  (void)qd;\n  (void)qdd;\n  (void)p;\n";
  for (const auto& [array, i] : print.inputs_)
    os << "  const hybridyn::Lane " << array << i << " = hybridyn::lanes::load(" << array << " + " << i
       << " * hybridyn::kLanes);\n";
  os << body.str() << "}\n\n}  // namespace " << ns(d) << "\n";
  return os.str();
}

// The functions the lane-wise form is emitted for (lane_function_names()).
const Function& lanes_function(const Derivation& d, const std::string& name) {
  for (const auto& f : d.functions)
    if (f.name == name) return f;
  throw std::logic_error("emit: no " + name + " for its lane-wise form");
}

// Forward dynamics' KKT factorization and solve for the sparsity of M and J
// in dynamics_terms (the entries it writes as 0.0 are zero for every q).
KktCode kkt_of(const Derivation& d) {
  const Function& f = lanes_function(d, "dynamics_terms");
  const int nq = static_cast<int>(d.model.coordinates.size());
  const std::size_t before_j = static_cast<std::size_t>(nq) * nq + 2 * nq;
  const int nc = static_cast<int>((f.outputs.size() - before_j) / (nq + 1));
  if (before_j + static_cast<std::size_t>(nc) * (nq + 1) != f.outputs.size())
    throw std::logic_error("emit: dynamics_terms' outputs are not M, h, g, J and Jdot qd");
  KktPattern p;
  p.nq = nq;
  p.nc = nc;
  for (std::size_t k = 0; k < static_cast<std::size_t>(nq) * nq; ++k) p.M.push_back(!f.outputs[k].is_zero());
  for (std::size_t k = 0; k < static_cast<std::size_t>(nc) * nq; ++k) p.J.push_back(!f.outputs[before_j + k].is_zero());
  return kkt_code(p, ns(d));
}

std::string kkt_file(const Derivation& d, const KktCode& c) {
  std::ostringstream os;
  os << stamp(d);
  const int nq = static_cast<int>(d.model.coordinates.size());
  const int n = nq + static_cast<int>(constraint_equation_names(d.model).size());
  os << "// kkt_factor_and_solve: forward dynamics' structured KKT factorization (L D L^T), its solve and one step of\n"
     << "// refinement, the runtime's factor_and_solve_structured written out for this model's sparsity: L has " << c.nonzeros
     << " of its\n// " << static_cast<long>(n) * (n - 1) / 2 << " entries below the diagonal, " << c.updates
     << " multiplications in the column updates.\n";
  if (!c.written)
    os << "// Not written: more than " << kLargestWrittenKkt
       << " multiplications and entries of L together (the runtime's loops factor this model).\n";
  os << "#include \"model.hpp\"\n\n";
  if (c.written) os << c.body;
  return os.str();
}

template <class T, class Fn>
std::string array(const std::string& type, const std::string& name, const std::vector<T>& v, Fn fmt,
                  const std::string& empty) {
  std::ostringstream os;
  os << "inline constexpr " << type << " " << name << "[] = {";
  if (v.empty()) os << empty;
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << fmt(v[i]);
  os << "};\n";
  return os.str();
}

std::string header(const Derivation& d, const KktCode& kkt) {
  const Model& m = d.model;
  std::vector<std::string> cn, cu, pn, pu, en, kn;
  std::vector<double> pd;
  std::vector<int> act;
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) {
    cn.push_back(m.coordinates[i].name);
    cu.push_back(m.coordinates[i].unit);
    if (m.coordinates[i].actuated) {
      act.push_back(static_cast<int>(i));
      en.push_back(m.coordinates[i].effort);
    }
  }
  for (const auto& p : m.parameters) {
    pn.push_back(p.name);
    pu.push_back(p.unit);
    pd.push_back(p.value);
  }
  kn = constraint_equation_names(m);
  auto q = [](const std::string& s) { return quoted(s); };
  auto num = [](double v) { return literal(v); };
  auto integer = [](int v) { return std::to_string(v); };
  std::ostringstream os;
  os << stamp(d);
  os << "// Sizes, names and parameter order of model '" << m.name << "'"
     << (m.title.empty() ? "" : " (" + m.title + ")") << ".\n";
  os << "// Every function has the one signature\n//   void f" << kSignature << ";\n"
     << "// q, qd, qdd: coordinates, rates, accelerations (nq each, SI units, coordinate order below);\n"
     << "// p: parameters (np, parameter order below";
  if (d.options.bake_parameters) os << "; this build has them baked in as constants, p is ignored";
  else os << ") followed by the nparameter_terms values parameter_terms computes from them\n"
          << "// (evaluation_parameters() below; parameter_checks and parameter_terms read the np alone";
  os << ");\n// out: caller-owned, filled completely, overlapping no input. Matrices are row-major. No allocation, no exceptions.\n";
  os << "#pragma once\n\n#include <limits>\n\n#include \"../hybridyn_generated_model.hpp\"\n\nnamespace " << ns(d) << " {\n\n";
  os << "inline constexpr const char* model_name = " << quoted(m.name) << ";\n";
  os << "inline constexpr const char* model_file = " << quoted(m.file_basename) << ";\n";
  os << "inline constexpr const char* model_sha256 = " << quoted(m.sha256) << ";\n";
  os << "inline constexpr bool parameters_baked = " << (d.options.bake_parameters ? "true" : "false") << ";\n";
  os << "inline constexpr int nq = " << cn.size() << ";  // generalized coordinates\n";
  os << "inline constexpr int nc = " << kn.size() << ";  // holonomic constraint equations\n";
  os << "inline constexpr int np = " << pn.size() << ";  // parameters\n";
  os << "inline constexpr int nu = " << act.size() << ";  // actuated coordinates\n";
  os << "inline constexpr int npoints = " << d.point_names.size() << ";\n";
  os << "inline constexpr int nframes = " << d.frame_names.size() << ";\n";
  os << "inline constexpr int nderived = " << d.derived_names.size() << ";\n";
  os << "inline constexpr int njacobians = " << m.jacobian_frames.size() << ";  // frames with generated Jacobians\n\n";
  os << array("const char*", "coordinate_names", cn, q, "nullptr");
  os << array("const char*", "coordinate_units", cu, q, "nullptr");
  os << "// Indices into q of the actuated coordinates, and the effort acting on each.\n";
  os << array("int", "actuated_coordinates", act, integer, "-1");
  os << array("const char*", "effort_names", en, q, "nullptr");
  os << array("const char*", "parameter_names", pn, q, "nullptr");
  os << array("const char*", "parameter_units", pu, q, "nullptr");
  os << "// Values from the model file (SI), in parameter order.\n";
  os << array("double", "parameter_defaults", pd, num, "0.0");
  os << "// The values each parameter may take (the model file's range; infinite bounds where none is given),\n"
     << "// and whether each bound is excluded.\n";
  std::vector<double> lo, hi;
  std::vector<int> lo_open, hi_open;
  std::vector<std::string> ranges;
  for (const auto& p : m.parameters) {
    lo.push_back(p.lower);
    hi.push_back(p.upper);
    lo_open.push_back(p.lower_open);
    hi_open.push_back(p.upper_open);
    ranges.push_back(p.range);
  }
  auto bound = [&](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "" : "-") + "std::numeric_limits<double>::infinity()";
    return num(v);
  };
  auto flag = [](int b) { return std::string(b ? "true" : "false"); };
  os << array("double", "parameter_lower", lo, bound, "0.0");
  os << array("double", "parameter_upper", hi, bound, "0.0");
  os << array("bool", "parameter_lower_open", lo_open, flag, "false");
  os << array("bool", "parameter_upper_open", hi_open, flag, "false");
  os << array("const char*", "parameter_ranges", ranges, q, "nullptr");
  os << "// The model's reference pose projected onto the constraints (Gauss-Newton), an assembled pose.\n";
  os << array("double", "reference_pose", d.mobility.pose, num, "0.0");
  os << array("const char*", "constraint_names", kn, q, "nullptr");
  os << array("const char*", "point_names", d.point_names, q, "nullptr");
  os << array("const char*", "frame_names", d.frame_names, q, "nullptr");
  os << array("const char*", "derived_names", d.derived_names, q, "nullptr");
  os << array("const char*", "jacobian_frames", m.jacobian_frames, q, "nullptr");
  if (!m.forces.empty()) {
    std::vector<std::string> fn;
    for (const auto& f : m.forces) fn.push_back(f.name);
    os << "// The force elements (forces:), whose generalized forces applied_forces sums.\n";
    os << "inline constexpr int nforces = " << fn.size() << ";\n";
    os << array("const char*", "force_names", fn, q, "nullptr");
  }
  {
    int tool = -1, tool_jacobian = -1;
    for (std::size_t i = 0; i < d.frame_names.size(); ++i)
      if (!m.tool_frame.empty() && d.frame_names[i] == m.tool_frame) tool = static_cast<int>(i);
    for (std::size_t i = 0; i < m.jacobian_frames.size(); ++i)
      if (!m.tool_frame.empty() && m.jacobian_frames[i] == m.tool_frame) tool_jacobian = static_cast<int>(i);
    os << "// The tool frame (outputs.tool): its index among the frames and among the Jacobian frames, -1 if none.\n";
    os << "inline constexpr int tool_frame = " << tool << ";\n";
    os << "inline constexpr int tool_jacobian = " << tool_jacobian << ";\n";
    std::vector<int> angle;
    for (const auto& c : m.coordinates) angle.push_back(c.unit == "rad");
    os << "// Whether each coordinate is an angle (unit rad): it wraps, 2 pi apart is the same pose.\n";
    os << array("bool", "coordinate_is_angle", angle, [](int b) { return std::string(b ? "true" : "false"); }, "false");
    std::vector<double> lower, upper, velocity, effort;
    for (const auto& c : m.coordinates) {
      lower.push_back(c.lower);
      upper.push_back(c.upper);
      velocity.push_back(c.velocity_limit);
      effort.push_back(c.effort_limit);
    }
    os << "// The model file's limits of each coordinate (limits:, a URDF joint's <limit>), infinite where none is\n"
       << "// given: lower and upper bound, largest |rate|, largest |effort|.\n";
    os << array("double", "coordinate_lower", lower, bound, "0.0");
    os << array("double", "coordinate_upper", upper, bound, "0.0");
    os << array("double", "velocity_limits", velocity, bound, "0.0");
    os << array("double", "effort_limits", effort, bound, "0.0");
  }
  {
    // The frames' tree and elementary transforms, and the points' frames, as
    // the model file gives them (transform_amounts and point_offsets hold the amounts).
    std::vector<int> parents, offsets = {0}, kinds, point_frames;
    auto index_of = [&](const std::string& name) {
      for (std::size_t i = 0; i < m.frames.size(); ++i)
        if (m.frames[i].name == name) return static_cast<int>(i);
      return -1;  // world
    };
    for (const auto& fr : m.frames) {
      parents.push_back(index_of(fr.parent));
      for (const Transform& op : fr.ops) kinds.push_back(static_cast<int>(op.kind));
      offsets.push_back(static_cast<int>(kinds.size()));
    }
    for (const auto& p : m.points) point_frames.push_back(index_of(p.frame));
    os << "// The frame tree: each frame's parent among the frames (-1: world), where its elementary transforms\n"
       << "// start in transform_amounts (nframes + 1 offsets), and their kinds: 0 rot_x, 1 rot_y, 2 rot_z,\n"
       << "// 3 trans_x, 4 trans_y, 5 trans_z, applied left to right (T = T_parent T_1 T_2 ...); each point's frame.\n";
    os << "inline constexpr int ntransforms = " << kinds.size() << ";\n";
    os << array("int", "frame_parents", parents, integer, "-1");
    os << array("int", "frame_transform_offsets", offsets, integer, "0");
    os << array("int", "transform_kinds", kinds, integer, "0");
    os << array("int", "point_frames", point_frames, integer, "-1");
  }
  os << "// Whether the constraints depend on each coordinate (the closed loops' coordinates).\n";
  std::vector<int> loop(d.loop_coordinates.begin(), d.loop_coordinates.end());
  os << array("bool", "loop_coordinates", loop, [](int b) { return std::string(b ? "true" : "false"); }, "false");
  os << "// Whether constraint i depends on coordinate j, nc x nq row-major.\n";
  std::vector<int> dep(d.constraint_dependence.begin(), d.constraint_dependence.end());
  auto boolean = [](int b) { return std::string(b ? "true" : "false"); };
  os << array("bool", "constraint_dependence", dep, boolean, "false");
  os << "// The coordinates' reference values in the model file, before the projection onto the constraints\n"
     << "// (the runtime projects them again when a parameter the constraints depend on changes).\n";
  std::vector<double> refs;
  for (const auto& c : m.coordinates) refs.push_back(c.reference);
  os << array("double", "coordinate_references", refs, num, "0.0");
  os << "// Whether the constraints depend on each parameter, in parameter order.\n";
  std::vector<int> cpar(d.constraint_parameters.begin(), d.constraint_parameters.end());
  os << array("bool", "constraint_parameters", cpar, boolean, "false");
  os << "// The model file's rules on parameter values (as hybridyn-gen applies them), for the runtime to apply to\n"
     << "// the values in use: kind, subject, offset and size into parameter_checks' out, then the first entry and\n"
     << "// the count in parameter_check_parameters of the parameters those values depend on.\n";
  std::vector<int> cp;
  std::vector<std::string> rows;
  int nvalues = 0;
  for (const auto& c : d.parameter_checks) {
    static const char* kinds[] = {"Mass",       "Inertia",           "Distance",          "RodLength",
                                  "RodInertia", "FrictionCoefficient", "SpringCoefficients"};
    rows.push_back("{hybridyn::ParameterCheckKind::" + std::string(kinds[static_cast<int>(c.kind)]) + ", " +
                   quoted(c.subject) + ", " + std::to_string(c.offset) + ", " + std::to_string(c.size) + ", " +
                   std::to_string(cp.size()) + ", " + std::to_string(c.parameters.size()) + "}");
    cp.insert(cp.end(), c.parameters.begin(), c.parameters.end());
    nvalues = c.offset + c.size;
  }
  os << "inline constexpr int nparameter_checks = " << rows.size() << ";\n";
  os << "inline constexpr int nparameter_check_values = " << nvalues << ";  // parameter_checks' out\n";
  os << "// Parameter-only values the functions read as p[np + k] (parameter_terms' out), computed once per parameter set.\n";
  os << "inline constexpr int nparameter_terms = " << d.parameter_terms.size() << ";\n";
  os << "inline constexpr int nevaluation_parameters = np + nparameter_terms;  // the p the functions read\n";
  os << array("int", "parameter_check_parameters", cp, integer, "-1");
  os << "inline constexpr hybridyn::ParameterCheck parameter_check_table[] = {";
  if (rows.empty()) os << "{hybridyn::ParameterCheckKind::Mass, nullptr, 0, 0, 0, 0}";
  for (std::size_t i = 0; i < rows.size(); ++i) os << "\n    " << rows[i] << (i + 1 < rows.size() ? "," : "");
  os << "};\n";
  os << "\n";
  for (const auto& f : d.functions) {
    os << "// " << f.doc << "\n// out: " << f.rows << " x " << f.cols << ".\n";
    os << "void " << f.name << signature(f) << ";\n";
  }
  for (const auto& f : lane_function_names())
    os << "// " << f << " for hybridyn::kLanes samples at once, arrays interleaved by lane (x[i * kLanes + l]).\n"
       << "void " << f << "_lanes" << kSignature << ";\n";
  if (kkt.written)
    os << "// Forward dynamics' KKT factorization, solve and refinement for this model's sparsity\n"
       << "// (hybridyn::GeneratedKktFunction), one sample and kLanes samples.\n"
       << "unsigned kkt_factor_and_solve" << kKktSignature << ";\nunsigned kkt_factor_and_solve_lanes" << kKktSignature
       << ";\n";
  os << "\n// The p the functions read (nevaluation_parameters): the np parameters, then their parameter terms.\n"
     << "// Call it once per parameter set, not per sample.\n"
     << "inline void evaluation_parameters(const double* parameters, double* p) noexcept {\n"
     << "  for (int i = 0; i < np; ++i) p[i] = parameters[i];\n"
     << "  parameter_terms(nullptr, nullptr, nullptr, parameters, p + np);\n}\n";
  os << "\n// Everything above, for the runtime.\nextern const hybridyn::GeneratedModel model;\n\n}  // namespace " << ns(d)
     << "\n";
  return os.str();
}

std::string descriptor(const Derivation& d, const KktCode& kkt) {
  std::ostringstream os;
  os << stamp(d) << "#include \"model.hpp\"\n\nnamespace " << ns(d) << " {\n\n";
  os << "const hybridyn::GeneratedModel model = {\n"
     << "    model_name, model_file, model_sha256, " << quoted(HYBRIDYN_GEN_VERSION) << ", parameters_baked,\n"
     << "    nq, nc, np, nu, npoints, nframes, nderived, njacobians,\n"
     << "    coordinate_names, coordinate_units, actuated_coordinates, effort_names,\n"
     << "    parameter_names, parameter_units, parameter_defaults, reference_pose,\n"
     << "    constraint_names, point_names, frame_names, derived_names, jacobian_frames, loop_coordinates,\n    constraint_dependence,\n"
     << "    coordinate_references, constraint_parameters, nparameter_checks, nparameter_check_values, nparameter_terms,\n"
     << "    parameter_check_table, parameter_check_parameters,\n"
     << "    parameter_lower, parameter_upper, parameter_lower_open, parameter_upper_open, parameter_ranges,\n"
     << "    tool_frame, tool_jacobian, coordinate_is_angle,\n"
     << "    coordinate_lower, coordinate_upper, velocity_limits, effort_limits,\n"
     << "    ntransforms, frame_parents, frame_transform_offsets, transform_kinds, point_frames,\n   ";
  for (const auto& f : d.functions)
    if (!f.force_signature) os << " " << f.name << ",";
  if (d.model.forces.empty()) {
    os << "\n    0, nullptr, nullptr, nullptr, nullptr, nullptr,  // no force elements";
  } else {
    os << "\n    nforces, force_names,";
    for (const auto& f : d.functions)
      if (f.force_signature) os << " " << f.name << ",";
  }
  os << "\n   ";
  for (const auto& f : lane_function_names()) os << " " << f << "_lanes,";
  os << "\n    hybridyn::kLanes,\n";
  os << (kkt.written ? "    kkt_factor_and_solve, kkt_factor_and_solve_lanes,\n"
                     : "    nullptr, nullptr,  // the runtime's loops factor this model\n");
  os << "};\n\n}  // namespace " << ns(d) << "\n";
  return os.str();
}

// What the lane-wise functions are written in: GCC's and Clang's vector
// extension (one vector register: two doubles in SSE2, the x86-64 baseline, four in AVX), its
// operators element by element; the functions of a lane one lane at a time
// (the same libm calls as the scalar code).
std::string lanes_support() {
  return "// The lane-wise functions' samples per call and their type: kLanes doubles, operated on element by element\n"
         "// (GCC's vector extension); a double operand is used in every lane. As wide as a vector register of the\n"
         "// instruction set compiled for: 4 with AVX (HYBRIDYN_ARCH=x86-64-v3 or native), 2 otherwise (SSE2, the\n"
         "// x86-64 baseline, and NEON). A descriptor records the width its code was compiled for (GeneratedModel::lanes),\n"
         "// and the runtime refuses one of another width; the declarations that depend on the width are in an inline\n"
         "// namespace named after it, so that inline functions of the two widths never stand in for each other.\n"
         "#if defined(__AVX__)\n"
         "#define HYBRIDYN_LANE_WIDTH 4\n"
         "#define HYBRIDYN_LANE_NAMESPACE lanes_of_4\n"
         "#else\n"
         "#define HYBRIDYN_LANE_WIDTH 2\n"
         "#define HYBRIDYN_LANE_NAMESPACE lanes_of_2\n"
         "#endif\n"
         "inline namespace HYBRIDYN_LANE_NAMESPACE {\n"
         "inline constexpr int kLanes = HYBRIDYN_LANE_WIDTH;\n"
         "typedef double Lane __attribute__((vector_size(kLanes * sizeof(double))));\n\n"
         "namespace lanes {\n"
         "inline Lane load(const double* x) noexcept {\n  Lane v;\n  __builtin_memcpy(&v, x, sizeof v);\n  return v;\n}\n"
         "inline void store(double* x, Lane v) noexcept { __builtin_memcpy(x, &v, sizeof v); }\n"
         "inline void store(double* x, double v) noexcept {\n  for (int l = 0; l < kLanes; ++l) x[l] = v;\n}\n"
         "inline Lane broadcast(double v) noexcept {\n  Lane r;\n  for (int l = 0; l < kLanes; ++l) r[l] = v;\n  return r;\n}\n"
         "// sin and cos of one argument together (the compiler makes them one sincos per lane).\n"
         "inline void sincos(Lane x, Lane& s, Lane& c) noexcept {\n"
         "  for (int l = 0; l < kLanes; ++l) {\n    s[l] = std::sin(x[l]);\n    c[l] = std::cos(x[l]);\n  }\n}\n"
         "#define HYBRIDYN_LANE_FUNCTION(f)                                            \\\n"
         "  inline double f(double x) noexcept { return std::f(x); }                  \\\n"
         "  inline Lane f(Lane x) noexcept {                                          \\\n"
         "    Lane r;                                                                 \\\n"
         "    for (int l = 0; l < kLanes; ++l) r[l] = std::f(x[l]);                   \\\n"
         "    return r;                                                               \\\n"
         "  }\n"
         "HYBRIDYN_LANE_FUNCTION(sin)\nHYBRIDYN_LANE_FUNCTION(cos)\nHYBRIDYN_LANE_FUNCTION(tan)\n"
         "HYBRIDYN_LANE_FUNCTION(atan)\nHYBRIDYN_LANE_FUNCTION(asin)\nHYBRIDYN_LANE_FUNCTION(acos)\n"
         "HYBRIDYN_LANE_FUNCTION(exp)\nHYBRIDYN_LANE_FUNCTION(log)\nHYBRIDYN_LANE_FUNCTION(fabs)\n"
         "HYBRIDYN_LANE_FUNCTION(sqrt)\n"
         "#undef HYBRIDYN_LANE_FUNCTION\n"
         "#define HYBRIDYN_LANE_FUNCTION2(f)                                                              \\\n"
         "  inline double f(double y, double x) noexcept { return std::f(y, x); }                        \\\n"
         "  inline Lane f(Lane y, Lane x) noexcept {                                                     \\\n"
         "    Lane r;                                                                                    \\\n"
         "    for (int l = 0; l < kLanes; ++l) r[l] = std::f(y[l], x[l]);                                \\\n"
         "    return r;                                                                                  \\\n"
         "  }                                                                                            \\\n"
         "  inline Lane f(Lane y, double x) noexcept { return f(y, broadcast(x)); }                        \\\n"
         "  inline Lane f(double y, Lane x) noexcept { return f(broadcast(y), x); }\n"
         "HYBRIDYN_LANE_FUNCTION2(atan2)\nHYBRIDYN_LANE_FUNCTION2(pow)\n"
         "#undef HYBRIDYN_LANE_FUNCTION2\n"
         "}  // namespace lanes\n\n"
         "// What every model's kkt_factor_and_solve (its kkt.cpp) is built from.\n"
         "namespace kkt {\n"
         "// One sample (double) or kLanes samples (Lane, arrays interleaved by lane): the same operations in the\n"
         "// same order, so that each lane is, bit for bit, the one-sample call.\n"
         "template <class T>\nstruct Io;\n"
         "template <>\nstruct Io<double> {\n"
         "  static double get(const double* x, int i) noexcept { return x[i]; }\n"
         "  static void put(double* x, int i, double v) noexcept { x[i] = v; }\n"
         "  static bool all() noexcept { return true; }\n"
         "  // The pivot of the expected sign (d > 0 for a coordinate, < 0 for a constraint), it and its reciprocal finite.\n"
         "  static bool good(double d, double s, bool positive) noexcept {\n"
         "    const double signed_pivot = positive ? d : -d;\n"
         "    return (signed_pivot > 0) & (signed_pivot - signed_pivot == 0) & (s - s == 0);\n  }\n"
         "  static unsigned bits(bool ok) noexcept { return ok ? 1u : 0u; }\n};\n"
         "template <>\nstruct Io<Lane> {\n"
         "  using Mask = decltype(Lane{} == Lane{});\n"
         "  static Lane get(const double* x, int i) noexcept { return lanes::load(x + i * kLanes); }\n"
         "  static void put(double* x, int i, Lane v) noexcept { lanes::store(x + i * kLanes, v); }\n"
         "  static Mask all() noexcept { return Lane{} == Lane{}; }\n"
         "  static Mask good(Lane d, Lane s, bool positive) noexcept {\n"
         "    const Lane signed_pivot = positive ? d : -d;\n"
         "    return (signed_pivot > 0) & (signed_pivot - signed_pivot == 0) & (s - s == 0);\n  }\n"
         "  static unsigned bits(Mask ok) noexcept {\n    unsigned b = 0;\n"
         "    for (int l = 0; l < kLanes; ++l) b |= (ok[l] != 0 ? 1u : 0u) << l;\n    return b;\n  }\n};\n\n"
         "// K = [A, -B^T; B, 0] by rows (n = nq + nc rows): row i subtracts entry minus_entry[p] of A (rows < nq) or\n"
         "// B (after them) times x[minus_x[p]], p in [minus_start[i], minus_start[i + 1]), and adds entry plus_entry[p]\n"
         "// of B times x[plus_x[p]] (the model's nonzeros only).\n"
         "struct Tables {\n  int n, nq;\n  const int *minus_start, *minus_entry, *minus_x, *plus_start, *plus_entry, *plus_x;\n};\n\n"
         "// r = v - K x with its sums in long double, for lanes l to l + P - 1 of S interleaved samples (S = 1: one\n"
         "// sample), P = 1 or 2 lanes side by side (two x87 accumulation chains; an array of long double sums would\n"
         "// live in memory): each lane's sums in the same order as one sample's. Inlined into each model's\n"
         "// factor_and_solve, where its tables are constants (shared, the loops read them from memory: 8 % slower).\n"
         "template <int S, int P>\n"
         "__attribute__((always_inline)) inline void residual(const Tables& t, const double* A, const double* B, const double* x, const double* v, double* r,\n"
         "              int l) noexcept {\n"
         "  using L = long double;\n"
         "  for (int i = 0; i < t.n; ++i) {\n"
         "    const double* K = i < t.nq ? A : B;\n"
         "    L s0 = v[i * S + l], s1 = P > 1 ? v[i * S + l + 1] : 0.0;\n"
         "    for (int p = t.minus_start[i]; p < t.minus_start[i + 1]; ++p) {\n"
         "      const double* k = K + t.minus_entry[p] * S + l;\n      const double* y = x + t.minus_x[p] * S + l;\n"
         "      s0 -= static_cast<L>(k[0]) * y[0];\n"
         "      if (P > 1) s1 -= static_cast<L>(k[1]) * y[1];\n    }\n"
         "    for (int p = t.plus_start[i]; p < t.plus_start[i + 1]; ++p) {\n"
         "      const double* k = B + t.plus_entry[p] * S + l;\n      const double* y = x + t.plus_x[p] * S + l;\n"
         "      s0 += static_cast<L>(k[0]) * y[0];\n"
         "      if (P > 1) s1 += static_cast<L>(k[1]) * y[1];\n    }\n"
         "    r[i * S + l] = static_cast<double>(s0);\n"
         "    if (P > 1) r[i * S + l + 1] = static_cast<double>(s1);\n"
         "  }\n}\n\n"
         "// The factorization, the solution and one refinement step (the runtime's factor_and_solve_structured) for\n"
         "// N = n unknowns of S samples, from the model's own factor(A, B, Q, Lt, inverse_pivot) and\n"
         "// solve(Q, Lt, B, inverse_pivot, v, x) over T (double, S = 1, or Lane, S = kLanes).\n"
         "template <class T, int S, int N, class Factor, class Solve>\n"
         "unsigned factor_and_solve(Factor factor, Solve solve, const Tables& t, const double* A, const double* B,\n"
         "                          const double* rhs, double* Q, double* Lt, double* inverse_pivot, double* x) noexcept {\n"
         "  const unsigned regular = factor(A, B, Q, Lt, inverse_pivot);\n"
         "  if (!regular) return 0;\n"
         "  solve(Q, Lt, B, inverse_pivot, rhs, x);\n"
         "  double r[N * S], correction[N * S];\n"
         "  if (S == 1) residual<S, 1>(t, A, B, x, rhs, r, 0);\n"
         "  else\n"
         "    for (int l = 0; l < S; l += 2) residual<S, 2>(t, A, B, x, rhs, r, l);  // kLanes is even\n"
         "  solve(Q, Lt, B, inverse_pivot, r, correction);\n"
         "  for (int i = 0; i < N * S; ++i) x[i] += correction[i];\n"
         "  return regular;\n}\n"
         "}  // namespace kkt\n"
         "}  // inline namespace HYBRIDYN_LANE_NAMESPACE\n\n";
}

std::string abi_header() {
  std::ostringstream os;
  os << "// Generated by hybridyn-gen " << HYBRIDYN_GEN_VERSION
     << ". Do not edit. The same for every model: what the runtime needs to call one.\n";
  // An include guard, not #pragma once: a program may see two identical
  // copies (the installed one and one generated for its own model).
  os << "#ifndef HYBRIDYN_GENERATED_MODEL_HPP\n#define HYBRIDYN_GENERATED_MODEL_HPP\n\n#include <cmath>\n\nnamespace hybridyn {\n\n"
     << "// q, qd, qdd: coordinates, rates, accelerations; p: the parameters, then their parameter terms (np +\n"
     << "// nparameter_terms; parameter_checks and parameter_terms read the np alone); out: caller-owned result,\n"
     << "// overlapping no input.\n"
     << "using GeneratedFunction = void (*)" << kSignature << ";\n"
     << "// The force elements' functions: t, the time (s), in place of qdd.\n"
     << "using GeneratedForceFunction = void (*)" << kForceSignature << ";\n"
     << "// Forward dynamics' structured KKT factorization Q = L D L^T, the solution x = K^-1 rhs and one step of\n"
     << "// refinement with a long double residual (runtime/src/forward_dynamics.cpp, factor_and_solve_structured),\n"
     << "// written out for one model's sparsity: A (nq x nq, column-major) and B (nc x nq, row-major) are the\n"
     << "// equilibrated M and J, rhs the equilibrated right-hand side; out: Q and Lt (n x n), inverse_pivot and x (n),\n"
     << "// n = nq + nc: Q column-major with d_j on its diagonal and L (unit lower triangular) below it, Lt by rows\n"
     << "// (row i holds d_k L(i, k), k < i), their lower triangles only, inverse_pivot 1 / d. The result has bit l set\n"
     << "// where sample l factored (bit 0 for one sample); x is not written where no sample did.\n"
     << "using GeneratedKktFunction = unsigned (*)" << kKktSignature << ";\n\n"
     << "// A rule of the model file on parameter values, applied by the runtime to the values in use:\n"
     << "// Mass >= 0 (1 value), Inertia symmetric, positive semi-definite, triangle inequality of the principal\n"
     << "// moments (9 values, row-major), Distance > 0 and RodLength > 0 (1), RodInertia >= 0 (1),\n"
     << "// FrictionCoefficient >= 0 (1), SpringCoefficients: a spring's stiffness, rest length and damping, each >= 0 (3).\n"
     << "enum class ParameterCheckKind : int {\n"
     << "  Mass, Inertia, Distance, RodLength, RodInertia, FrictionCoefficient, SpringCoefficients\n};\n\n"
     << "struct ParameterCheck {\n"
     << "  ParameterCheckKind kind;\n"
     << "  const char* subject;  // the body, rod or constraint; for friction, the coordinate or derived angle\n"
     << "  int offset, size;     // the values in parameter_checks' out\n"
     << "  int first_parameter, nparameters;  // their parameters: parameter_check_parameters[first ...]\n"
     << "};\n\n"
     << "struct GeneratedModel {\n"
     << "  const char* name;\n  const char* model_file;\n  const char* model_sha256;\n  const char* generator_version;\n"
     << "  bool parameters_baked;\n"
     << "  int nq, nc, np, nu, npoints, nframes, nderived, njacobians;\n"
     << "  const char* const* coordinate_names;\n  const char* const* coordinate_units;\n"
     << "  const int* actuated_coordinates;\n  const char* const* effort_names;\n"
     << "  const char* const* parameter_names;\n  const char* const* parameter_units;\n"
     << "  const double* parameter_defaults;\n  const double* reference_pose;\n"
     << "  const char* const* constraint_names;\n  const char* const* point_names;\n"
     << "  const char* const* frame_names;\n  const char* const* derived_names;\n"
     << "  const char* const* jacobian_frames;\n  const bool* loop_coordinates;\n"
     << "  const bool* constraint_dependence;  // nc x nq\n"
     << "  const double* coordinate_references;  // nq: the model file's reference values, not projected\n"
     << "  const bool* constraint_parameters;    // np: whether the constraints depend on p_i\n"
     << "  int nparameter_checks, nparameter_check_values;\n"
     << "  // parameter_terms' out: every function but parameter_checks and parameter_terms reads p[0, np + nparameter_terms).\n"
     << "  int nparameter_terms;\n"
     << "  const ParameterCheck* parameter_check_table;  // nparameter_checks\n"
     << "  const int* parameter_check_parameters;\n"
     << "  // np each: the values a parameter may take, lower and upper bound (infinite where none), whether\n"
     << "  // each bound is excluded, and the range as the model file writes it (\"\" where none).\n"
     << "  const double* parameter_lower;\n  const double* parameter_upper;\n"
     << "  const bool* parameter_lower_open;\n  const bool* parameter_upper_open;\n"
     << "  const char* const* parameter_ranges;\n"
     << "  int tool_frame, tool_jacobian;  // the tool frame among the frames and the Jacobian frames, -1 if none\n"
     << "  const bool* coordinate_is_angle;  // nq: angles wrap (2 pi apart is the same pose)\n"
     << "  // nq each: the model file's limits (a URDF joint's <limit>), infinite where none is given: the lower and\n"
     << "  // upper bound of the coordinate, the largest |rate| and the largest |effort| on it.\n"
     << "  const double* coordinate_lower;\n  const double* coordinate_upper;\n"
     << "  const double* velocity_limits;\n  const double* effort_limits;\n"
     << "  // The frame tree as the model file gives it: each frame's parent (-1: world), the offsets of its\n"
     << "  // elementary transforms in transform_amounts (nframes + 1), their kinds (0 rot_x, 1 rot_y, 2 rot_z,\n"
     << "  // 3 trans_x, 4 trans_y, 5 trans_z; T = T_parent T_1 T_2 ...), and each point's frame (-1: world).\n"
     << "  int ntransforms;\n  const int* frame_parents;\n  const int* frame_transform_offsets;\n"
     << "  const int* transform_kinds;\n  const int* point_frames;\n";
  for (const auto& f : function_names()) os << "  GeneratedFunction " << f << ";\n";
  os << "  // Force elements (the model file's forces:): their count and names; the generalized forces Q(q, qd, t)\n"
     << "  // of all of them (nq), the springs' potential energy (1, J) and the dampers' dissipated power (1, W).\n"
     << "  // A model without force elements has nforces = 0 and null pointers.\n"
     << "  int nforces;\n  const char* const* force_names;\n";
  for (const auto& f : force_function_names()) os << "  GeneratedForceFunction " << f << ";\n";
  os << "  // inverse_dynamics_terms and dynamics_terms for kLanes samples at once (batches): every array\n"
     << "  // interleaved by lane, x[i * kLanes + l] for entry i of sample l; p as for one sample.\n";
  for (const auto& f : lane_function_names()) os << "  GeneratedFunction " << f << "_lanes;\n";
  os << "  // kLanes of the code that filled this descriptor: the width of its lane-wise functions' arrays.\n"
     << "  int lanes;\n"
     << "  // kkt_factor_and_solve, one sample and kLanes samples (arrays interleaved by lane); null where the\n"
     << "  // factorization is too large to be written out (the runtime's loops factor the model).\n"
     << "  GeneratedKktFunction kkt_factor_and_solve, kkt_factor_and_solve_lanes;\n";
  os << "};\n\n" << lanes_support() << "}  // namespace hybridyn\n\n#endif  // HYBRIDYN_GENERATED_MODEL_HPP\n";
  return os.str();
}

}  // namespace

const std::vector<std::string>& function_names() {
  static const std::vector<std::string> names = {
      "constraints",     "constraint_jacobian", "constraint_bias",  "mass_matrix",      "velocity_product",
      "gravity",         "inverse_dynamics",    "inverse_dynamics_terms", "dynamics_terms",
      "kinetic_energy",  "potential_energy",    "points",
      "frames",          "derived",             "derived_rates",    "frame_jacobians",  "frame_biases",
      "transform_amounts", "point_offsets",     "friction_forces",  "parameter_checks", "parameter_terms"};
  return names;
}

const std::vector<std::string>& lane_function_names() {
  static const std::vector<std::string> names = {"inverse_dynamics_terms", "dynamics_terms"};
  return names;
}

const std::vector<std::string>& force_function_names() {
  static const std::vector<std::string> names = {"applied_forces", "spring_forces", "spring_energy", "damping_power"};
  return names;
}

std::vector<std::string> model_function_names(const Model& m) {
  std::vector<std::string> names = function_names();
  if (!m.forces.empty())  // the force functions come right before parameter_checks
    names.insert(names.end() - 2, force_function_names().begin(), force_function_names().end());
  return names;
}

std::vector<std::string> model_files(const Model& m) {
  const std::string dir = m.name + "/";
  std::vector<std::string> files = {dir + "model.hpp", dir + "model.cpp"};
  for (const auto& f : model_function_names(m)) files.push_back(dir + f + ".cpp");
  for (const auto& f : lane_function_names()) files.push_back(dir + f + "_lanes.cpp");
  files.push_back(dir + "kkt.cpp");
  return files;
}

FileSet emit_descriptor_header() {
  return {{"hybridyn_generated_model.hpp", abi_header()}};
}

FileSet emit(const Derivation& d, Part part) {
  // The descriptor header lists function_names(); the model's descriptor lists d.functions in the same order.
  std::vector<std::string> have;
  for (const auto& f : d.functions) have.push_back(f.name);
  if (have != model_function_names(d.model))
    throw std::logic_error("emit: the derivation's functions differ from model_function_names()");
  FileSet files;
  if (part != Part::Model) files = emit_descriptor_header();
  if (part == Part::Header) return files;
  const std::string dir = d.model.name + "/";
  const KktCode kkt = kkt_of(d);
  files[dir + "model.hpp"] = header(d, kkt);
  files[dir + "model.cpp"] = descriptor(d, kkt);
  files[dir + "kkt.cpp"] = kkt_file(d, kkt);
  for (const auto& f : d.functions) files[dir + f.name + ".cpp"] = function_file(d, f);
  for (const auto& f : lane_function_names()) files[dir + f + "_lanes.cpp"] = lanes_file(d, lanes_function(d, f));
  for (const auto& f : model_files(d.model))  // what build systems are told (--print-files)
    if (!files.count(f)) throw std::logic_error("emit: model_files() names " + f + ", which is not written");
  if (files.size() != model_files(d.model).size() + (part == Part::All ? 1 : 0))
    throw std::logic_error("emit: the files written differ from model_files()");
  return files;
}

std::string count_text(double n) {
  char b[32];
  std::snprintf(b, sizeof b, n < 1e15 ? "%.0f" : "%.3g", n);
  return b;
}

double shared_ops(const Derivation& d, const std::vector<std::string>& names) {
  std::vector<ex> outs;
  for (const auto& f : d.functions)
    for (const auto& n : names)
      if (f.name == n) outs.insert(outs.end(), f.outputs.begin(), f.outputs.end());
  double n = 0;
  for (const auto& o : outs) n += Tape::ops(o);
  const std::vector<char> parameter_only = d.tape->parameter_only();  // read, not computed, where hoisted
  const bool hoisted = !d.options.bake_parameters;
  for (int t : d.tape->reachable(outs, hoisted ? &parameter_only : nullptr)) n += Tape::ops(d.tape->def(t));
  return n;
}

}  // namespace hybridyn::gen
