#include "cli_general.hpp"

#include "hybridyn/output_files.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <iterator>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "hybridyn/assembly.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/singularity_analysis.hpp"
#include "hybridyn/tool_kinematics.hpp"
#include "hybridyn/trajectory.hpp"

namespace hybridyn::cli {

using nlohmann::ordered_json;

namespace {

ordered_json named(const char* const* names, const Eigen::VectorXd& v) {
  ordered_json j = ordered_json::object();
  for (Eigen::Index i = 0; i < v.size(); ++i) j[names[i]] = v[i];
  return j;
}

void print_named(const char* title, const char* const* names, const Eigen::VectorXd& v) {
  std::printf("%s:", title);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf(" %s=%.12g", names[i], v[i]);
  std::printf("\n");
}

int mobility(const Model& m, const Eigen::VectorXd& q) {
  if (m.nc() == 0) return m.nq();
  return m.nq() - numerical_rank(constraint_jacobian(m, q));
}

ordered_json tool_json(const Model& m, const Eigen::VectorXd& q) {
  if (m.generated().tool_frame < 0) return nullptr;
  const ToolPose p = tool_pose(m, q);
  ordered_json j;
  j["frame"] = m.generated().frame_names[m.generated().tool_frame];
  j["position"] = {p.position.x(), p.position.y(), p.position.z()};
  std::vector<double> R;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) R.push_back(p.rotation(i, k));
  j["rotation"] = R;
  return j;
}

ordered_json modes_json(const Model& m, const Eigen::MatrixXd& modes) {
  ordered_json j = ordered_json::array();
  for (Eigen::Index k = 0; k < modes.cols(); ++k) {
    ordered_json mode = ordered_json::object();
    for (Eigen::Index i = 0; i < modes.rows(); ++i)
      if (modes(i, k) != 0) mode[m.generated().coordinate_names[i]] = modes(i, k);
    j.push_back(mode);
  }
  return j;
}

// Each coordinate's limits from the model file (a URDF joint's <limit>), null where none.
ordered_json limits_json(const GeneratedModel& g, int i) {
  const double v[4] = {g.coordinate_lower[i], g.coordinate_upper[i], g.velocity_limits[i], g.effort_limits[i]};
  const char* k[4] = {"lower", "upper", "velocity", "effort"};
  ordered_json j = ordered_json::object();
  for (int n = 0; n < 4; ++n) j[k[n]] = std::isinf(v[n]) ? ordered_json(nullptr) : ordered_json(v[n]);
  return j;
}

// The unit of the generalized force on a coordinate: a torque on an angle, a
// force on a length.
// info's NOTE on a reference pose this near a forward singularity (sigma_min/sigma_max of J_p).
constexpr double kReferenceNearSingularRatio = 1e-3;

const char* effort_unit(const std::string& coordinate_unit) {
  return coordinate_unit == "rad" ? "N m" : coordinate_unit == "m" ? "N" : "(force times length per coordinate unit)";
}

bool has_limits(const GeneratedModel& g, int i) {
  return !std::isinf(g.coordinate_lower[i]) || !std::isinf(g.coordinate_upper[i]) || !std::isinf(g.velocity_limits[i]) ||
         !std::isinf(g.effort_limits[i]);
}

}  // namespace

namespace {
// The coordinates whose reference pose q differs from the model file's
// reference value by more than 1e-6 (relative above 1; angles modulo 2 pi),
// the largest change first.
std::vector<int> moved_references(const Model& m, const Eigen::VectorXd& q) {
  const GeneratedModel& g = m.generated();
  std::vector<std::pair<double, int>> changes;
  for (int i = 0; i < g.nq; ++i) {
    double d = q[i] - g.coordinate_references[i];
    if (g.coordinate_is_angle[i]) d = std::remainder(d, 2 * M_PI);
    if (std::fabs(d) > 1e-6 * std::max(1.0, std::fabs(g.coordinate_references[i]))) changes.emplace_back(-std::fabs(d), i);
  }
  std::sort(changes.begin(), changes.end());
  std::vector<int> out;
  for (const auto& c : changes) out.push_back(c.second);
  return out;
}
}  // namespace

void info(const Model& m, bool json) {
  const GeneratedModel& g = m.generated();
  const Eigen::VectorXd& q = m.reference_pose();
  const CoordinateRoles roles = coordinate_roles(m);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nq());
  const double residual = m.nc() ? constraints(m, q).cwiseAbs().maxCoeff() : 0.0;
  const Eigen::MatrixXd modes = passive_modes(m, q);
  if (json) {
    ordered_json j;
    j["name"] = g.name;
    j["file"] = g.model_file;
    j["sha256"] = g.model_sha256;
    j["nq"] = g.nq;
    j["nc"] = g.nc;
    j["nu"] = g.nu;
    j["np"] = g.np;
    ordered_json cs = ordered_json::array();
    std::vector<int> effort_of(g.nq, -1);
    for (int a = 0; a < g.nu; ++a) effort_of[g.actuated_coordinates[a]] = a;
    for (int i = 0; i < g.nq; ++i) {
      ordered_json c = {{"name", g.coordinate_names[i]}, {"unit", g.coordinate_units[i]}, {"loop", g.loop_coordinates[i]}};
      c["effort"] = effort_of[i] >= 0 ? ordered_json(g.effort_names[effort_of[i]]) : ordered_json(nullptr);
      c["limits"] = limits_json(g, i);
      cs.push_back(c);
    }
    j["coordinates"] = cs;
    std::vector<std::string> kn(g.constraint_names, g.constraint_names + g.nc);
    j["constraints"] = kn;
    ordered_json ps = ordered_json::object();
    for (int i = 0; i < g.np; ++i) ps[g.parameter_names[i]] = m.parameters()[i];
    j["parameters"] = ps;
    j["mobility"] = mobility(m, q);
    j["motors"] = g.nu;
    j["passive_modes"] = modes_json(m, modes);
    j["reference_pose"] = named(g.coordinate_names, q);
    ordered_json mv = ordered_json::object();  // the file's values that assembly moved (by more than 1e-6)
    for (int i : moved_references(m, q)) mv[g.coordinate_names[i]] = g.coordinate_references[i];
    j["reference_moved_from"] = mv;
    j["reference_residual"] = residual;
    j["length_scale"] = m.length_scale();
    if (g.nc > 0) {
      const BlockConditioning f = singularity_measures(m, q).forward;
      j["reference_forward_sigma_ratio"] = f.sigma_min / f.sigma_max;
    }
    j["tool"] = tool_json(m, q);
    j["potential_energy"] = potential_energy(m, q);
    if (m.has_forces()) {
      j["force_elements"] = std::vector<std::string>(g.force_names, g.force_names + g.nforces);
      j["spring_energy"] = spring_energy(m, q);
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("model %s (%s, sha256 %s, hybridyn-gen %s%s)\n", g.name, g.model_file, g.model_sha256,
              g.generator_version, g.parameters_baked ? ", parameters baked in" : "");
  std::printf("  %d coordinates, %d constraint equations, %d actuated, %d parameters; mobility %d (coordinates minus "
              "the rank of the constraint Jacobian at the reference pose), %d motors\n",
              g.nq, g.nc, g.nu, g.np, mobility(m, q), g.nu);
  std::printf("  parameters:");
  for (int i = 0; i < g.np; ++i) std::printf(" %s=%.6g%s", g.parameter_names[i], m.parameters()[i], g.parameter_units[i]);
  std::printf("\n  actuators:");
  for (int i = 0; i < g.nu; ++i) std::printf(" %s on %s", g.effort_names[i], g.coordinate_names[g.actuated_coordinates[i]]);
  if (!roles.free_passive.empty()) {
    std::printf("\n  passive coordinates outside the loops:");
    for (int i : roles.free_passive) std::printf(" %s", g.coordinate_names[i]);
  }
  if (modes.cols() > 0)
    std::printf("\n  passive modes at the reference pose (motions with every motor still): %s",
                describe_passive_modes(m, modes).c_str());
  bool any_limits = false;
  for (int i = 0; i < g.nq; ++i) any_limits = any_limits || has_limits(g, i);
  if (any_limits) {
    std::printf("\n  limits (the model file's; a URDF joint's <limit>):");
    auto bound = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.9g", v);
      return std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : std::string(b);
    };
    for (int i = 0; i < g.nq; ++i)
      if (has_limits(g, i))
        std::printf("\n    %s: position [%s, %s] %s, speed %s %s/s, effort %s %s", g.coordinate_names[i],
                    bound(g.coordinate_lower[i]).c_str(), bound(g.coordinate_upper[i]).c_str(), g.coordinate_units[i],
                    bound(g.velocity_limits[i]).c_str(), g.coordinate_units[i], bound(g.effort_limits[i]).c_str(),
                    effort_unit(g.coordinate_units[i]));
  }
  std::printf("\n  reference pose:");
  for (int i = 0; i < g.nq; ++i) std::printf(" %s=%.12g", g.coordinate_names[i], q[i]);
  // Where assembly moved the file's reference values (as hybridyn-gen
  // reports): a length in cm or an angle in degrees shows here.
  const std::vector<int> moved = moved_references(m, q);
  if (!moved.empty()) {
    std::printf("\n  moved onto the constraints from the model file's reference values (by more than 1e-6):");
    for (std::size_t k = 0; k < moved.size(); ++k)
      std::printf("%s %s from %.9g to %.9g", k ? "," : "", g.coordinate_names[moved[k]],
                  g.coordinate_references[moved[k]], q[moved[k]]);
  }
  std::printf("\n  there: |Gamma| = %.3g, K = %.6g J, U = %.6g J; length scale L = %.6g m (the farthest point or "
              "frame origin from the world origin, or length coordinate from 0)\n",
              residual, kinetic_energy(m, q, zero), potential_energy(m, q), m.length_scale());
  // The reference pose outside the file's own limits (a parameter change
  // that assembles the mechanism only in a mode nobody meant): said here.
  for (int i = 0; i < g.nq; ++i)
    if (q[i] < g.coordinate_lower[i] || q[i] > g.coordinate_upper[i])
      std::printf("  NOTE: the reference pose's %s = %.9g %s is outside its limits [%.9g, %.9g]: the mechanism assembled "
                  "in another mode than the model file's reference values (check the parameter values)\n",
                  g.coordinate_names[i], q[i], g.coordinate_units[i], g.coordinate_lower[i], g.coordinate_upper[i]);
  if (g.nc > 0) {
    // A reference pose next to a forward singularity (values that assemble in
    // an unintended, stretched mode) makes every effort there huge: said here.
    const BlockConditioning f = singularity_measures(m, q).forward;
    const double ratio = f.sigma_min / f.sigma_max;
    std::printf("  there: sigma_min/sigma_max of J_p (the passive loop coordinates' block) %.3g\n", ratio);
    if (!(ratio >= kReferenceNearSingularRatio))
      std::printf("  NOTE: the reference pose is within sigma_min/sigma_max %.3g of a forward (type II) singularity "
                  "(below %.0e): efforts and accelerations near it are large; if it is not the assembly mode meant, "
                  "give the coordinates' reference values nearer that mode\n",
                  ratio, kReferenceNearSingularRatio);
  }
  if (m.has_forces()) {
    std::printf("  force elements:");
    for (int k = 0; k < g.nforces; ++k) std::printf(" %s", g.force_names[k]);
    std::printf(" (springs' energy there %.6g J)\n", spring_energy(m, q));
  }
  auto pts = points(m, q);
  for (int k = 0; k < g.npoints; ++k)
    std::printf("  point %-12s (%10.3f, %10.3f, %10.3f) mm\n", g.point_names[k], 1e3 * pts(k, 0), 1e3 * pts(k, 1),
                1e3 * pts(k, 2));
  auto th = derived(m, q);
  for (int k = 0; k < g.nderived; ++k) std::printf("  %-10s %10.4f deg\n", g.derived_names[k], th[k] * 180 / M_PI);
  auto gv = gravity(m, q);
  std::printf("  gravity vector g(q):");
  for (int i = 0; i < g.nq; ++i) std::printf(" %.6g", gv[i]);
  std::printf("\n");
}

// t to 10 significant digits after its integer part's (1.7e9 s still shows
// its fractions).
std::string time_text(double t) {
  const int whole = std::fabs(t) >= 1 ? static_cast<int>(std::floor(std::log10(std::fabs(t)))) + 1 : 1;
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", std::min(17, std::max(10, whole + 7)), t);
  return b;
}

// Below this sigma_min/sigma_max a pose counts as touching a singularity.
constexpr double kNearSingularRatio = 1e-6;
// Above this kappa_1 of J_p, id along a trajectory says where: the efforts
// are still computed (refused only past InverseDynamicsOptions::max_condition),
// but grow as 1 / distance to the singularity.
constexpr double kNearSingularCondition = 1e3;

void forward_kinematics(const Model& m, const Eigen::VectorXd& actuated, const Eigen::VectorXd& seed, bool seed_given,
                        bool json) {
  FollowedAssembly f;
  if (seed_given) {
    f.pose = assemble(m, actuated, seed);
    f.steps = 1;
  } else {
    f = assemble_from(m, actuated, seed);
  }
  // The actuated angles printed as given (--actuated 7 is theta1=7, not 0.717).
  const GeneratedModel& gm = m.generated();
  Eigen::VectorXd given = f.pose.q;
  for (int a = 0; a < gm.nu; ++a) given[gm.actuated_coordinates[a]] = actuated[a];
  keep_whole_turns(m, given, f.pose.q);
  const AssemblyResult& r = f.pose;
  // How near the pose is to a forward singularity, where the actuators no
  // longer determine it (assembly refuses only beyond condition 1e10).
  const double forward_ratio = singularity_measures(m, r.q).forward.ratio();
  if (json) {
    ordered_json j;
    j["q"] = named(m.generated().coordinate_names, r.q);
    j["residual"] = r.residual;
    j["iterations"] = r.iterations;
    j["tool"] = tool_json(m, r.q);
    j["forward_ratio"] = forward_ratio;
    // Without --seed: whether the pose is the reference pose's assembly mode, followed step by step.
    if (!seed_given) {
      j["followed_from_reference"] = f.followed;
      j["follow_steps"] = f.steps;
      if (!f.followed) j["not_followed_because"] = f.why;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  print_named("coordinates", m.generated().coordinate_names, r.q);
  if (m.generated().tool_frame >= 0) {
    const ToolPose p = tool_pose(m, r.q);
    std::printf("tool %s at (%.9f, %.9f, %.9f) m\n", m.generated().frame_names[m.generated().tool_frame],
                p.position.x(), p.position.y(), p.position.z());
  }
  if (m.nc() == 0) std::printf("no loops to close: the pose is the actuated values\n");
  else if (seed_given) std::printf("max |Gamma| = %.3g, %d Newton iterations from the seed\n", r.residual, r.iterations);
  else if (f.followed)
    std::printf("max |Gamma| = %.3g; followed from the reference pose in %d step%s (its assembly mode)\n", r.residual,
                f.steps, f.steps == 1 ? "" : "s");
  else
    std::printf("max |Gamma| = %.3g, %d Newton iterations from the reference pose\nNOTE: not followed from the "
                "reference pose (the straight line of the actuated values meets a singularity or leaves the "
                "workspace at %s); this pose may be of another assembly mode than the reference pose's\n",
                r.residual, r.iterations, f.why.c_str());
  if (forward_ratio < kNearSingularRatio)
    std::printf("NOTE: sigma_min/sigma_max of J_p is %.3g here: next to a forward (type II) singularity, where the "
                "actuators do not determine the pose (another mode is as close; the passive coordinates move much "
                "for a small change of the actuated ones)\n",
                forward_ratio);
}

void inverse_kinematics(const Model& m, const Eigen::Vector3d& position, const std::optional<Eigen::Matrix3d>& rotation,
                        const Eigen::VectorXd& seed, bool json) {
  const ToolInverseKinematicsResult r = tool_inverse_kinematics(m, rotation, position, seed);
  if (json) {
    ordered_json j;
    j["q"] = named(m.generated().coordinate_names, r.q);
    j["error"] = r.error;
    j["iterations"] = r.iterations;
    j["undetermined"] = r.undetermined;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  print_named("coordinates", m.generated().coordinate_names, r.q);
  std::printf("remaining error %.3g after %d iterations", r.error, r.iterations);
  if (r.undetermined > 0)
    std::printf("; %d direction(s) of the coordinates move neither the tool nor the loops: this is one solution of many, "
                "the one reached from the seed",
                r.undetermined);
  std::printf("\n");
}

void inverse_dynamics(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                      double time, bool json, const std::string& note) {
  InverseDynamicsOptions o;
  o.time = time;
  const InverseDynamicsResult r = hybridyn::inverse_dynamics(m, q, qd, qdd, o);
  const GeneratedModel& g = m.generated();
  if (json) {
    ordered_json j;
    j["efforts"] = named(g.effort_names, r.efforts);
    j["multipliers"] = named(g.constraint_names, r.multipliers);
    j["condition"] = std::isnan(r.condition) ? ordered_json(nullptr) : ordered_json(r.condition);
    j["passive_modes"] = modes_json(m, r.passive_modes);
    j["friction"] = m.has_friction();
    if (m.has_forces()) {
      j["force_elements"] = true;
      j["time"] = time;
    }
    if (!note.empty()) j["note"] = note;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  if (!note.empty()) std::printf("%s\n", note.c_str());
  if (m.has_friction()) std::printf("viscous friction of the model included\n");
  if (m.has_forces()) std::printf("the model's %d force elements included (at t = %.9g s)\n", g.nforces, time);
  print_named("efforts    ", g.effort_names, r.efforts);
  print_named("multipliers", g.constraint_names, r.multipliers);
  std::printf("condition number: %.4g\n", r.condition);
  if (r.passive_modes.cols() > 0)
    std::printf("passive modes (%d motors for mobility %d; the motion is consistent with these modes' own dynamics): %s\n",
                g.nu, mobility(m, q), describe_passive_modes(m, r.passive_modes).c_str());
}

void inverse_dynamics_along_trajectory(const Model& m, const std::string& csv, const std::string& out,
                                       double smoothing) {
  if (out.empty()) throw std::invalid_argument("--trajectory: give --out FILE.csv for the efforts");
  {
    std::error_code ec;
    if (std::filesystem::equivalent(out, csv, ec))
      throw std::invalid_argument("--out " + out + " is the trajectory file itself: writing the efforts would replace "
                                  "it; give another file");
  }
  const ActuatorTrajectory traj(m, csv, smoothing);
  for (const std::string& note : traj.notes()) std::printf("NOTE: %s: %s\n", csv.c_str(), note.c_str());
  const GeneratedModel& g = m.generated();
  const CoordinateRoles roles = coordinate_roles(m);
  prepare_output_file(out);
  // Written once all rows are solved: a trajectory that fails part-way (it
  // leaves the workspace) leaves no partial file behind.
  std::ostringstream f;
  f << "t";
  for (int i = 0; i < g.nu; ++i) f << "," << g.effort_names[i];
  for (int i = 0; i < g.nc; ++i) f << "," << g.constraint_names[i];
  f << "\n";
  Eigen::VectorXd seed = m.reference_pose(), a, ad, add;
  InverseDynamicsWorkspace ws(m);
  InverseDynamicsResult r;
  char b[40];
  double worst_condition = 0, worst_t = traj.start(), previous_t = traj.start();
  for (double t : traj.times()) {
    traj.sample(t, a, ad, add);
    Eigen::VectorXd q, qd = Eigen::VectorXd::Zero(g.nq), qdd = Eigen::VectorXd::Zero(g.nq);
    try {
      // The previous row's pose seeds the next: one assembly mode throughout,
      // the reference pose's from the first row on (fk's without a seed).
      // Rows far apart are followed along the spline in sub-steps of at most
      // kFollowStep (rad, or times the length scale: follow_steps), each pose seeding the next: one Newton solve
      // over a long step can land in another mode (a Jansen leg's loop near
      // its fold, with rows 0.157 rad of crank apart, did).
      if (t == traj.times().front()) {
        q = assemble_from(m, a, seed).pose.q;
      } else {
        const int n = follow_steps(m, a - traj.value(previous_t));
        // Where a sub-step has no pose (the spline between two rows overshoots
        // past the workspace's edge, which the rows themselves respect), the
        // row is one solve from the previous row's pose, as before, with a NOTE.
        Eigen::VectorXd followed = seed;
        for (int k = 1; k < n; ++k) {
          const double tk = previous_t + (t - previous_t) * k / n;
          try {
            followed = assemble(m, traj.value(tk), followed).q;
          } catch (const KinematicsError& e) {
            std::printf("NOTE: %s: at t = %.10g s the sub-step from the previous row has no pose (%s); the row at t = "
                        "%.10g s is one solve from the previous row's pose, which may be of another assembly mode\n",
                        csv.c_str(), tk, e.what(), t);
            followed = seed;
            break;
          }
        }
        seed = followed;
        q = assemble(m, a, seed).q;
      }
      for (int i = 0; i < g.nu; ++i) {
        qd[roles.actuated[i]] = ad[i];
        qdd[roles.actuated[i]] = add[i];
      }
      qd = consistent_rates(m, q, qd);
      qdd = consistent_accelerations(m, q, qd, qdd);
      InverseDynamicsOptions o;
      o.time = t;  // the time the force elements see is the row's
      hybridyn::inverse_dynamics(m, q, qd, qdd, ws, r, o);
    } catch (const std::exception& e) {
      std::snprintf(b, sizeof b, "%.10g", t);
      throw std::runtime_error(csv + ": at t = " + b + " s: " + e.what());
    }
    seed = q;
    previous_t = t;
    if (r.condition > worst_condition) worst_condition = r.condition, worst_t = t;
    std::snprintf(b, sizeof b, "%.17g", t);
    f << b;
    for (int i = 0; i < g.nu; ++i) std::snprintf(b, sizeof b, ",%.17g", r.efforts[i]), f << b;
    for (int i = 0; i < g.nc; ++i) std::snprintf(b, sizeof b, ",%.17g", r.multipliers[i]), f << b;
    f << "\n";
  }
  write_file_atomically(out, f.str());
  if (smoothing > 0)
    std::printf("smoothing spline, lambda = %g s^3: largest departure from the samples %.3g\n", smoothing,
                traj.smoothing_residual());
  std::printf("wrote %s: efforts and multipliers at %zu samples from t = %g to %g s (largest condition number %.3g)\n",
              out.c_str(), traj.times().size(), traj.start(), traj.end(), worst_condition);
  // Following the actuated coordinates, a motion that reaches a forward
  // singularity turns back on its assembly branch (a fold) rather than
  // crossing it: the efforts past it are those of the branch followed.
  // Square systems only: elsewhere the condition is that of [J^T B] (inverse_dynamics.hpp).
  if (m.nc() + m.nu() == m.nq() && worst_condition > kNearSingularCondition)
    std::printf("NOTE: the condition number of J_p reached %.3g at t = %.10g: the trajectory passes near a forward "
                "(type II) singularity there, or reaches it and folds back (each pose is assembled from the "
                "actuated coordinates, on the branch of the previous one); 'singular --trajectory %s' locates it\n",
                worst_condition, worst_t, csv.c_str());
}

void simulate(const Model& m, const SimulateRequest& rq) {
  if (rq.efforts.size() != m.nu())
    throw std::invalid_argument("--efforts: expected " + std::to_string(m.nu()) + " values, got " +
                                std::to_string(rq.efforts.size()));
  if (!(rq.to >= rq.from) || !std::isfinite(rq.from) || !std::isfinite(rq.to))
    throw std::invalid_argument("--from/--to: expected finite times with from <= to");
  ForwardDynamicsOptions o = rq.options;
  o.start_time = rq.from;
  o.output_step = std::min(o.output_step, std::max(1e-6, rq.to - rq.from));
  if (!rq.csv.empty()) prepare_output_file(rq.csv);  // before the run, not after it
  const Eigen::VectorXd u0 = rq.efforts;
  auto efforts = [&](double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) { u = u0; };
  const SimulationResult r = hybridyn::simulate(m, rq.q0, rq.qd0, rq.to - rq.from, efforts, o);
  double drift = 0, balance = 0;
  const double E0 = r.samples.front().kinetic + r.samples.front().potential;
  for (const auto& p : r.samples) {
    drift = std::max(drift, p.position_drift);
    // W_forces: the force elements' work (springs, dampers, applied loads), zero without them.
    balance = std::max(balance, std::fabs(p.kinetic + p.potential - E0 - p.input_work + p.dissipated_work - p.force_work));
  }
  std::printf("simulated %s from %g s to %g s: %lld steps accepted, %lld rejected; max constraint drift %.3g; energy "
              "balance |K + U - E0 - W_in + W_friction%s| <= %.3g J (E0 = %.6g J)\n",
              m.name().c_str(), rq.from, rq.to, r.accepted_steps, r.rejected_steps, drift,
              m.has_forces() ? " - W_forces" : "", balance, E0);
  if (rq.csv.empty()) return;
  std::ostringstream f;
  const GeneratedModel& g = m.generated();
  f << "t";
  for (int i = 0; i < g.nq; ++i) f << "," << g.coordinate_names[i];
  for (int i = 0; i < g.nq; ++i) f << "," << g.coordinate_names[i] << "_dot";
  f << "\n";
  char b[32];
  for (const auto& p : r.samples) {
    std::snprintf(b, sizeof b, "%.17g", p.t);
    f << b;
    for (int i = 0; i < g.nq; ++i) std::snprintf(b, sizeof b, ",%.17g", p.q[i]), f << b;
    for (int i = 0; i < g.nq; ++i) std::snprintf(b, sizeof b, ",%.17g", p.qd[i]), f << b;
    f << "\n";
  }
  write_file_atomically(rq.csv, f.str());
}

void singular_along_trajectory(const Model& m, const std::string& csv, double step, double smoothing,
                               bool tool_position_only) {
  const ActuatorTrajectory traj(m, csv, smoothing);
  for (const std::string& note : traj.notes()) std::printf("NOTE: %s: %s\n", csv.c_str(), note.c_str());
  const double span = traj.end() - traj.start();
  if (!(step > 0)) step = span / 200;
  if (step > span) {
    char b[160];
    std::snprintf(b, sizeof b, "--step: expected at most the trajectory's span %g s, got %g", span, step);
    throw std::invalid_argument(b);
  }
  // Each pose is followed from the pose already found at the largest earlier
  // t (the reference pose for the first), through sub-steps of at most
  // span / 2000 (a long step would let Newton land in another mode): the walk
  // and its bisections follow one assembly mode from the left, whatever
  // order they ask in and whatever --step. The walk never asks more than two
  // steps behind its latest t, so older poses are dropped.
  const double substep = std::min(step, span / 2000);
  std::map<double, Eigen::VectorXd> found;
  auto path = [&](double t) {
    auto after = found.upper_bound(t);
    if (after != found.begin() && std::prev(after)->first == t) return std::prev(after)->second;
    double from = traj.start();
    Eigen::VectorXd q;
    if (after != found.begin()) from = std::prev(after)->first, q = std::prev(after)->second;
    else q = assemble_from(m, traj.value(from), m.reference_pose()).pose.q;  // fk's pose without a seed
    const int n = std::max(1, static_cast<int>(std::ceil((t - from) / substep - 1e-9)));
    for (int k = 1; k <= n; ++k) q = assemble(m, traj.value(k == n ? t : from + (t - from) * k / n), q).q;
    found.emplace_hint(after, t, q);
    found.erase(found.begin(), found.lower_bound(t - 2.5 * step));
    return q;
  };
  const PathSingularities r = locate_path_singularities(m, path, traj.start(), traj.end(), step, kPathTimeTolerance,
                                                              tool_position_only);
  std::printf("%zu singular points along %s (t from %s to %s)\n", r.points.size(), csv.c_str(),
              time_text(traj.start()).c_str(), time_text(traj.end()).c_str());
  const GeneratedModel& g = m.generated();
  auto unit = [&](int i) { return g.coordinate_is_angle[i] ? "rad" : "m"; };
  // J_a of one motor is one column: its sigma ratio is 1 unless the column
  // vanishes, so its norm says more; without a motor in the loops it has no
  // column (and no ratio).
  const std::size_t ja_columns = coordinate_roles(m).loop_actuated.size();
  const bool one_column = ja_columns == 1;
  // With a tool frame the inverse test is the output's: S = [J; J_tool]
  // (singularity_analysis.hpp); its ratio is sigma_min/sigma_max where the
  // tool fixes every rate, else the next singular value past the generic
  // null directions.
  const bool output = r.inverse_from_output;
  const char* output_ratio = r.output_nullity > 0 ? "sigma/sigma_1" : "sigma_min/sigma_max";
  for (const auto& p : r.points) {
    char inverse[96] = "";
    if (output)
      std::snprintf(inverse, sizeof inverse, ", %s of [J; J_tool] %.3g", output_ratio, p.measures.output.ratio());
    else if (ja_columns > 0)
      std::snprintf(inverse, sizeof inverse, one_column ? ", |J_a| (one column) %.3g" : ", of J_a %.3g",
                    one_column ? p.measures.inverse.sigma_max : p.measures.inverse.ratio());
    std::printf("  t = %s: %s; sigma_min/sigma_max of J_p %.3g%s\n", time_text(p.t).c_str(), p.kind.c_str(),
                p.measures.forward.ratio(), inverse);
    if (!p.gap && p.t_high - p.t_low > kPathTimeTolerance)
      std::printf("    located to [%.17g, %.17g], as closely as t's own resolution there allows\n", p.t_low, p.t_high);
    if (p.gap) {
      std::printf("    only bracketed, to [%.17g, %.17g]: no pose was found at a midpoint of the bisection (the "
                  "trajectory leaves the workspace there, or J_p is too near singular there for the assembly to follow)",
                  p.t_low, p.t_high);
      if (p.clearance >= kJumpClearRatio)
        std::printf("; sigma_min/sigma_max %.3g or more at both ends: as likely a jump of the pose across the gap as a "
                    "singular point in it",
                    p.clearance);
      std::printf("\n");
    }
    if (p.jump > 0)
      std::printf("    the assembly hops there by %.3g between two branches that meet at the singular pose\n", p.jump);
    if (p.end)
      std::printf("    the trajectory's last pose: none at t = %.17g, just after (the trajectory leaves the workspace "
                  "at its edge there, or the assembly cannot follow it through the singular pose, where branches "
                  "meet)\n",
                  p.t_high);
  }
  for (std::size_t i = 0; i < r.discontinuities.size(); ++i) {
    const PathDiscontinuity& d = r.discontinuities[i];
    // One jump where both determinants change sign across it (overlapping brackets): one line.
    const PathDiscontinuity* next = i + 1 < r.discontinuities.size() ? &r.discontinuities[i + 1] : nullptr;
    const bool both = next && next->t_low <= d.t_high && d.t_low <= next->t_high;
    const char* which = both ? "det J_p and det J_a change" : d.kind.rfind("forward", 0) == 0 ? "det J_p changes" : "det J_a changes";
    std::printf("  t in [%.12g, %.12g] (the step from %.10g to %.10g): the pose jumps (%s by %.3g %s) to another "
                "assembly mode, far from singular on both sides, and %s sign across the jump, not through zero: no "
                "singular point (a smaller --step may follow one mode)\n",
                d.t_low, d.t_high, d.step_low, d.step_high, g.coordinate_names[d.coordinate], d.jump,
                unit(d.coordinate), which);
    if (both) ++i;
  }
  if (!std::isnan(r.reached) && output)
    std::printf("smallest sigma_min/sigma_max met: of J_p %.3g at t = %s, %s of [J; J_tool] %.3g at t = %s\n",
                r.smallest_forward_ratio, time_text(r.smallest_forward_t).c_str(), output_ratio,
                r.smallest_output_ratio, time_text(r.smallest_output_t).c_str());
  else if (!std::isnan(r.reached) && ja_columns <= 1)  // a pose was visited
    std::printf("smallest sigma_min/sigma_max met: of J_p %.3g at t = %s\n", r.smallest_forward_ratio,
                time_text(r.smallest_forward_t).c_str());
  else if (!std::isnan(r.reached))
    std::printf("smallest sigma_min/sigma_max met: of J_p %.3g at t = %s, of J_a %.3g at t = %s\n",
                r.smallest_forward_ratio, time_text(r.smallest_forward_t).c_str(), r.smallest_inverse_ratio,
                time_text(r.smallest_inverse_t).c_str());
  // A near-singular pose with no sign change near it: the trajectory touches
  // a singularity or folds back at it (a square-root fold keeps det's sign).
  auto near_miss = [&](double ratio, double t, const char* block, const char* kind) {
    if (!(ratio < kNearSingularRatio)) return;
    for (const auto& p : r.points)
      if (p.kind.rfind(kind, 0) == 0 && std::fabs(p.t - t) <= step) return;
    // Singular to rounding: a block that is singular at every pose (a
    // biglide's J_a, whose motor columns are dependent) says nothing there.
    if (ratio < 1e-13) {
      std::printf("NOTE: %s is singular to rounding at t = %.10g (sigma_min/sigma_max %.3g) and det %s does not change "
                  "sign: the trajectory touches a%s %s singularity there, or %s is singular at every pose of this model "
                  "(its columns dependent by the design) and its determinant detects no %s singularity\n",
                  block, t, ratio, block, kind[0] == 'i' ? "n" : "", kind, block, kind);
      return;
    }
    std::printf("NOTE: %s came within sigma_min/sigma_max %.3g of singular at t = %.10g, where det %s does not "
                "change sign: the trajectory touches a%s %s singularity there or folds back at it (or a smaller --step "
                "finds a crossing)\n",
                block, ratio, t, block, kind[0] == 'i' ? "n" : "", kind);
  };
  near_miss(r.smallest_forward_ratio, r.smallest_forward_t, "J_p", "forward");
  if (!output) near_miss(r.smallest_inverse_ratio, r.smallest_inverse_t, "J_a", "inverse");
  const GeneratedModel& gm = m.generated();
  if (output) {
    const char* tool = gm.jacobian_frames[gm.tool_jacobian];
    std::printf("inverse (type I) test: %s '%s'%s still while a motor moves, where [J; J_tool] gains a null direction",
                tool_position_only ? "the origin of the tool frame" : "the tool frame", tool,
                tool_position_only ? " (--tool-output position)" : "");
    if (r.output_nullity > 0)
      std::printf(" beyond the %d it has at generic poses (motions that keep the tool still everywhere: redundancy, "
                  "or joints the tool does not see; sigma is the singular value %d from the smallest)",
                  r.output_nullity, r.output_nullity + 1);
    std::printf("\n");
    for (const auto& st : r.output_singular_stretches)
      std::printf("NOTE: [J; J_tool] is singular (%s below %.0e) at each of the %d steps from t = %s to %s: the tool "
                  "frame stands still there while the mechanism moves, an inverse (type I) singularity the trajectory "
                  "keeps to; no point is claimed inside\n",
                  output_ratio, kOutputRankTolerance, st.samples, time_text(st.t_from).c_str(),
                  time_text(st.t_to).c_str());
    // Near singular with no point or stretch there: touched, or passed close by.
    bool located = false;
    for (const auto& p : r.points)
      located = located || (p.kind.rfind("inverse", 0) == 0 && std::fabs(p.t - r.smallest_output_t) <= step);
    for (const auto& st : r.output_singular_stretches)
      located = located || (r.smallest_output_t >= st.t_from - step && r.smallest_output_t <= st.t_to + step);
    if (std::isnan(r.smallest_output_ratio))
      std::printf("NOTE: [J; J_tool] is not finite at t = %s (the model's tool or loop Jacobian is not defined at "
                  "that pose): no inverse test there\n",
                  time_text(r.smallest_output_t).c_str());
    // The walk searches a minimum between two steps: one within half a step
    // of the trajectory's start or end is not searched.
    if (!located && r.smallest_output_ratio < 1e-2 && r.smallest_output_ratio >= kNearSingularRatio &&
        (r.smallest_output_t == traj.start() || r.smallest_output_t == traj.end()))
      std::printf("NOTE: [J; J_tool] is smallest (%s %.3g) at the trajectory's %s, t = %s: a crossing within half a "
                  "step of it is not searched (a smaller --step finds one there)\n",
                  output_ratio, r.smallest_output_ratio, r.smallest_output_t == traj.start() ? "start" : "end",
                  time_text(r.smallest_output_t).c_str());
    if (!located && r.smallest_output_ratio < kNearSingularRatio)
      std::printf("NOTE: [J; J_tool] came within %s %.3g of singular at t = %.10g, with no inverse point there: %s\n",
                  output_ratio, r.smallest_output_ratio, r.smallest_output_t,
                  r.smallest_output_ratio < 1e-13
                      ? "the tool frame is still there (to rounding) while the mechanism moves; where a motor moves in "
                        "that motion, an inverse (type I) singularity the trajectory touches (at its start or end, or "
                        "without crossing), where none does, a forward one"
                      : "the trajectory passes near an inverse (type I) singularity (the tool frame nearly still while a "
                        "motor moves)");
  } else if (r.output_nullity >= m.nq()) {
    std::printf("NOTE: the tool frame '%s' moves with no coordinate (fixed to the world or to a body the "
                "coordinates do not move): no inverse test from it%s\n",
                gm.jacobian_frames[gm.tool_jacobian],
                ja_columns > 0 ? "; the inverse points listed are det J_a's sign changes" : "");
  } else if (r.output_nullity >= 0 && !std::isnan(r.reached)) {
    std::printf("NOTE: [J; J_tool] (the tool frame '%s') was singular at every pose visited (%s at most %.3g, with "
                "%d null direction%s at generic poses near the start): the trajectory keeps to an inverse (type I) "
                "singularity of the tool all the way%s\n",
                gm.jacobian_frames[gm.tool_jacobian], output_ratio, r.largest_output_ratio, r.output_nullity,
                r.output_nullity == 1 ? "" : "s",
                ja_columns > 0 ? ", and the inverse points listed are det J_a's sign changes"
                               : " (no motor in the loops: no other inverse test)");
  }
  // The inverse test is J_a's rank, which does not see every inverse
  // singularity (singularity_analysis.hpp): said where it found none.
  bool inverse_found = false;
  for (const auto& p : r.points) inverse_found = inverse_found || p.kind.rfind("inverse", 0) == 0;
  if (r.output_nullity < 0 && !inverse_found && ja_columns > 0 && !std::isnan(r.reached) && r.stopped.empty() &&
      !(r.smallest_inverse_ratio < kNearSingularRatio))  // else a NOTE above says J_a came near singular
    std::printf("NOTE: no inverse (type I) point: J_a, the motors' columns of J, kept its rank; where passive joints "
                "between a motor and the output are coordinates (a 3-RRR's elbows), a leg stretched straight is an "
                "inverse singularity that J_a does not see (name the output in the model file, outputs: {tool: "
                "FRAME}, and the test is the tool's)\n");
  // What was found is printed; that the rest of the trajectory was not searched is an error.
  if (!r.stopped.empty()) {
    char b[128];
    if (std::isnan(r.reached))
      std::snprintf(b, sizeof b, "no pose at the trajectory's start t = %g s: ", traj.start());
    else if (!r.points.empty() && r.points.back().end)
      std::snprintf(b, sizeof b, "the search stopped at the forward singular point t = %.10g s, short of the "
                    "trajectory's end %g s: ", r.points.back().t, traj.end());
    else
      std::snprintf(b, sizeof b, "the search stopped at t = %.10g s, short of the trajectory's end %g s: ", r.reached,
                    traj.end());
    throw std::runtime_error(csv + ": " + b + r.stopped);
  }
}

}  // namespace hybridyn::cli
