// hybridyn: the command-line program. Subcommands grow with the runtime.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "hybridyn/assembly_modes.hpp"
#include "hybridyn/case_studies.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_kinematics.hpp"
#include "hybridyn/models.hpp"
#include "hybridyn/singularity.hpp"

namespace {

const hybridyn::GeneratedModel& shipped(const std::string& name) {
  if (name == "3prs_rrp") return hybridyn::models::prs3_rrp();
  if (name == "fourbar") return hybridyn::models::fourbar();
  throw std::invalid_argument("unknown model '" + name + "' (shipped: 3prs_rrp, fourbar)");
}

// Sizes, names, parameters, and the generated terms at the reference pose.
void info(const hybridyn::Model& m) {
  const auto& g = m.generated();
  std::printf("model %s (%s, sha256 %s, hybridyn-gen %s%s)\n", g.name, g.model_file, g.model_sha256,
              g.generator_version, g.parameters_baked ? ", parameters baked in" : "");
  std::printf("  %d coordinates, %d constraint equations, %d actuated, %d parameters\n", g.nq, g.nc, g.nu, g.np);
  std::printf("  parameters:");
  for (int i = 0; i < g.np; ++i) std::printf(" %s=%.6g%s", g.parameter_names[i], m.parameters()[i], g.parameter_units[i]);
  std::printf("\n  actuators:");
  for (int i = 0; i < g.nu; ++i) std::printf(" %s on %s", g.effort_names[i], g.coordinate_names[g.actuated_coordinates[i]]);
  Eigen::Map<const Eigen::VectorXd> q(g.reference_pose, g.nq);
  std::printf("\n  reference pose:");
  for (int i = 0; i < g.nq; ++i) std::printf(" %s=%.9g", g.coordinate_names[i], q[i]);
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(g.nq);
  std::printf("\n  there: |Gamma| = %.3g, K = %.6g J, U = %.6g J\n", hybridyn::constraints(m, q).norm(),
              hybridyn::kinetic_energy(m, q, qd), hybridyn::potential_energy(m, q));
  auto pts = hybridyn::points(m, q);
  for (int k = 0; k < g.npoints; ++k)
    std::printf("  point %-12s (%10.3f, %10.3f, %10.3f) mm\n", g.point_names[k], 1e3 * pts(k, 0), 1e3 * pts(k, 1),
                1e3 * pts(k, 2));
  auto th = hybridyn::derived(m, q);
  for (int k = 0; k < g.nderived; ++k) std::printf("  %-10s %10.4f deg\n", g.derived_names[k], th[k] * 180 / M_PI);
  auto gv = hybridyn::gravity(m, q);
  std::printf("  gravity vector g(q):");
  for (int i = 0; i < g.nq; ++i) std::printf(" %.6g", gv[i]);
  std::printf("\n");
}

Eigen::VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

void print_pose(const hybridyn::Model& m, const hybridyn::ForwardKinematicsResult& r) {
  const auto& g = m.generated();
  std::printf("  coordinates:");
  for (int i = 0; i < g.nq; ++i) std::printf(" %s=%.12g", g.coordinate_names[i], r.q[i]);
  std::printf("\n  tool point e: (%.9f, %.9f, %.9f) m\n  tool rotation R_WT:", r.tool_position.x(),
              r.tool_position.y(), r.tool_position.z());
  for (int i = 0; i < 3; ++i) std::printf(" [%.9f %.9f %.9f]", r.tool_rotation(i, 0), r.tool_rotation(i, 1), r.tool_rotation(i, 2));
  std::printf("\n  passive angles (deg):");
  for (int k = 0; k < g.nderived; ++k) std::printf(" %s=%.6f", g.derived_names[k], r.passive_angles[k] * 180 / M_PI);
  std::printf("\n  max |Gamma| = %.3g m, %d Newton iterations\n", r.residual, r.iterations);
}

std::vector<double> need(const std::vector<double>& v, std::size_t n, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(n) + " values, got " +
                                std::to_string(v.size()));
  for (double x : v)
    if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + ": values must be finite");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hybridyn: kinematics and dynamics of hybrid (parallel + serial) robots from generated code"};
  app.require_subcommand(1);
  std::string model_name = "3prs_rrp", params_file;
  auto* cmd_info = app.add_subcommand("info", "print the model's sizes, names and terms at its reference pose");
  cmd_info->add_option("--model", model_name, "shipped model: 3prs_rrp or fourbar")->capture_default_str();
  cmd_info->add_option("--parameters", params_file, "model file whose parameter values to use");

  std::vector<double> strokes, arm = {0, 0, 0}, seed, position, rotation;
  bool all_modes = false;
  auto* cmd_fk = app.add_subcommand("fk", "forward kinematics: slider strokes and arm joints -> platform and tool pose");
  cmd_fk->add_option("--strokes", strokes, "d15,d25,d35 (m)")->required()->delimiter(',')->expected(3);
  cmd_fk->add_option("--arm", arm, "theta13,theta14,s15 (rad, rad, m)")->delimiter(',')->expected(3)->capture_default_str();
  cmd_fk->add_option("--seed", seed, "a full pose (12 values) to start Newton from; default the reference pose")->delimiter(',');
  cmd_fk->add_flag("--all-modes", all_modes, "every real assembly mode, not just the Newton solution");
  auto* cmd_ik = app.add_subcommand("ik", "inverse kinematics: tool pose -> arm joints, platform pose and strokes");
  cmd_ik->add_option("--position", position, "tool point e in world, x,y,z (m)")->required()->delimiter(',')->expected(3);
  cmd_ik->add_option("--rotation", rotation, "R_WT row-major, 9 values; default the home tool orientation")->delimiter(',')->expected(9);
  cmd_ik->add_option("--seed", seed, "a full pose (12 values) to start from; default the reference pose")->delimiter(',');
  std::string case_name = "alpha";
  double step = 0.1;
  auto* cmd_sing = app.add_subcommand("singular", "locate the singular points along a case study of MODEL.md");
  cmd_sing->add_option("--case", case_name, "alpha or beta")->capture_default_str();
  cmd_sing->add_option("--step", step, "sampling step (s) before bisection")->capture_default_str();
  for (auto* c : {cmd_fk, cmd_ik, cmd_sing}) c->add_option("--model", model_name, "shipped model")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    hybridyn::Model m(shipped(model_name));
    if (!params_file.empty()) m = m.with_parameters_from_file(params_file);
    if (*cmd_info) info(m);
    if (*cmd_fk || *cmd_ik || *cmd_sing) {
      hybridyn::HybridStructure s = hybridyn::prs3_rrp_structure(m);
      Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(m.generated().reference_pose, m.nq());
      if (!seed.empty()) q0 = vec(need(seed, m.nq(), "--seed"));
      if (*cmd_fk) {
        std::vector<double> a = need(strokes, 3, "--strokes");
        std::vector<double> b = need(arm, 3, "--arm");
        a.insert(a.end(), b.begin(), b.end());
        if (all_modes) {
          auto modes = hybridyn::assembly_modes(m, s, vec(a));
          std::printf("%zu real assembly modes\n", modes.size());
          for (std::size_t i = 0; i < modes.size(); ++i) {
            std::printf("mode %zu\n", i + 1);
            print_pose(m, modes[i]);
          }
        } else {
          print_pose(m, hybridyn::forward_kinematics(m, s, vec(a), q0));
        }
      }
      if (*cmd_ik) {
        Eigen::Vector3d p = vec(need(position, 3, "--position"));
        Eigen::Matrix3d R;
        if (rotation.empty()) {
          hybridyn::ForwardKinematicsResult home;
          home.q = q0;
          hybridyn::complete_outputs(m, s, home);
          R = home.tool_rotation;
        } else {
          auto r = need(rotation, 9, "--rotation");
          for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = r[i];
        }
        print_pose(m, hybridyn::inverse_kinematics(m, s, R, p, q0));
      }
      if (*cmd_sing) {
        if (!(step > 0) || !std::isfinite(step)) throw std::invalid_argument("--step: expected a positive number of seconds");
        hybridyn::CaseStudy c = hybridyn::case_study_from_name(case_name);
        auto path = [&](double t) { return hybridyn::case_sample(m, s, c, t).q; };
        auto pts = hybridyn::locate_singularities(m, s, path, 0.0, hybridyn::kCaseDuration, step);
        std::printf("case %s: %zu singular points in 0..90 s\n", case_name.c_str(), pts.size());
        for (const auto& p : pts)
          std::printf("  t = %.10f s (%s = %.8f deg): %s\n    %s\n    %s\n", p.t, case_name.c_str(), p.t,
                      p.kind.c_str(), p.report.describe().c_str(), p.how.c_str());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hybridyn: error: " << e.what() << "\n";
    return 2;
  }
}
