#include "hybridyn/generated_terms.hpp"

#include <cmath>
#include <functional>
#include <initializer_list>
#include <utility>
#include <stdexcept>
#include <string>

namespace hybridyn {

namespace {

void check_size(const char* fn, const char* what, Eigen::Index got, int expected) {
  if (got != expected)
    throw std::invalid_argument(std::string(fn) + ": " + what + " has " + std::to_string(got) + " entries, expected " +
                                std::to_string(expected));
}

void check_input(const Model& m, const char* fn, const char* what, const ConstVectorRef& v) {
  check_size(fn, what, v.size(), m.nq());
  // x * 0 is +-0 for every finite x and NaN for an infinity or a NaN (which
  // every later sum keeps): one branch-free pass (Eigen vectorizes the sum)
  // on the path every sample takes; the entry is looked for only when there is one.
  if ((v.array() * 0.0).sum() == 0) return;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string(fn) + ": " + what + "[" + std::to_string(i) + "] (" +
                                  m.generated().coordinate_names[i] + ") is " + std::to_string(v[i]) +
                                  ", expected a finite number");
}

// The generated code declares its pointers __restrict (generator/emit.cpp):
// an output that shares storage with an input is refused, not computed wrong.
void check_apart(const char* fn, const double* out, Eigen::Index n,
                 std::initializer_list<std::pair<const double*, Eigen::Index>> inputs) {
  const std::less<const double*> before;
  for (const auto& [in, k] : inputs)
    if (k > 0 && n > 0 && before(out, in + k) && before(in, out + n))
      throw std::invalid_argument(std::string(fn) + ": the output shares storage with an input (expected separate buffers)");
}

void check_out(const char* fn, const RowMatrixRef& out, int rows, int cols) {
  if (out.rows() != rows || out.cols() != cols)
    throw std::invalid_argument(std::string(fn) + ": output is " + std::to_string(out.rows()) + " x " +
                                std::to_string(out.cols()) + ", expected " + std::to_string(rows) + " x " +
                                std::to_string(cols));
  if (rows > 1 && out.outerStride() != cols)
    throw std::invalid_argument(std::string(fn) + ": output must be contiguous row-major storage");
}

}  // namespace

void constraints(const Model& m, ConstVectorRef q, VectorRef out) {
  check_input(m, "constraints", "q", q);
  check_size("constraints", "output", out.size(), m.nc());
  check_apart("constraints", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().constraints(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void constraint_jacobian(const Model& m, ConstVectorRef q, RowMatrixRef out) {
  check_input(m, "constraint_jacobian", "q", q);
  check_out("constraint_jacobian", out, m.nc(), m.nq());
  check_apart("constraint_jacobian", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().constraint_jacobian(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void constraint_bias(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "constraint_bias", "q", q);
  check_input(m, "constraint_bias", "qd", qd);
  check_size("constraint_bias", "output", out.size(), m.nc());
  check_apart("constraint_bias", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().constraint_bias(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}
void mass_matrix(const Model& m, ConstVectorRef q, RowMatrixRef out) {
  check_input(m, "mass_matrix", "q", q);
  check_out("mass_matrix", out, m.nq(), m.nq());
  check_apart("mass_matrix", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().mass_matrix(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void velocity_product(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "velocity_product", "q", q);
  check_input(m, "velocity_product", "qd", qd);
  check_size("velocity_product", "output", out.size(), m.nq());
  check_apart("velocity_product", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().velocity_product(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}
void gravity(const Model& m, ConstVectorRef q, VectorRef out) {
  check_input(m, "gravity", "q", q);
  check_size("gravity", "output", out.size(), m.nq());
  check_apart("gravity", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().gravity(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void inverse_dynamics_residual(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd, VectorRef out) {
  check_input(m, "inverse_dynamics_residual", "q", q);
  check_input(m, "inverse_dynamics_residual", "qd", qd);
  check_input(m, "inverse_dynamics_residual", "qdd", qdd);
  check_size("inverse_dynamics_residual", "output", out.size(), m.nq());
  check_apart("inverse_dynamics_residual", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}, {qdd.data(), qdd.size()}});
  m.generated().inverse_dynamics(q.data(), qd.data(), qdd.data(), m.evaluation_parameters().data(), out.data());
}
void inverse_dynamics_terms(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd, VectorRef out) {
  check_input(m, "inverse_dynamics_terms", "q", q);
  check_input(m, "inverse_dynamics_terms", "qd", qd);
  check_input(m, "inverse_dynamics_terms", "qdd", qdd);
  check_size("inverse_dynamics_terms", "output", out.size(), inverse_dynamics_terms_size(m));
  check_apart("inverse_dynamics_terms", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}, {qdd.data(), qdd.size()}});
  m.generated().inverse_dynamics_terms(q.data(), qd.data(), qdd.data(), m.evaluation_parameters().data(), out.data());
}
void dynamics_terms(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "dynamics_terms", "q", q);
  check_input(m, "dynamics_terms", "qd", qd);
  check_size("dynamics_terms", "output", out.size(), dynamics_terms_size(m));
  check_apart("dynamics_terms", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().dynamics_terms(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}
double kinetic_energy(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  check_input(m, "kinetic_energy", "q", q);
  check_input(m, "kinetic_energy", "qd", qd);
  double k = 0;
  m.generated().kinetic_energy(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), &k);
  return k;
}
double potential_energy(const Model& m, ConstVectorRef q) {
  check_input(m, "potential_energy", "q", q);
  double u = 0;
  m.generated().potential_energy(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), &u);
  return u;
}
void points(const Model& m, ConstVectorRef q, RowMatrixRef out) {
  check_input(m, "points", "q", q);
  check_out("points", out, m.generated().npoints, 3);
  check_apart("points", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().points(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void frames(const Model& m, ConstVectorRef q, RowMatrixRef out) {
  check_input(m, "frames", "q", q);
  check_out("frames", out, m.generated().nframes, 12);
  check_apart("frames", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().frames(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void derived(const Model& m, ConstVectorRef q, VectorRef out) {
  check_input(m, "derived", "q", q);
  check_size("derived", "output", out.size(), m.generated().nderived);
  check_apart("derived", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().derived(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void derived_rates(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "derived_rates", "q", q);
  check_input(m, "derived_rates", "qd", qd);
  check_size("derived_rates", "output", out.size(), m.generated().nderived);
  check_apart("derived_rates", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().derived_rates(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}

void frame_jacobians(const Model& m, ConstVectorRef q, RowMatrixRef out) {
  check_input(m, "frame_jacobians", "q", q);
  check_out("frame_jacobians", out, 6 * m.generated().njacobians, m.nq());
  check_apart("frame_jacobians", out.data(), out.size(), {{q.data(), q.size()}});
  m.generated().frame_jacobians(q.data(), nullptr, nullptr, m.evaluation_parameters().data(), out.data());
}
void frame_biases(const Model& m, ConstVectorRef q, ConstVectorRef qd, RowMatrixRef out) {
  check_input(m, "frame_biases", "q", q);
  check_input(m, "frame_biases", "qd", qd);
  check_out("frame_biases", out, m.generated().njacobians, 6);
  check_apart("frame_biases", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().frame_biases(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}
RowMatrix frame_jacobians(const Model& m, ConstVectorRef q) {
  RowMatrix r(6 * m.generated().njacobians, m.nq());
  frame_jacobians(m, q, r);
  return r;
}
RowMatrix frame_biases(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  RowMatrix r(m.generated().njacobians, 6);
  frame_biases(m, q, qd, r);
  return r;
}

void friction_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "friction_forces", "q", q);
  check_input(m, "friction_forces", "qd", qd);
  check_size("friction_forces", "output", out.size(), m.nq());
  check_apart("friction_forces", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  m.generated().friction_forces(q.data(), qd.data(), nullptr, m.evaluation_parameters().data(), out.data());
}
double dissipation_power(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  // 2F = -Q_f . qd for a Rayleigh function F quadratic in qd.
  Eigen::VectorXd Q(m.nq());
  friction_forces(m, q, qd, Q);
  return -Q.dot(qd);
}
Eigen::VectorXd friction_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  Eigen::VectorXd r(m.nq());
  friction_forces(m, q, qd, r);
  return r;
}

void check_applied_forces(const Model& m, ConstVectorRef Q, const char* who) {
  if (Q.allFinite()) return;
  const GeneratedModel& g = m.generated();
  std::string on, elements;
  for (int i = 0; i < Q.size(); ++i)
    if (!std::isfinite(Q[i])) on += std::string(on.empty() ? "" : ", ") + g.coordinate_names[i];
  for (int k = 0; k < g.nforces; ++k) elements += std::string(k ? ", " : "") + g.force_names[k];
  throw std::domain_error(std::string(who) + ": the force elements' generalized forces " +
                          (Q.hasNaN() ? "are not numbers (NaN)" : "overflowed") + " on " + on +
                          " at this state: a spring of zero length, or an expression outside its domain (the "
                          "square root or logarithm of a negative value), or the state's values too large for double "
                          "precision; force elements: " + (elements.empty() ? std::string("none") : elements));
}

void applied_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, double t, VectorRef out) {
  check_input(m, "applied_forces", "q", q);
  check_input(m, "applied_forces", "qd", qd);
  check_size("applied_forces", "output", out.size(), m.nq());
  check_apart("applied_forces", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  if (!std::isfinite(t))
    throw std::invalid_argument("applied_forces: the time t is " + std::to_string(t) + ", expected a finite number");
  if (!m.has_forces()) {
    out.setZero();
    return;
  }
  m.generated().applied_forces(q.data(), qd.data(), t, m.evaluation_parameters().data(), out.data());
}
Eigen::VectorXd applied_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, double t) {
  Eigen::VectorXd r(m.nq());
  applied_forces(m, q, qd, t, r);
  return r;
}
void spring_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd, VectorRef out) {
  check_input(m, "spring_forces", "q", q);
  check_input(m, "spring_forces", "qd", qd);
  check_size("spring_forces", "output", out.size(), m.nq());
  check_apart("spring_forces", out.data(), out.size(), {{q.data(), q.size()}, {qd.data(), qd.size()}});
  if (!m.has_forces()) {
    out.setZero();
    return;
  }
  m.generated().spring_forces(q.data(), qd.data(), 0.0, m.evaluation_parameters().data(), out.data());
}
Eigen::VectorXd spring_forces(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  Eigen::VectorXd r(m.nq());
  spring_forces(m, q, qd, r);
  return r;
}
double spring_energy(const Model& m, ConstVectorRef q) {
  check_input(m, "spring_energy", "q", q);
  double u = 0;
  if (m.has_forces()) m.generated().spring_energy(q.data(), nullptr, 0.0, m.evaluation_parameters().data(), &u);
  return u;
}
double damping_power(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  check_input(m, "damping_power", "q", q);
  check_input(m, "damping_power", "qd", qd);
  double w = 0;
  if (m.has_forces()) m.generated().damping_power(q.data(), qd.data(), 0.0, m.evaluation_parameters().data(), &w);
  return w;
}

Eigen::MatrixXd select_columns(const RowMatrix& J, const std::vector<int>& idx) {
  Eigen::MatrixXd r(J.rows(), idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) r.col(k) = J.col(idx[k]);
  return r;
}

Eigen::VectorXd constraints(const Model& m, ConstVectorRef q) {
  Eigen::VectorXd r(m.nc());
  constraints(m, q, r);
  return r;
}
RowMatrix constraint_jacobian(const Model& m, ConstVectorRef q) {
  RowMatrix r(m.nc(), m.nq());
  constraint_jacobian(m, q, r);
  return r;
}
Eigen::VectorXd constraint_bias(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  Eigen::VectorXd r(m.nc());
  constraint_bias(m, q, qd, r);
  return r;
}
RowMatrix mass_matrix(const Model& m, ConstVectorRef q) {
  RowMatrix r(m.nq(), m.nq());
  mass_matrix(m, q, r);
  return r;
}
Eigen::VectorXd velocity_product(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  Eigen::VectorXd r(m.nq());
  velocity_product(m, q, qd, r);
  return r;
}
Eigen::VectorXd gravity(const Model& m, ConstVectorRef q) {
  Eigen::VectorXd r(m.nq());
  gravity(m, q, r);
  return r;
}
Eigen::VectorXd inverse_dynamics_residual(const Model& m, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd) {
  Eigen::VectorXd r(m.nq());
  inverse_dynamics_residual(m, q, qd, qdd, r);
  return r;
}
RowMatrix points(const Model& m, ConstVectorRef q) {
  RowMatrix r(m.generated().npoints, 3);
  points(m, q, r);
  return r;
}
RowMatrix frames(const Model& m, ConstVectorRef q) {
  RowMatrix r(m.generated().nframes, 12);
  frames(m, q, r);
  return r;
}
Eigen::VectorXd derived(const Model& m, ConstVectorRef q) {
  Eigen::VectorXd r(m.generated().nderived);
  derived(m, q, r);
  return r;
}
Eigen::VectorXd derived_rates(const Model& m, ConstVectorRef q, ConstVectorRef qd) {
  Eigen::VectorXd r(m.generated().nderived);
  derived_rates(m, q, qd, r);
  return r;
}

}  // namespace hybridyn
