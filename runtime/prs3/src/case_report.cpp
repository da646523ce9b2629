#include "hybridyn/output_files.hpp"
#include "hybridyn/prs3/case_report.hpp"
#include "hybridyn/process.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/generated_terms.hpp"
#include "hybridyn/inverse_dynamics.hpp"
#include "hybridyn/prs3/newton_euler.hpp"
#include "hybridyn/prs3/singularity.hpp"

namespace hybridyn {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Runs gnuplot on script in dir without a shell (the folder's name is never
// parsed as a command), its output in dir/gnuplot.log. Returns "" on success,
// otherwise what went wrong.
std::string run_gnuplot(const fs::path& dir, const std::string& script) {
  const ProcessResult r = run_process({"gnuplot", script}, (dir / "gnuplot.log").string(), dir.string(), false);
  if (r.spawn_error != 0)
    return std::string("gnuplot could not be started (") + std::strerror(r.spawn_error) + "; install gnuplot-nox)";
  if (r.exit_status == 0) return "";
  if (r.exit_status == 127) return "gnuplot is missing (install gnuplot-nox)";
  return r.exit_status > 0 ? "gnuplot failed with exit status " + std::to_string(r.exit_status) + " (see gnuplot.log)"
                           : std::string("gnuplot was killed by a signal (see gnuplot.log)");
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

struct Row {
  double t = 0;
  Eigen::VectorXd q, values;  // values: every column after t
};

struct CaseRun {
  std::string name;
  std::vector<Row> rows;
  bool singular_found = false;
  SingularPoint singular;
  std::string stopped;
  double max_nl_abs = 0, max_nl_rel = 0;
};

}  // namespace

std::vector<Column> case_columns(const Model& m) {
  const GeneratedModel& g = m.generated();
  std::vector<Column> c = {{"t", "s"},       {"alpha", "rad"},  {"beta", "rad"},    {"gamma", "rad"}, {"qx", "m"},
                           {"qy", "m"},      {"qz", "m"},       {"d1", "m"},        {"d2", "m"},      {"d3", "m"},
                           {"theta13", "rad"}, {"theta14", "rad"}, {"s15", "m"},    {"F1", "N"},      {"F2", "N"},
                           {"F3", "N"},      {"T4", "N*m"},     {"T5", "N*m"},      {"F6", "N"}};
  for (int i = 0; i < g.nc; ++i) c.push_back({"lambda" + std::to_string(i + 1), "N"});
  for (const char* e : {"F1", "F2", "F3", "T4", "T5", "F6"})
    c.push_back({std::string(e) + "_newton", std::string(e)[0] == 'T' ? "N*m" : "N"});
  for (int i = 0; i < g.nderived; ++i) c.push_back({g.derived_names[i], "rad"});
  for (const char* e : {"ex", "ey", "ez"}) c.push_back({e, "m"});
  c.push_back({"condition_id", "1"});
  c.push_back({"sigma_min_forward", "1"});
  return c;
}

namespace {

CaseRun run_case(const Model& m, const HybridStructure& s, CaseStudy c, const CaseReportOptions& o) {
  CaseRun r;
  r.name = case_study_name(c);
  auto path = [&](double t) { return case_sample(m, s, c, t).q; };
  auto pts = locate_singularities(m, s, path, 0.0, kCaseDuration, 0.5);
  // The first point met stops the sweep, whatever its kind.
  if (!pts.empty()) {
    r.singular = pts.front();
    r.singular_found = true;
  }
  const double t_end = r.singular_found ? r.singular.t - o.stop_margin : kCaseDuration;
  r.stopped = r.singular_found ? "the sweep stops " + fixed(o.stop_margin, 2) + " deg before the located singular point"
                               : "no singular point before 90 deg: the sweep ran to its end";
  CaseSampleWorkspace ws(m, s);
  const InverseDynamicsResult& idr = ws.efforts;  // the condition estimate with the efforts
  const int n = static_cast<int>(std::floor(t_end / o.step + 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double t = k * o.step;
    if (o.progress) o.progress(r.name, t * kCaseRate * kDeg, t_end * kCaseRate * kDeg);
    CaseSample x;
    NewtonEulerResult ne;
    try {
      case_sample_with_efforts(m, s, c, t, ws, x);
      ne = inverse_dynamics_newton_euler(m, x.q, x.qd, x.qdd);
    } catch (const std::exception& e) {
      r.stopped = std::string("stopped at t = ") + num(t) + " s: " + e.what();
      break;
    }
    Row row;
    row.t = t;
    row.q = x.q;
    std::vector<double> v;
    for (int i : {s.alpha, s.beta, s.gamma, s.qx, s.qy, s.qz}) v.push_back(x.q[i]);
    for (const Leg& leg : s.legs) v.push_back(x.q[leg.stroke]);
    for (int i : s.serial) v.push_back(x.q[i]);
    for (int i = 0; i < idr.efforts.size(); ++i) v.push_back(idr.efforts[i]);
    for (int i = 0; i < idr.multipliers.size(); ++i) v.push_back(idr.multipliers[i]);
    for (int i = 0; i < 6; ++i) v.push_back(ne.efforts[i]);
    Eigen::VectorXd th = derived(m, x.q);
    for (int i = 0; i < th.size(); ++i) v.push_back(th[i]);
    RowMatrix F = frames(m, x.q);
    for (int i = 0; i < 3; ++i) v.push_back(F(s.tool_frame, 9 + i));
    v.push_back(idr.condition);
    SingularityReport sr = analyze_singularity(m, s, x.q);
    v.push_back(sr.forward.sigma_min / sr.forward.sigma_max);
    for (double d : v)
      if (!std::isfinite(d)) {
        r.stopped = "stopped at t = " + num(t) + " s: a non-finite value";
        return r;
      }
    row.values = Eigen::Map<Eigen::VectorXd>(v.data(), v.size());
    const double diff = (idr.efforts - ne.efforts).cwiseAbs().maxCoeff();
    r.max_nl_abs = std::max(r.max_nl_abs, diff);
    r.max_nl_rel = std::max(r.max_nl_rel, diff / std::max(1.0, idr.efforts.cwiseAbs().maxCoeff()));
    r.rows.push_back(row);
  }
  return r;
}

std::string csv(const std::vector<Column>& cols, const CaseRun& r) {
  std::ostringstream os;
  for (std::size_t i = 0; i < cols.size(); ++i) os << (i ? "," : "") << cols[i].name;
  os << "\n";
  for (const Row& row : r.rows) {
    os << num(row.t);
    for (int i = 0; i < row.values.size(); ++i) os << "," << num(row.values[i]);
    os << "\n";
  }
  return os.str();
}

int col(const std::vector<Column>& cols, const std::string& name) {
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].name == name) return static_cast<int>(i) + 1;  // gnuplot counts from 1
  throw std::logic_error("case report: no column " + name);
}

struct Figure {
  std::string file, title, csv, xlabel, ylabel, y2label;
  std::string x;  // gnuplot expression for x
  std::vector<std::pair<std::string, std::string>> lines, lines2;  // (expression, title) on y and y2
  std::vector<std::string> styles;  // per line on y: "" solid, "dash", "points"
  double mark = NAN;                // x of the singular point
};

// every_n: the check points (Newton-Euler beside Lagrange) are drawn at every
// n-th sample only, so that the lines they confirm stay visible.
std::string gnuplot_script(const std::vector<Figure>& figs, int every_n) {
  std::ostringstream os;
  os << "set datafile separator ','\nset terminal pngcairo size 900,600 font 'DejaVu Sans,11'\nset grid\n"
     << "set key outside right top\n";
  for (const Figure& f : figs) {
    // The legend beside the plot, never over the curves.
    os << "reset session\nset datafile separator ','\nset terminal pngcairo size 1100,600 font 'DejaVu Sans,11'\n"
       << "set grid\nset key outside right top\nset offsets graph 0, graph 0.06, graph 0.02, graph 0.02\n";
    os << "set output '" << f.file << ".tmp'\n";
    os << "set title \"" << f.title << "\"\nset xlabel \"" << f.xlabel << "\"\nset ylabel \"" << f.ylabel << "\"\n";
    if (!f.lines2.empty()) os << "set y2label \"" << f.y2label << "\"\nset y2tics\nset ytics nomirror\n";
    if (std::isfinite(f.mark))
      os << "set arrow from " << num(f.mark) << ", graph 0 to " << num(f.mark)
         << ", graph 1 nohead dt 2 lw 2 lc rgb 'red'\nset label \"singular " << fixed(f.mark, 2)
         << "\" at " << num(f.mark) << ", graph 0.95 right offset -0.5,0 tc rgb 'red'\n";
    os << "plot ";
    bool first = true;
    for (std::size_t i = 0; i < f.lines.size(); ++i) {
      const std::string st = i < f.styles.size() ? f.styles[i] : "";
      const std::string title = f.lines[i].second.empty() ? " notitle" : " title \"" + f.lines[i].second + "\"";
      os << (first ? "" : ", ") << "'" << f.csv << "' every " << (st == "points" ? std::to_string(every_n) : "")
         << "::1 using (" << f.x << "):(" << f.lines[i].first << ") with "
         << (st == "points" ? "points pt 6 ps 0.9 lw 1" : st == "dash" ? "lines dt 2 lw 2" : "lines lw 2") << title;
      first = false;
    }
    // Dark colours for the right axis' dashed curves, legible in print.
    const char* dark[] = {"#8c2d04", "#08306b", "#3f007d"};
    for (std::size_t i = 0; i < f.lines2.size(); ++i) {
      const auto& l = f.lines2[i];
      os << ", '" << f.csv << "' every ::1 using (" << f.x << "):(" << l.first << ") axes x1y2 with lines dt (10,5) lw 2.5 lc rgb '"
         << dark[i % 3] << "' title \""
         << l.second << "\"";
    }
    os << "\nunset output\n";
  }
  return os.str();
}

// Curves that coincide over the whole sweep (F2 = F3 and d25 = d35 on the
// alpha sweep, by symmetry) are labelled once, the second drawn dashed on
// top. names: the columns of g.lines[0..], suffix: of their CSV columns;
// with_points: g.lines[names.size() + k] are their check points.
void label_coinciding(Figure& g, const CaseRun& run, const std::vector<Column>& c, const std::vector<std::string>& names,
                      const std::string& suffix, const std::string& method, bool with_points) {
  const std::size_t n = names.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (run.rows.empty() || g.lines[j].second.empty() || g.lines[i].second.empty()) continue;
      const int ci = col(c, names[i] + suffix) - 2, cj = col(c, names[j] + suffix) - 2;  // values: the columns after t
      double diff = 0, big = 1e-300;
      for (const Row& row : run.rows) {
        diff = std::max(diff, std::fabs(row.values[ci] - row.values[cj]));
        big = std::max(big, std::fabs(row.values[ci]));
      }
      if (diff > 1e-9 * big) continue;
      const std::string label = g.lines[i].second.substr(0, g.lines[i].second.size() - method.size());
      const std::string other = g.lines[j].second.substr(0, g.lines[j].second.size() - method.size());
      g.lines[i].second = label + " = " + other + method;
      g.lines[j].second = "";
      g.styles[j] = "dash";
      if (with_points) {
        g.lines[n + i].second = label + " = " + other + " Newton-Euler";
        g.lines[n + j].second = "";
      }
    }
}

std::vector<Figure> figures(const std::vector<Column>& c, const CaseRun& a, const CaseRun& b) {
  auto label_coinciding = [&](Figure& g, const CaseRun& run, const std::vector<std::string>& names,
                              const std::string& suffix, const std::string& method, bool with_points) {
    ::hybridyn::label_coinciding(g, run, c, names, suffix, method, with_points);
  };
  auto C = [&](const std::string& n) { return "column(" + std::to_string(col(c, n)) + ")"; };
  auto deg = [&](const std::string& n) { return C(n) + "*180/pi"; };
  auto mm = [&](const std::string& n) { return C(n) + "*1000"; };
  const double ma = a.singular_found ? a.singular.t : NAN, mb = b.singular_found ? b.singular.t : NAN;
  std::vector<Figure> f;
  auto forces = [&](const std::string& file, const std::string& title, const std::string& csv, const std::string& ang,
                    bool newton, double mark) {
    Figure g{file, title, csv, ang + " (deg)", "slider force (N)", "", deg(ang), {}, {}, {}, mark};
    for (const char* F : {"F1", "F2", "F3"}) {
      const std::string fn = newton ? std::string(F) + "_newton" : F;
      g.lines.push_back({C(fn), std::string(F) + (newton ? " Newton-Euler" : " Lagrange")});
      g.styles.push_back("");
    }
    if (!newton)
      for (const char* F : {"F1", "F2", "F3"}) {
        g.lines.push_back({C(std::string(F) + "_newton"), std::string(F) + " Newton-Euler"});
        g.styles.push_back("points");
      }
    label_coinciding(g, csv == "alpha.csv" ? a : b, {"F1", "F2", "F3"}, newton ? "_newton" : "",
                     newton ? " Newton-Euler" : " Lagrange", !newton);
    return g;
  };
  f.push_back(forces("fig06_alpha_slider_forces_newton.png", "Fig. 6: slider forces vs alpha, Newton-Euler", "alpha.csv", "alpha", true, ma));
  f.push_back(forces("fig07_alpha_slider_forces_lagrange.png", "Fig. 7: slider forces vs alpha, Lagrange (Newton-Euler as points)", "alpha.csv", "alpha", false, ma));
  f.push_back(Figure{"fig08_alpha_leg_angles_and_q.png", "Fig. 8: leg angles and q vs alpha", "alpha.csv", "alpha (deg)",
                     "angle (deg)", "q (mm)", deg("alpha"),
                     {{deg("theta16"), "theta16"}, {deg("theta17"), "theta17"}, {deg("theta26"), "theta26 = theta36"}, {deg("theta27"), "theta27 = theta37"}},
                     {{mm("qx"), "q_x"}, {mm("qz"), "q_z"}}, {}, ma});
  {
    Figure g{"fig09_alpha_strokes_and_q.png", "Fig. 9: slider strokes and q vs alpha", "alpha.csv", "alpha (deg)",
                     "stroke (mm)", "q (mm)", deg("alpha"), {{mm("d1"), "d15"}, {mm("d2"), "d25"}, {mm("d3"), "d35"}},
                     {{mm("qx"), "q_x"}, {mm("qz"), "q_z"}}, {"", "", ""}, ma};
    label_coinciding(g, a, {"d1", "d2", "d3"}, "", "", false);
    f.push_back(g);
  }
  f.push_back(Figure{"fig10_alpha_serial_torques.png", "Fig. 10: serial-arm torques vs theta14 (alpha case)", "alpha.csv",
                     "theta14 (deg)", "torque (N m)", "", deg("theta14"),
                     {{C("T4"), "T4 Lagrange"}, {C("T5"), "T5 Lagrange"}, {C("T4_newton"), "T4 Newton-Euler"}, {C("T5_newton"), "T5 Newton-Euler"}},
                     {}, {"", "", "points", "points"}, ma});
  f.push_back(Figure{"fig11_alpha_F6.png", "Fig. 11: F6 vs s15 (alpha case), Newton-Euler and Lagrange", "alpha.csv",
                     "s15 (mm)", "F6 (N)", "", mm("s15"), {{C("F6"), "F6 Lagrange"}, {C("F6_newton"), "F6 Newton-Euler"}},
                     {}, {"", "points"}, a.singular_found ? a.singular.q[11] * 1000 : NAN});
  f.push_back(forces("fig12_beta_slider_forces_newton.png", "Fig. 12: slider forces vs beta, Newton-Euler", "beta.csv", "beta", true, mb));
  f.push_back(forces("fig13_beta_slider_forces_lagrange.png", "Fig. 13: slider forces vs beta, Lagrange (Newton-Euler as points)", "beta.csv", "beta", false, mb));
  {
    Figure g{"fig14_beta_strokes_and_q.png", "Fig. 14: slider strokes and q vs beta", "beta.csv", "beta (deg)",
                     "stroke (mm)", "q (mm)", deg("beta"), {{mm("d1"), "d15"}, {mm("d2"), "d25"}, {mm("d3"), "d35"}},
                     {{mm("qx"), "q_x"}, {mm("qz"), "q_z"}}, {"", "", ""}, mb};
    label_coinciding(g, b, {"d1", "d2", "d3"}, "", "", false);
    f.push_back(g);
  }
  f.push_back(Figure{"fig15_beta_theta_k6.png", "Fig. 15: theta_k6 vs beta", "beta.csv", "beta (deg)", "theta_k6 (deg)", "",
                     deg("beta"), {{deg("theta16"), "theta16"}, {deg("theta26"), "theta26"}, {deg("theta36"), "theta36"}}, {}, {}, mb});
  f.push_back(Figure{"fig16_beta_serial_torques.png", "Fig. 16: serial-arm torques vs theta14 (beta case)", "beta.csv",
                     "theta14 (deg)", "torque (N m)", "", deg("theta14"),
                     {{C("T4"), "T4 Lagrange"}, {C("T5"), "T5 Lagrange"}, {C("T4_newton"), "T4 Newton-Euler"}, {C("T5_newton"), "T5 Newton-Euler"}},
                     {}, {"", "", "points", "points"}, mb});
  f.push_back(Figure{"fig17_beta_F6.png", "Fig. 17: F6 vs s15 (beta case), Newton-Euler and Lagrange", "beta.csv",
                     "s15 (mm)", "F6 (N)", "", mm("s15"), {{C("F6"), "F6 Lagrange"}, {C("F6_newton"), "F6 Newton-Euler"}},
                     {}, {"", "points"}, b.singular_found ? b.singular.q[11] * 1000 : NAN});
  return f;
}

std::string type_text(const SingularPoint& p) {
  std::string s = p.kind;
  for (int t : p.report.paper_types) {
    if (t == 1) s += "; paper type 1 (theta_k6 = 90 deg, a rod perpendicular to its rail)";
    if (t == 2) s += "; paper type 2 (theta_k7 = 0, rod " + std::to_string(p.report.nearest_leg + 1) + " in line with the platform radius)";
    if (t == 3) s += "; paper type 3 (both)";
    if (t == 4) s += "; paper type 4 (platform turned over)";
  }
  if (p.report.paper_types.empty()) s += "; none of the paper's leg-angle types (nearest: leg " + std::to_string(p.report.nearest_leg + 1) + ", |theta_k7| = " + fixed(p.report.theta7_margin_deg, 2) + " deg)";
  return s;
}

// The discussion, every statement of a result derived from the computed
// values (and a different statement, or none, when they differ).
std::string discussion(const Model& m, const CaseRun& a, const CaseRun& b) {
  std::ostringstream md;
  auto deg = [](const CaseRun& r) { return r.singular.t * kCaseRate * kDeg; };
  // Agreement of the two methods, as measured.
  for (const CaseRun* r : {&a, &b}) {
    md << "**" << r->name << "**: ";
    if (r->rows.empty()) {
      md << "no sample could be computed (" << r->stopped << ").\n\n";
      continue;
    }
    md << "Newton-Euler and Lagrange " << (r->max_nl_rel < 1e-10 ? "agree to rounding error" : "differ")
       << ": the largest difference of the efforts over the " << r->rows.size() << " samples is "
       << r->max_nl_abs << " N (" << r->max_nl_rel << " relative to the largest effort)"
       << (m.has_friction() ? ", friction included in both" : "") << ". ";
    if (!r->singular_found) {
      md << "No singular point was found before 90 deg.\n\n";
      continue;
    }
    md << "The sweep meets a singular point at " << fixed(deg(*r), 4) << " deg (" << r->singular.kind << ")";
    bool aligned = false;
    for (int t : r->singular.report.paper_types)
      if (t == 2) aligned = true;
    if (aligned)
      md << ", where rod " << r->singular.report.nearest_leg + 1
         << " lines up with the platform radius through its S joint (theta_k7 = 0, the paper's type 2)";
    else if (r->singular.report.paper_types.empty())
      md << "; it is none of the paper's leg-angle types (nearest: leg " << r->singular.report.nearest_leg + 1
         << ", |theta_k7| = " << fixed(r->singular.report.theta7_margin_deg, 2)
         << " deg, ||theta_k6| - 90| = " << fixed(r->singular.report.theta6_margin_deg, 2)
         << " deg), but the platform block of the constraint Jacobian loses rank there all the same";
    md << ". ";
    if (r == &a) {
      const double dn = deg(*r) - 52.0, dl = deg(*r) - 63.1;
      md << "That is " << fixed(std::fabs(dn), 1) << " deg from the paper's Newton result (about 52 deg) and "
         << fixed(std::fabs(dl), 1) << " deg from its Lagrange result (63.1 deg)";
      if (std::fabs(dn) < 1.0 && std::fabs(dl) > 1.0)
        md << ": it matches the Newton result"
           << (aligned ? " and its explanation (rod and platform aligned)" : "")
           << ", so the 63.1 deg of the paper's Lagrange method is the outlier, as the paper itself suspects.";
      else if (std::fabs(dl) < 1.0 && std::fabs(dn) > 1.0)
        md << ": it matches the Lagrange result, not the Newton one.";
      else if (std::fabs(dn) >= 1.0 && std::fabs(dl) >= 1.0)
        md << ": it matches neither of the paper's values (the geometry or parameters differ from the paper's).";
      else
        md << ".";
    } else {
      const double d = deg(*r) - 57.0;
      md << "That is " << fixed(std::fabs(d), 1) << " deg " << (d >= 0 ? "past" : "before")
         << " the paper's beta_max of about 57 deg";
      if (std::fabs(d) < 1.0)
        md << ", in agreement with it.";
      else
        md << ". The paper reads the divergence off sampled force curves, which begin to climb well before the "
              "singular point, and its inertias are not given (ours are MODEL.md's stated assumptions); either "
              "can move its value. The located point itself depends on the kinematics only (det J_p).";
    }
    md << "\n\n";
  }
  return md.str();
}

}  // namespace

std::vector<std::string> write_case_studies(const Model& m, const CaseReportOptions& o) {
  if (!(o.step > 0) || !std::isfinite(o.step) || o.step > 10)
    throw std::invalid_argument("case studies: the step must be in (0, 10] s, got " + num(o.step));
  const HybridStructure s = prs3_rrp_structure(m);
  prepare_output_folder(o.out_dir);
  const fs::path dir(o.out_dir);
  const std::vector<Column> cols = case_columns(m);
  CaseRun a = run_case(m, s, CaseStudy::Alpha, o), b = run_case(m, s, CaseStudy::Beta, o);
  write_file_atomically(dir / "alpha.csv", csv(cols, a));
  write_file_atomically(dir / "beta.csv", csv(cols, b));

  using nlohmann::ordered_json;
  ordered_json j;
  j["model"] = {{"name", m.name()}, {"file", m.generated().model_file}, {"sha256", m.generated().model_sha256},
                {"generator", m.generated().generator_version}};
  j["step_s"] = o.step;
  j["stop_margin_deg"] = o.stop_margin;
  ordered_json columns = ordered_json::array();
  for (const auto& c : cols) columns.push_back({{"name", c.name}, {"unit", c.unit}});
  j["columns"] = columns;
  for (const CaseRun* r : {&a, &b}) {
    ordered_json c;
    if (r->singular_found) {
      c["singular_at_deg"] = r->singular.t * kCaseRate * kDeg;
      c["singular_type"] = type_text(r->singular);
      c["found_by"] = "det J_p and each leg's dGamma_k/dd_k sampled every 0.5 deg along the sweep; " + r->singular.how;
      c["forward_sigma_ratio_at_singular"] = r->singular.report.forward.sigma_min / r->singular.report.forward.sigma_max;
      c["q_at_singular"] = std::vector<double>(r->singular.q.data(), r->singular.q.data() + r->singular.q.size());
    } else {
      c["singular_at_deg"] = nullptr;
    }
    c["rows"] = r->rows.size();
    c["last_sample_t_s"] = r->rows.empty() ? 0.0 : r->rows.back().t;
    c["last_sample_deg"] = r->rows.empty() ? 0.0 : r->rows.back().t * kCaseRate * kDeg;
    c["stopped_because"] = r->stopped;
    c["max_newton_lagrange_difference"] = r->max_nl_abs;
    c["max_newton_lagrange_difference_relative"] = r->max_nl_rel;
    if (r == &a)
      c["paper"] = {{"newton_singular_deg", 52.0}, {"lagrange_singular_deg", 63.1},
                    {"note", "the paper blames the difference on numerical error of its Lagrange method"}};
    else
      c["paper"] = {{"beta_max_deg", 57.0}, {"note", "both of the paper's methods place the jump near 57 deg"}};
    j["cases"][r->name] = c;
  }
  write_file_atomically(dir / "summary.json", j.dump(2) + "\n");

  std::vector<std::string> written;
  std::vector<Figure> figs = figures(cols, a, b);
  bool figures_ok = false;
  std::string figure_note;
  if (o.figures) {
    const std::size_t rows = std::max(a.rows.size(), b.rows.size());
    write_file_atomically(dir / "figures.gp", gnuplot_script(figs, std::max<int>(1, static_cast<int>(rows / 25))));
    const std::string failure = run_gnuplot(dir, "figures.gp");
    figures_ok = failure.empty();
    for (const Figure& f : figs) {
      fs::path tmp = dir / (f.file + ".tmp");
      if (figures_ok && fs::exists(tmp)) {
        fs::rename(tmp, dir / f.file);
        written.push_back(f.file);
      } else if (fs::exists(tmp)) {
        fs::remove(tmp);
      }
    }
    if (!figures_ok) figure_note = failure + ": no figures were drawn.";
    else fs::remove(dir / "gnuplot.log");
  }

  std::ostringstream md;
  md << "# 3PRS-RRP case studies\n\n";
  md << "Generated by `hybridyn cases` from model `" << m.name() << "` (" << m.generated().model_file << ", sha256 `"
     << m.generated().model_sha256 << "`, hybridyn-gen " << m.generated().generator_version << ").\n\n";
  md << "## What was run\n\nThe two sweeps of `shared/spec/MODEL.md` (paper §8, §9), sampled every " << o.step
     << " s (" << o.step << " deg):\n\n"
     << "- **alpha**: alpha = 1 deg/s t, beta = gamma = 0, q_x = r2/2 (cos alpha - 1), q_y = 0, q_z = "
     << fixed(kCaseHeight * 1000, 1) << " mm, theta13 = 0, theta14 = alpha, s15 = 1 mm/s t.\n"
     << "- **beta**: beta = 1 deg/s t, alpha = gamma = 0, q_x = r2/2 (1 - cos beta), q_y = 0, q_z = "
     << fixed(kCaseHeight * 1000, 1) << " mm, theta13 = 0, theta14 = beta, s15 = 1 mm/s t.\n\n"
     << "Exact time derivatives; the strokes d_k5 from the leg quadratic (smaller root) and their rates and "
        "accelerations from the constraint Jacobian and its bias. Efforts and multipliers by Lagrange's equations "
        "with the generated residual (`F`, `lambda` columns) and independently by Newton-Euler free-body "
        "equations (`*_newton` columns)"
     << (m.has_friction() ? ", both with the model's viscous joint friction" : "")
     << ". Each sweep walks toward its singular point and stops "
     << o.stop_margin << " deg before it.\n\nParameters:\n\n| name | value | unit |\n|---|---|---|\n";
  for (int i = 0; i < m.np(); ++i)
    md << "| " << m.generated().parameter_names[i] << " | " << m.parameters()[i] << " | "
       << m.generated().parameter_units[i] << " |\n";
  md << "\n## Comparison with the paper\n\n| quantity | paper | this project |\n|---|---|---|\n";
  auto at = [](const CaseRun& r) { return r.singular_found ? fixed(r.singular.t * kCaseRate * kDeg, 4) + " deg" : std::string("none"); };
  md << "| alpha sweep singular point, Newton method | about 52 deg | " << at(a) << " |\n";
  md << "| alpha sweep singular point, Lagrange method | 63.1 deg | " << at(a) << " |\n";
  md << "| beta sweep singular point (beta_max) | about 57 deg | " << at(b) << " |\n";
  md << "| largest Newton-Euler / Lagrange difference, alpha | (the methods disagree) | " << a.max_nl_abs << " N ("
     << a.max_nl_rel << " relative) over " << a.rows.size() << " samples |\n";
  md << "| largest Newton-Euler / Lagrange difference, beta | (close) | " << b.max_nl_abs << " N (" << b.max_nl_rel
     << " relative) over " << b.rows.size() << " samples |\n\n";
  for (const CaseRun* r : {&a, &b}) {
    md << "**" << r->name << "**: ";
    if (r->singular_found)
      md << "singular at " << at(*r) << ": " << type_text(r->singular) << ". Found by " << r->singular.how
         << "; there sigma_min/sigma_max of J_p is " << r->singular.report.forward.sigma_min / r->singular.report.forward.sigma_max
         << ". ";
    md << "Last sample " << fixed(r->rows.empty() ? 0.0 : r->rows.back().t, 2) << " s: " << r->stopped << ".\n\n";
  }
  md << "## Discussion\n\n" << discussion(m, a, b);
  md << "## Figures\n\n";
  if (!figure_note.empty()) md << figure_note << "\n\n";
  for (const Figure& f : figs)
    if (figures_ok) md << "### " << f.title << "\n\n![" << f.title << "](" << f.file << ")\n\n";
  write_file_atomically(dir / "report.md", md.str());
  return written;
}

}  // namespace hybridyn
