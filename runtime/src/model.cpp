#include "hybridyn/model.hpp"

#include "hybridyn/conditioning.hpp"


#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hybridyn {

namespace {
int find(const char* const* names, int n, std::string_view name, const char* what) {
  for (int i = 0; i < n; ++i)
    if (name == names[i]) return i;
  std::string known;
  for (int i = 0; i < n; ++i) known += (i ? ", " : "") + std::string(names[i]);
  throw std::invalid_argument(std::string("unknown ") + what + " '" + std::string(name) + "' (known: " +
                              (known.empty() ? "none" : known) + ")");
}
}  // namespace

Model::Model(const GeneratedModel& generated)
    : g_(&generated), p_(generated.parameter_defaults, generated.parameter_defaults + generated.np) {
  update({}, "");
}

namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string subject(const ParameterCheck& c) {
  switch (c.kind) {
    case ParameterCheckKind::Mass:
    case ParameterCheckKind::Inertia: return "body '" + std::string(c.subject) + "'";
    case ParameterCheckKind::Distance: return "constraint '" + std::string(c.subject) + "'";
    case ParameterCheckKind::RodLength:
    case ParameterCheckKind::RodInertia: return "rod '" + std::string(c.subject) + "'";
    case ParameterCheckKind::FrictionCoefficient: return "the friction on '" + std::string(c.subject) + "'";
    case ParameterCheckKind::SpringCoefficients: return "spring '" + std::string(c.subject) + "'";
  }
  return c.subject;
}

// What the check is about, for the list of further failures.
std::string quantity(const ParameterCheck& c) {
  switch (c.kind) {
    case ParameterCheckKind::Mass: return "the mass of " + subject(c);
    case ParameterCheckKind::Inertia: return "the inertia tensor of " + subject(c);
    case ParameterCheckKind::Distance: return "the distance of " + subject(c);
    case ParameterCheckKind::RodLength: return "the length of " + subject(c);
    case ParameterCheckKind::RodInertia: return "the perpendicular inertia of " + subject(c);
    case ParameterCheckKind::FrictionCoefficient: return "the coefficient of " + subject(c);
    case ParameterCheckKind::SpringCoefficients: return "the stiffness, rest length or damping of " + subject(c);
  }
  return subject(c);
}

// The rule of one check on its values; empty when it holds. The tolerances are
// hybridyn-gen's (generator/derive.cpp, prepare_bodies), so a value the
// generator accepts in a model file is accepted here and the other way round.
std::string violation(const ParameterCheck& c, const double* v) {
  auto scalar = [&](const char* what, bool strict) -> std::string {
    const double x = v[0];
    if (!std::isfinite(x)) return "needs a finite " + std::string(what) + " (got " + num(x) + ")";
    if (strict ? x > 0 : x >= 0) return "";
    return "needs " + std::string(what) + (strict ? " > 0" : " >= 0") + " (got " + num(x) + ")";
  };
  switch (c.kind) {
    case ParameterCheckKind::Mass: return scalar("a mass", false);
    case ParameterCheckKind::Distance: return scalar("a distance", true);
    case ParameterCheckKind::RodLength: return scalar("a length", true);
    case ParameterCheckKind::RodInertia: return scalar("an inertia about its perpendicular axes", false);
    case ParameterCheckKind::FrictionCoefficient: return scalar("a coefficient", false);
    case ParameterCheckKind::SpringCoefficients: {
      static const char* what[] = {"a stiffness", "a rest length", "a damping"};
      for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i])) return "needs a finite " + std::string(what[i] + 2) + " (got " + num(v[i]) + ")";
        if (!(v[i] >= 0)) return "needs " + std::string(what[i]) + " >= 0 (got " + num(v[i]) + ")";
      }
      return "";
    }
    case ParameterCheckKind::Inertia: {
      const Eigen::Matrix3d I = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v);
      if (!I.allFinite()) return "needs a finite inertia tensor";
      const double scale = std::max(1e-300, I.cwiseAbs().maxCoeff());
      const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
      if (asym > 1e-12 * scale) return "needs a symmetric inertia tensor (|I - I^T| up to " + num(asym) + ")";
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
      const Eigen::Vector3d ev = es.eigenvalues();  // increasing
      if (ev[0] < -1e-12 * scale)
        return "needs a positive semi-definite inertia tensor (smallest eigenvalue " + num(ev[0]) + ")";
      if (ev[0] + ev[1] < ev[2] - 1e-9 * scale)
        return "needs principal moments of inertia that satisfy the triangle inequality (got " + num(ev[0]) + " + " +
               num(ev[1]) + " < " + num(ev[2]) + ")";
      return "";
    }
  }
  return "";
}

}  // namespace

// "parameter a6 = 0" or "parameters a6 = 0, m2 = 1".
static std::string describe(const GeneratedModel& g, const std::vector<double>& p, const std::vector<int>& which) {
  std::string s = which.size() == 1 ? "parameter " : "parameters ";
  for (std::size_t k = 0; k < which.size(); ++k)
    s += (k ? ", " : "") + std::string(g.parameter_names[which[k]]) + " = " + num(p[which[k]]);
  return s;
}

void Model::update(const std::vector<int>& changed, const std::string& context) {
  const GeneratedModel& g = *g_;
  // Of `candidates`, the changed ones, or all of them when none changed.
  auto naming = [&](std::vector<int> candidates) {
    std::vector<int> r;
    for (int i : candidates)
      if (std::find(changed.begin(), changed.end(), i) != changed.end()) r.push_back(i);
    if (r.empty()) r = candidates.empty() ? changed : candidates;
    return r.empty() ? context : context + describe(g, p_, r) + ": ";
  };

  std::vector<double> values(std::max(1, g.nparameter_check_values), 0.0);
  g.parameter_checks(nullptr, nullptr, nullptr, p_.data(), values.data());
  int first = -1;
  std::string rule, also;
  for (int k = 0; k < g.nparameter_checks; ++k) {
    const ParameterCheck& c = g.parameter_check_table[k];
    const std::string v = violation(c, values.data() + c.offset);
    if (v.empty()) continue;
    if (first < 0) {
      first = k;
      rule = subject(c) + " " + v;
    } else {
      also += (also.empty() ? "" : ", ") + quantity(c);
    }
  }
  if (first >= 0) {
    const ParameterCheck& c = g.parameter_check_table[first];
    std::vector<int> involved(g.parameter_check_parameters + c.first_parameter,
                              g.parameter_check_parameters + c.first_parameter + c.nparameters);
    throw std::invalid_argument(naming(involved) + rule + (also.empty() ? "" : " (also failing: " + also + ")"));
  }
  // The parameter terms, for the values that passed the rules.
  pe_.assign(p_.begin(), p_.end());
  pe_.resize(g.np + g.nparameter_terms);
  if (g.nparameter_terms > 0) g.parameter_terms(nullptr, nullptr, nullptr, p_.data(), pe_.data() + g.np);
  // Friction forces are linear in the coefficients: they vanish for every
  // state exactly when every coefficient is zero.
  has_friction_ = false;
  for (int k = 0; k < g.nparameter_checks; ++k) {
    const ParameterCheck& c = g.parameter_check_table[k];
    if (c.kind == ParameterCheckKind::FrictionCoefficient && values[c.offset] != 0.0) has_friction_ = true;
  }

  // The reference pose: the generated one while the constraints see the model
  // file's values (so it is a function of the parameter values, not of the
  // order of the changes), otherwise projected afresh like hybridyn-gen does.
  std::vector<int> geometry;
  for (int i = 0; i < g.np; ++i)
    if (g.constraint_parameters[i] && p_[i] != g.parameter_defaults[i]) geometry.push_back(i);
  if (geometry.empty()) {
    reference_ = Eigen::Map<const Eigen::VectorXd>(g.reference_pose, g.nq);
    return;
  }
  Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(g.coordinate_references, g.nq);
  Eigen::VectorXd G(g.nc);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(g.nc, g.nq);
  auto eval = [&]() {
    g.constraints(q.data(), nullptr, nullptr, pe_.data(), G.data());
    g.constraint_jacobian(q.data(), nullptr, nullptr, pe_.data(), J.data());
  };
  const std::string who = naming(geometry);
  // Gauss-Newton with minimum-norm steps: the nearest assembled pose (generator/derive.cpp, check_mobility).
  for (int it = 0; it < 50 && g.nc > 0; ++it) {
    eval();
    if (!G.allFinite() || !J.allFinite())
      throw std::invalid_argument(who + "the constraints are not finite on the way from the model file's "
                                        "reference pose to an assembled one");
    if (G.norm() < 1e-14) break;
    q -= Eigen::MatrixXd(J).completeOrthogonalDecomposition().solve(G);
  }
  if (g.nc > 0) {
    eval();
    const double residual = G.norm();
    if (!(residual <= 1e-9))
      throw std::invalid_argument(who + "the mechanism does not assemble: Gauss-Newton from the model file's "
                                        "reference pose ends at |Gamma| = " + num(residual) + " (expected < 1e-09)");
    const int rank = numerical_rank(J);
    if (rank < g.nc)
      throw std::invalid_argument(who + "the " + std::to_string(g.nc) + " constraint equations are not independent "
                                  "at the assembled pose (rank of the constraint Jacobian " + std::to_string(rank) +
                                  ", expected " + std::to_string(g.nc) + ")");
  }
  reference_ = q;
}

void Model::set(std::string_view name, double value) {
  int i = parameter_index(name);
  if (!std::isfinite(value))
    throw std::invalid_argument("parameter '" + std::string(name) + "': expected a finite value, got " +
                                std::to_string(value));
  if (g_->parameters_baked)
    throw std::invalid_argument("model '" + this->name() +
                                "' was generated with --bake-parameters: regenerate to change '" + std::string(name) +
                                "'");
  const GeneratedModel& g = *g_;
  const bool low_ok = g.parameter_lower_open[i] ? value > g.parameter_lower[i] : value >= g.parameter_lower[i];
  const bool high_ok = g.parameter_upper_open[i] ? value < g.parameter_upper[i] : value <= g.parameter_upper[i];
  if (!low_ok || !high_ok)
    throw std::invalid_argument("parameter " + std::string(name) + " = " + num(value) + ": outside its range " +
                                g.parameter_ranges[i] + " (model file " + g.model_file + ")");
  p_[i] = value;
}

Model Model::with_parameter(std::string_view name, double value) const {
  Model m = *this;
  m.set(name, value);
  m.update({parameter_index(name)}, "");
  return m;
}

Model Model::with_parameters(const std::vector<std::pair<std::string, double>>& values,
                             const std::string& context) const {
  Model m = *this;
  for (const auto& [name, value] : values) {
    try {
      m.set(name, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(context + e.what());
    }
  }
  std::vector<int> changed;
  for (int i = 0; i < np(); ++i)
    if (m.p_[i] != p_[i]) changed.push_back(i);
  m.update(changed, context);
  return m;
}

double Model::parameter(std::string_view name) const { return p_[parameter_index(name)]; }
int Model::coordinate_index(std::string_view n) const { return find(g_->coordinate_names, g_->nq, n, "coordinate"); }
int Model::parameter_index(std::string_view n) const { return find(g_->parameter_names, g_->np, n, "parameter"); }
int Model::point_index(std::string_view n) const { return find(g_->point_names, g_->npoints, n, "point"); }
int Model::frame_index(std::string_view n) const { return find(g_->frame_names, g_->nframes, n, "frame"); }
int Model::derived_index(std::string_view n) const { return find(g_->derived_names, g_->nderived, n, "derived angle"); }

}  // namespace hybridyn
