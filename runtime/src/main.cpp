// hybridyn: the command-line program. Subcommands grow with the runtime.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include <unistd.h>

#include "hybridyn/prs3/assembly_modes.hpp"
#include "hybridyn/prs3/case_report.hpp"
#include "hybridyn/forward_dynamics.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/prs3/newton_euler.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/prs3/inverse_kinematics.hpp"
#include "hybridyn/assembly.hpp"
#include "hybridyn/models.hpp"
#include "hybridyn/output_files.hpp"
#include "hybridyn/prs3/singularity.hpp"
#include "hybridyn/tool_kinematics.hpp"
#include "hybridyn/model_files.hpp"
#include "hybridyn/parameter_files.hpp"
#include "hybridyn/verification.hpp"
#include "hybridyn/worker_pool.hpp"
#include "cli_general.hpp"
#include "cli_workspace.hpp"
#include "cli_draw.hpp"

namespace {

// A whole number from lo to hi. CLI::Range alone calls "2.5" and "abc" out of
// range; this says what was expected.
CLI::Validator whole_number(long long lo, long long hi) {
  const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
          return "expected a whole number from " + range + ", got '" + s + "'";
        return "";
      },
      "INT from " + range);
}

// A finite number > 0 of seconds (a step); "nan", "-1", "0" say what was expected.
CLI::Validator positive_seconds() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
          return "expected a positive number of seconds, got '" + s + "'";
        return "";
      },
      "SECONDS > 0");
}

// A shipped model's name, or the path of a model file (generated, compiled and cached on first use).
const hybridyn::GeneratedModel& resolve_model(const std::string& name, const std::string& closures, bool verbose) {
  hybridyn::ModelFileOptions o;
  o.verbose = verbose;
  o.closures = closures;
  return *hybridyn::models::resolve(name, o).model;
}

bool is_prs3(const hybridyn::Model& m) {
  try {
    hybridyn::prs3_rrp_structure(m);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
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

// A state must describe a possible motion: Gamma = 0, J qd = 0 and
// J qdd + Jdot qd = 0, each relative to the size of what enters it. Returns
// "" or, with allow, the note to print; throws otherwise.
std::string state_problem(const hybridyn::Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd, bool allow) {
  const hybridyn::MotionInconsistency c = hybridyn::motion_inconsistency(m, q, qd, qdd);
  if (c.what == hybridyn::MotionInconsistency::What::Position) throw std::invalid_argument("--state: " + c.message);
  const std::string& problem = c.message;
  if (problem.empty()) return "";
  if (!allow)
    throw std::invalid_argument("--state: " + problem +
                                "; no motion of the mechanism has these rates and accelerations "
                                "(--allow-inconsistent computes the efforts anyway)");
  return "NOTE: the state is not a possible motion: " + problem + "; the efforts below solve the equations for it all the same";
}

std::vector<double> need(const std::vector<double>& v, std::size_t n, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(n) + " values, got " +
                                std::to_string(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string(what) + ": values must be finite, got " +
                                  (std::isnan(v[i]) ? "nan" : v[i] > 0 ? "inf" : "-inf") + " as value " +
                                  std::to_string(i + 1) + " of " + std::to_string(v.size()));
  return v;
}

// hybridyn cache [--clear]: the model-file cache's entries (model_files.hpp).
int cache_command(bool clear, const std::string& folder_option) {
  hybridyn::ModelFileOptions o;
  o.cache_dir = folder_option;
  const std::string folder = hybridyn::model_file_cache_folder(o);
  // A folder named on the command line must exist (a typo would read as an empty cache).
  if (!folder_option.empty() && !std::filesystem::is_directory(folder))
    throw std::invalid_argument("--folder " + folder + ": no such folder");
  if (clear) {
    const int n = hybridyn::clear_model_file_cache(o);
    std::printf("removed %d entr%s from %s\n", n, n == 1 ? "y" : "ies", folder.c_str());
    return 0;
  }
  const auto entries = hybridyn::model_file_cache_entries(o);
  std::uintmax_t bytes = 0;
  for (const auto& e : entries) bytes += e.bytes;
  std::printf("%s: %zu entr%s, %.2f MB (entries unused for 30 days are removed when a new one is built)\n",
              folder.c_str(), entries.size(), entries.size() == 1 ? "y" : "ies", static_cast<double>(bytes) / 1e6);
  for (const auto& e : entries) {
    char when[32] = "?";
    std::tm t{};
    if (gmtime_r(&e.last_used, &t)) std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", &t);
    std::printf("  %s  last used %s  %.0f kB  model %s  from %s\n",
                std::filesystem::path(e.library).filename().c_str(), when, static_cast<double>(e.bytes) / 1e3,
                e.model.empty() ? "?" : e.model.c_str(), e.source.empty() ? "?" : e.source.c_str());
  }
  return 0;
}

// --tool-output's value (singular, workspace): pose or position, on a model
// with a tool frame.
void check_tool_output(const hybridyn::Model& m, const std::string& value, const char* who) {
  if (value != "pose" && value != "position")
    throw std::invalid_argument("--tool-output: expected pose or position, got '" + value + "'");
  hybridyn::need_tool(m, who);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hybridyn: kinematics and dynamics of hybrid (parallel + serial) robots from generated code"};
  app.require_subcommand(1);
  std::string model_name = "3prs_rrp", params_file;
  auto* cmd_info = app.add_subcommand("info", "print the model's sizes, names and terms at its reference pose");
  cmd_info->add_option("--model", model_name, "a shipped model's name or the path of a model file")->capture_default_str();
  cmd_info->add_option("--parameters", params_file, "model file whose parameter values to use");

  std::vector<double> strokes, arm = {0, 0, 0}, seed, position, rotation;
  bool all_modes = false;
  auto* cmd_fk = app.add_subcommand("fk", "forward kinematics: actuated coordinates -> the assembled pose (3PRS-RRP: slider strokes and arm joints -> platform and tool pose)");
  std::vector<double> actuated_values;
  cmd_fk->add_option("--actuated", actuated_values, "any model: the actuated coordinates' values in effort order")->delimiter(',');
  cmd_fk->add_option("--strokes", strokes, "3PRS-RRP: d15,d25,d35 (m)")->delimiter(',')->expected(3);
  cmd_fk->add_option("--arm", arm, "theta13,theta14,s15 (rad, rad, m)")->delimiter(',')->expected(3)->capture_default_str();
  cmd_fk->add_option("--seed", seed, "a full pose (nq values, coordinate order) to start Newton from; default the reference pose")->delimiter(',');
  cmd_fk->add_flag("--all-modes", all_modes, "every real assembly mode, not just the Newton solution");
  auto* cmd_ik = app.add_subcommand("ik", "inverse kinematics: the tool's pose -> every coordinate (3PRS-RRP: arm joints, platform pose and strokes)");
  cmd_ik->add_option("--position", position, "the tool point in world, x,y,z (m; 3PRS-RRP: e)")->required()->delimiter(',')->expected(3);
  cmd_ik->add_option("--rotation", rotation, "R_WT row-major, 9 values; omitted: the position alone (3PRS-RRP without --json: the home tool orientation)")->delimiter(',')->expected(9);
  cmd_ik->add_option("--seed", seed, "a full pose (nq values, coordinate order) to start from; default the reference pose")->delimiter(',');
  std::string case_name = "alpha";
  double step = 0.1;
  auto* cmd_sing = app.add_subcommand("singular", "locate the singular points along a path of the actuated coordinates (--trajectory; 3PRS-RRP: a case study of MODEL.md)");
  cmd_sing->add_option("--case", case_name, "alpha or beta")->capture_default_str();
  cmd_sing->add_option("--step", step,
                       "sampling step (s) before bisection (default 0.1 on a 3PRS-RRP case, the trajectory's span / "
                       "200 with --trajectory, whose poses are followed in sub-steps of at most span / 2000 whatever "
                       "the step); a coarse step can miss a singularity the trajectory only touches")
      ->check(positive_seconds());
  std::string trajectory;
  cmd_sing->add_option("--trajectory", trajectory, "any model: a CSV with t and a column per actuated coordinate");
  std::string tool_output = "pose";
  auto* tool_output_opt = cmd_sing->add_option(
      "--tool-output", tool_output,
      "with --trajectory on a model with a tool frame, what of the tool is the output whose standstill while a motor "
      "moves is an inverse (type I) singularity: pose (its turn and its origin's motion) or position (the origin's "
      "motion alone: a planar linkage's end point on a link that turns)")->capture_default_str();
  double smoothing = 0;
  const char* smoothing_help =
      "with --trajectory: lambda >= 0 (s^3) of the smoothing spline through the samples; 0 interpolates";
  cmd_sing->add_option("--smoothing", smoothing, smoothing_help)->capture_default_str();
  double time = 0, t_from = 10, t_to = 20;
  std::vector<double> state;
  auto* cmd_id = app.add_subcommand("id", "inverse dynamics: efforts and multipliers (3PRS-RRP: Lagrange and Newton-Euler)");
  cmd_id->add_option("--case", case_name, "case study giving the state: alpha or beta")->capture_default_str();
  cmd_id->add_option("--time", time,
                     "time on the case study (s); with --state, the time t the model's force elements see")
      ->capture_default_str();
  cmd_id->add_option("--state", state, "instead: q,qd,qdd (3 nq values), a consistent state")->delimiter(',');
  std::string id_trajectory, id_out;
  cmd_id->add_option("--trajectory", id_trajectory,
                     "any model: a CSV with t and the actuated coordinates (optionally <name>_dot, <name>_ddot)");
  cmd_id->add_option("--out", id_out, "with --trajectory: the CSV to write (t, efforts, multipliers)");
  cmd_id->add_option("--smoothing", smoothing, smoothing_help)->capture_default_str();
  bool allow_inconsistent = false;
  cmd_id->add_flag("--allow-inconsistent", allow_inconsistent,
                   "with --state: compute the efforts even if qd or qdd violate the constraints, and say so");
  bool passive = false;
  std::string stab = "projection", csv;
  auto* cmd_sim = app.add_subcommand("simulate", "forward dynamics from --q0, --qd0 under constant --efforts (3PRS-RRP: from a case-study state, driven by its inverse-dynamics efforts or passive)");
  cmd_sim->add_option("--case", case_name, "alpha or beta")->capture_default_str();
  cmd_sim->add_option("--from", t_from, "start time (s): on the 3PRS-RRP's case study (default 10), else the time of --q0 (default 0)");
  cmd_sim->add_option("--to", t_to, "end time (s): on the 3PRS-RRP's case study (default 20), else (default --from + 1)");
  cmd_sim->add_flag("--passive", passive, "3PRS-RRP: zero efforts instead of the case's inverse dynamics");
  cmd_sim->add_option("--stabilization", stab, "projection, baumgarte or none")->capture_default_str();
  cmd_sim->add_option("--csv", csv, "write t, q, qd (and for a case study energy and drift) to this file");
  std::vector<double> q0_values, qd0_values, effort_values;
  double rtol = 1e-10, atol = 1e-10;
  cmd_sim->add_option("--q0", q0_values,
                      "any model: the initial coordinates (default the reference pose); assembled from its actuated "
                      "values, the others the seed")
      ->delimiter(',');
  cmd_sim->add_option("--qd0", qd0_values,
                      "any model: the initial rates (default zero); the loop-passive ones are solved from J qd = 0")
      ->delimiter(',');
  cmd_sim->add_option("--efforts", effort_values, "any model: constant efforts (default zero)")->delimiter(',');
  cmd_sim->add_option("--rtol", rtol, "relative error tolerance")->capture_default_str();
  cmd_sim->add_option("--atol", atol, "absolute error tolerance")->capture_default_str();
  long long max_steps = hybridyn::ForwardDynamicsOptions{}.max_steps;
  cmd_sim->add_option("--max-steps", max_steps, "the most integrator steps shorter than 1e-4 of the largest step (1e-6 s) the run may take (a state or efforts far beyond the model's scale; refused past it, naming the time reached)")
      ->check(whole_number(1, 1000000000000LL))->capture_default_str();
  std::string out_dir = "out";
  double case_step = 0.1;
  bool quiet = false;
  auto* cmd_cases = app.add_subcommand("cases", "the paper's two case studies: CSV data, summary.json, figures, report.md");
  cmd_cases->add_option("--out", out_dir, "output folder")->capture_default_str();
  cmd_cases->add_option("--step", case_step, "sample step (s; 1 deg/s)")->capture_default_str();
  cmd_cases->add_flag("--quiet", quiet, "no progress on the terminal");
  int verify_samples = 4;
  unsigned verify_seed = 1;
  auto* cmd_verify = app.add_subcommand(
      "verify", "check the model's compiled code against independent numeric computations (exit 1 if a check fails)");
  cmd_verify->add_option("--samples", verify_samples, "random states near the reference pose")
      ->capture_default_str()
      ->check(whole_number(1, 1000000));
  cmd_verify->add_option("--seed", verify_seed, "seed of the random states")
      ->capture_default_str()
      ->check(whole_number(0, 4294967295LL));
  hybridyn::cli::WorkspaceRequest ws_req;
  std::string ws_axes;
  bool ws_quiet = false;
  auto* cmd_ws = app.add_subcommand(
      "workspace", "maps over two coordinates (or a sweep along one): reachability, forward/inverse conditioning, static efforts; "
                   "3PRS-RRP: the platform orientations (alpha, beta) at a height, with the singular loci");
  cmd_ws->add_option("--qz", ws_req.qz, "3PRS-RRP: the platform height q_z (m)")->capture_default_str();
  cmd_ws->add_option("--range-deg", ws_req.range_deg, "each axis from -range to +range about the start pose (deg)")
      ->capture_default_str();
  cmd_ws->add_option("--step-deg", ws_req.step_deg, "grid step (deg); must divide 2 x range")->capture_default_str();
  cmd_ws->add_option("--range", ws_req.range, "a length axis from -range to +range about the start pose (its unit, m)");
  cmd_ws->add_option("--step", ws_req.step, "a length axis' grid step (m); must divide 2 x range");
  cmd_ws->add_option("--axes", ws_axes, "any model: two coordinates, name1,name2, or one, a sweep along it (3PRS-RRP default alpha,beta)");
  cmd_ws->add_option("--fix", ws_req.fixed,
                     "name=value: hold a coordinate at this value (SI); the other loop coordinates are solved; repeatable");
  cmd_ws->add_option("--threads", ws_req.threads, "worker threads (0: every core)")
      ->capture_default_str()
      ->check(whole_number(0, hybridyn::kMaxWorkerThreads));
  cmd_ws->add_option("--out", ws_req.out_dir, "output folder")->capture_default_str();
  cmd_ws->add_flag("--quiet", ws_quiet, "no progress bar");
  std::string ws_tool_output = "pose";
  auto* ws_tool_output_opt =
      cmd_ws->add_option("--tool-output", ws_tool_output,
                         "on a model with a tool frame, the output of the inverse (type I) test in workspace.csv's "
                         "output_sigma_ratio: pose or position (the tool frame's origin alone), as singular's")
          ->capture_default_str();
  hybridyn::cli::DrawRequest draw_req;
  std::vector<double> draw_q, draw_view;
  double draw_time = 0;
  auto* cmd_draw = app.add_subcommand("draw", "a 3D line drawing of the model at a pose (PNG, gnuplot)");
  cmd_draw->add_option("--q", draw_q, "an assembled pose, nq values (default the reference pose)")->delimiter(',');
  cmd_draw->add_option("--case", case_name, "3PRS-RRP: the pose of a case study, alpha or beta (with --time)");
  cmd_draw->add_option("--time", draw_time, "time on the case study (s)")->capture_default_str();
  cmd_draw->add_option("--view", draw_view, "azimuth,elevation (deg)")->delimiter(',')->expected(2);
  cmd_draw->add_flag("--labels", draw_req.labels, "the named points' names");
  cmd_draw->add_flag("--script", draw_req.keep_script,
                     "keep the gnuplot script beside the PNG (OUT.gp; gnuplot OUT.gp redraws it), to restyle the drawing");
  cmd_draw->add_option("--out", draw_req.out, "the PNG to write")->capture_default_str();
  bool cache_clear = false;
  std::string cache_folder;
  auto* cmd_cache = app.add_subcommand(
      "cache", "the compiled models of model files (--model FILE): list them, the most recently used first, or remove them");
  cmd_cache->add_flag("--clear", cache_clear, "remove every entry (the next use of a model file compiles it again)");
  cmd_cache->add_option("--folder", cache_folder,
                        "the cache folder (default $XDG_CACHE_HOME/hybridyn, else ~/.cache/hybridyn; Python's cache_dir)");
  std::vector<std::string> sets;
  std::string closures;
  bool json = false, verbose = false;
  for (auto* c : {cmd_fk, cmd_ik, cmd_sing, cmd_id, cmd_sim, cmd_cases, cmd_info, cmd_verify, cmd_ws, cmd_draw}) {
    if (c != cmd_info)
      c->add_option("--model", model_name, "a shipped model's name or the path of a model file")->capture_default_str();
    c->add_option("--set", sets, "change a parameter, name=value (SI), no regeneration; repeatable");
    c->add_option("--closures", closures, "with --model ROBOT.urdf: its closure file (closed_loop, type, name_mot)");
    c->add_flag("--verbose", verbose, "say how the model was loaded (cached, or generated and compiled now)");
    if (c == cmd_info || c == cmd_fk || c == cmd_ik || c == cmd_id || c == cmd_verify)
      c->add_flag("--json", json, "print one JSON object");
  }
  // A first word that is no subcommand is named (CLI11 would only say that
  // a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {  // every one, in order
      known = known || c->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + c->get_name();
    }
    if (!known) {
      std::cerr << "hybridyn: error: unknown subcommand '" << argv[1] << "' (expected one of " << names << ")\n";
      return 2;
    }
  }
  // An empty value or field of a comma-separated option (--actuated "" from
  // an unset shell variable, "1,,2", "1,", ",1", "1, ,2"): CLI11 reads a
  // blank value as 0 and drops an empty field while splitting, so a script's
  // "$A,$B" with A unset would pass one value for two, or B alone for A.
  // Checked on the raw arguments, before CLI11 splits them.
  for (int i = 1; i + 1 < argc || (i < argc && std::strchr(argv[i], '=')); ++i) {
    const std::string arg = argv[i];
    const std::size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    bool listed = false;
    for (CLI::App* sub : app.get_subcommands({}))
      for (const CLI::Option* o : sub->get_options())
        listed = listed || (o->check_lname(name.size() > 2 && name.rfind("--", 0) == 0 ? name.substr(2) : "") &&
                            o->get_delimiter() == ',');
    if (!listed) continue;
    // The option's values: after '=', or the arguments up to the next option
    // (--actuated 2.4 "" passes two values; "-1.5" is a value, "-h" an option).
    const auto is_option = [](const char* a) {
      return a[0] == '-' && (a[1] == '-' || (a[1] != '\0' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.'));
    };
    // --actuated=2.4 "" passes two values too: the arguments after it count.
    std::vector<std::string> values;
    if (eq != std::string::npos) values.push_back(arg.substr(eq + 1));
    for (int j = i + 1; j < argc && !is_option(argv[j]); ++j) values.emplace_back(argv[j]);
    for (const std::string& value : values) {
      bool blank = false;
      for (std::size_t begin = 0, end = 0; end != std::string::npos && !blank; begin = end + 1) {
        end = value.find(',', begin);
        const std::string field = value.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        blank = field.find_first_not_of(" \t") == std::string::npos;
      }
      if (blank) {
        const bool whole = value.find(',') == std::string::npos;
        std::cerr << "hybridyn: error: " << name << ": an empty value" << (whole ? "" : " in '" + value + "'")
                  << " (expected a value between each two commas; an unset shell variable?)\n";
        return 2;
      }
    }
  }
  // A command line CLI11 refuses gets the same one line as every other
  // error (CLI11_PARSE would print its own format, with its own exit codes).
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "hybridyn: error: " << e.what() << " (hybridyn --help, or hybridyn SUBCOMMAND --help)\n";
    return 2;
  }
  if (*cmd_cache) {
    try {
      return cache_command(cache_clear, cache_folder);
    } catch (const std::exception& e) {
      std::cerr << "hybridyn: error: cache: " << e.what() << "\n";
      return 2;
    }
  }
  const bool sim_from_set = cmd_sim->count("--from") > 0, sim_to_set = cmd_sim->count("--to") > 0;
  const bool sing_step_set = cmd_sing->count("--step") > 0;
  try {
    hybridyn::Model m(resolve_model(model_name, closures, verbose));
    if (!params_file.empty()) m = with_parameters_from_file(m, params_file);
    // All --set values at once: the rules and the model's checks judge the
    // final values, not each step on the way (m2=0 then mp=0 would otherwise
    // blame mp alone, and mp=0 m2=0 m2=0.7 be refused on the way).
    std::vector<std::pair<std::string, double>> changes;
    for (const auto& kv : sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--set: expected name=value, got '" + kv + "'");
      char* end = nullptr;
      const std::string v = kv.substr(eq + 1);
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') throw std::invalid_argument("--set " + kv + ": the value is not a number");
      changes.emplace_back(kv.substr(0, eq), x);
    }
    if (!changes.empty()) m = m.with_parameters(changes, "");
    const bool prs3 = is_prs3(m);
    // The case-study options belong to the 3PRS-RRP: on another model they
    // would be ignored, so they are refused by name.
    if (!prs3) {
      const std::string which = "model '" + m.name() + "'";
      const auto refuse = [&](CLI::App* c, const char* option, const std::string& instead) {
        if (*c && c->count(option) > 0)
          throw std::invalid_argument(std::string(c->get_name()) + ": " + option +
                                      " is for the 3PRS-RRP's case studies, not for " + which + "; " + instead);
      };
      refuse(cmd_id, "--case", "give --state q,qd,qdd or --trajectory");
      refuse(cmd_sim, "--case", "give --q0, --qd0 and --efforts");
      refuse(cmd_sim, "--passive", "without --efforts its efforts are zero");
      refuse(cmd_sing, "--case", "give --trajectory");
      if (*cmd_cases)
        throw std::invalid_argument("cases: the paper's case studies are of the 3PRS-RRP (models/3prs_rrp.yaml and its "
                                    "variants), not of " + which + "; for any model: id --trajectory, simulate, workspace");
    }
    Eigen::VectorXd seed_q = m.reference_pose();  // assembled for the parameter values in use
    if (!seed.empty()) seed_q = vec(need(seed, m.nq(), "--seed"));
    auto read_state = [&](Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
      auto v = need(state, 3 * m.nq(), "--state");
      q = vec(std::vector<double>(v.begin(), v.begin() + m.nq()));
      qd = vec(std::vector<double>(v.begin() + m.nq(), v.begin() + 2 * m.nq()));
      qdd = vec(std::vector<double>(v.begin() + 2 * m.nq(), v.end()));
    };
    std::string inconsistent_note;
    auto check_state = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
      inconsistent_note = state_problem(m, q, qd, qdd, allow_inconsistent);
    };
    // The subcommands for any model; what is left goes to the 3PRS-RRP ones below.
    bool done = false;
    if (*cmd_verify) {
      hybridyn::VerificationOptions vo;
      vo.samples = verify_samples;
      vo.seed = verify_seed;
      const hybridyn::VerificationReport r = hybridyn::verify(m, vo);
      std::fputs((json ? hybridyn::format_report_json(r) : hybridyn::format_report(r)).c_str(), stdout);
      return r.passed() ? 0 : 1;
    }
    if (*cmd_draw) {
      const bool by_case = cmd_draw->count("--case") > 0 || cmd_draw->count("--time") > 0;
      if (by_case && !draw_q.empty()) throw std::invalid_argument("draw: give --q or --case/--time, not both");
      if (!draw_view.empty()) {
        draw_req.azimuth = draw_view[0];
        draw_req.elevation = draw_view[1];
      }
      if (by_case) {
        if (!prs3) throw std::invalid_argument("draw: --case needs a 3PRS-RRP model; give --q for " + m.name());
        if (!std::isfinite(draw_time)) throw std::invalid_argument("--time: expected a finite number");
        const hybridyn::HybridStructure s = hybridyn::prs3_rrp_structure(m);
        const hybridyn::CaseStudy c = hybridyn::case_study_from_name(case_name);
        draw_req.q = hybridyn::case_sample(m, s, c, draw_time).q;
        char t[128];
        std::snprintf(t, sizeof t, "model %s, %s case study at t = %g s (%s = %g deg)", m.name().c_str(), case_name.c_str(),
                      draw_time, case_name.c_str(), draw_time * hybridyn::kCaseRate * 180 / M_PI);
        draw_req.title = t;
      } else {
        draw_req.q = draw_q.empty() ? m.reference_pose() : vec(need(draw_q, m.nq(), "--q"));
        draw_req.title = "model " + m.name() + (draw_q.empty() ? ", reference pose" : "");
      }
      hybridyn::cli::draw(m, draw_req);
      return 0;
    }
    if (*cmd_ws) {
      ws_req.qz_given = cmd_ws->count("--qz") > 0;
      if (!ws_axes.empty()) {
        ws_req.axes.clear();
        std::string rest = ws_axes;
        for (std::size_t at; (at = rest.find(',')) != std::string::npos; rest = rest.substr(at + 1))
          ws_req.axes.push_back(rest.substr(0, at));
        ws_req.axes.push_back(rest);
      }
      ws_req.progress = !ws_quiet && isatty(fileno(stderr));
      if (ws_tool_output_opt->count()) check_tool_output(m, ws_tool_output, "workspace --tool-output");
      ws_req.tool_position_only = ws_tool_output == "position";
      hybridyn::cli::workspace(m, prs3, ws_req);
      return 0;
    }
    if (*cmd_info) {
      hybridyn::cli::info(m, json);
      done = true;
    }
    if (*cmd_fk && (!actuated_values.empty() || !prs3)) {
      if (actuated_values.empty()) throw std::invalid_argument("fk: give --actuated with " + std::to_string(m.nu()) + " values");
      hybridyn::cli::forward_kinematics(m, vec(need(actuated_values, m.nu(), "--actuated")), seed_q, !seed.empty(), json);
      done = true;
    }
    if (*cmd_ik && (!prs3 || json)) {
      std::optional<Eigen::Matrix3d> R;
      if (!rotation.empty()) {
        auto r = need(rotation, 9, "--rotation");
        Eigen::Matrix3d Rm;
        for (int i = 0; i < 9; ++i) Rm(i / 3, i % 3) = r[i];
        R = Rm;
      }
      hybridyn::cli::inverse_kinematics(m, vec(need(position, 3, "--position")), R, seed_q, json);
      done = true;
    }
    if (*cmd_id && !id_trajectory.empty()) {
      hybridyn::cli::inverse_dynamics_along_trajectory(m, id_trajectory, id_out, smoothing);
      done = true;
    }
    if (*cmd_id && !done && !state.empty() && (!prs3 || json)) {
      Eigen::VectorXd q, qd, qdd;
      read_state(q, qd, qdd);
      check_state(q, qd, qdd);
      if (!std::isfinite(time)) throw std::invalid_argument("--time: expected a finite number");
      hybridyn::cli::inverse_dynamics(m, q, qd, qdd, time, json, inconsistent_note);
      done = true;
    }
    if (*cmd_id && !done && state.empty() && !prs3) throw std::invalid_argument("id: give --state q,qd,qdd (" + std::to_string(3 * m.nq()) + " values)");
    const bool general_sim = !q0_values.empty() || !qd0_values.empty() || !effort_values.empty() || !prs3;
    if (*cmd_sim && general_sim) {
      hybridyn::cli::SimulateRequest r;
      Eigen::VectorXd q0 = q0_values.empty() ? m.reference_pose() : vec(need(q0_values, m.nq(), "--q0"));
      r.qd0 = qd0_values.empty() ? Eigen::VectorXd::Zero(m.nq()) : vec(need(qd0_values, m.nq(), "--qd0"));
      r.efforts = effort_values.empty() ? Eigen::VectorXd::Zero(m.nu()) : vec(need(effort_values, m.nu(), "--efforts"));
      // A consistent start: the loops closed and their rates consistent.
      const hybridyn::CoordinateRoles roles = hybridyn::coordinate_roles(m);
      Eigen::VectorXd a(m.nu());
      for (int i = 0; i < m.nu(); ++i) a[i] = q0[roles.actuated[i]];
      r.q0 = hybridyn::assemble(m, a, q0).q;
      // The given whole turns kept: the run goes on from the angles written
      // and a closed start is not "changed".
      hybridyn::keep_whole_turns(m, q0, r.q0);
      const Eigen::VectorXd qd_given = r.qd0;
      r.qd0 = hybridyn::consistent_rates(m, r.q0, r.qd0);
      // The start is not the one given where the given one was no motion: say so.
      auto note_change = [&](const char* option, const Eigen::VectorXd& given, const Eigen::VectorXd& used,
                             const char* how) {
        // Per coordinate: a whole turn on one angle does not loosen the others'.
        Eigen::Index k = 0;
        const Eigen::ArrayXd scale = given.cwiseAbs().array().max(1.0);
        const double change = ((used - given).cwiseAbs().array() / scale).maxCoeff(&k);
        if (change > 1e-9)
          std::printf("NOTE: %s %s: the largest change %s from %.9g to %.9g\n", option, how,
                      m.generated().coordinate_names[k], given[k] + 0.0, used[k] + 0.0);  // + 0.0: no "-0"
      };
      if (!q0_values.empty())
        note_change("--q0", q0, r.q0, "was assembled from its actuated values (the loops did not close)");
      if (!qd0_values.empty())
        note_change("--qd0", qd_given, r.qd0, "was made consistent (the loop-passive rates solve J qd = 0)");
      r.from = sim_from_set ? t_from : 0.0;
      r.to = sim_to_set ? t_to : r.from + 1.0;
      r.options.relative_tolerance = rtol;
      r.options.absolute_tolerance = atol;
      r.options.max_steps = max_steps;
      if (stab == "projection") r.options.stabilization = hybridyn::Stabilization::Projection;
      else if (stab == "baumgarte") r.options.stabilization = hybridyn::Stabilization::Baumgarte;
      else if (stab == "none") r.options.stabilization = hybridyn::Stabilization::None;
      else throw std::invalid_argument("--stabilization: expected projection, baumgarte or none, got '" + stab + "'");
      r.csv = csv;
      hybridyn::cli::simulate(m, r);
      done = true;
    }
    if (*cmd_sing && tool_output_opt->count()) {
      if (trajectory.empty()) throw std::invalid_argument("--tool-output: only with --trajectory");
      check_tool_output(m, tool_output, "singular --tool-output");
    }
    if (*cmd_sing && !trajectory.empty()) {
      hybridyn::cli::singular_along_trajectory(m, trajectory, sing_step_set ? step : 0.0, smoothing,
                                               tool_output == "position");
      done = true;
    }
    if (*cmd_sing && trajectory.empty() && !prs3) throw std::invalid_argument("singular: give --trajectory FILE.csv");
    if (*cmd_cases) {
      hybridyn::CaseReportOptions o;
      o.out_dir = out_dir;
      o.step = case_step;
      const bool tty = !quiet && isatty(fileno(stderr));
      if (tty)
        o.progress = [](const std::string& name, double at, double end) {
          std::fprintf(stderr, "\r  %-5s %6.1f of %6.1f deg", name.c_str(), at, end);
          std::fflush(stderr);
        };
      auto figs = hybridyn::write_case_studies(m, o);
      // The robot moving: each sweep up to where it stops (0.5 deg before its
      // forward singular point), 50 frames 0.1 s apart, and stills of its
      // start and of its last pose, linked from the report.
      {
        const hybridyn::HybridStructure s = hybridyn::prs3_rrp_structure(m);
        std::string section = "\n## The robot moving\n\n";
        for (hybridyn::CaseStudy c : {hybridyn::CaseStudy::Alpha, hybridyn::CaseStudy::Beta}) {
          const std::string name = hybridyn::case_study_name(c);
          auto path = [&](double t) { return hybridyn::case_sample(m, s, c, t).q; };
          double end = hybridyn::kCaseDuration;
          int rod = -1;  // the rod the singular point's paper type names
          std::string rod_title;
          for (const auto& p : hybridyn::locate_singularities(m, s, path, 0.0, hybridyn::kCaseDuration, 0.1))
            if (p.kind.rfind("forward", 0) == 0) {
              end = p.t - o.stop_margin;
              const auto& types = p.report.paper_types;
              const std::string k = std::to_string(p.report.nearest_leg + 1);
              if (std::find(types.begin(), types.end(), 2) != types.end()) {
                rod = p.report.nearest_leg;
                rod_title = "rod " + k + ": in line with the platform radius at the singular point (paper type 2)";
              } else if (std::find(types.begin(), types.end(), 1) != types.end()) {
                rod = p.report.nearest_leg;
                rod_title = "rod " + k + ": perpendicular to its rail at the singular point (paper type 1)";
              }
              break;
            }
          std::vector<Eigen::VectorXd> poses;
          std::vector<std::string> titles;
          const int frames = 50;
          for (int i = 0; i < frames; ++i) {
            const double t = end * i / (frames - 1);
            poses.push_back(path(t));
            char b[128];
            std::snprintf(b, sizeof b, "%s case study: t = %5.1f s, %s = %5.1f deg", name.c_str(), t, name.c_str(),
                          t * hybridyn::kCaseRate * 180 / M_PI);
            titles.push_back(b);
          }
          hybridyn::cli::animate(m, poses, titles, out_dir + "/" + name + ".gif");
          for (int k : {0, frames - 1}) {
            hybridyn::cli::DrawRequest d;
            d.q = poses[k];
            d.title = titles[k];
            d.out = out_dir + "/" + name + (k ? "_last.png" : "_start.png");
            d.quiet = true;
            if (k && rod >= 0) {
              d.highlight_from = s.legs[rod].base_point;
              d.highlight_to = s.legs[rod].end_point;
              d.highlight_title = rod_title;
            }
            hybridyn::cli::draw(m, d);
          }
          char b[512];
          std::snprintf(b, sizeof b,
                        "The %s sweep from 0 to %.1f deg, where it stops (%.1f deg before its forward singular "
                        "point): [%s.gif](%s.gif) (%d frames, %.0f s).\n\n| start | last pose |\n|---|---|\n"
                        "| ![%s start](%s_start.png) | ![%s last pose](%s_last.png) |\n\n",
                        name.c_str(), end * hybridyn::kCaseRate * 180 / M_PI, o.stop_margin, name.c_str(), name.c_str(),
                        frames, frames * 0.1, name.c_str(), name.c_str(), name.c_str(), name.c_str());
          section += b;
          if (rod >= 0) section += "In the last pose the red link is " + rod_title + ".\n\n";
        }
        std::FILE* f = std::fopen((out_dir + "/report.md").c_str(), "a");
        if (!f || std::fputs(section.c_str(), f) < 0 || std::fclose(f) != 0)
          throw std::runtime_error("cannot write " + out_dir + "/report.md");
      }
      if (tty) std::fprintf(stderr, "\r%40s\r", "");
      if (!quiet) {
        std::printf("wrote %s/alpha.csv, beta.csv, summary.json, report.md and %zu figures\n", out_dir.c_str(), figs.size());
        std::printf("wrote %s/alpha.gif, beta.gif and the stills alpha_start.png, alpha_last.png, beta_start.png, "
                    "beta_last.png (linked from report.md)\n", out_dir.c_str());
        std::FILE* f = std::fopen((out_dir + "/summary.json").c_str(), "r");
        if (f) {
          char line[512];
          while (std::fgets(line, sizeof line, f))
            if (std::strstr(line, "singular_at_deg") || std::strstr(line, "max_newton_lagrange_difference\"") ||
                std::strstr(line, "stopped_because"))
              std::fputs(line, stdout);
          std::fclose(f);
        }
      }
    }
    if (!done && (*cmd_fk || *cmd_ik || *cmd_sing || *cmd_id || *cmd_sim)) {
      hybridyn::HybridStructure s = hybridyn::prs3_rrp_structure(m);
      const Eigen::VectorXd q0 = seed_q;
      if (*cmd_fk) {
        if (strokes.empty()) throw std::invalid_argument("fk: give --strokes d15,d25,d35 or --actuated with all " +
                                                         std::to_string(m.nu()) + " actuated values");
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
        hybridyn::CaseStudy c = hybridyn::case_study_from_name(case_name);
        auto path = [&](double t) { return hybridyn::case_sample(m, s, c, t).q; };
        auto pts = hybridyn::locate_singularities(m, s, path, 0.0, hybridyn::kCaseDuration, step);
        std::printf("case %s: %zu singular points in 0..90 s\n", case_name.c_str(), pts.size());
        for (const auto& p : pts)
          std::printf("  t = %.10f s (%s = %.8f deg): %s\n    %s\n    %s\n", p.t, case_name.c_str(), p.t,
                      p.kind.c_str(), p.report.describe().c_str(), p.how.c_str());
      }
      if (*cmd_id) {
        Eigen::VectorXd q, qd, qdd;
        if (!state.empty()) {
          read_state(q, qd, qdd);
          check_state(q, qd, qdd);
        } else {
          if (!std::isfinite(time)) throw std::invalid_argument("--time: expected a finite number");
          auto x = hybridyn::case_sample(m, s, hybridyn::case_study_from_name(case_name), time);
          q = x.q;
          qd = x.qd;
          qdd = x.qdd;
        }
        auto L = hybridyn::inverse_dynamics(m, q, qd, qdd);
        auto N = hybridyn::inverse_dynamics_newton_euler(m, q, qd, qdd);
        if (!inconsistent_note.empty()) std::printf("%s\n", inconsistent_note.c_str());
        if (m.has_friction()) std::printf("viscous friction of the model included in both methods\n");
        std::printf("efforts (Lagrange)     :");
        for (int i = 0; i < m.nu(); ++i) std::printf(" %s=%.9g", m.generated().effort_names[i], L.efforts[i]);
        std::printf("\nefforts (Newton-Euler) :");
        for (int i = 0; i < m.nu(); ++i) std::printf(" %s=%.9g", m.generated().effort_names[i], N.efforts[i]);
        std::printf("\nmultipliers            :");
        for (int i = 0; i < m.nc(); ++i) std::printf(" %s=%.9g", m.generated().constraint_names[i], L.multipliers[i]);
        std::printf("\ncondition number of J_p (kappa_1): %.4g; largest difference Lagrange - Newton-Euler: %.3g\n",
                    L.condition, (L.efforts - N.efforts).cwiseAbs().maxCoeff());
        for (int k = 0; k < 3; ++k)
          std::printf("S joint %d force on the platform: (%.6g, %.6g, %.6g) N; R joint %d force on the rod: (%.6g, %.6g, %.6g) N\n",
                      k + 1, N.s_joint_force[k].x(), N.s_joint_force[k].y(), N.s_joint_force[k].z(), k + 1,
                      N.r_joint_force[k].x(), N.r_joint_force[k].y(), N.r_joint_force[k].z());
      }
      if (*cmd_sim) {
        hybridyn::CaseStudy c = hybridyn::case_study_from_name(case_name);
        if (!(t_to >= t_from) || !std::isfinite(t_from) || !std::isfinite(t_to))
          throw std::invalid_argument("--from/--to: expected finite times with from <= to");
        hybridyn::ForwardDynamicsOptions o;
        o.relative_tolerance = rtol;
        o.absolute_tolerance = atol;
        o.max_steps = max_steps;
        if (stab == "projection") o.stabilization = hybridyn::Stabilization::Projection;
        else if (stab == "baumgarte") o.stabilization = hybridyn::Stabilization::Baumgarte;
        else if (stab == "none") o.stabilization = hybridyn::Stabilization::None;
        else throw std::invalid_argument("--stabilization: expected projection, baumgarte or none, got '" + stab + "'");
        auto x0 = hybridyn::case_sample(m, s, c, t_from);
        o.start_time = t_from;  // times (samples, errors) on the case study's clock
        hybridyn::InverseDynamicsWorkspace ws(m);
        hybridyn::InverseDynamicsResult idr;
        auto efforts = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& u) {
          if (passive) return u.setZero(), void();
          auto x = hybridyn::case_sample(m, s, c, t);
          hybridyn::inverse_dynamics(m, x.q, x.qd, x.qdd, ws, idr);
          u = idr.efforts;
        };
        if (!csv.empty()) hybridyn::prepare_output_file(csv);  // before the run, not after it
        auto r = hybridyn::simulate(m, x0.q, x0.qd, t_to - t_from, efforts, o);
        double track = 0, drift = 0, E0 = r.samples.front().kinetic + r.samples.front().potential, balance = 0;
        for (const auto& p : r.samples) {
          if (!passive) track = std::max(track, (p.q - hybridyn::case_sample(m, s, c, p.t).q).cwiseAbs().maxCoeff());
          drift = std::max(drift, p.position_drift);
          balance = std::max(balance, std::fabs(p.kinetic + p.potential - E0 - p.input_work + p.dissipated_work));
        }
        std::printf("simulated %s case from %g s to %g s (%s, %s): %lld steps accepted, %lld rejected\n", case_name.c_str(),
                    t_from, t_to, passive ? "passive" : "driven by inverse dynamics", stab.c_str(), r.accepted_steps,
                    r.rejected_steps);
        std::printf("  max constraint drift %.3g m; energy balance |K + U - E0 - W_in + W_friction| <= %.3g J (E0 = %.6g J)\n",
                    drift, balance, E0);
        if (!passive) std::printf("  largest difference from the case-study trajectory: %.3g (m or rad)\n", track);
        if (!csv.empty()) {
          std::FILE* f = std::fopen(csv.c_str(), "w");
          if (!f) throw std::runtime_error("cannot write " + csv);
          std::fprintf(f, "t");
          for (int i = 0; i < m.nq(); ++i) std::fprintf(f, ",%s", m.generated().coordinate_names[i]);
          for (int i = 0; i < m.nq(); ++i) std::fprintf(f, ",%s_dot", m.generated().coordinate_names[i]);
          std::fprintf(f, ",K,U,W_in,W_friction,drift\n");
          for (const auto& p : r.samples) {
            std::fprintf(f, "%.17g", p.t);
            for (int i = 0; i < m.nq(); ++i) std::fprintf(f, ",%.17g", p.q[i]);
            for (int i = 0; i < m.nq(); ++i) std::fprintf(f, ",%.17g", p.qd[i]);
            std::fprintf(f, ",%.17g,%.17g,%.17g,%.17g,%.3g\n", p.kinetic, p.potential, p.input_work, p.dissipated_work, p.position_drift);
          }
          std::fclose(f);
        }
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hybridyn: error: " << e.what() << "\n";
    hybridyn::remove_empty_prepared_folders();  // the output folders this run made and wrote nothing into
    return 2;
  }
}
