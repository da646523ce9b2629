#include "model.hpp"
#include "expression.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace hybridyn::gen {

std::string Location::str() const {
  std::ostringstream os;
  os << (file.empty() ? "<model>" : file);
  if (line >= 0) os << ":" << line << ":" << column;
  if (!path.empty()) os << ": " << path;
  return os.str();
}

ModelError::ModelError(const Location& where, const std::string& message)
    : std::runtime_error(where.str() + ": " + message), where_(where) {}

int Mobility::joint_count() const {
  int n = 0;
  for (const auto& j : joints) n += j.count;
  return n;
}
int Mobility::joint_freedoms() const {
  int n = 0;
  for (const auto& j : joints) n += j.count * j.dof;
  return n;
}

int Model::constraint_count() const {
  int n = 0;
  for (const auto& c : constraints) n += c.count();
  return n;
}
std::vector<std::string> constraint_equation_names(const Model& m) {
  std::vector<std::string> names;
  for (const auto& c : m.constraints) {
    if (c.kind == Constraint::Kind::Coincident || c.kind == Constraint::Kind::SameOrientation) {
      for (int k : c.components) names.push_back(c.name + "_" + "xyz"[k]);
    } else {
      names.push_back(c.name);
    }
  }
  return names;
}
const Frame* Model::find_frame(const std::string& n) const {
  for (const auto& f : frames)
    if (f.name == n) return &f;
  return nullptr;
}
const Point* Model::find_point(const std::string& n) const {
  for (const auto& p : points)
    if (p.name == n) return &p;
  return nullptr;
}

namespace {

// A node with its key path and the `foreach` substitutions in force.
struct Ctx {
  const std::string* file;
  std::string path;
  std::map<std::string, std::string> subst;
};

std::string node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return "a scalar '" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined node";
  }
}

Location loc(const YAML::Node& n, const Ctx& c) {
  Location l;
  l.file = *c.file;
  if (n.IsDefined()) {
    auto m = n.Mark();
    if (m.line >= 0) {
      l.line = m.line + 1;
      l.column = m.column + 1;
    }
  }
  l.path = c.path;
  return l;
}

[[noreturn]] void fail(const YAML::Node& n, const Ctx& c, const std::string& msg) {
  throw ModelError(loc(n, c), msg);
}

Ctx child(const Ctx& c, const std::string& key) {
  Ctx r = c;
  r.path = c.path.empty() ? key : c.path + "." + key;
  return r;
}
Ctx child(const Ctx& c, std::size_t i) {
  Ctx r = c;
  r.path = c.path + "[" + std::to_string(i) + "]";
  return r;
}

std::string substitute(const std::string& s, const Ctx& c) {
  if (c.subst.empty() || s.find('{') == std::string::npos) return s;
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '{') {
      auto j = s.find('}', i);
      if (j != std::string::npos) {
        auto it = c.subst.find(s.substr(i + 1, j - i - 1));
        if (it != c.subst.end()) {
          out += it->second;
          i = j;
          continue;
        }
      }
    }
    out += s[i];
  }
  return out;
}

void require_map(const YAML::Node& n, const Ctx& c, const std::set<std::string>& allowed,
                 const std::set<std::string>& required) {
  if (!n.IsMap()) fail(n, c, "expected a mapping, got " + node_kind(n));
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, c, "expected a key name, got " + node_kind(kv.first));
    const std::string k = kv.first.Scalar();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, child(c, k), "unknown key '" + k + "' (expected one of: " + list + ")");
    }
  }
  for (const auto& r : required)
    if (!n[r]) fail(n, c, "missing required key '" + r + "'");
}

std::string scalar(const YAML::Node& n, const Ctx& c) {
  if (!n.IsScalar()) fail(n, c, "expected a scalar, got " + node_kind(n));
  return substitute(n.Scalar(), c);
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

std::string name_of(const YAML::Node& n, const Ctx& c) {
  std::string s = scalar(n, c);
  if (!is_identifier(s))
    fail(n, c, "expected a name made of letters, digits and '_' (not starting with a digit), got '" + s + "'");
  return s;
}

double number(const YAML::Node& n, const Ctx& c) {
  std::string s = scalar(n, c);
  std::string lower;
  for (char ch : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* bad : {".nan", "nan", ".inf", "-.inf", "+.inf", "inf", "-inf", "+inf", "infinity"})
    if (lower == bad) fail(n, c, "expected a finite number, got '" + s + "'");
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    fail(n, c, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) fail(n, c, "expected a finite number, got '" + s + "'");
  return v;
}

// The shortest decimal that reads back as v.
std::string fmt_number(double v) {
  for (int digits = 1;; ++digits) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    if (digits >= 17 || std::stod(os.str()) == v) return os.str();
  }
}

// range: an interval "(lo, hi)", "[lo, hi]" or mixed, bounds numbers or
// -inf / inf (always open).
void read_range(const YAML::Node& n, const Ctx& c, Parameter& p) {
  const std::string s = scalar(n, c);
  const auto comma = s.find(',');
  if (s.size() < 5 || (s.front() != '(' && s.front() != '[') || (s.back() != ')' && s.back() != ']') ||
      comma == std::string::npos)
    fail(n, c, "expected an interval such as \"(0, inf)\" or \"[0, 1.5]\", got '" + s + "'");
  auto bound = [&](std::string t) {
    t.erase(0, t.find_first_not_of(" \t"));
    t.erase(t.find_last_not_of(" \t") + 1);
    if (t == "inf" || t == "+inf") return std::numeric_limits<double>::infinity();
    if (t == "-inf") return -std::numeric_limits<double>::infinity();
    try {
      std::size_t used = 0;
      const double v = std::stod(t, &used);
      if (used == t.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    fail(n, c, "expected a number, -inf or inf as a bound of the range, got '" + t + "'");
    return 0.0;
  };
  p.lower = bound(s.substr(1, comma - 1));
  p.upper = bound(s.substr(comma + 1, s.size() - comma - 2));
  p.lower_open = s.front() == '(' || std::isinf(p.lower);
  p.upper_open = s.back() == ')' || std::isinf(p.upper);
  if (!(p.lower < p.upper || (p.lower == p.upper && !p.lower_open && !p.upper_open)))
    fail(n, c, "the range '" + s + "' is empty");
  p.range = s;
}

bool in_range(const Parameter& p, double v) {
  return (p.lower_open ? v > p.lower : v >= p.lower) && (p.upper_open ? v < p.upper : v <= p.upper);
}

int integer(const YAML::Node& n, const Ctx& c) {
  double v = number(n, c);
  if (v != std::floor(v) || std::fabs(v) > 1e6) fail(n, c, "expected a whole number, got '" + scalar(n, c) + "'");
  return static_cast<int>(v);
}

Expr expr(const YAML::Node& n, const Ctx& c) {
  Expr e;
  e.text = scalar(n, c);
  e.where = loc(n, c);
  if (e.text.empty()) fail(n, c, "expected an expression, got an empty string");
  return e;
}

// A number, or an expression of numbers, pi and the names in `known`
// (-15*pi/180, 2*r1), evaluated now: parameter values and reference values.
double constant(const YAML::Node& n, const Ctx& c, const std::map<std::string, double>& known,
                const std::string& what) {
  const std::string s = scalar(n, c);
  bool plain = false;
  try {
    std::size_t used = 0;
    (void)std::stod(s, &used);
    plain = used == s.size();
  } catch (const std::exception&) {
  }
  std::string lower;
  for (char ch : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* bad : {".nan", ".inf", "-.inf", "+.inf"})
    if (lower == bad) plain = true;
  if (plain) return number(n, c);  // its messages for nan and inf
  return evaluate_constant(expr(n, c), known, what);
}

void vec3(const YAML::Node& n, const Ctx& c, Expr out[3]) {
  if (!n.IsSequence() || n.size() != 3)
    fail(n, c, "expected a list of 3 expressions [x, y, z], got " +
                   (n.IsSequence() ? "a list of " + std::to_string(n.size()) : node_kind(n)));
  for (std::size_t i = 0; i < 3; ++i) out[i] = expr(n[i], child(c, i));
}

int axis_index(const YAML::Node& n, const Ctx& c, int* sign, bool allow_z) {
  std::string s = scalar(n, c);
  *sign = 1;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    *sign = s[0] == '-' ? -1 : 1;
    s = s.substr(1);
  }
  if (s == "x") return 0;
  if (s == "y") return 1;
  if (s == "z" && allow_z) return 2;
  fail(n, c, std::string("expected an axis (") + (allow_z ? "x, y or z" : "x or y") +
                 ", optionally signed), got '" + scalar(n, c) + "'");
}

// Calls fn(item, ctx) for every item of a list, expanding
// {foreach: {var: [v1, v2, ...]}, do: [items]} groups with {var} substituted.
template <class Fn>
void each(const YAML::Node& list, const Ctx& c, Fn fn) {
  if (!list.IsSequence()) fail(list, c, "expected a list, got " + node_kind(list));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    Ctx ci = child(c, i);
    if (item.IsMap() && item["foreach"]) {
      require_map(item, ci, {"foreach", "do"}, {"foreach", "do"});
      const YAML::Node fe = item["foreach"];
      Ctx cf = child(ci, "foreach");
      if (!fe.IsMap() || fe.size() != 1) fail(fe, cf, "expected one variable with its values, e.g. {k: [1, 2, 3]}");
      const std::string var = name_of(fe.begin()->first, cf);
      const YAML::Node values = fe.begin()->second;
      if (!values.IsSequence() || values.size() == 0) fail(values, child(cf, var), "expected a non-empty list of values");
      for (std::size_t v = 0; v < values.size(); ++v) {
        Ctx cv = child(ci, "do");
        cv.subst[var] = scalar(values[v], child(child(cf, var), v));
        cv.path += "(" + var + "=" + cv.subst[var] + ")";
        each(item["do"], cv, fn);
      }
    } else {
      fn(item, ci);
    }
  }
}

Direction direction(const YAML::Node& n, const Ctx& c) {
  Direction d;
  if (n.IsMap() && n["axis"]) {
    require_map(n, c, {"frame", "axis"}, {"frame", "axis"});
    d.is_axis = true;
    d.frame = name_of(n["frame"], child(c, "frame"));
    d.axis = axis_index(n["axis"], child(c, "axis"), &d.sign, true);
  } else {
    require_map(n, c, {"from", "to"}, {"from", "to"});
    d.from = name_of(n["from"], child(c, "from"));
    d.to = name_of(n["to"], child(c, "to"));
  }
  return d;
}

void read_inertia(const YAML::Node& n, const Ctx& c, Body& b) {
  for (auto& row : b.inertia)
    for (auto& e : row) e = Expr{"0", loc(n, c)};
  if (n.IsScalar() && scalar(n, c) == "zero") return;
  if (n.IsMap() && n["diag"]) {
    require_map(n, c, {"diag"}, {"diag"});
    Expr d[3];
    vec3(n["diag"], child(c, "diag"), d);
    for (int i = 0; i < 3; ++i) b.inertia[i][i] = d[i];
    return;
  }
  if (n.IsMap() && n["matrix"]) {
    require_map(n, c, {"matrix"}, {"matrix"});
    const YAML::Node m = n["matrix"];
    Ctx cm = child(c, "matrix");
    if (!m.IsSequence() || m.size() != 3) fail(m, cm, "expected 3 rows of 3 expressions");
    for (std::size_t i = 0; i < 3; ++i) vec3(m[i], child(cm, i), b.inertia[i]);
    return;
  }
  fail(n, c, "expected 'zero', {diag: [Ixx, Iyy, Izz]} or {matrix: [[..], [..], [..]]}, got " + node_kind(n));
}

const std::map<std::string, int>& joint_dofs() {
  static const std::map<std::string, int> m = {{"R", 1}, {"P", 1}, {"H", 1}, {"C", 2}, {"U", 2},
                                               {"S", 3}, {"E", 3}, {"F", 0}};
  return m;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned i = 0; i < len; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 15];
  }
  return s;
}

}  // namespace

namespace {
Model parse(const std::string& text, const std::string& file, bool imported) {
  Model m;
  m.imported = imported;
  m.file = file;
  auto slash = file.find_last_of('/');
  m.file_basename = slash == std::string::npos ? file : file.substr(slash + 1);
  m.sha256 = sha256_hex(text);
  Ctx c{&m.file, "", {}};

  if (text.find('\0') != std::string::npos)
    throw ModelError(Location{file, -1, -1, ""}, "expected a YAML text file, got binary data (a NUL byte)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Location l{file, e.mark.line >= 0 ? e.mark.line + 1 : -1, e.mark.column >= 0 ? e.mark.column + 1 : -1, ""};
    throw ModelError(l, "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw ModelError(Location{file, -1, -1, ""}, "expected a model (a YAML mapping), got an empty file");
  require_map(root, c,
              {"format", "name", "title", "source", "parameters", "gravity", "coordinates", "frames", "points",
               "derived", "bodies", "constraints", "mobility", "outputs", "friction", "forces"},
              imported ? std::set<std::string>{"format", "name", "parameters", "coordinates", "frames", "bodies", "constraints"}
                       : std::set<std::string>{"format", "name", "parameters", "coordinates", "frames", "bodies", "constraints", "mobility"});
  if (imported && root["mobility"])
    fail(root["mobility"], child(c, "mobility"), "a URDF import takes its mobility from the rank of the closures, not from a mobility section");
  {
    std::string f = scalar(root["format"], child(c, "format"));
    if (f != "hybridyn-model 1")
      fail(root["format"], child(c, "format"), "expected 'hybridyn-model 1', got '" + f + "'");
  }
  // The model name may start with a digit: it is used behind "hybridyn_".
  m.name = scalar(root["name"], child(c, "name"));
  if (!is_identifier("m" + m.name))
    fail(root["name"], child(c, "name"), "expected a model name of letters, digits and '_', got '" + m.name + "'");
  if (root["title"]) m.title = scalar(root["title"], child(c, "title"));

  std::set<std::string> names = {"world"};
  auto claim = [&](const std::string& n, const YAML::Node& node, const Ctx& cc) {
    // GiNaC's reader takes these as its constants whatever a symbol table
    // says: a parameter named Euler would silently be 0.5772 in the code.
    for (const char* constant : {"pi", "Pi", "Euler", "Catalan", "I"})
      if (n == constant)
        fail(node, cc, "the name '" + n + "' is reserved: expressions read pi, Pi, Euler, Catalan and I as constants "
                       "(pi, Euler's gamma 0.5772, Catalan's 0.9160, the imaginary unit); choose another");
    if (!names.insert(n).second) fail(node, cc, "the name '" + n + "' is used twice (or is reserved)");
  };

  // parameters: {name: {value, unit, source, assumption}}
  {
    const YAML::Node ps = root["parameters"];
    Ctx cp = child(c, "parameters");
    if (!ps.IsMap()) fail(ps, cp, "expected a mapping of parameter names, got " + node_kind(ps));
    // Values may be expressions of the parameters above them.
    std::map<std::string, double> known;
    for (const auto& kv : ps) {
      Parameter p;
      p.name = name_of(kv.first, cp);
      Ctx ck = child(cp, p.name);
      claim(p.name, kv.first, ck);
      if (kv.second.IsScalar()) {
        p.value = constant(kv.second, ck, known, "a parameter value");
      } else {
        require_map(kv.second, ck, {"value", "unit", "source", "assumption", "range"}, {"value"});
        p.value = constant(kv.second["value"], child(ck, "value"), known, "a parameter value");
        if (kv.second["range"]) read_range(kv.second["range"], child(ck, "range"), p);
        if (kv.second["unit"]) p.unit = scalar(kv.second["unit"], child(ck, "unit"));
        if (kv.second["source"]) p.source = scalar(kv.second["source"], child(ck, "source"));
        if (kv.second["assumption"]) p.assumption = scalar(kv.second["assumption"], child(ck, "assumption"));
      }
      p.where = loc(kv.first, ck);
      if (!p.range.empty() && !in_range(p, p.value))
        fail(kv.second, ck, "the value " + fmt_number(p.value) + " is outside the parameter's range " + p.range);
      known[p.name] = p.value;
      m.parameters.push_back(p);
    }
  }

  // coordinates; reference values may be expressions of the parameters
  std::map<std::string, double> parameter_values;
  for (const Parameter& p : m.parameters) parameter_values[p.name] = p.value;
  each(root["coordinates"], child(c, "coordinates"), [&](const YAML::Node& n, const Ctx& cc) {
    require_map(n, cc, {"name", "unit", "reference", "actuated", "limits", "note"}, {"name", "unit", "reference"});
    Coordinate q;
    q.name = name_of(n["name"], child(cc, "name"));
    claim(q.name, n["name"], child(cc, "name"));
    // The unit says what the coordinate is: an angle (wrapped, efforts in
    // N m) or a length (efforts in N); SI only, as everywhere in the file.
    q.unit = scalar(n["unit"], child(cc, "unit"));
    if (q.unit != "rad" && q.unit != "m")
      fail(n["unit"], child(cc, "unit"),
           "expected rad (an angle) or m (a length), in SI units as everywhere in the file, got '" + q.unit + "'");
    q.reference = constant(n["reference"], child(cc, "reference"), parameter_values, "a reference value");
    if (n["actuated"]) {
      const YAML::Node a = n["actuated"];
      Ctx ca = child(cc, "actuated");
      require_map(a, ca, {"effort", "unit"}, {"effort"});
      q.actuated = true;
      q.effort = name_of(a["effort"], child(ca, "effort"));
      // Efforts are named in the results (id --json, Python's effort_names): one name, one effort.
      for (const Coordinate& o : m.coordinates)
        if (o.actuated && o.effort == q.effort)
          fail(a["effort"], child(ca, "effort"),
               "the effort name '" + q.effort + "' is used twice (coordinates " + o.name + " and " + q.name + ")");
      if (a["unit"]) {
        q.effort_unit = scalar(a["unit"], child(ca, "unit"));
        // The effort on a length is a force, on an angle a torque: a unit that says otherwise is a slip
        // (a motor on the wrong coordinate, or a torque where the joint is prismatic).
        const bool angle = q.unit == "rad";
        static const char* const torque[] = {"N*m", "N m", "Nm", "N.m", "N-m", "N\u00b7m"};
        bool ok = !angle && q.effort_unit == "N";
        for (const char* t : torque) ok = ok || (angle && q.effort_unit == t);
        if (!ok)
          fail(a["unit"], child(ca, "unit"),
               std::string("expected ") +
                   (angle ? "N*m (or N m, Nm, N.m, N-m, N\u00b7m: a torque, coordinate '" : "N (a force: coordinate '") +
                   q.name + "' is " + (angle ? "an angle, rad" : "a length, m") + "), got '" + q.effort_unit + "'");
      }
    }
    if (const YAML::Node l = n["limits"]) {
      Ctx cl = child(cc, "limits");
      require_map(l, cl, {"lower", "upper", "velocity", "effort"}, {});
      if (l["lower"]) q.lower = constant(l["lower"], child(cl, "lower"), parameter_values, "a lower limit");
      if (l["upper"]) q.upper = constant(l["upper"], child(cl, "upper"), parameter_values, "an upper limit");
      if (!(q.lower <= q.upper))
        fail(l, cl, "expected lower <= upper, got " + fmt_number(q.lower) + " > " + fmt_number(q.upper));
      if (l["velocity"]) q.velocity_limit = constant(l["velocity"], child(cl, "velocity"), parameter_values, "a velocity limit");
      if (l["effort"]) q.effort_limit = constant(l["effort"], child(cl, "effort"), parameter_values, "an effort limit");
      if (!(q.velocity_limit >= 0)) fail(l["velocity"], child(cl, "velocity"), "expected a velocity limit >= 0, got " + fmt_number(q.velocity_limit));
      if (!(q.effort_limit >= 0)) fail(l["effort"], child(cl, "effort"), "expected an effort limit >= 0, got " + fmt_number(q.effort_limit));
    }
    q.where = loc(n, cc);
    m.coordinates.push_back(q);
  });
  if (m.coordinates.empty()) fail(root["coordinates"], child(c, "coordinates"), "expected at least one coordinate");

  if (root["gravity"]) {
    vec3(root["gravity"], child(c, "gravity"), m.gravity);
  } else {
    for (auto& g : m.gravity) g = Expr{"0", Location{file, -1, -1, "gravity"}};
  }

  // frames
  std::set<std::string> frame_names = {"world"};
  each(root["frames"], child(c, "frames"), [&](const YAML::Node& n, const Ctx& cc) {
    require_map(n, cc, {"name", "parent", "dh", "transforms", "note"}, {"name", "parent"});
    Frame f;
    f.name = name_of(n["name"], child(cc, "name"));
    claim(f.name, n["name"], child(cc, "name"));
    f.parent = name_of(n["parent"], child(cc, "parent"));
    f.where = loc(n, cc);
    if (!frame_names.count(f.parent))
      fail(n["parent"], child(cc, "parent"),
           "unknown parent frame '" + f.parent + "' (a frame's parent must be 'world' or listed before it)");
    if (n["dh"] && n["transforms"]) fail(n, cc, "give either 'dh' or 'transforms', not both");
    if (n["dh"]) {
      const YAML::Node d = n["dh"];
      Ctx cd = child(cc, "dh");
      require_map(d, cd, {"alpha", "a", "theta", "d"}, {"alpha", "a", "theta", "d"});
      f.from_dh = true;
      f.dh_alpha = expr(d["alpha"], child(cd, "alpha"));
      f.dh_a = expr(d["a"], child(cd, "a"));
      f.dh_theta = expr(d["theta"], child(cd, "theta"));
      f.dh_d = expr(d["d"], child(cd, "d"));
      f.ops = {{Transform::Kind::RotX, f.dh_alpha},
               {Transform::Kind::TransX, f.dh_a},
               {Transform::Kind::RotZ, f.dh_theta},
               {Transform::Kind::TransZ, f.dh_d}};
    } else if (n["transforms"]) {
      static const std::map<std::string, Transform::Kind> kinds = {
          {"rot_x", Transform::Kind::RotX},     {"rot_y", Transform::Kind::RotY},
          {"rot_z", Transform::Kind::RotZ},     {"trans_x", Transform::Kind::TransX},
          {"trans_y", Transform::Kind::TransY}, {"trans_z", Transform::Kind::TransZ}};
      const YAML::Node t = n["transforms"];
      Ctx ct = child(cc, "transforms");
      if (!t.IsSequence()) fail(t, ct, "expected a list of {rot_x|rot_y|rot_z|trans_x|trans_y|trans_z: expression}");
      for (std::size_t i = 0; i < t.size(); ++i) {
        Ctx ci = child(ct, i);
        if (!t[i].IsMap() || t[i].size() != 1)
          fail(t[i], ci, "expected one {rot_x|rot_y|rot_z|trans_x|trans_y|trans_z: expression}, got " + node_kind(t[i]));
        std::string k = scalar(t[i].begin()->first, ci);
        auto it = kinds.find(k);
        if (it == kinds.end())
          fail(t[i].begin()->first, ci, "unknown transform '" + k + "' (expected rot_x, rot_y, rot_z, trans_x, trans_y or trans_z)");
        f.ops.push_back({it->second, expr(t[i].begin()->second, child(ci, k))});
      }
    } else {
      fail(n, cc, "expected 'dh: {alpha, a, theta, d}' or 'transforms: [...]'");
    }
    frame_names.insert(f.name);
    m.frames.push_back(f);
  });

  if (root["points"]) {
    each(root["points"], child(c, "points"), [&](const YAML::Node& n, const Ctx& cc) {
      require_map(n, cc, {"name", "frame", "at", "note"}, {"name", "frame", "at"});
      Point p;
      p.name = name_of(n["name"], child(cc, "name"));
      claim(p.name, n["name"], child(cc, "name"));
      p.frame = name_of(n["frame"], child(cc, "frame"));
      if (!frame_names.count(p.frame)) fail(n["frame"], child(cc, "frame"), "unknown frame '" + p.frame + "'");
      vec3(n["at"], child(cc, "at"), p.at);
      p.where = loc(n, cc);
      m.points.push_back(p);
    });
  }
  auto need_point = [&](const std::string& p, const YAML::Node& n, const Ctx& cc) {
    if (!m.find_point(p)) fail(n, cc, "unknown point '" + p + "'");
  };
  auto need_frame = [&](const std::string& f, const YAML::Node& n, const Ctx& cc) {
    if (!frame_names.count(f)) fail(n, cc, "unknown frame '" + f + "'");
  };

  if (root["derived"]) {
    each(root["derived"], child(c, "derived"), [&](const YAML::Node& n, const Ctx& cc) {
      require_map(n, cc, {"name", "unit", "angle", "note"}, {"name", "angle"});
      Derived d;
      d.name = name_of(n["name"], child(cc, "name"));
      claim(d.name, n["name"], child(cc, "name"));
      if (n["unit"]) d.unit = scalar(n["unit"], child(cc, "unit"));
      if (n["note"]) d.note = scalar(n["note"], child(cc, "note"));
      const YAML::Node a = n["angle"];
      Ctx ca = child(cc, "angle");
      require_map(a, ca, {"frame", "axis", "toward"}, {"frame", "axis", "toward"});
      d.frame = name_of(a["frame"], child(ca, "frame"));
      need_frame(d.frame, a["frame"], child(ca, "frame"));
      d.axis = axis_index(a["axis"], child(ca, "axis"), &d.sign, false);
      d.toward = direction(a["toward"], child(ca, "toward"));
      if (d.toward.is_axis) need_frame(d.toward.frame, a["toward"], child(ca, "toward"));
      else {
        need_point(d.toward.from, a["toward"], child(ca, "toward"));
        need_point(d.toward.to, a["toward"], child(ca, "toward"));
      }
      d.where = loc(n, cc);
      m.derived.push_back(d);
    });
  }

  each(root["bodies"], child(c, "bodies"), [&](const YAML::Node& n, const Ctx& cc) {
    Body b;
    b.where = loc(n, cc);
    if (n.IsMap() && n["rod"]) {
      require_map(n, cc, {"name", "rod", "mass", "com_from_start", "inertia_perpendicular", "assumption", "note"},
                  {"name", "rod", "mass", "com_from_start", "inertia_perpendicular"});
      b.kind = Body::Kind::Rod;
      const YAML::Node r = n["rod"];
      Ctx cr = child(cc, "rod");
      require_map(r, cr, {"from", "to", "length"}, {"from", "to", "length"});
      b.from = name_of(r["from"], child(cr, "from"));
      b.to = name_of(r["to"], child(cr, "to"));
      need_point(b.from, r["from"], child(cr, "from"));
      need_point(b.to, r["to"], child(cr, "to"));
      b.length = expr(r["length"], child(cr, "length"));
      b.com_from_start = expr(n["com_from_start"], child(cc, "com_from_start"));
      b.inertia_perpendicular = expr(n["inertia_perpendicular"], child(cc, "inertia_perpendicular"));
    } else {
      require_map(n, cc, {"name", "frame", "mass", "com", "inertia", "assumption", "note"},
                  {"name", "frame", "mass", "com", "inertia"});
      b.frame = name_of(n["frame"], child(cc, "frame"));
      need_frame(b.frame, n["frame"], child(cc, "frame"));
      vec3(n["com"], child(cc, "com"), b.com);
      read_inertia(n["inertia"], child(cc, "inertia"), b);
    }
    b.name = name_of(n["name"], child(cc, "name"));
    claim(b.name, n["name"], child(cc, "name"));
    b.mass = expr(n["mass"], child(cc, "mass"));
    if (n["assumption"]) b.assumption = scalar(n["assumption"], child(cc, "assumption"));
    m.bodies.push_back(b);
  });

  each(root["constraints"], child(c, "constraints"), [&](const YAML::Node& n, const Ctx& cc) {
    require_map(n, cc, {"name", "distance", "point_on_plane", "coincident", "same_orientation", "expression", "paper"},
                {"name"});
    Constraint k;
    k.name = name_of(n["name"], child(cc, "name"));
    claim(k.name, n["name"], child(cc, "name"));
    if (n["paper"]) k.paper = scalar(n["paper"], child(cc, "paper"));
    k.where = loc(n, cc);
    int kinds = !!n["distance"] + !!n["point_on_plane"] + !!n["coincident"] + !!n["same_orientation"] + !!n["expression"];
    if (kinds != 1)
      fail(n, cc, "expected exactly one of distance, point_on_plane, coincident, same_orientation, expression");
    if (n["distance"]) {
      const YAML::Node d = n["distance"];
      Ctx cd = child(cc, "distance");
      require_map(d, cd, {"between", "value"}, {"between", "value"});
      if (!d["between"].IsSequence() || d["between"].size() != 2)
        fail(d["between"], child(cd, "between"), "expected two point names [A, B]");
      k.kind = Constraint::Kind::Distance;
      k.a = name_of(d["between"][0], child(cd, "between"));
      k.b = name_of(d["between"][1], child(cd, "between"));
      need_point(k.a, d["between"], child(cd, "between"));
      need_point(k.b, d["between"], child(cd, "between"));
      k.value = expr(d["value"], child(cd, "value"));
    } else if (n["point_on_plane"]) {
      const YAML::Node d = n["point_on_plane"];
      Ctx cd = child(cc, "point_on_plane");
      require_map(d, cd, {"point", "frame", "normal"}, {"point", "frame", "normal"});
      k.kind = Constraint::Kind::PointOnPlane;
      k.a = name_of(d["point"], child(cd, "point"));
      need_point(k.a, d["point"], child(cd, "point"));
      k.b = name_of(d["frame"], child(cd, "frame"));
      need_frame(k.b, d["frame"], child(cd, "frame"));
      int sign = 1;
      k.normal = axis_index(d["normal"], child(cd, "normal"), &sign, true);
    } else if (n["coincident"]) {
      const YAML::Node d = n["coincident"];
      Ctx cd = child(cc, "coincident");
      require_map(d, cd, {"points", "components"}, {"points"});
      if (!d["points"].IsSequence() || d["points"].size() != 2)
        fail(d["points"], child(cd, "points"), "expected two point names [A, B]");
      k.kind = Constraint::Kind::Coincident;
      k.a = name_of(d["points"][0], child(cd, "points"));
      k.b = name_of(d["points"][1], child(cd, "points"));
      need_point(k.a, d["points"], child(cd, "points"));
      need_point(k.b, d["points"], child(cd, "points"));
      if (d["components"]) {
        const YAML::Node comp = d["components"];
        Ctx ck = child(cd, "components");
        if (!comp.IsSequence() || comp.size() == 0 || comp.size() > 3) fail(comp, ck, "expected a list of x, y, z");
        for (std::size_t i = 0; i < comp.size(); ++i) {
          int s = 1;
          int a = axis_index(comp[i], child(ck, i), &s, true);
          for (int prev : k.components)
            if (prev == a) fail(comp[i], child(ck, i), "component listed twice");
          k.components.push_back(a);
        }
      } else {
        k.components = {0, 1, 2};
      }
    } else if (n["same_orientation"]) {
      const YAML::Node d = n["same_orientation"];
      Ctx cd = child(cc, "same_orientation");
      require_map(d, cd, {"frames", "components"}, {"frames"});
      if (!d["frames"].IsSequence() || d["frames"].size() != 2)
        fail(d["frames"], child(cd, "frames"), "expected two frame names [A, B]");
      k.kind = Constraint::Kind::SameOrientation;
      k.components = {0, 1, 2};
      if (d["components"]) {
        const YAML::Node comp = d["components"];
        Ctx ck = child(cd, "components");
        if (!comp.IsSequence() || comp.size() == 0 || comp.size() > 3) fail(comp, ck, "expected a list of x, y, z");
        k.components.clear();
        for (std::size_t i = 0; i < comp.size(); ++i) {
          int s = 1;
          int a = axis_index(comp[i], child(ck, i), &s, true);
          for (int prev : k.components)
            if (prev == a) fail(comp[i], child(ck, i), "component listed twice");
          k.components.push_back(a);
        }
      }
      k.a = name_of(d["frames"][0], child(cd, "frames"));
      k.b = name_of(d["frames"][1], child(cd, "frames"));
      need_frame(k.a, d["frames"], child(cd, "frames"));
      need_frame(k.b, d["frames"], child(cd, "frames"));
    } else {
      k.kind = Constraint::Kind::Expression;
      k.value = expr(n["expression"], child(cc, "expression"));
    }
    m.constraints.push_back(k);
  });

  if (imported) {
    m.mobility.where = Location{file, -1, -1, ""};
  } else {
    const YAML::Node mo = root["mobility"];
    Ctx cm = child(c, "mobility");
    require_map(mo, cm, {"space", "links", "joints", "note"}, {"space", "links", "joints"});
    m.mobility.where = loc(mo, cm);
    m.mobility.space = integer(mo["space"], child(cm, "space"));
    if (m.mobility.space != 3 && m.mobility.space != 6)
      fail(mo["space"], child(cm, "space"), "expected 3 (planar) or 6 (spatial), got " + std::to_string(m.mobility.space));
    m.mobility.links = integer(mo["links"], child(cm, "links"));
    if (m.mobility.links < 1) fail(mo["links"], child(cm, "links"), "expected at least 1 link (the base counts)");
    const YAML::Node js = mo["joints"];
    Ctx cj = child(cm, "joints");
    if (!js.IsMap()) fail(js, cj, "expected a mapping of joint type to count, e.g. {R: 4}");
    for (const auto& kv : js) {
      JointCount j;
      j.type = scalar(kv.first, cj);
      auto it = joint_dofs().find(j.type);
      if (it == joint_dofs().end())
        fail(kv.first, child(cj, j.type), "unknown joint type '" + j.type + "' (expected R, P, H, C, U, S, E or F)");
      j.dof = it->second;
      j.count = integer(kv.second, child(cj, j.type));
      if (j.count < 0) fail(kv.second, child(cj, j.type), "expected a count >= 0");
      m.mobility.joints.push_back(j);
    }
  }
  if (root["outputs"]) {
    const YAML::Node o = root["outputs"];
    Ctx co = child(c, "outputs");
    require_map(o, co, {"jacobians", "tool"}, {});
    if (o["jacobians"]) {
      const YAML::Node j = o["jacobians"];
      Ctx cj = child(co, "jacobians");
      if (!j.IsSequence()) fail(j, cj, "expected a list of frame names");
      for (std::size_t i = 0; i < j.size(); ++i) {
        std::string f = name_of(j[i], child(cj, i));
        need_frame(f, j[i], child(cj, i));
        m.jacobian_frames.push_back(f);
      }
    }
    if (o["tool"]) {
      m.tool_frame = name_of(o["tool"], child(co, "tool"));
      need_frame(m.tool_frame, o["tool"], child(co, "tool"));
      // The tool's Jacobian is what its inverse kinematics needs.
      if (std::find(m.jacobian_frames.begin(), m.jacobian_frames.end(), m.tool_frame) == m.jacobian_frames.end())
        m.jacobian_frames.push_back(m.tool_frame);
    }
  }
  if (root["friction"]) {
    each(root["friction"], child(c, "friction"), [&](const YAML::Node& n, const Ctx& cc) {
      require_map(n, cc, {"rate_of", "coefficient", "note"}, {"rate_of", "coefficient"});
      Friction f;
      f.rate_of = name_of(n["rate_of"], child(cc, "rate_of"));
      bool known = false;
      for (const auto& q : m.coordinates) known = known || q.name == f.rate_of;
      for (const auto& d : m.derived) known = known || d.name == f.rate_of;
      if (!known)
        fail(n["rate_of"], child(cc, "rate_of"), "unknown coordinate or derived angle '" + f.rate_of + "'");
      f.coefficient = expr(n["coefficient"], child(cc, "coefficient"));
      f.where = loc(n, cc);
      m.friction.push_back(f);
    });
  }
  if (root["forces"]) {
    // Names the force expressions see besides the parameters and coordinates.
    std::set<std::string> rate_names = {"t"};
    for (const auto& q : m.coordinates) rate_names.insert(q.name + "_dot");
    for (const auto& n : rate_names)
      if (names.count(n))
        fail(root["forces"], child(c, "forces"),
             "the name '" + n + "' is taken, but force expressions use it for " +
                 (n == "t" ? std::string("the time") : "the rate of coordinate '" + n.substr(0, n.size() - 4) + "'") +
                 "; rename the parameter, coordinate or element");
    each(root["forces"], child(c, "forces"), [&](const YAML::Node& n, const Ctx& cc) {
      require_map(n, cc, {"name", "spring", "generalized", "point_force", "body_torque", "note"}, {"name"});
      ForceElement f;
      f.name = name_of(n["name"], child(cc, "name"));
      claim(f.name, n["name"], child(cc, "name"));
      if (rate_names.count(f.name))
        fail(n["name"], child(cc, "name"), "the name '" + f.name + "' is reserved in force expressions");
      f.where = loc(n, cc);
      const int kinds = !!n["spring"] + !!n["generalized"] + !!n["point_force"] + !!n["body_torque"];
      if (kinds != 1)
        fail(n, cc, "expected exactly one of spring, generalized, point_force, body_torque, got " + std::to_string(kinds));
      auto frame_in = [&](const YAML::Node& d, const Ctx& cd) {
        if (!d["in"]) fail(d, cd, "missing required key 'in' (world or a frame name)");
        f.in = name_of(d["in"], child(cd, "in"));
        need_frame(f.in, d["in"], child(cd, "in"));
      };
      if (n["spring"]) {
        const YAML::Node d = n["spring"];
        Ctx cd = child(cc, "spring");
        require_map(d, cd, {"between", "stiffness", "rest_length", "damping"}, {"between", "stiffness", "rest_length"});
        f.kind = ForceElement::Kind::Spring;
        if (!d["between"].IsSequence() || d["between"].size() != 2)
          fail(d["between"], child(cd, "between"),
               "expected two point names [A, B], got " +
                   (d["between"].IsSequence() ? "a list of " + std::to_string(d["between"].size()) : node_kind(d["between"])));
        f.a = name_of(d["between"][0], child(child(cd, "between"), 0));
        f.b = name_of(d["between"][1], child(child(cd, "between"), 1));
        need_point(f.a, d["between"][0], child(child(cd, "between"), 0));
        need_point(f.b, d["between"][1], child(child(cd, "between"), 1));
        if (f.a == f.b) fail(d["between"], child(cd, "between"), "expected two different points, got '" + f.a + "' twice");
        f.stiffness = expr(d["stiffness"], child(cd, "stiffness"));
        f.rest_length = expr(d["rest_length"], child(cd, "rest_length"));
        f.has_damping = !!d["damping"];
        f.damping = f.has_damping ? expr(d["damping"], child(cd, "damping")) : Expr{"0", loc(d, cd)};
      } else if (n["generalized"]) {
        const YAML::Node d = n["generalized"];
        Ctx cd = child(cc, "generalized");
        require_map(d, cd, {"coordinate", "value"}, {"coordinate", "value"});
        f.kind = ForceElement::Kind::Generalized;
        f.coordinate = name_of(d["coordinate"], child(cd, "coordinate"));
        bool known = false;
        for (const auto& q : m.coordinates) known = known || q.name == f.coordinate;
        if (!known) fail(d["coordinate"], child(cd, "coordinate"), "unknown coordinate '" + f.coordinate + "'");
        f.value[0] = expr(d["value"], child(cd, "value"));
      } else {
        const bool point = !!n["point_force"];
        const YAML::Node d = point ? n["point_force"] : n["body_torque"];
        Ctx cd = child(cc, point ? "point_force" : "body_torque");
        const char* key = point ? "point" : "frame";
        require_map(d, cd, {key, "value", "in"}, {key, "value", "in"});
        f.kind = point ? ForceElement::Kind::PointForce : ForceElement::Kind::BodyTorque;
        f.a = name_of(d[key], child(cd, key));
        if (point) need_point(f.a, d[key], child(cd, key));
        else {
          need_frame(f.a, d[key], child(cd, key));
          if (f.a == "world") fail(d[key], child(cd, key), "expected a moving frame, got 'world' (a torque on the ground does no work)");
        }
        vec3(d["value"], child(cd, "value"), f.value);
        frame_in(d, cd);
      }
      m.forces.push_back(f);
    });
  }
  // An import's redundant closure equations are reduced to an independent subset first (derive.cpp).
  if (!imported && m.constraint_count() >= static_cast<int>(m.coordinates.size()))
    fail(root["constraints"], child(c, "constraints"),
         "expected fewer constraint equations than coordinates (" + std::to_string(m.coordinates.size()) + "), got " +
             std::to_string(m.constraint_count()));
  return m;
}
}  // namespace

Model parse_model(const std::string& text, const std::string& file) { return parse(text, file, false); }
Model parse_imported_model(const std::string& text, const std::string& file) { return parse(text, file, true); }

Model load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(Location{path, -1, -1, ""}, "cannot open the model file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_model(ss.str(), path);
}

}  // namespace hybridyn::gen
