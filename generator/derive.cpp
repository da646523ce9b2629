#include "derive.hpp"
#include "expression.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace hybridyn::gen {

using namespace GiNaC;

namespace {

using V3 = std::array<ex, 3>;

struct FrameState {
  ex R[3][3];             // orientation in world (columns are the frame's axes)
  V3 p;                   // origin in world
  std::vector<V3> Jb;     // angular-velocity Jacobian columns, expressed in this frame
};

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

class Deriver {
 public:
  Deriver(const Model& m, const Options& o)
      : m_(m), o_(o), tape_(std::make_shared<Tape>(static_cast<int>(m.coordinates.size()),
                                                   static_cast<int>(m.parameters.size()))) {
    nq_ = static_cast<int>(m.coordinates.size());
    for (std::size_t i = 0; i < m.parameters.size(); ++i) {
      pvals_.push_back(m.parameters[i].value);
      syms_[m.parameters[i].name] = o.bake_parameters ? ex(numeric(m.parameters[i].value)) : ex(tape_->p(i));
    }
    for (int i = 0; i < nq_; ++i) syms_[m.coordinates[i].name] = tape_->q(i);
    for (std::size_t i = 0; i < m.derived.size(); ++i) {
      placeholders_.emplace_back(m.derived[i].name);
      syms_[m.derived[i].name] = placeholders_.back();
    }
    syms_["pi"] = Pi;
    syms_["Pi"] = Pi;
    // Force expressions also see the rates <coordinate>_dot and the time t.
    force_syms_ = syms_;
    for (int i = 0; i < nq_; ++i) force_syms_[m.coordinates[i].name + "_dot"] = tape_->qd(i);
    force_syms_["t"] = tape_->time();
    derived_.resize(m.derived.size());
    derived_length_.resize(m.derived.size());
    derived_state_.resize(m.derived.size(), 0);
    V3 zero = {ex(0), ex(0), ex(0)};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) world_.R[i][j] = i == j ? 1 : 0;
    world_.p = zero;
    world_.Jb.assign(nq_, zero);
  }

  std::shared_ptr<Tape> tape() { return tape_; }
  int nq() const { return nq_; }
  const std::vector<double>& pvals() const { return pvals_; }

  // force: an expression of a force element, which may also use the rates
  // <coordinate>_dot and the time t.
  ex parse(const Expr& src, bool force = false) {
    check_expression_text(src);
    ex e = read_expression(force ? force_syms_ : syms_, src,
                           force ? " (expected arithmetic over parameters, coordinates, derived angles, "
                                   "rates <coordinate>_dot, the time t and pi)"
                                 : " (expected arithmetic over parameters, coordinates, derived angles and pi)");
    check_functions(e, src);
    check_numbers(e, src);
    for (std::size_t i = 0; i < placeholders_.size(); ++i)
      if (e.has(placeholders_[i])) e = e.subs(placeholders_[i] == derived(static_cast<int>(i)));
    try {
      return tape_->intern(e);
    } catch (const std::exception& err) {
      throw ModelError(src.where, "the expression '" + src.text + "' is not a real number: " + err.what());
    }
  }

  // A constant (parameter-only) expression, checked to depend on no coordinate.
  ex parse_constant(const Expr& src, const std::string& what) {
    ex e = parse(src);
    if (tape_->deps(e).any())
      throw ModelError(src.where, what + " must not depend on the coordinates, got '" + src.text + "'");
    return e;
  }
  double value(const ex& e) {
    std::vector<double> z(nq_, 0.0);
    if (tape_->deps(e).any()) throw std::logic_error("value() of a coordinate-dependent expression");
    auto tv = tape_->evaluate_for({e}, z, z, z, pvals_);
    return tape_->eval(e, tv, z, z, z, pvals_);
  }

  const FrameState& frame(const std::string& name, const Location& from) {
    if (name == "world") return world_;
    auto it = frames_.find(name);
    if (it != frames_.end()) return it->second;
    const Frame* f = m_.find_frame(name);
    if (!f) throw ModelError(from, "unknown frame '" + name + "'");
    if (!busy_.insert("frame " + name).second)
      throw ModelError(f->where, "frame '" + name + "' depends on itself (through a derived angle)");
    FrameState s = frame(f->parent, f->where);
    for (const Transform& op : f->ops) {
      ex a = parse(op.amount);
      switch (op.kind) {
        case Transform::Kind::RotX: rotate(s, 0, a); break;
        case Transform::Kind::RotY: rotate(s, 1, a); break;
        case Transform::Kind::RotZ: rotate(s, 2, a); break;
        case Transform::Kind::TransX: translate(s, 0, a); break;
        case Transform::Kind::TransY: translate(s, 1, a); break;
        case Transform::Kind::TransZ: translate(s, 2, a); break;
      }
    }
    busy_.erase("frame " + name);
    return frames_.emplace(name, std::move(s)).first->second;
  }

  V3 point(const std::string& name, const Location& from) {
    auto it = points_.find(name);
    if (it != points_.end()) return it->second;
    const Point* pt = m_.find_point(name);
    if (!pt) throw ModelError(from, "unknown point '" + name + "'");
    const FrameState& f = frame(pt->frame, pt->where);
    ex at[3];
    for (int i = 0; i < 3; ++i) at[i] = parse(pt->at[i]);
    V3 r;
    for (int i = 0; i < 3; ++i) r[i] = tape_->intern(f.p[i] + f.R[i][0] * at[0] + f.R[i][1] * at[1] + f.R[i][2] * at[2]);
    return points_.emplace(name, r).first->second;
  }

  ex derived(int i) {
    if (derived_state_[i] == 2) return derived_[i];
    const Derived& d = m_.derived[i];
    if (derived_state_[i] == 1) throw ModelError(d.where, "derived angle '" + d.name + "' depends on itself");
    derived_state_[i] = 1;
    const FrameState& f = frame(d.frame, d.where);
    ex F[3][2];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 2; ++c) F[r][c] = f.R[r][c];
    V3 v;
    if (d.toward.is_axis) {
      const FrameState& g = frame(d.toward.frame, d.where);
      for (int r = 0; r < 3; ++r) v[r] = d.toward.sign * g.R[r][d.toward.axis];
    } else {
      V3 a = point(d.toward.from, d.where), b = point(d.toward.to, d.where);
      for (int r = 0; r < 3; ++r) v[r] = tape_->intern(b[r] - a[r]);
    }
    ex x = tape_->intern(v[0] * F[0][0] + v[1] * F[1][0] + v[2] * F[2][0]);
    ex y = tape_->intern(v[0] * F[0][1] + v[1] * F[1][1] + v[2] * F[2][1]);
    // Angle of the frame's own axis in its xy plane: x 0, y pi/2, -x pi, -y -pi/2.
    ex axis_angle = d.axis == 0 ? (d.sign > 0 ? ex(0) : ex(Pi)) : (d.sign > 0 ? Pi / 2 : -Pi / 2);
    derived_[i] = tape_->intern(atan2(y, x) - axis_angle);
    // The frames turn by this angle: their cos and sin are x/r and y/r (turned
    // by the axis angle), not calls on the atan2.
    const ex r = tape_->intern(sqrt(x * x + y * y));
    derived_length_[i] = r;
    const ex c = tape_->intern(x / r), sn = tape_->intern(y / r);
    const ex cos_d = tape_->intern(c * cos(axis_angle) + sn * sin(axis_angle));
    const ex sin_d = tape_->intern(sn * cos(axis_angle) - c * sin(axis_angle));
    tape_->set_trigonometry(derived_[i], cos_d, sin_d);
    derived_state_[i] = 2;
    return derived_[i];
  }

  Derivation run() {
    using clock = std::chrono::steady_clock;
    auto t_all = clock::now();
    Derivation out;
    out.model = m_;
    out.options = o_;
    const int nc = m_.constraint_count();
    auto timed = [&](Function f, auto build) {
      auto t0 = clock::now();
      build(f);
      f.seconds = std::chrono::duration<double>(clock::now() - t0).count();
      out.functions.push_back(std::move(f));
    };
    auto q_deps_only = " Reads q only (qd, qdd may be null).";
    auto function = [](const std::string& name, const std::string& doc, int rows, int cols) {
      Function f;
      f.name = name;
      f.doc = doc;
      f.rows = rows;
      f.cols = cols;
      return f;
    };

    std::vector<ex> gamma;
    timed(function("constraints", "Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order." + std::string(q_deps_only), nc, 1), [&](Function& f) {
      gamma = constraints();
      f.outputs = gamma;
    });
    timed(function("constraint_jacobian", "Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j." + std::string(q_deps_only), nc, nq_), [&](Function& f) {
      for (int i = 0; i < nc; ++i)
        for (int j = 0; j < nq_; ++j) f.outputs.push_back(tape_->partial(gamma[i], j));
    });
    // Refuse a model whose mobility disagrees before spending time on dynamics.
    out.mobility = check_mobility(gamma, out.functions.back().outputs);
    reference_q_ = out.mobility.pose;
    timed(function("constraint_bias", "Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.", nc, 1), [&](Function& f) {
      for (int i = 0; i < nc; ++i) f.outputs.push_back(tape_->dt(tape_->dt(gamma[i], false), false));
    });
    prepare_bodies();
    timed(function("mass_matrix", "Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]." + std::string(q_deps_only), nq_, nq_), [&](Function& f) {
      f.outputs = mass_matrix();
    });
    timed(function("velocity_product", "Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.", nq_, 1), [&](Function& f) {
      f.outputs = residual(false, false);
    });
    timed(function("gravity", "Gravity vector g(q) = dU/dq. out[j]." + std::string(q_deps_only), nq_, 1), [&](Function& f) {
      f.outputs = gravity_vector();
    });
    timed(function("inverse_dynamics", "Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.", nq_, 1), [&](Function& f) {
      f.outputs = residual(true, true);
    });
    // What one sample of inverse or forward dynamics needs together, in one
    // function each: the temporaries the separate functions share (the
    // trigonometry of the joints first) are evaluated once.
    auto outputs_of = [&](const std::string& name) -> const std::vector<ex>& {
      for (const auto& f : out.functions)
        if (f.name == name) return f.outputs;
      throw std::logic_error("derive: no function " + name + " before the fused ones");
    };
    // Without constraints they share little (J and Jdot qd are empty; the
    // n-joint chain's M, h and g share 4 % of their operations) and would
    // double the code of the dynamics (the n = 32 chain's compile time), so
    // there they are calls of the separate functions.
    const bool fuse = nc > 0;
    auto concatenation = [&](Function& f, std::initializer_list<const char*> names) {
      for (const char* n : names) {
        const std::vector<ex>& o = outputs_of(n);
        f.outputs.insert(f.outputs.end(), o.begin(), o.end());
        if (!fuse) f.calls.push_back(n);
      }
    };
    timed(function("inverse_dynamics_terms", "inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.", nq_ + nc * nq_, 1), [&](Function& f) {
      concatenation(f, {"inverse_dynamics", "constraint_jacobian"});
    });
    timed(function("dynamics_terms", "mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.", nq_ * nq_ + 2 * nq_ + nc * nq_ + nc, 1), [&](Function& f) {
      concatenation(f, {"mass_matrix", "velocity_product", "gravity", "constraint_jacobian", "constraint_bias"});
    });
    timed(function("kinetic_energy", "Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.", 1, 1), [&](Function& f) {
      f.outputs = {kinetic_energy()};
    });
    timed(function("potential_energy", "Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]." + std::string(q_deps_only), 1, 1), [&](Function& f) {
      f.outputs = {potential_energy()};
    });
    timed(function("points", "Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order." + std::string(q_deps_only), static_cast<int>(m_.points.size()), 3), [&](Function& f) {
      for (const auto& p : m_.points) {
        out.point_names.push_back(p.name);
        V3 r = point(p.name, p.where);
        f.outputs.insert(f.outputs.end(), r.begin(), r.end());
      }
    });
    timed(function("frames", "Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i." + std::string(q_deps_only), static_cast<int>(m_.frames.size()), 12), [&](Function& f) {
      for (const auto& fr : m_.frames) {
        out.frame_names.push_back(fr.name);
        const FrameState& s = frame(fr.name, fr.where);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) f.outputs.push_back(s.R[i][j]);
        for (int i = 0; i < 3; ++i) f.outputs.push_back(s.p[i]);
      }
    });
    refuse_coordinates_that_move_nothing(out);
    timed(function("derived", "Derived angles (passive joint angles), rad. out[k], k in derived order." + std::string(q_deps_only), static_cast<int>(m_.derived.size()), 1), [&](Function& f) {
      for (std::size_t i = 0; i < m_.derived.size(); ++i) {
        out.derived_names.push_back(m_.derived[i].name);
        f.outputs.push_back(derived(static_cast<int>(i)));
      }
    });
    refuse_undefined_derived_angles(out.mobility.pose);
    timed(function("derived_rates", "Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.", static_cast<int>(m_.derived.size()), 1), [&](Function& f) {
      for (std::size_t i = 0; i < m_.derived.size(); ++i) f.outputs.push_back(tape_->dt(derived(static_cast<int>(i)), false));
    });

    const int nj = static_cast<int>(m_.jacobian_frames.size());
    timed(function("frame_jacobians", "World Jacobians of the model's Jacobian frames, (nj*6) x nq, row-major: rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of the origin, of frame k, in world." + std::string(q_deps_only), 6 * nj, nq_), [&](Function& f) {
      for (const auto& name : m_.jacobian_frames) {
        const FrameState& s = frame(name, m_.mobility.where);
        std::vector<V3> w(nq_);
        for (int j = 0; j < nq_; ++j)
          for (int i = 0; i < 3; ++i)
            w[j][i] = tape_->intern(s.R[i][0] * s.Jb[j][0] + s.R[i][1] * s.Jb[j][1] + s.R[i][2] * s.Jb[j][2]);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < nq_; ++j) f.outputs.push_back(w[j][i]);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < nq_; ++j) f.outputs.push_back(tape_->partial(s.p[i], j));
      }
    });
    timed(function("frame_biases", "Acceleration biases Jdot qd of the Jacobian frames, nj x 6: angular then linear, world. Reads q, qd.", nj, 6), [&](Function& f) {
      for (const auto& name : m_.jacobian_frames) {
        const FrameState& s = frame(name, m_.mobility.where);
        for (int i = 0; i < 3; ++i) {
          ex w = 0;
          for (int j = 0; j < nq_; ++j)
            w += tape_->intern(s.R[i][0] * s.Jb[j][0] + s.R[i][1] * s.Jb[j][1] + s.R[i][2] * s.Jb[j][2]) * tape_->qd(j);
          f.outputs.push_back(tape_->dt(w, false));
        }
        for (int i = 0; i < 3; ++i) f.outputs.push_back(tape_->dt(tape_->dt(s.p[i], false), false));
      }
    });
    // The model's own description of its frames and points, for a numeric
    // product that checks the composed frames (hybridyn verify): each frame's
    // elementary transforms' amounts, and each point's coordinates in its frame.
    int ntransforms = 0;
    for (const auto& fr : m_.frames) ntransforms += static_cast<int>(fr.ops.size());
    timed(function("transform_amounts", "The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).", ntransforms, 1), [&](Function& f) {
      for (const auto& fr : m_.frames)
        for (const Transform& op : fr.ops) f.outputs.push_back(parse(op.amount));
    });
    timed(function("point_offsets", "Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).", static_cast<int>(m_.points.size()), 3), [&](Function& f) {
      for (const auto& p : m_.points)
        for (int i = 0; i < 3; ++i) f.outputs.push_back(parse(p.at[i]));
    });
    // Rayleigh dissipation F = 1/2 sum c_i rho_i^2 over joint rates rho_i
    // (coordinate rates or derived-angle rates, linear in qd).
    std::vector<std::pair<ex, std::vector<ex>>> fr;  // (c_i rho_i, d rho_i / d qd)
    auto friction_terms = [&]() {
      if (!fr.empty() || m_.friction.empty()) return;
      for (const Friction& f : m_.friction) {
        ex c = parse_constant(f.coefficient, "the friction coefficient on '" + f.rate_of + "'");
        if (!(value(c) >= 0))
          throw ModelError(f.coefficient.where, "expected a friction coefficient >= 0, got " + fmt(value(c)));
        add_check(ParameterCheck::Kind::FrictionCoefficient, f.rate_of, {c});
        std::vector<ex> grad(nq_, 0);
        for (int j = 0; j < nq_; ++j)
          if (m_.coordinates[j].name == f.rate_of) grad[j] = 1;
        for (std::size_t i = 0; i < m_.derived.size(); ++i)
          if (m_.derived[i].name == f.rate_of)
            for (int j = 0; j < nq_; ++j) grad[j] = tape_->partial(derived(static_cast<int>(i)), j);
        ex rho = 0;
        for (int j = 0; j < nq_; ++j) rho += grad[j] * tape_->qd(j);
        fr.emplace_back(tape_->intern(c * tape_->intern(rho)), grad);
      }
    };
    timed(function("friction_forces", "Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.", nq_, 1), [&](Function& f) {
      friction_terms();
      std::vector<ex> Q(nq_, 0);
      for (const auto& [crho, grad] : fr)
        for (int j = 0; j < nq_; ++j)
          if (!grad[j].is_zero()) Q[j] = tape_->intern(Q[j] - crho * grad[j]);
      f.outputs = Q;
    });
    // Force elements: only a model with a forces: section has these functions,
    // so every other model generates what it did before them.
    if (!m_.forces.empty()) {
      ForceTerms ft = force_terms();
      auto force_function = [&](const std::string& name, const std::string& doc, int rows) {
        Function f = function(name, doc, rows, 1);
        f.force_signature = true;
        return f;
      };
      timed(force_function("applied_forces", "Generalized forces Q(q, qd, t) of all force elements together (springs -dU/dq - c ldot dl/dq, generalized forces, point forces (dp/dq)^T F, body torques J_w^T tau). out[j]. Reads q, qd, t.", nq_), [&](Function& f) {
        f.outputs = ft.Q;
      });
      timed(force_function("spring_forces", "The springs' and their dampers' part of applied_forces, -(k (l - l0) + c ldot) dl/dq, N or N m. out[j]. Reads q, qd (t unused).", nq_), [&](Function& f) {
        f.outputs = ft.Qs;
      });
      timed(force_function("spring_energy", "Potential energy of the springs, sum 1/2 k (l - l0)^2, J. out[0]. Reads q only (qd may be null).", 1), [&](Function& f) {
        f.outputs = {ft.U};
      });
      timed(force_function("damping_power", "Power dissipated by the springs' dampers, sum c ldot^2 >= 0, W. out[0]. Reads q, qd.", 1), [&](Function& f) {
        f.outputs = {ft.P};
      });
    }
    // The values the model-file checks above were applied to, so that the
    // runtime can apply them to the parameter values in use.
    friction_terms();
    timed(function("parameter_checks", "Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).", static_cast<int>(check_values()), 1), [&](Function& f) {
      for (auto& [c, values] : checks_) {
        c.offset = static_cast<int>(f.outputs.size());
        c.size = static_cast<int>(values.size());
        c.parameters = parameter_dependence(values);
        f.outputs.insert(f.outputs.end(), values.begin(), values.end());
        out.parameter_checks.push_back(c);
      }
    });
    {
      std::vector<int> used = parameter_dependence(gamma);
      out.constraint_parameters.assign(m_.parameters.size(), false);
      for (int i : used) out.constraint_parameters[i] = true;
    }
    {
      Tape::Deps d;
      for (const ex& g : gamma) {
        Tape::Deps di = tape_->deps(g);
        for (int j = 0; j < nq_; ++j) out.constraint_dependence.push_back(di.test(j));
        d |= di;
      }
      for (int i = 0; i < nq_; ++i) out.loop_coordinates.push_back(d.test(i));
    }

    // The parameter terms: in each function with code of its own (but the
    // checks, which the runtime applies before anything is evaluated), the
    // parameter-only temporaries its other temporaries or its outputs read,
    // in a structural order (so that the output is byte-identical run to run).
    const std::vector<char> parameter_only = tape_->parameter_only();
    {
      std::vector<char> listed(parameter_only.size(), 0);
      auto collect = [&](const ex& e) {
        std::vector<std::pair<std::uint64_t, int>> found;
        for (const ex& s : symbols_of(e)) {
          const Tape::Info* in = tape_->info(s);
          if (in && in->kind == Tape::Kind::Temp && parameter_only[in->index] && !listed[in->index])
            found.emplace_back(tape_->key(s), in->index);
        }
        std::stable_sort(found.begin(), found.end());
        for (const auto& [key, t] : found)
          if (!listed[t]) {
            listed[t] = 1;
            out.parameter_terms.push_back(t);
          }
      };
      for (auto& f : out.functions) {
        if (o_.bake_parameters || !f.calls.empty() || f.name == "parameter_checks") continue;
        f.reads_parameter_terms = true;
        for (int t : tape_->emission_order(f.outputs, &parameter_only)) collect(tape_->def(t));
        for (const ex& o : f.outputs) collect(o);
      }
      Function f = function("parameter_terms", "The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).", static_cast<int>(out.parameter_terms.size()), 1);
      for (int t : out.parameter_terms) f.outputs.push_back(tape_->temp_symbol(t));
      out.functions.push_back(std::move(f));
    }

    for (auto& f : out.functions) {
      if (!f.calls.empty()) continue;  // no code of its own
      for (const auto& o : f.outputs) {
        f.ops_before_cse += tape_->tree_ops(o);
        f.ops_after_cse += Tape::ops(o);
      }
      auto temps = tape_->reachable(f.outputs, f.reads_parameter_terms ? &parameter_only : nullptr);
      f.temporaries = static_cast<int>(temps.size());
      for (int t : temps) f.ops_after_cse += Tape::ops(tape_->def(t));
    }
    out.tape = tape_;
    out.seconds = std::chrono::duration<double>(clock::now() - t_all).count();
    return out;
  }

  // A URDF import: assemble the reference pose on the closures (Gauss-Newton
  // with minimum-norm, clipped steps; deterministic restarts when the zero
  // pose is stuck at a singular or far configuration, as CAD exports are),
  // wrap the angles, then keep an independent subset of the closure
  // equations: column-pivoted QR of J^T with every row scaled to unit norm,
  // and a clear gap between the kept and the dropped pivots. Returns the
  // model with that subset and the assembled pose as its reference.
  Model select_independent(MobilityReport& r) {
    Model out = m_;
    std::vector<ex> gamma = constraints();
    const int nc = static_cast<int>(gamma.size());
    r.imported = true;
    r.equations_before = nc;
    std::vector<ex> jac;
    for (int i = 0; i < nc; ++i)
      for (int j = 0; j < nq_; ++j) jac.push_back(tape_->partial(gamma[i], j));
    std::vector<double> q(nq_), z(nq_, 0.0), ref(nq_);
    for (int i = 0; i < nq_; ++i) ref[i] = m_.coordinates[i].reference;
    Eigen::MatrixXd J(nc, nq_);
    Eigen::VectorXd G(nc);
    auto eval = [&]() { evaluate_constraints(gamma, jac, q, G, J); };
    auto is_angle = [&](int i) { return m_.coordinates[i].unit == "rad"; };
    std::uint64_t state = 0x9e3779b97f4a7c15ull;  // fixed seed: the same pose on every run
    auto uniform = [&]() {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(state >> 11) / 9007199254740992.0 * 2 - 1;
    };
    double best = std::numeric_limits<double>::infinity();
    bool assembled = false;
    const int attempts = nc == 0 ? 1 : 64;
    for (int attempt = 0; attempt < attempts && !assembled; ++attempt) {
      r.assembly_attempts = attempt + 1;
      for (int i = 0; i < nq_; ++i)
        q[i] = ref[i] + (attempt == 0 ? 0.0 : is_angle(i) ? M_PI * uniform() : 0.1 * uniform());
      for (int it = 0; it < 200; ++it) {
        eval();
        if (!G.allFinite() || !J.allFinite()) break;
        if (G.norm() < 1e-14) break;
        Eigen::VectorXd dq = J.completeOrthogonalDecomposition().solve(G);
        if (dq.norm() > 0.5) dq *= 0.5 / dq.norm();  // far from the closures: stay in the linear region
        for (int i = 0; i < nq_; ++i) q[i] -= dq[i];
      }
      eval();
      if (G.allFinite()) best = std::min(best, G.norm());
      assembled = G.allFinite() && G.norm() < 1e-12;
    }
    if (!assembled) {
      // Name the closure that stays open the most at the best attempt's end.
      std::string worst;
      double gap = -1;
      int row = 0;
      for (const auto& k : m_.constraints) {
        double s2 = 0;
        for (int c = 0; c < k.count(); ++c, ++row) s2 += G[row] * G[row];
        if (std::sqrt(s2) > gap) { gap = std::sqrt(s2); worst = k.name; }
      }
      throw ModelError(m_.mobility.where, "the closures cannot be assembled: from the reference pose and " +
                                              std::to_string(attempts - 1) + " other starts, Gauss-Newton leaves |Gamma| >= " +
                                              fmt(best) + "; closure '" + worst + "' stays open (check its frames and the geometry)");
    }
    for (int i = 0; i < nq_; ++i)
      if (is_angle(i)) q[i] = std::remainder(q[i], 2 * M_PI);  // into [-pi, pi]: the same pose
    eval();
    // Rows scaled to unit norm (metres and radians mixed); zero rows are dropped outright.
    std::vector<int> rows;
    for (int i = 0; i < nc; ++i)
      if (J.row(i).norm() > 1e-12 * std::max(1.0, J.norm())) rows.push_back(i);
    std::vector<bool> keep(nc, false);
    r.kept_pivot = std::numeric_limits<double>::infinity();
    r.dropped_pivot = 0;
    if (!rows.empty()) {
      Eigen::MatrixXd At(nq_, rows.size());
      for (std::size_t c = 0; c < rows.size(); ++c) At.col(c) = J.row(rows[c]).transpose() / J.row(rows[c]).norm();
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(At);
      const Eigen::MatrixXd R = qr.matrixR().template triangularView<Eigen::Upper>();
      const int n = static_cast<int>(std::min<std::size_t>(nq_, rows.size()));
      int rank = 0;
      for (int k = 0; k < n; ++k)
        if (std::fabs(R(k, k)) > 1e-8) ++rank;
      r.kept_pivot = rank > 0 ? std::fabs(R(rank - 1, rank - 1)) : 0;
      r.dropped_pivot = rank < n ? std::fabs(R(rank, rank)) : 0;
      // A pivot between 1e-10 and 1e-6 is neither clearly independent nor clearly dependent.
      if ((rank > 0 && r.kept_pivot < 1e-6) || r.dropped_pivot > 1e-10)
        throw ModelError(m_.mobility.where,
                         "the rank of the closure equations is unclear at the assembled pose (QR pivots " +
                             fmt(r.kept_pivot) + " kept, " + fmt(r.dropped_pivot) +
                             " dropped): the pose is near a singularity; give reference values away from it");
      for (int k = 0; k < rank; ++k) keep[rows[qr.colsPermutation().indices()[k]]] = true;
    }
    out.constraints.clear();
    const std::vector<std::string> names = constraint_equation_names(m_);  // one per row
    int row = 0;
    for (const auto& k : m_.constraints) {
      Constraint kk = k;
      const bool per_component = k.kind == Constraint::Kind::Coincident || k.kind == Constraint::Kind::SameOrientation;
      kk.components.clear();
      bool any = false;
      for (int c = 0; c < k.count(); ++c, ++row) {
        if (keep[row]) {
          any = true;
          if (per_component) kk.components.push_back(k.components[c]);
        } else {
          r.dropped.push_back(names[row]);
        }
      }
      if (any) out.constraints.push_back(kk);
    }
    for (int i = 0; i < nq_; ++i) out.coordinates[i].reference = q[i];
    return out;
  }

 private:
  void rotate(FrameState& s, int a, const ex& theta) {
    if (theta.is_zero()) return;
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    ex c = tape_->intern(cos(theta)), sn = tape_->intern(sin(theta));
    for (int i = 0; i < 3; ++i) {
      ex ru = s.R[i][u], rv = s.R[i][v];
      s.R[i][u] = tape_->intern(c * ru + sn * rv);
      s.R[i][v] = tape_->intern(-sn * ru + c * rv);
    }
    for (int j = 0; j < nq_; ++j) {
      V3& w = s.Jb[j];
      ex wu = w[u], wv = w[v];
      w[u] = tape_->intern(c * wu + sn * wv);
      w[v] = tape_->intern(-sn * wu + c * wv);
      w[a] = tape_->intern(w[a] + tape_->partial(theta, j));
    }
  }
  void translate(FrameState& s, int a, const ex& d) {
    if (d.is_zero()) return;
    for (int i = 0; i < 3; ++i) s.p[i] = tape_->intern(s.p[i] + d * s.R[i][a]);
  }

  struct ForceTerms {
    std::vector<ex> Q;   // nq, every element
    std::vector<ex> Qs;  // nq, the springs and their dampers alone
    ex U = 0, P = 0;     // spring energy, damping power
  };
  ForceTerms force_terms() {
    ForceTerms r;
    r.Q.assign(nq_, 0);
    r.Qs.assign(nq_, 0);
    auto add = [&](int j, const ex& v) {
      if (!v.is_zero()) r.Q[j] = tape_->intern(r.Q[j] + v);
    };
    auto nonnegative = [&](const Expr& src, const std::string& what) {
      ex v = parse_constant(src, what);
      if (!(value(v) >= 0)) throw ModelError(src.where, "expected " + what + " >= 0, got " + fmt(value(v)));
      return v;
    };
    // R_WF v: a vector given in frame F, in world.
    auto to_world = [&](const std::string& in, const V3& v, const Location& where) {
      if (in == "world") return v;
      const FrameState& s = frame(in, where);
      V3 w;
      for (int i = 0; i < 3; ++i) w[i] = tape_->intern(s.R[i][0] * v[0] + s.R[i][1] * v[1] + s.R[i][2] * v[2]);
      return w;
    };
    for (const ForceElement& e : m_.forces) {
      switch (e.kind) {
        case ForceElement::Kind::Spring: {
          ex k = nonnegative(e.stiffness, "the stiffness of spring '" + e.name + "'");
          ex l0 = nonnegative(e.rest_length, "the rest length of spring '" + e.name + "'");
          ex c = nonnegative(e.damping, "the damping of spring '" + e.name + "'");
          add_check(ParameterCheck::Kind::SpringCoefficients, e.name, {k, l0, c});
          V3 a = point(e.a, e.where), b = point(e.b, e.where);
          ex s = 0;
          for (int i = 0; i < 3; ++i) s += pow(tape_->intern(b[i] - a[i]), 2);
          ex l = tape_->intern(sqrt(tape_->intern(s)));
          // Between two points that coincide at the reference pose its direction is 0/0: NaN forces.
          if (reference_q_.size() == static_cast<std::size_t>(nq_)) {
            const std::vector<double> z(nq_, 0.0);
            const double length = tape_->eval(l, tape_->evaluate_for({l}, reference_q_, z, z, pvals_), reference_q_, z, z, pvals_);
            if (!(length > 1e-10))
              throw ModelError(e.where, "spring '" + e.name + "': its points '" + e.a + "' and '" + e.b +
                                            "' coincide at the reference pose (length " + fmt(length) +
                                            "): its direction, and so its force, is undefined there; attach it to "
                                            "points that stay apart");
          }
          ex stretch = tape_->intern(l - l0);
          ex ldot = tape_->dt(l, false);
          r.U = tape_->intern(r.U + k * stretch * stretch / 2);
          if (!c.is_zero()) r.P = tape_->intern(r.P + c * ldot * ldot);
          // The tension k (l - l0) + c ldot pulls A and B together along dl/dq.
          ex tension = tape_->intern(k * stretch + c * ldot);
          for (int j = 0; j < nq_; ++j) {
            const ex f = tape_->intern(-tension * tape_->partial(l, j));
            add(j, f);
            if (!f.is_zero()) r.Qs[j] = tape_->intern(r.Qs[j] + f);
          }
          break;
        }
        case ForceElement::Kind::Generalized: {
          ex v = parse(e.value[0], true);
          for (int j = 0; j < nq_; ++j)
            if (m_.coordinates[j].name == e.coordinate) add(j, v);
          break;
        }
        case ForceElement::Kind::PointForce: {
          V3 F;
          for (int i = 0; i < 3; ++i) F[i] = parse(e.value[i], true);
          F = to_world(e.in, F, e.where);
          V3 p = point(e.a, e.where);
          for (int j = 0; j < nq_; ++j)
            add(j, tape_->intern(tape_->partial(p[0], j) * F[0] + tape_->partial(p[1], j) * F[1] +
                                 tape_->partial(p[2], j) * F[2]));
          break;
        }
        case ForceElement::Kind::BodyTorque: {
          V3 T;
          for (int i = 0; i < 3; ++i) T[i] = parse(e.value[i], true);
          const FrameState& f = frame(e.a, e.where);
          // Jb holds the angular velocity's Jacobian columns in the body's own
          // frame, so the torque there is R_WF^T tau_W.
          V3 Tb = T;
          if (e.in != e.a) {
            V3 w = to_world(e.in, T, e.where);
            for (int i = 0; i < 3; ++i) Tb[i] = tape_->intern(f.R[0][i] * w[0] + f.R[1][i] * w[1] + f.R[2][i] * w[2]);
          }
          for (int j = 0; j < nq_; ++j) add(j, dot(f.Jb[j], Tb));
          break;
        }
      }
    }
    return r;
  }

  std::vector<ex> constraints() {
    std::vector<ex> g;
    for (const auto& k : m_.constraints) {
      switch (k.kind) {
        case Constraint::Kind::Distance: {
          V3 a = point(k.a, k.where), b = point(k.b, k.where);
          ex L = parse(k.value);
          if (tape_->deps(L).any()) {
            // A variable length (a prismatic leg between two joints): positive
            // at the reference pose, checked with the mobility.
            variable_distances_.push_back({static_cast<int>(g.size()), L, k.name, k.value.where});
          } else {
            if (!(value(L) > 0)) throw ModelError(k.value.where, "expected a positive distance, got " + fmt(value(L)));
            add_check(ParameterCheck::Kind::Distance, k.name, {L});
          }
          ex s = 0;
          for (int i = 0; i < 3; ++i) s += pow(tape_->intern(b[i] - a[i]), 2);
          // (|AB|^2 - L^2) / (2 L): no square root, and J rows are unit directions.
          g.push_back(tape_->intern((tape_->intern(s) - L * L) / (2 * L)));
          break;
        }
        case Constraint::Kind::PointOnPlane: {
          V3 a = point(k.a, k.where);
          const FrameState& f = frame(k.b, k.where);
          ex s = 0;
          for (int i = 0; i < 3; ++i) s += tape_->intern(a[i] - f.p[i]) * f.R[i][k.normal];
          g.push_back(tape_->intern(s));
          break;
        }
        case Constraint::Kind::Coincident: {
          V3 a = point(k.a, k.where), b = point(k.b, k.where);
          for (int c : k.components) g.push_back(tape_->intern(b[c] - a[c]));
          break;
        }
        case Constraint::Kind::SameOrientation: {
          // 1/2 sum_i a_i x b_i over the frames' axes: zero when aligned, the
          // small rotation from A to B to first order (full rank 3).
          const FrameState& A = frame(k.a, k.where);
          const FrameState& B = frame(k.b, k.where);
          for (int r : k.components) {
            const int u = (r + 1) % 3, v = (r + 2) % 3;
            ex e = 0;
            for (int i = 0; i < 3; ++i) e += A.R[u][i] * B.R[v][i] - A.R[v][i] * B.R[u][i];
            g.push_back(tape_->intern(e / 2));
          }
          break;
        }
        case Constraint::Kind::Expression: g.push_back(parse(k.value)); break;
      }
    }
    return g;
  }

  // Gamma and J (row-major jac, nc x nq) at rest at q, numerically on the tape.
  void evaluate_constraints(const std::vector<ex>& gamma, const std::vector<ex>& jac, const std::vector<double>& q,
                            Eigen::VectorXd& G, Eigen::MatrixXd& J) const {
    const std::vector<double> z(nq_, 0.0);
    std::vector<ex> all = gamma;
    all.insert(all.end(), jac.begin(), jac.end());
    auto tv = tape_->evaluate_for(all, q, z, z, pvals_);
    for (std::size_t i = 0; i < gamma.size(); ++i) {
      G[i] = tape_->eval(gamma[i], tv, q, z, z, pvals_);
      for (int j = 0; j < nq_; ++j) J(i, j) = tape_->eval(jac[i * nq_ + j], tv, q, z, z, pvals_);
    }
  }

  MobilityReport check_mobility(const std::vector<ex>& gamma, const std::vector<ex>& jac) {
    MobilityReport r;
    const int nc = static_cast<int>(gamma.size());
    // An import has no Gruebler data: its mobility is what the rank gives.
    r.gruebler = m_.imported ? -1 : m_.mobility.gruebler();
    r.coordinates = nq_;
    r.constraint_equations = nc;
    std::vector<double> q(nq_), z(nq_, 0.0);
    for (int i = 0; i < nq_; ++i) q[i] = m_.coordinates[i].reference;
    Eigen::MatrixXd J(nc, nq_);
    Eigen::VectorXd G(nc);
    auto eval = [&]() { evaluate_constraints(gamma, jac, q, G, J); };
    // Gauss-Newton with minimum-norm steps over the coordinates that moves
    // marks, from the reference values. The iterate with the smallest |Gamma|
    // is kept: where no pose closes the loops the iterates need not approach one.
    std::vector<bool> passive(nq_), every(nq_, true);
    auto project = [&](const std::vector<bool>& moves) {
      for (int i = 0; i < nq_; ++i) q[i] = m_.coordinates[i].reference;
      std::vector<double> best = q;
      double best_norm = std::numeric_limits<double>::infinity();
      for (int it = 0; it < 50; ++it) {
        eval();
        if (!G.allFinite() || !J.allFinite()) {
          if (it == 0 || moves == every) {
            // Which equation: an expression in it (a point's coordinate with
            // sqrt of a negative number, a division by zero) is not finite.
            const std::vector<std::string> names = constraint_equation_names(m_);
            int bad = 0;
            while (bad + 1 < nc && std::isfinite(G[bad]) && J.row(bad).allFinite()) ++bad;
            std::ostringstream os;
            os << "the constraint equation " << names[bad] << " is " << (std::isfinite(G[bad]) ? "finite" : std::isnan(G[bad]) ? "nan" : fmt(G[bad]))
               << (J.row(bad).allFinite() ? "" : ", its Jacobian row not finite,") << " at "
               << (it == 0 ? "the reference pose" : "a pose on the way from the reference pose to an assembled one")
               << ": an expression of a point or frame in it is not finite for these values (the square root of a "
                  "negative number: a triangle whose sides cannot close; a division by zero), or check the "
                  "coordinates' reference values";
            throw ModelError(m_.mobility.where, os.str());
          }
          break;  // the motors held: the iterates left the region where the loops are defined; all coordinates next
        }
        if (G.norm() < best_norm) best_norm = G.norm(), best = q;
        if (G.norm() < 1e-14) break;
        for (int i = 0; i < nq_; ++i)
          if (!moves[i]) J.col(i).setZero();
        Eigen::VectorXd dq = J.completeOrthogonalDecomposition().solve(G);
        for (int i = 0; i < nq_; ++i) q[i] -= dq[i];
      }
      eval();
      if (!(G.norm() <= best_norm)) {
        q = best;
        eval();
      }
      return G.norm();
    };
    // The motors held at the file's values first: the reference pose is then
    // the assembly there, as fk gives it (a workspace axis or a trajectory
    // from the reference starts at the values written). Where that does not
    // close the loops (the values out of reach, or J_p singular on the way),
    // over every coordinate: the nearest assembled pose.
    // The held pose is kept only if it is about as near the reference values
    // as the nearest assembled pose (3 times its largest change, angles
    // modulo 2 pi): large minimum-norm steps with the motors held, where J_p
    // is ill-conditioned at the file's values, can land in another mode.
    bool any_motor = false;
    for (int i = 0; i < nq_; ++i) passive[i] = !m_.coordinates[i].actuated, any_motor = any_motor || m_.coordinates[i].actuated;
    auto largest_change = [&]() {
      double d = 0;
      for (int i = 0; i < nq_; ++i) {
        const double c = q[i] - m_.coordinates[i].reference;
        d = std::max(d, std::fabs(m_.coordinates[i].unit == "rad" ? std::remainder(c, 2 * M_PI) : c));
      }
      return d;
    };
    project(every);
    if (any_motor) {
      const std::vector<double> nearest = q;
      const double nearest_change = largest_change();
      if (!(project(passive) <= 1e-12 && largest_change() <= 3 * nearest_change + 1e-9)) {
        q = nearest;
        eval();
      }
    }
    // Moves below rounding level (1e-13, of the coordinate's unit or relative
    // to a reference above 1) are put back: a coordinate the constraints
    // leave at its reference would otherwise carry 1e-25 of noise whose bits
    // depend on the generator's compiler flags (FMA, vectorization). The
    // coordinates that move keep their last bits' dependence on them. Kept
    // only if the constraints stay as closed.
    {
      std::vector<double> snapped = q;
      for (int i = 0; i < nq_; ++i) {
        const double ref = m_.coordinates[i].reference;
        if (std::fabs(q[i] - ref) <= 1e-13 * std::max(1.0, std::fabs(ref))) snapped[i] = ref;
      }
      if (snapped != q) {
        const double before = G.norm();
        std::swap(q, snapped);
        eval();
        if (!(G.norm() <= std::max(before, 1e-14))) {
          std::swap(q, snapped);
          eval();
        }
      }
    }
    r.residual = G.norm();
    r.pose = q;
    if (nc > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
      auto s = svd.singularValues();
      r.sigma_max = s[0];
      r.sigma_min = s[s.size() - 1];
      r.jacobian_rank = 0;
      for (int i = 0; i < s.size(); ++i)
        if (s[i] > 1e-9 * std::max(1.0, s[0])) ++r.jacobian_rank;
    }
    std::ostringstream pose;
    for (int i = 0; i < nq_; ++i) pose << (i ? ", " : "") << m_.coordinates[i].name << "=" << q[i];
    if (r.residual > 1e-9) {
      // The equations that stay open, largest first, and the pose with its
      // angles reduced modulo 2 pi (the iterates may have wound them up).
      const std::vector<std::string> names = constraint_equation_names(m_);
      std::vector<int> order(nc);
      for (int i = 0; i < nc; ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(G[a]) > std::fabs(G[b]); });
      std::ostringstream open, reached;
      for (int k = 0; k < std::min(nc, 3); ++k)  // the largest always, the next two where they are open
        if (k == 0 || std::fabs(G[order[k]]) > 1e-9) open << (k ? ", " : "") << names[order[k]] << " = " << fmt(G[order[k]]);
      for (int i = 0; i < nq_; ++i) {
        const bool angle = m_.coordinates[i].unit == "rad";
        reached << (i ? ", " : "") << m_.coordinates[i].name << "=" << (angle ? std::remainder(q[i], 2 * M_PI) : q[i]);
      }
      throw ModelError(m_.mobility.where, "the reference pose cannot be brought onto the constraints (|Gamma| = " +
                                              fmt(r.residual) + " at best after Gauss-Newton; open: " + open.str() +
                                              "; at " + reached.str() +
                                              ", angles modulo 2 pi): give reference values near an assembled pose, "
                                              "or check that the dimensions let the loops close");
    }
    for (const VariableDistance& v : variable_distances_) {
      auto tv = tape_->evaluate_for({v.length}, q, z, z, pvals_);
      const double L = tape_->eval(v.length, tv, q, z, z, pvals_);
      if (!(L > 0))
        throw ModelError(v.where, "the length of distance constraint '" + v.name + "' is " + fmt(L) +
                                      " at the reference pose (" + pose.str() + "); expected a positive length");
    }
    if (r.jacobian_rank != nc)
      throw ModelError(m_.mobility.where,
                       "the " + std::to_string(nc) + " constraint equations are not independent at the reference pose "
                       "(rank of the constraint Jacobian is " + std::to_string(r.jacobian_rank) +
                       "); remove redundant constraints or choose a regular reference pose");
    if (m_.imported) r.gruebler = nq_ - r.jacobian_rank;
    if (nq_ - r.jacobian_rank != r.gruebler)
      throw ModelError(m_.mobility.where,
                       "mobility mismatch: Gruebler's formula (paper eq. 1) gives " + std::to_string(r.gruebler) +
                           " degrees of freedom, but " + std::to_string(nq_) + " coordinates minus rank " +
                           std::to_string(r.jacobian_rank) + " of the constraint Jacobian give " +
                           std::to_string(nq_ - r.jacobian_rank));
    return r;
  }

  struct BodyTerms {
    const Body* b;
    ex mass;
    V3 rG;
    std::vector<V3> Jv;  // d rG / d q_j
    // Rigid: body-frame angular Jacobian and inertia about the centre of mass.
    std::vector<V3> Jb;
    ex I[3][3];
    bool has_inertia = false;
    V3 c;  // centre of mass in the body's frame
    // Its terms are the d'Alembert projection Jv^T f + Jb^T n (a rod, a centre
    // of mass that moves in its frame, or Dynamics::Projection) rather than
    // part of the frame tree's recursion; only then are Jv (and JD) formed.
    bool projected = true;
    // Rod: D = to - from, kinetic energy 1/2 k |dD/dt|^2 with k = I_perp / L^2.
    V3 D;
    std::vector<V3> JD;
    ex k;
  };

  std::vector<V3> jacobian(const V3& r) {
    std::vector<V3> J(nq_);
    for (int j = 0; j < nq_; ++j)
      for (int i = 0; i < 3; ++i) J[j][i] = tape_->partial(r[i], j);
    return J;
  }

  void prepare_bodies() {
    for (const Body& b : m_.bodies) {
      BodyTerms t;
      t.b = &b;
      t.mass = parse_constant(b.mass, "the mass of body '" + b.name + "'");
      double mv = value(t.mass);
      if (!(mv >= 0)) throw ModelError(b.mass.where, "expected a mass >= 0 for body '" + b.name + "', got " + fmt(mv));
      add_check(ParameterCheck::Kind::Mass, b.name, {t.mass});
      if (b.kind == Body::Kind::Rigid) {
        const FrameState& f = frame(b.frame, b.where);
        V3& c = t.c;
        for (int i = 0; i < 3; ++i) c[i] = parse(b.com[i]);
        for (int i = 0; i < 3; ++i) t.rG[i] = tape_->intern(f.p[i] + f.R[i][0] * c[0] + f.R[i][1] * c[1] + f.R[i][2] * c[2]);
        t.Jb = f.Jb;
        t.projected = o_.dynamics == Options::Dynamics::Projection ||
                      (tape_->deps(c[0]) | tape_->deps(c[1]) | tape_->deps(c[2])).any();
        Eigen::Matrix3d In;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            t.I[i][j] = parse_constant(b.inertia[i][j], "the inertia of body '" + b.name + "'");
            In(i, j) = value(t.I[i][j]);
            if (!t.I[i][j].is_zero()) t.has_inertia = true;
          }
        add_check(ParameterCheck::Kind::Inertia, b.name,
                  {t.I[0][0], t.I[0][1], t.I[0][2], t.I[1][0], t.I[1][1], t.I[1][2], t.I[2][0], t.I[2][1], t.I[2][2]});
        // The runtime repeats these three rules with the same tolerances (runtime/src/model.cpp).
        const double scale = std::max(1e-300, In.cwiseAbs().maxCoeff());
        if ((In - In.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
          throw ModelError(b.where, "the inertia tensor of body '" + b.name + "' is not symmetric");
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(In);
        if (es.eigenvalues().minCoeff() < -1e-12 * scale)
          throw ModelError(b.where, "the inertia tensor of body '" + b.name +
                                        "' is not positive semi-definite (smallest eigenvalue " +
                                        fmt(es.eigenvalues().minCoeff()) + ")");
        // A physical inertia also satisfies the triangle inequality of its principal moments.
        auto ev = es.eigenvalues();
        if (ev[0] + ev[1] < ev[2] - 1e-9 * scale)
          throw ModelError(b.where, "the inertia tensor of body '" + b.name +
                                        "' violates the triangle inequality of principal moments (" + fmt(ev[0]) +
                                        " + " + fmt(ev[1]) + " < " + fmt(ev[2]) + ")");
      } else {
        V3 a = point(b.from, b.where), e = point(b.to, b.where);
        ex L = parse_constant(b.length, "the length of rod '" + b.name + "'");
        ex c = parse_constant(b.com_from_start, "the centre-of-mass offset of rod '" + b.name + "'");
        ex Ip = parse_constant(b.inertia_perpendicular, "the inertia of rod '" + b.name + "'");
        if (!(value(L) > 0)) throw ModelError(b.length.where, "expected a rod length > 0, got " + fmt(value(L)));
        if (!(value(Ip) >= 0)) throw ModelError(b.inertia_perpendicular.where, "expected an inertia >= 0, got " + fmt(value(Ip)));
        add_check(ParameterCheck::Kind::RodLength, b.name, {L});
        add_check(ParameterCheck::Kind::RodInertia, b.name, {Ip});
        ex frac = tape_->intern(c / L);
        for (int i = 0; i < 3; ++i) {
          t.D[i] = tape_->intern(e[i] - a[i]);
          t.rG[i] = tape_->intern(a[i] + frac * t.D[i]);
        }
        t.k = tape_->intern(Ip / (L * L));
        t.JD = jacobian(t.D);
      }
      if (t.projected) t.Jv = jacobian(t.rG);
      bodies_.push_back(std::move(t));
    }
  }

  void add_check(ParameterCheck::Kind kind, const std::string& subject, std::vector<ex> values) {
    ParameterCheck c;
    c.kind = kind;
    c.subject = subject;
    checks_.emplace_back(std::move(c), std::move(values));
  }
  std::size_t check_values() const {
    std::size_t n = 0;
    for (const auto& c : checks_) n += c.second.size();
    return n;
  }
  // Indices of the parameters the expressions depend on, through their temporaries; increasing.
  std::vector<int> parameter_dependence(const std::vector<ex>& es) const {
    std::vector<bool> used(m_.parameters.size(), false);
    auto visit = [&](const ex& sym) {
      const Tape::Info* in = tape_->info(sym);
      if (in && in->kind == Tape::Kind::P) used[in->index] = true;
    };
    for (const ex& e : es)
      for (const ex& sym : symbols_of(e)) visit(sym);
    for (int t : tape_->reachable(es))
      for (const ex& sym : tape_->def_symbols(t)) visit(sym);
    std::vector<int> r;
    for (std::size_t i = 0; i < used.size(); ++i)
      if (used[i]) r.push_back(static_cast<int>(i));
    return r;
  }

  ex dot(const V3& a, const V3& b) { return tape_->intern(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]); }
  V3 mat(const ex I[3][3], const V3& w) {
    V3 r;
    for (int i = 0; i < 3; ++i) r[i] = tape_->intern(I[i][0] * w[0] + I[i][1] * w[1] + I[i][2] * w[2]);
    return r;
  }
  V3 scale(const ex& s, const V3& v) { return {tape_->intern(s * v[0]), tape_->intern(s * v[1]), tape_->intern(s * v[2])}; }
  V3 dt(const V3& v, bool qdd) { return {tape_->dt(v[0], qdd), tape_->dt(v[1], qdd), tape_->dt(v[2], qdd)}; }
  V3 omega(const BodyTerms& t) {
    V3 w;
    for (int i = 0; i < 3; ++i) {
      ex s = 0;
      for (int j = 0; j < nq_; ++j) s += t.Jb[j][i] * tape_->qd(j);
      w[i] = tape_->intern(s);
    }
    return w;
  }

  // A derived angle is atan2(y, x) of its direction in its frame's plane:
  // where that has no length (two points that coincide once assembled, as a
  // spherical joint's centre seen from both sides, or a direction along the
  // frame's z) the angle is undefined, its rate 0/0, and friction on it
  // 1e15. Refused at the reference pose, as distances that must be positive.
  void refuse_undefined_derived_angles(const std::vector<double>& q) const {
    if (q.size() != static_cast<std::size_t>(nq_)) return;  // no projected pose (nothing to judge)
    const std::vector<double> z(nq_, 0.0);
    for (std::size_t i = 0; i < m_.derived.size(); ++i) {
      const ex& r = derived_length_[i];
      const auto tv = tape_->evaluate_for({r}, q, z, z, pvals_);
      const double length = tape_->eval(r, tv, q, z, z, pvals_);
      if (length > 1e-10) continue;
      const Derived& d = m_.derived[i];
      const std::string toward = d.toward.is_axis ? "the axis of frame '" + d.toward.frame + "'"
                                                  : "the direction from point '" + d.toward.from + "' to '" + d.toward.to + "'";
      throw ModelError(d.where, "derived angle '" + d.name + "': " + toward + " has no length in the x-y plane of frame '" +
                                    d.frame + "' at the reference pose (" + fmt(length) + "): the angle is undefined "
                                    "there; choose a direction that stays off the frame's z axis (points that stay apart)");
    }
  }

  // A coordinate that moves no frame, no point and no body and enters no
  // constraint (a transform written with a number where the coordinate was
  // meant) has no inertia and no constraint force: the mobility count can
  // still come out right, and every forward-dynamics solve is singular. (A
  // coordinate that moves only massless frames is kept: kinematics and
  // inverse dynamics still hold; one that moves only a centre of mass, a ball
  // rolling along a beam, has M(i, i) = m.)
  void refuse_coordinates_that_move_nothing(const Derivation& out) const {
    std::vector<bool> used(nq_, false);
    for (const Function& f : out.functions) {
      if (f.name == "frames" || f.name == "points" || f.name == "constraints")
        for (const ex& e : f.outputs) {
          const auto d = tape_->deps(e);
          for (int i = 0; i < nq_; ++i) used[i] = used[i] || d[i];
        }
      if (f.name == "mass_matrix")
        for (int i = 0; i < nq_; ++i) used[i] = used[i] || !f.outputs[i * nq_ + i].is_zero();
    }
    for (int i = 0; i < nq_; ++i) {
      if (used[i]) continue;
      const Coordinate& c = m_.coordinates[i];
      throw ModelError(c.where, "coordinate '" + c.name + "' moves no frame, point or body and enters no constraint: it "
                                "has no inertia and no constraint acts on it, so the dynamics would be singular; use it "
                                "in a frame's transforms (or remove it)");
    }
  }

  std::vector<ex> mass_matrix() {
    std::vector<ex> M = o_.dynamics == Options::Dynamics::Recursive ? composite_mass_matrix() : std::vector<ex>(nq_ * nq_, 0);
    for (const auto& t : bodies_) {
      if (!t.projected) continue;
      std::vector<V3> IJ;
      if (t.has_inertia)
        for (int j = 0; j < nq_; ++j) IJ.push_back(mat(t.I, t.Jb[j]));
      for (int i = 0; i < nq_; ++i)
        for (int j = i; j < nq_; ++j) {
          ex s = t.mass * dot(t.Jv[i], t.Jv[j]);
          if (t.b->kind == Body::Kind::Rigid && t.has_inertia) s += dot(t.Jb[i], IJ[j]);
          if (t.b->kind == Body::Kind::Rod) s += t.k * dot(t.JD[i], t.JD[j]);
          M[i * nq_ + j] = tape_->intern(M[i * nq_ + j] + s);
        }
    }
    for (int i = 0; i < nq_; ++i)
      for (int j = 0; j < i; ++j) M[i * nq_ + j] = M[j * nq_ + i];
    return M;
  }

  V3 gravity_field() {
    V3 g;
    for (int i = 0; i < 3; ++i) g[i] = parse_constant(m_.gravity[i], "gravity");
    return g;
  }

  std::vector<ex> gravity_vector() {
    std::vector<ex> out(nq_, 0);
    if (o_.dynamics == Options::Dynamics::Recursive) tree_gravity(out);
    projected_gravity(out);
    return out;
  }
  // -sum m g . Jv_j over the projected bodies, added to out.
  void projected_gravity(std::vector<ex>& out) {
    const V3 g = gravity_field();
    for (const auto& t : bodies_)
      if (t.projected)
        for (int j = 0; j < nq_; ++j) out[j] = tape_->intern(out[j] - t.mass * dot(g, t.Jv[j]));
  }

  // d'Alembert: sum over bodies of Jv^T m a_G + Jb^T (I alpha + w x I w), + g.
  std::vector<ex> residual(bool with_qdd, bool with_gravity) {
    std::vector<ex> out(nq_, 0);
    if (o_.dynamics == Options::Dynamics::Recursive) newton_euler(with_qdd, with_gravity, out);
    if (with_gravity) projected_gravity(out);
    for (const auto& t : bodies_) {
      if (!t.projected) continue;
      V3 a = dt(dt(t.rG, false), with_qdd);
      V3 f = scale(t.mass, a);
      V3 n = {0, 0, 0};
      V3 fD = {0, 0, 0};
      if (t.b->kind == Body::Kind::Rigid && t.has_inertia) {
        V3 w = omega(t);
        V3 al = dt(w, with_qdd);
        V3 Iw = mat(t.I, w), Ia = mat(t.I, al);
        n = plus(Ia, cross(w, Iw));
      }
      if (t.b->kind == Body::Kind::Rod) fD = scale(t.k, dt(dt(t.D, false), with_qdd));
      for (int j = 0; j < nq_; ++j) {
        ex s = dot(t.Jv[j], f);
        if (t.b->kind == Body::Kind::Rigid && t.has_inertia) s += dot(t.Jb[j], n);
        if (t.b->kind == Body::Kind::Rod) s += dot(t.JD[j], fD);
        out[j] = tape_->intern(out[j] + s);
      }
    }
    return out;
  }


  // ---- The frame tree: recursive Newton-Euler and composite rigid bodies ----
  // Every elementary transform of a frame is a step of the tree. A step whose
  // amount depends on the coordinates is a joint: its generalized force Q_k
  // (the moment about, or the force along, its axis) goes onto the coordinates
  // by the chain rule, tau_j += Q_k d amount_k / d q_j, so derived angles and
  // coordinate expressions need nothing of their own. Vectors are in the
  // running frame's own coordinates, so a step turns or shifts them about one
  // axis: a few products instead of a 3 x 3 one, and no Jacobian of a body is
  // ever formed (the d'Alembert sum touches every body's whole Jacobian).
  struct Step {
    bool rotation = true;
    int a = 0, u = 1, v = 2;                // its axis and the two others, cyclic
    ex amount, c, s;                        // c, s: cos and sin of a rotation
    std::vector<std::pair<int, ex>> grad;   // (j, d amount / d q_j), the nonzero ones
  };
  struct TreeFrame {
    int parent = -1;  // index into tree_, -1 for world
    std::vector<Step> steps;
    std::vector<const BodyTerms*> bodies;  // the rigid bodies on it that the recursion carries
    bool carries = false;                   // a body on it or on a frame below it
  };
  struct Wrench {
    V3 f, n;  // force, and moment about the running origin
  };
  struct SpatialInertia {
    ex m = 0;
    V3 h = {0, 0, 0};  // first moment m c about the running origin
    ex I[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // inertia about the running origin
  };

  void prepare_tree() {
    if (!tree_.empty() || m_.frames.empty()) return;
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < m_.frames.size(); ++i) index[m_.frames[i].name] = static_cast<int>(i);
    tree_.resize(m_.frames.size());
    for (std::size_t i = 0; i < m_.frames.size(); ++i) {
      const Frame& f = m_.frames[i];
      frame(f.name, f.where);  // resolved (and checked) first, derived angles included
      tree_[i].parent = f.parent == "world" ? -1 : index.at(f.parent);
      for (const Transform& op : f.ops) {
        const ex amount = parse(op.amount);
        if (amount.is_zero()) continue;
        Step st;
        const int k = static_cast<int>(op.kind);
        st.rotation = k < 3;
        st.a = k % 3;
        st.u = (st.a + 1) % 3;
        st.v = (st.a + 2) % 3;
        st.amount = amount;
        if (st.rotation) {
          st.c = tape_->intern(cos(amount));
          st.s = tape_->intern(sin(amount));
        }
        const Tape::Deps d = tape_->deps(amount);
        for (int j = 0; j < nq_; ++j)
          if (d.test(j)) {
            ex g = tape_->partial(amount, j);
            if (!g.is_zero()) st.grad.emplace_back(j, g);
          }
        tree_[i].steps.push_back(std::move(st));
      }
    }
    for (const BodyTerms& t : bodies_)
      if (!t.projected && t.b->frame != "world") tree_[index.at(t.b->frame)].bodies.push_back(&t);
    // The reader lists every frame after its parent (model.cpp refuses a file
    // that does not), so file order is parents first and its reverse children first.
    for (int i = static_cast<int>(tree_.size()) - 1; i >= 0; --i) {
      TreeFrame& f = tree_[i];
      if (f.parent >= i) throw std::logic_error("prepare_tree: frame listed before its parent");
      f.carries = f.carries || !f.bodies.empty();
      if (f.carries && f.parent >= 0) tree_[f.parent].carries = true;
    }
  }

  ex in(const ex& e) { return tape_->intern(e); }
  // A vector in the coordinates after a rotation step, from those before it, and back.
  V3 turn_in(const V3& x, const Step& st) {
    V3 r = x;
    r[st.u] = in(st.c * x[st.u] + st.s * x[st.v]);
    r[st.v] = in(st.c * x[st.v] - st.s * x[st.u]);
    return r;
  }
  V3 turn_out(const V3& x, const Step& st) {
    V3 r = x;
    r[st.u] = in(st.c * x[st.u] - st.s * x[st.v]);
    r[st.v] = in(st.s * x[st.u] + st.c * x[st.v]);
    return r;
  }
  V3 cross(const V3& a, const V3& b) {
    return {in(a[1] * b[2] - a[2] * b[1]), in(a[2] * b[0] - a[0] * b[2]), in(a[0] * b[1] - a[1] * b[0])};
  }
  V3 plus(const V3& a, const V3& b) { return {in(a[0] + b[0]), in(a[1] + b[1]), in(a[2] + b[2])}; }
  // A wrench at the origin after a step, as the wrench at the origin before it
  // in the coordinates before it; and the joint's share of it (Q_k).
  Wrench step_back(const Wrench& w, const Step& st) {
    if (st.rotation) return {turn_out(w.f, st), turn_out(w.n, st)};
    Wrench r = w;  // n about the origin before the shift by amount e_a: n + amount e_a x f
    r.n[st.u] = in(w.n[st.u] - st.amount * w.f[st.v]);
    r.n[st.v] = in(w.n[st.v] + st.amount * w.f[st.u]);
    return r;
  }
  ex joint_share(const Wrench& w, const Step& st) { return st.rotation ? w.n[st.a] : w.f[st.a]; }

  // tau (or h) of the bodies the tree carries, added to tau. Forward
  // pass: angular velocity w, angular acceleration dw and the acceleration dv
  // of each frame's origin; gravity enters as the base acceleration -g, the
  // joints' rates as the amounts' time derivatives. Backward pass: each
  // body's inertial wrench about its frame's origin, carried to the root.
  // (velocities: w and the origin's velocity v instead, for the kinetic energy)
  struct Motion {
    V3 w = {0, 0, 0}, dw = {0, 0, 0}, dv = {0, 0, 0}, v = {0, 0, 0};
  };
  std::vector<Motion> tree_motion(bool with_qdd, bool with_gravity, bool velocities) {
    prepare_tree();
    Motion base;
    if (with_gravity) {
      const V3 g = gravity_field();
      base.dv = {in(-g[0]), in(-g[1]), in(-g[2])};
    }
    std::vector<Motion> motion(tree_.size());
    for (int i = 0; i < static_cast<int>(tree_.size()); ++i) {
      const TreeFrame& f = tree_[i];
      if (!f.carries) continue;
      Motion m = f.parent < 0 ? base : motion[f.parent];
      for (const Step& st : f.steps) {
        const ex rate = tape_->dt(st.amount, false);
        const int a = st.a, u = st.u, v = st.v;
        const ex& d = st.amount;
        if (velocities) {
          if (st.rotation) {
            m.v = turn_in(m.v, st);
            m.w = turn_in(m.w, st);
            m.w[a] = in(m.w[a] + rate);
          } else {  // v + w x (amount e_a) + rate e_a
            m.v[u] = in(m.v[u] + d * m.w[v]);
            m.v[v] = in(m.v[v] - d * m.w[u]);
            m.v[a] = in(m.v[a] + rate);
          }
          continue;
        }
        const ex accel = tape_->dt(rate, with_qdd);
        if (st.rotation) {
          m.w = turn_in(m.w, st);
          m.dw = turn_in(m.dw, st);
          m.dv = turn_in(m.dv, st);
          // d/dt (rate e_a) = accel e_a + rate w x e_a, e_a turning with the frame before the step.
          m.dw[u] = in(m.dw[u] + rate * m.w[v]);
          m.dw[v] = in(m.dw[v] - rate * m.w[u]);
          m.dw[a] = in(m.dw[a] + accel);
          m.w[a] = in(m.w[a] + rate);
        } else {
          // The origin moves by r = amount e_a: dv + dw x r + w x (w x r) + 2 w x (rate e_a) + accel e_a.
          const V3 w = m.w, dw = m.dw;
          m.dv[u] = in(m.dv[u] + d * in(dw[v] + w[a] * w[u]) + 2 * rate * w[v]);
          m.dv[v] = in(m.dv[v] + d * in(w[a] * w[v] - dw[u]) - 2 * rate * w[u]);
          m.dv[a] = in(m.dv[a] + accel - d * in(w[u] * w[u] + w[v] * w[v]));
        }
      }
      motion[i] = m;
    }
    return motion;
  }

  // g of the bodies the tree carries, added to tau: at each joint, the
  // moment about (or force along) its axis of gravity on everything beyond
  // it, -e_a . (h x g) for a rotation and -m g_a for a translation, from the
  // composite mass m and first moment h of what lies beyond (carried back as
  // in composite_mass_matrix) and gravity in the joint's coordinates. About
  // half the operations of Newton-Euler without velocities: no wrench is
  // turned back through the steps, only h.
  void tree_gravity(std::vector<ex>& tau) {
    prepare_tree();
    const V3 g0 = gravity_field();
    std::vector<std::vector<V3>> g_after(tree_.size());  // gravity in the coordinates after each step
    std::vector<V3> g_end(tree_.size());
    for (int i = 0; i < static_cast<int>(tree_.size()); ++i) {
      const TreeFrame& f = tree_[i];
      if (!f.carries) continue;
      V3 g = f.parent < 0 ? g0 : g_end[f.parent];
      for (const Step& st : f.steps) {
        if (st.rotation) g = turn_in(g, st);
        g_after[i].push_back(g);
      }
      g_end[i] = g;
    }
    std::vector<ex> mass(tree_.size(), 0);
    std::vector<V3> moment(tree_.size(), V3{0, 0, 0});
    for (int i = static_cast<int>(tree_.size()) - 1; i >= 0; --i) {
      const TreeFrame& f = tree_[i];
      if (!f.carries) continue;
      ex m = mass[i];
      V3 h = moment[i];
      for (const BodyTerms* t : f.bodies) {
        m = in(m + t->mass);
        h = plus(h, scale(t->mass, t->c));
      }
      for (int k = static_cast<int>(f.steps.size()) - 1; k >= 0; --k) {
        const Step& st = f.steps[k];
        if (!st.grad.empty()) {
          const V3& g = g_after[i][k];
          const ex Q = st.rotation ? in(h[st.v] * g[st.u] - h[st.u] * g[st.v]) : in(-m * g[st.a]);
          for (const auto& [j, d] : st.grad) tau[j] = in(tau[j] + d * Q);
        }
        if (st.rotation) h = turn_out(h, st);
        else h[st.a] = in(h[st.a] + m * st.amount);
      }
      if (f.parent >= 0) {
        mass[f.parent] = in(mass[f.parent] + m);
        moment[f.parent] = plus(moment[f.parent], h);
      }
    }
  }

  void newton_euler(bool with_qdd, bool with_gravity, std::vector<ex>& tau) {
    const std::vector<Motion> motion = tree_motion(with_qdd, with_gravity, false);
    std::vector<Wrench> load(tree_.size(), Wrench{{0, 0, 0}, {0, 0, 0}});
    for (int i = static_cast<int>(tree_.size()) - 1; i >= 0; --i) {
      const TreeFrame& f = tree_[i];
      if (!f.carries) continue;
      const Motion& m = motion[i];
      Wrench w = load[i];
      for (const BodyTerms* t : f.bodies) {
        // f = m (dv + dw x c + w x (w x c)), n = I dw + w x I w + c x f.
        const V3 aG = plus(plus(m.dv, cross(m.dw, t->c)), cross(m.w, cross(m.w, t->c)));
        const V3 force = scale(t->mass, aG);
        V3 moment = cross(t->c, force);
        if (t->has_inertia) moment = plus(moment, plus(mat(t->I, m.dw), cross(m.w, mat(t->I, m.w))));
        w = {plus(w.f, force), plus(w.n, moment)};
      }
      for (auto st = f.steps.rbegin(); st != f.steps.rend(); ++st) {
        if (!st->grad.empty()) {
          const ex Q = joint_share(w, *st);
          for (const auto& [j, g] : st->grad) tau[j] = in(tau[j] + g * Q);
        }
        w = step_back(w, *st);
      }
      if (f.parent >= 0) load[f.parent] = {plus(load[f.parent].f, w.f), plus(load[f.parent].n, w.n)};
    }
  }

  // M of the bodies the tree carries (Featherstone's composite-rigid-body
  // algorithm over the steps): the composite inertia beyond joint k times
  // k's unit motion is the force F_k; carried back toward the root, its share
  // at every joint l on the way is M_op(k, l), and M = A^T M_op A with
  // A = d amounts / dq.
  std::vector<ex> composite_mass_matrix() {
    prepare_tree();
    std::vector<ex> M(nq_ * nq_, 0);
    auto couple = [&](const Step& k, const Step& l, const ex& Mkl) {
      if (Mkl.is_zero()) return;
      for (const auto& [i, gi] : k.grad)
        for (const auto& [j, gj] : l.grad) {
          if (&k == &l && i > j) continue;
          // Upper triangle; a pair k != l adds to (i, j) and to (j, i).
          const ex v = in(gi * Mkl * gj);
          ex& e = M[std::min(i, j) * nq_ + std::max(i, j)];
          e = in(e + (&k != &l && i == j ? 2 * v : v));
        }
    };
    struct Pending {
      const Step* joint;
      Wrench F;
    };
    std::vector<SpatialInertia> composite(tree_.size());
    std::vector<std::vector<Pending>> pending(tree_.size());
    for (int i = static_cast<int>(tree_.size()) - 1; i >= 0; --i) {
      const TreeFrame& f = tree_[i];
      if (!f.carries) continue;
      SpatialInertia I = composite[i];
      std::vector<Pending> P = std::move(pending[i]);
      for (const BodyTerms* t : f.bodies) {
        // About the frame's origin: I_G + m (|c|^2 1 - c c^T), first moment m c.
        const V3& c = t->c;
        const ex cc = dot(c, c);
        I.m = in(I.m + t->mass);
        for (int r = 0; r < 3; ++r) {
          I.h[r] = in(I.h[r] + t->mass * c[r]);
          for (int s = r; s < 3; ++s) I.I[r][s] = in(I.I[r][s] + t->I[r][s] + t->mass * in((r == s ? cc : ex(0)) - c[r] * c[s]));
        }
        for (int r = 0; r < 3; ++r)
          for (int s = 0; s < r; ++s) I.I[r][s] = I.I[s][r];
      }
      for (auto st = f.steps.rbegin(); st != f.steps.rend(); ++st) {
        const int a = st->a, u = st->u, v = st->v;
        if (!st->grad.empty()) {
          for (const Pending& p : P) couple(*p.joint, *st, joint_share(p.F, *st));
          Wrench F{{0, 0, 0}, {0, 0, 0}};
          if (st->rotation) {  // unit rotation about e_a: f = e_a x h, n = I e_a
            F.f[u] = in(-I.h[v]);
            F.f[v] = I.h[u];
            for (int r = 0; r < 3; ++r) F.n[r] = I.I[r][a];
          } else {  // unit translation along e_a: f = m e_a, n = h x e_a
            F.f[a] = I.m;
            F.n[u] = I.h[v];
            F.n[v] = in(-I.h[u]);
          }
          couple(*st, *st, joint_share(F, *st));
          P.push_back({&*st, F});
        }
        for (Pending& p : P) p.F = step_back(p.F, *st);
        I = inertia_back(I, *st);
      }
      if (f.parent >= 0) {
        SpatialInertia& C = composite[f.parent];
        C.m = in(C.m + I.m);
        C.h = plus(C.h, I.h);
        for (int r = 0; r < 3; ++r)
          for (int s = 0; s < 3; ++s) C.I[r][s] = in(C.I[r][s] + I.I[r][s]);
        std::vector<Pending>& up = pending[f.parent];
        up.insert(up.end(), P.begin(), P.end());
      }
    }
    for (int i = 0; i < nq_; ++i)
      for (int j = 0; j < i; ++j) M[i * nq_ + j] = M[j * nq_ + i];
    return M;
  }

  // A spatial inertia about the origin after a step, as the one about the
  // origin before it in the coordinates before it.
  SpatialInertia inertia_back(const SpatialInertia& I, const Step& st) {
    const int a = st.a, u = st.u, v = st.v;
    SpatialInertia r = I;
    if (st.rotation) {  // R I R^T with R the turn about e_a
      const ex &c = st.c, &s = st.s;
      r.h = turn_out(I.h, st);
      r.I[a][u] = r.I[u][a] = in(c * I.I[a][u] - s * I.I[a][v]);
      r.I[a][v] = r.I[v][a] = in(s * I.I[a][u] + c * I.I[a][v]);
      // (R B) for the 2 x 2 block B over (u, v), then (R B) R^T.
      const ex Buu = in(c * I.I[u][u] - s * I.I[u][v]), Buv = in(c * I.I[u][v] - s * I.I[v][v]);
      const ex Bvu = in(s * I.I[u][u] + c * I.I[u][v]), Bvv = in(s * I.I[u][v] + c * I.I[v][v]);
      r.I[u][u] = in(c * Buu - s * Buv);
      r.I[u][v] = r.I[v][u] = in(s * Buu + c * Buv);
      r.I[v][v] = in(s * Bvu + c * Bvv);
    } else {  // about the origin before the shift by d e_a (parallel axes)
      const ex& d = st.amount;
      const ex diag = in(d * in(2 * I.h[a] + I.m * d));
      r.I[u][u] = in(I.I[u][u] + diag);
      r.I[v][v] = in(I.I[v][v] + diag);
      r.I[u][a] = r.I[a][u] = in(I.I[u][a] - d * I.h[u]);
      r.I[v][a] = r.I[a][v] = in(I.I[v][a] - d * I.h[v]);
      r.h[a] = in(I.h[a] + I.m * d);
    }
    return r;
  }

  // 1/2 (m |v + w x c|^2 + w . I w) of the bodies the tree carries, with the
  // velocities of the frames' origins carried along the tree.
  ex tree_kinetic_energy() {
    const std::vector<Motion> motion = tree_motion(false, false, true);
    ex K = 0;
    for (std::size_t i = 0; i < tree_.size(); ++i)
      for (const BodyTerms* t : tree_[i].bodies) {
        const Motion& m = motion[i];
        const V3 vG = plus(m.v, cross(m.w, t->c));
        K += t->mass * dot(vG, vG) / 2;
        if (t->has_inertia) K += dot(m.w, mat(t->I, m.w)) / 2;
        K = in(K);
      }
    return K;
  }

  ex kinetic_energy() {
    ex K = o_.dynamics == Options::Dynamics::Recursive ? tree_kinetic_energy() : ex(0);
    for (const auto& t : bodies_) {
      if (!t.projected) continue;
      V3 v = dt(t.rG, false);
      K += t.mass * dot(v, v) / 2;
      if (t.b->kind == Body::Kind::Rigid && t.has_inertia) {
        V3 w = omega(t);
        K += dot(w, mat(t.I, w)) / 2;
      }
      if (t.b->kind == Body::Kind::Rod) {
        V3 dD = dt(t.D, false);
        K += t.k * dot(dD, dD) / 2;
      }
      K = tape_->intern(K);
    }
    return tape_->intern(K);
  }

  ex potential_energy() {
    V3 g = gravity_field();
    ex U = 0;
    for (const auto& t : bodies_) U = tape_->intern(U - t.mass * dot(g, t.rG));
    return U;
  }

  const Model& m_;
  Options o_;
  std::shared_ptr<Tape> tape_;
  // Distance constraints whose length depends on the coordinates.
  struct VariableDistance {
    int row;
    ex length;
    std::string name;
    Location where;
  };
  std::vector<VariableDistance> variable_distances_;
  int nq_ = 0;
  std::vector<double> pvals_;
  symtab syms_, force_syms_;
  std::vector<symbol> placeholders_;
  std::vector<ex> derived_;
  std::vector<ex> derived_length_;
  std::vector<double> reference_q_;  // the reference pose projected onto the constraints (check_mobility)  // r = |(x, y)| of each derived angle's direction in its frame's plane
  std::vector<int> derived_state_;
  FrameState world_;
  std::map<std::string, FrameState> frames_;
  std::map<std::string, V3> points_;
  std::set<std::string> busy_;
  std::vector<BodyTerms> bodies_;
  std::vector<TreeFrame> tree_;  // in model frame order: parents first
  std::vector<std::pair<ParameterCheck, std::vector<ex>>> checks_;  // in the order they were applied
};

}  // namespace

Derivation derive(const Model& model, const Options& options) {
  if (!model.imported) {
    Deriver d(model, options);
    return d.run();
  }
  MobilityReport selection;
  const Model reduced = Deriver(model, options).select_independent(selection);
  Deriver d(reduced, options);
  Derivation out = d.run();
  out.mobility.imported = true;
  out.mobility.equations_before = selection.equations_before;
  out.mobility.dropped = selection.dropped;
  out.mobility.kept_pivot = selection.kept_pivot;
  out.mobility.dropped_pivot = selection.dropped_pivot;
  out.mobility.assembly_attempts = selection.assembly_attempts;
  return out;
}

struct Evaluator::Impl {
  Model model;
  Deriver d;
  explicit Impl(const Model& m) : model(m), d(model, Options{}) {}
};
Evaluator::Evaluator(const Model& model) : impl_(std::make_unique<Impl>(model)) {}
Evaluator::~Evaluator() = default;
double Evaluator::operator()(const Expr& e, const std::vector<double>& q) {
  ex x = impl_->d.parse(e);
  std::vector<double> z(impl_->d.nq(), 0.0);
  auto tape = impl_->d.tape();
  std::vector<double> tv(tape->temp_count(), 0.0);
  for (int t : tape->reachable({x})) tv[t] = tape->eval(tape->def(t), tv, q, z, z, impl_->d.pvals());
  return tape->eval(x, tv, q, z, z, impl_->d.pvals());
}

}  // namespace hybridyn::gen
