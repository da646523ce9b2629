#include "expression.hpp"

#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace hybridyn::gen {

using namespace GiNaC;

namespace {
const std::set<std::string>& supported_names() {
  static const std::set<std::string> s = {"sin", "cos", "tan", "atan2", "atan", "asin", "acos", "exp", "log", "abs"};
  return s;
}
}  // namespace

void check_expression_text(const Expr& src) {
  const std::string& t = src.text;
  if (t.size() > 2000)
    throw ModelError(src.where, "expression longer than 2000 characters (" + std::to_string(t.size()) + ")");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '^') continue;
    std::size_t j = i + 1;
    while (j < t.size() && (t[j] == ' ' || t[j] == '(')) ++j;
    if (j < t.size() && (t[j] == '-' || t[j] == '+')) ++j;
    std::size_t k = j;
    while (k < t.size() && std::isdigit(static_cast<unsigned char>(t[k]))) ++k;
    bool ok = k > j && k - j <= 2 && std::stoi(t.substr(j, k - j)) <= 64;
    std::size_t r = k;
    while (r < t.size() && (t[r] == ' ' || t[r] == ')')) ++r;
    if (ok && r < t.size() && (t[r] == '^' || t[r] == '.' || t[r] == 'e' || t[r] == 'E')) ok = false;
    if (!ok)
      throw ModelError(src.where, "in '" + t + "': an exponent must be a whole number from -64 to 64 "
                                  "(write sqrt(x) for a square root)");
  }
}

void check_functions(const ex& e, const Expr& src) {
  if (is_a<function>(e)) {
    const std::string n = ex_to<function>(e).get_name();
    if (!supported_names().count(n))
      throw ModelError(src.where, "expression '" + src.text + "' uses the function '" + n +
                                      "', which the generator does not emit (use sin, cos, tan, atan2, atan, asin, "
                                      "acos, exp, log, abs, sqrt)");
  }
  for (std::size_t i = 0; i < e.nops(); ++i) check_functions(e.op(i), src);
}

void check_numbers(const ex& e, const Expr& src) {
  if (is_a<numeric>(e)) {
    const numeric& n = ex_to<numeric>(e);
    const double v = n.is_real() ? n.to_double() : NAN;
    if (!std::isfinite(v)) throw ModelError(src.where, "in '" + src.text + "': a number out of range");
  }
  for (std::size_t i = 0; i < e.nops(); ++i) check_numbers(e.op(i), src);
}

const prototype_table& supported_reader() {
  static const prototype_table table = [] {
    prototype_table t;
    for (const auto& [proto, reader] : get_default_reader())
      if (supported_names().count(proto.first) || proto.first == "sqrt") t.emplace(proto, reader);
    return t;
  }();
  return table;
}

ex read_expression(const symtab& symbols, const Expr& src, const std::string& expected) {
  // YAML's spellings of NaN and infinity (.nan, .inf, -.Inf, ...) and C's:
  // GiNaC would report an "illegal number syntax" of its own rewriting.
  {
    std::string t;
    for (char c : src.text)
      if (!std::isspace(static_cast<unsigned char>(c))) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
    if (!t.empty() && t[0] == '.') t.erase(0, 1);
    const bool named = symbols.count(src.text) > 0;  // a parameter may be called nan
    if (!named && (t == "nan" || t == "inf" || t == "infinity"))
      throw ModelError(src.where, "expected a finite number, got '" + src.text + "' (YAML's NaN or infinity)" + expected);
  }
  try {
    parser reader(symbols, true, supported_reader());
    return reader(src.text);
  } catch (const std::exception& err) {
    std::string why = err.what();
    why = why.substr(0, why.find('\n'));  // GiNaC appends its own source location
    const std::string marker = "no function \"";
    const auto at = why.find(marker);
    if (at != std::string::npos) {
      const std::string name = why.substr(at + marker.size(), why.find('"', at + marker.size()) - at - marker.size());
      throw ModelError(src.where, "expression '" + src.text + "' uses the function '" + name +
                                      "', which the generator does not emit (use sin, cos, tan, atan2, atan, asin, "
                                      "acos, exp, log, abs, sqrt, with their number of arguments)");
    }
    const std::string unknown = "symbol \"";
    const auto u = why.find(unknown);
    if (u != std::string::npos && why.find("not found", u) != std::string::npos)
      why = "unknown name '" + why.substr(u + unknown.size(), why.find('"', u + unknown.size()) - u - unknown.size()) + "'";
    throw ModelError(src.where, "cannot read the expression '" + src.text + "': " + why + expected);
  }
}

double evaluate_constant(const Expr& src, const std::map<std::string, double>& known, const std::string& what) {
  check_expression_text(src);
  symtab syms;
  for (const auto& [name, v] : known) syms[name] = numeric(v);
  syms["pi"] = Pi;
  syms["Pi"] = Pi;
  const std::string expected = " (expected a number, or an expression of numbers" +
                               std::string(known.empty() ? " and pi" : ", pi and the parameters above it") + ", for " +
                               what + ")";
  const ex e = read_expression(syms, src, expected);
  check_functions(e, src);
  double v = NAN;
  try {
    const ex n = e.evalf();
    if (is_a<numeric>(n) && ex_to<numeric>(n).is_real()) v = ex_to<numeric>(n).to_double();
  } catch (const std::exception& err) {
    throw ModelError(src.where, "cannot evaluate '" + src.text + "': " + err.what() + expected);
  }
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << e;
    throw ModelError(src.where, "'" + src.text + "' is not a finite real number (it reads as " + os.str() + ")" + expected);
  }
  return v;
}

}  // namespace hybridyn::gen
