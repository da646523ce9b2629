// hybridyn: the command-line program. Subcommands grow with the runtime.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/models.hpp"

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hybridyn: kinematics and dynamics of hybrid (parallel + serial) robots from generated code"};
  app.require_subcommand(1);
  std::string model_name = "3prs_rrp", params_file;
  auto* cmd_info = app.add_subcommand("info", "print the model's sizes, names and terms at its reference pose");
  cmd_info->add_option("--model", model_name, "shipped model: 3prs_rrp or fourbar")->capture_default_str();
  cmd_info->add_option("--parameters", params_file, "model file whose parameter values to use");
  CLI11_PARSE(app, argc, argv);
  try {
    hybridyn::Model m(shipped(model_name));
    if (!params_file.empty()) m = m.with_parameters_from_file(params_file);
    if (*cmd_info) info(m);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hybridyn: error: " << e.what() << "\n";
    return 2;
  }
}
