#include "cli_workspace.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "hybridyn/output_files.hpp"
#include "hybridyn/grid_continuation.hpp"
#include "hybridyn/process.hpp"
#include "hybridyn/prs3/case_studies.hpp"
#include "hybridyn/prs3/singular_locus.hpp"
#include "hybridyn/prs3/singularity.hpp"

namespace hybridyn::cli {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// A CSV cell: empty where not finite.
std::string num(double v, const char* fmt = "%.10g") {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

// A value in a message: nan and inf as such ("got nan", not "got ").
std::string shown(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

int coordinate(const Model& m, const std::string& name, const char* what) {
  for (int i = 0; i < m.nq(); ++i)
    if (name == m.generated().coordinate_names[i]) return i;
  std::string all;
  for (int i = 0; i < m.nq(); ++i) all += (i ? ", " : "") + std::string(m.generated().coordinate_names[i]);
  throw std::invalid_argument(std::string(what) + ": no coordinate '" + name + "' in model " + m.name() +
                              " (expected one of " + all + ")");
}

// How an axis is given: an angle in degrees (--range-deg, --step-deg), a
// length in its own unit (--range, --step).
struct AxisUnit {
  double per_si = 1;        // the option's unit per SI unit (deg per rad, 1 for m)
  std::string unit;         // "deg", "m"
  const char* range_option;
  const char* step_option;
  double range = 0, step = 0;
  const char* csv_format;   // microdegrees; lengths to 9 digits
};

AxisUnit axis_unit(const Model& m, int c, const WorkspaceRequest& r) {
  const GeneratedModel& g = m.generated();
  if (g.coordinate_is_angle[c]) return {kDeg, "deg", "--range-deg", "--step-deg", r.range_deg, r.step_deg, "%.6f"};
  if (std::isnan(r.range) || std::isnan(r.step))
    throw std::invalid_argument(std::string("--axes: '") + g.coordinate_names[c] + "' is a length (" +
                                g.coordinate_units[c] + "): give its grid with --range and --step (" +
                                g.coordinate_units[c] + ")");
  return {1.0, g.coordinate_units[c], "--range", "--step", r.range, r.step, "%.9g"};
}

// Values center +- range every step (in the axis' unit): a whole number of
// steps, so the grid is symmetric about the start pose.
GridAxis axis(int coord, double center, const AxisUnit& u) {
  if (!(u.step > 0) || !std::isfinite(u.step))
    throw std::invalid_argument(std::string(u.step_option) + ": expected a positive step (" + u.unit + "), got " +
                                shown(u.step));
  const double n = 2 * u.range / u.step;
  if (std::fabs(n - std::round(n)) > 1e-9 * std::max(1.0, n))
    throw std::invalid_argument(std::string(u.step_option) + ": expected a step dividing 2 x " + u.range_option +
                                " = " + shown(2 * u.range) + " " + u.unit + " into a whole number of steps, got " +
                                shown(u.step));
  if (std::round(n) > 4000)
    throw std::invalid_argument(std::string(u.step_option) + ": at most 4000 steps per axis, got " + shown(std::round(n)));
  GridAxis a;
  a.coordinate = coord;
  a.count = static_cast<int>(std::round(n)) + 1;
  a.first = center - u.range / u.per_si;
  a.last = center + u.range / u.per_si;
  return a;
}

struct Mark {
  std::string title;
  double x_end = 0, y_end = 0;  // the path from (0, 0) to here (deg)
  bool singular = false;        // the end is a located singular point
};

// One colour map with the loci and marks; z: gnuplot expression of the value.
std::string map_script(const std::string& png, const std::string& title, const std::string& cblabel,
                       const std::string& xlabel, const std::string& ylabel, const std::string& z, double xlo,
                       double xhi, double ylo, double yhi, const std::vector<LocusPoint>* loci, double ray_step,
                       const std::vector<Mark>& marks, bool log_colour = false) {
  std::ostringstream os;
  os << "reset session\nset terminal pngcairo size 1000,900 font 'DejaVu Sans,11'\nset output '" << png << ".tmp'\n"
     << "set datafile separator ','\nset title \"" << title << "\"\nset xlabel \"" << xlabel << "\"\nset ylabel \""
     << ylabel << "\"\nset cblabel \"" << cblabel << "\"\nset size ratio -1\n"
     << "set xrange [" << xlo << ":" << xhi << "]\nset yrange [" << ylo << ":" << yhi << "]\n"
     << "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n"
     // Unreachable samples are NaN: not drawn, so the grey background shows.
     << "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb '#bdbdbd' fillstyle solid noborder\n"
     << (log_colour ? "set logscale cb\nset format cb '10^{%L}'\n" : "")
     << "set key outside below horizontal maxcols 2\nset grid front lc rgb '#808080' lw 0.5\n";
  for (std::size_t i = 0; i < marks.size(); ++i)
    os << "$path" << i << " << EOD\n0,0\n" << num(marks[i].x_end) << "," << num(marks[i].y_end) << "\nEOD\n";
  // The loci, a blank line (a break in the curve) between rays that are not neighbours.
  for (const char* type : {"forward", "inverse"}) {
    if (!loci) break;
    os << "$" << type << " << EOD\n";
    double last = NAN;
    for (const LocusPoint& p : *loci) {
      if ((p.type == "forward") != (std::string(type) == "forward")) continue;
      if (std::isfinite(last) && std::fabs(p.direction_deg - last - ray_step) > 1e-9) os << "\n";
      os << num(p.alpha_deg) << "," << num(p.beta_deg) << "\n";
      last = p.direction_deg;
    }
    os << "EOD\n";
  }
  os << "plot 'workspace.csv' every ::1 using 1:2:(column(3) > 0 ? " << z
     << " : NaN) with image notitle, keyentry with boxes fc rgb '#bdbdbd' fs solid title 'out of reach'";
  if (loci)
    os << ", $forward using 1:2 with linespoints lw 2 pt 7 ps 0.5 lc rgb 'red' title 'forward (type II) locus'"
       << ", $inverse using 1:2 with linespoints lw 2 pt 5 ps 0.5 lc rgb 'black' title 'inverse (type I) locus: edge of reach'";
  const char* colours[] = {"#ff7f0e", "#e377c2"};
  for (std::size_t i = 0; i < marks.size(); ++i) {
    os << ", $path" << i << " using 1:2 with lines lw 2.5 dt 2 lc rgb '" << colours[i % 2] << "' title \""
       << marks[i].title << "\"";
    if (marks[i].singular)
      os << ", $path" << i << " every ::1::1 using 1:2 with points pt 3 ps 2.5 lw 2.5 lc rgb '" << colours[i % 2]
         << "' title \"" << marks[i].title << ": singular point " << num(std::hypot(marks[i].x_end, marks[i].y_end), "%.2f")
         << " deg\"";
  }
  os << "\nunset output\n";
  return os.str();
}

// A sweep's two plots along its axis (workspace.csv's columns: the axis, then
// reachable, the two sigma ratios, the actuators, the largest effort): the
// conditioning and, with effort_column > 0, the largest static effort.
std::string sweep_script(const std::string& title, const std::string& xlabel, double xlo, double xhi,
                         bool inverse_line, int effort_column, const std::string& effort_title,
                         const std::string& effort_unit, int output_column) {
  std::ostringstream os;
  const auto plot = [&](const std::string& png, const std::string& t, const std::string& ylabel) {
    os << "reset session\nset terminal pngcairo size 1000,600 font 'DejaVu Sans,11'\nset output '" << png
       << ".tmp'\nset datafile separator ','\nset title \"" << t << "\"\nset xlabel \"" << xlabel
       << "\"\nset ylabel \"" << ylabel << "\"\nset xrange [" << xlo << ":" << xhi
       << "]\nset yrange [0:*]\nset grid\nset key outside below horizontal\n";
  };
  // Unreachable samples: grey points on the axis (the curves have no value there).
  const std::string unreachable = ", '' every ::1 using 1:(column(2) > 0 ? NaN : 0) with points pt 7 ps 0.5 lc rgb "
                                  "'#9e9e9e' title 'out of reach'\nunset output\n";
  plot("workspace.png", (output_column > 0 ? "forward and inverse conditioning" : "forward conditioning") + title,
       "σ_{min} / σ_{max}");
  os << "plot 'workspace.csv' every ::1 using 1:(column(2) > 0 ? column(3) : NaN) with lines lw 2 lc rgb '#d62728' "
        "title 'of J_p (0: forward, type II, singular)'";
  if (inverse_line)
    os << ", '' every ::1 using 1:(column(2) > 0 ? column(4) : NaN) with lines lw 2 dt 2 lc rgb 'black' title 'of J_a'";
  if (output_column > 0)
    os << ", '' every ::1 using 1:(column(2) > 0 ? column(" << output_column
       << ") : NaN) with lines lw 2 lc rgb '#2ca02c' title 'of [J; J_{tool}] (0: the tool still, inverse (type I) where a motor moves)'";
  os << unreachable;
  if (effort_column > 0) {
    plot("efforts.png", effort_title + title, "max |effort| (" + effort_unit + ")");
    os << "plot 'workspace.csv' every ::1 using 1:(column(2) > 0 ? column(" << effort_column
       << ") : NaN) with lines lw 2 lc rgb '#1f77b4' title 'largest |effort|'" << unreachable;
  }
  return os.str();
}

}  // namespace

void workspace(const Model& m, bool prs3, const WorkspaceRequest& r) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!(r.step_deg > 0) || !std::isfinite(r.step_deg))
    throw std::invalid_argument("--step-deg: expected a positive number of degrees, got " + shown(r.step_deg));
  if (!(r.range_deg > 0) || !std::isfinite(r.range_deg) || r.range_deg > 180)
    throw std::invalid_argument("--range-deg: expected a number of degrees in (0, 180], got " + shown(r.range_deg));
  if (std::isnan(r.range) != std::isnan(r.step))
    throw std::invalid_argument(std::string("workspace: ") + (std::isnan(r.range) ? "--step" : "--range") +
                                " given without " + (std::isnan(r.range) ? "--range" : "--step") +
                                " (both set the grid of a length axis)");
  if (!std::isnan(r.range) && (!(r.range > 0) || !std::isfinite(r.range)))
    throw std::invalid_argument("--range: expected a positive length, got " + shown(r.range));
  if (r.axes.size() > 2)
    throw std::invalid_argument("--axes: expected one or two coordinate names, got " + std::to_string(r.axes.size()));
  // One axis: a sweep along it (a linkage of one degree of freedom, or one
  // with the others fixed).
  const bool sweep = r.axes.size() == 1;
  const bool orientation_map = prs3 && (r.axes.empty() || (!sweep && r.axes[0] == "alpha" && r.axes[1] == "beta"));
  if (!prs3 && r.axes.empty())
    throw std::invalid_argument("workspace: give --axes name1,name2 (two coordinates of model " + m.name() +
                                "), or --axes name for a sweep along one");
  if (r.qz_given && !prs3) throw std::invalid_argument("--qz: only for the 3PRS-RRP; use --fix name=value");
  const std::string n1 = r.axes.empty() ? "alpha" : r.axes[0], n2 = r.axes.empty() ? "beta" : sweep ? "" : r.axes[1];
  const int c1 = coordinate(m, n1, "--axes"), c2 = sweep ? -1 : coordinate(m, n2, "--axes");
  if (c1 == c2) throw std::invalid_argument("--axes: expected two different coordinates, got '" + n1 + "' twice");
  const GeneratedModel& gm = m.generated();
  int loop = 0;  // the loop coordinates; loop - nc of them are the loops' degrees of freedom
  for (int i = 0; i < gm.nq; ++i) loop += gm.loop_coordinates[i] ? 1 : 0;
  if (!sweep) {
    // Two axes in the loops need two degrees of freedom there: a one-motor
    // linkage (a four-bar, a Jansen leg) has one, and prescribed_pose's
    // "fix more or fewer coordinates" could not be followed.
    if (!prs3 && gm.loop_coordinates[c1] && gm.loop_coordinates[c2] && loop - gm.nc < 2)
      throw std::invalid_argument("workspace: a map over two axes needs two degrees of freedom in the loops; model " +
                                  m.name() + "'s loops have " + std::to_string(loop) + " coordinates and " +
                                  std::to_string(gm.nc) + " constraint equations: mobility " + std::to_string(loop - gm.nc) +
                                  " (sweep it along one axis: --axes " + n1 + ")");
  }
  const AxisUnit u1 = axis_unit(m, c1, r), u2 = sweep ? u1 : axis_unit(m, c2, r);
  if (!std::isnan(r.range) && u1.per_si != 1.0 && u2.per_si != 1.0)
    throw std::invalid_argument("--range, --step: for length axes, and '" + n1 + (sweep ? "' is an angle" : "' and '" + n2 + "' are angles") +
                                " (use --range-deg, --step-deg)");
  Eigen::VectorXd start = m.reference_pose();
  std::vector<int> fixed;
  if (prs3) {
    const HybridStructure s = prs3_rrp_structure(m);
    if (!std::isfinite(r.qz)) throw std::invalid_argument("--qz: expected a finite height (m)");
    start[s.qz] = r.qz;
    // q_z is held at --qz, or is an axis about it.
    if (c1 != s.qz && c2 != s.qz) fixed.push_back(s.qz);  // (c2 is -1 in a sweep)
  }
  for (const std::string& kv : r.fixed) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--fix: expected name=value, got '" + kv + "'");
    const int c = coordinate(m, kv.substr(0, eq), "--fix");
    char* end = nullptr;
    const std::string v = kv.substr(eq + 1);
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x))
      throw std::invalid_argument("--fix " + kv + ": expected a finite number after '='");
    if (c == c1 || c == c2) throw std::invalid_argument("--fix " + kv + ": '" + kv.substr(0, eq) + "' is an axis");
    if (prs3 && c == prs3_rrp_structure(m).qz)
      throw std::invalid_argument("--fix " + kv + ": the 3PRS-RRP's platform height is held by --qz (give --qz " + v +
                                  ")");
    if (std::find(fixed.begin(), fixed.end(), c) != fixed.end())
      throw std::invalid_argument("--fix " + kv + ": '" + kv.substr(0, eq) + "' is fixed twice");
    start[c] = x;
    fixed.push_back(c);
  }
  if (m.nc() > 0) {
    // The axes and the fixed coordinates must hold as many loop coordinates
    // as the loops' degrees of freedom (a five-bar's sweep: one axis and one
    // --fix; an axis outside the loops holds none of them).
    int held = 0;
    for (int c : {c1, c2}) held += c >= 0 && gm.loop_coordinates[c] ? 1 : 0;
    for (int c : fixed) held += gm.loop_coordinates[c] ? 1 : 0;
    const int dof = loop - gm.nc;
    if (held != dof)
      throw std::invalid_argument(
          "workspace: " + (sweep ? "a sweep along " + n1 : "a map over " + n1 + ", " + n2) + " holds " +
          std::to_string(held) + " loop coordinate" + (held == 1 ? "" : "s") + (sweep ? " (the axis, --fix" : " (the axes, --fix") +
          (prs3 ? ", --qz" : "") + "), expected " + std::to_string(dof) + ": model " + m.name() + "'s loops have " +
          std::to_string(loop) + " coordinates and " + std::to_string(gm.nc) + " constraint equations (" +
          (held < dof ? "fix " + std::to_string(dof - held) + " more with --fix name=value"
                      : "fix " + std::to_string(held - dof) + " fewer") + ")");
  }
  const GridAxis a1 = axis(c1, start[c1], u1), a2 = sweep ? GridAxis{} : axis(c2, start[c2], u2);
  prepare_output_folder(r.out_dir);
  const fs::path dir(r.out_dir);

  WorkerPool pool(r.threads);
  GridSamplingOptions go;
  go.tool_position_only = r.tool_position_only;
  if (r.progress)
    go.progress = [](int done, int total) {
      const int w = 40, k = done * w / total;
      std::fprintf(stderr, "\r  workspace [%.*s%*s] %3d%%", k, "########################################", w - k, "",
                   done * 100 / total);
      std::fflush(stderr);
    };
  std::vector<OrientationPoseWorkspace> branch;
  std::unique_ptr<HybridStructure> structure;
  if (orientation_map) {
    structure = std::make_unique<HybridStructure>(prs3_rrp_structure(m));
    for (int w = 0; w < pool.size(); ++w) branch.emplace_back(m);
    go.complete = [&](Eigen::Ref<Eigen::VectorXd> q, int worker) {
      return strokes_on_branch(m, *structure, q, branch[worker]);
    };
  }
  GridSamples g;
  try {
    g = sample_grid(m, start, a1, a2, fixed, pool, go);
  } catch (const KinematicsError& e) {
    throw KinematicsError(std::string("workspace: out of reach: ") + e.what());
  }
  if (r.progress) std::fprintf(stderr, "\r%60s\r", "");

  // Trailing columns: the loop actuators' values and the largest static effort among them.
  const CoordinateRoles roles = coordinate_roles(m);
  std::vector<int> act_cols, act_efforts;
  std::vector<std::string> act_names;
  // The loop actuators' efforts; without loop actuators (a serial arm, a
  // tree), every motor's.
  const bool every_motor = !orientation_map && roles.loop_actuated.empty();
  for (int c : every_motor ? roles.actuated : roles.loop_actuated) {
    act_cols.push_back(c);
    act_efforts.push_back(static_cast<int>(std::find(roles.actuated.begin(), roles.actuated.end(), c) - roles.actuated.begin()));
    act_names.push_back(m.generated().coordinate_names[c]);
  }
  std::string effort_column = every_motor ? "max_effort" : "max_loop_effort";
  if (orientation_map) {
    const HybridStructure s = prs3_rrp_structure(m);
    act_cols.clear();
    act_efforts.clear();
    act_names.clear();
    for (std::size_t k = 0; k < s.legs.size(); ++k) {
      act_cols.push_back(s.legs[k].stroke);
      act_efforts.push_back(static_cast<int>(std::find(s.actuated.begin(), s.actuated.end(), s.legs[k].stroke) - s.actuated.begin()));
      act_names.push_back("stroke_" + std::to_string(k + 1));
    }
    effort_column = "max_slider_force_N";
  }
  std::ostringstream csv;
  csv << n1 << "_" << u1.unit << (sweep ? "" : "," + n2 + "_" + u2.unit) << ",reachable,forward_sigma_ratio,inverse_sigma_ratio";
  for (const auto& n : act_names) csv << "," << n;
  // With a tool frame, last: the output's inverse test (singularity_analysis.hpp).
  const bool output = g.output_nullity >= 0;
  csv << "," << effort_column << (output ? ",output_sigma_ratio" : "") << "\n";
  int reachable = 0;
  // A log colour scale needs positive values a decade or more apart (gnuplot
  // draws no image over an empty log range, and labels only powers of 10).
  double largest_effort = 0, smallest_effort = INFINITY;
  bool any_finite_effort = false;
  for (int i = 0; i < a1.count; ++i)
    for (int j = 0; j < a2.count; ++j) {
      const int k = g.index(i, j);
      const bool ok = g.reachable[k];
      reachable += ok;
      csv << num(a1.value(i) * u1.per_si, u1.csv_format) << (sweep ? "" : "," + num(a2.value(j) * u2.per_si, u2.csv_format))
          << "," << (ok ? 1 : 0) << ","
          << (ok ? num(g.forward_ratio[k]) : "") << "," << (ok ? num(g.inverse_ratio[k]) : "");
      for (int c : act_cols) csv << "," << (ok ? num(g.q(c, k)) : "");
      double big = ok ? 0.0 : NAN;
      for (int e : act_efforts) big = std::max(big, std::fabs(g.efforts(e, k)));  // NaN stays NaN
      for (int e : act_efforts) if (std::isnan(g.efforts(e, k))) big = NAN;
      csv << "," << (ok ? num(big) : "");
      if (output) csv << "," << (ok ? num(g.output_ratio[k]) : "");
      csv << "\n";
      any_finite_effort = any_finite_effort || (ok && std::isfinite(big));
      if (ok && big > 0) largest_effort = std::max(largest_effort, big), smallest_effort = std::min(smallest_effort, big);
    }
  write_file_atomically(dir / "workspace.csv", csv.str());

  std::vector<LocusPoint> locus;
  std::vector<Mark> marks;
  if (orientation_map) {
    const HybridStructure s = prs3_rrp_structure(m);
    SingularLocusOptions lo;
    lo.range_deg = r.range_deg;
    lo.step_deg = std::min(r.step_deg, 1.0);
    Eigen::VectorXd home = start;
    home[s.alpha] = home[s.beta] = 0;
    OrientationPoseWorkspace ws(m);
    if (!platform_orientation_pose(m, platform_orientation_problem(m, s), s, 0, 0, home, ws))
      throw KinematicsError("workspace: out of reach: the home orientation does not assemble at qz = " + shown(r.qz));
    locus = singular_locus(m, s, home, pool, lo);
    std::ostringstream lc;
    lc << "direction_deg,alpha_deg,beta_deg,type\n";
    for (const LocusPoint& p : locus)
      lc << num(p.direction_deg, "%.1f") << "," << num(p.alpha_deg, "%.9f") << "," << num(p.beta_deg, "%.9f") << ","
         << p.type << "\n";
    write_file_atomically(dir / "singular_locus.csv", lc.str());
    // The case studies run at their own height (MODEL.md): marked only there.
    if (std::fabs(r.qz - kCaseHeight) < 1e-12)
      for (CaseStudy c : {CaseStudy::Alpha, CaseStudy::Beta}) {
        auto path = [&](double t) { return case_sample(m, s, c, t).q; };
        const auto pts = locate_singularities(m, s, path, 0.0, kCaseDuration, 0.1);
        Mark mk;
        mk.title = case_study_name(c) + " case study";
        double end = kCaseDuration;
        for (const auto& p : pts)
          if (p.kind.rfind("forward", 0) == 0) {
            end = p.t * kCaseRate * kDeg;
            mk.singular = true;
            break;
          }
        if (end > r.range_deg) {  // beyond the map: the path to its edge, no mark
          end = r.range_deg;
          mk.singular = false;
        }
        (c == CaseStudy::Alpha ? mk.x_end : mk.y_end) = end;
        marks.push_back(mk);
      }
  }
  std::vector<std::string> pngs;
  if (r.figures) {
    const double x0 = a1.first * u1.per_si, x1 = a1.last * u1.per_si, y0 = a2.first * u2.per_si,
                 y1 = a2.last * u2.per_si;
    const std::string xl = n1 + " (" + u1.unit + ")", yl = n2 + " (" + u2.unit + ")";
    // The title names what is held: q_z of the orientation map, else the held coordinates' values.
    std::string where = orientation_map ? " at q_z = " + num(r.qz, "%.4f") + " m" : "";
    if (!orientation_map)
      for (std::size_t k = 0; k < fixed.size(); ++k) {
        const int c = fixed[k];
        const bool angle = std::string(m.generated().coordinate_units[c]) == "rad";
        where += (k == 0 ? " at " : ", ") + std::string(m.generated().coordinate_names[c]) + " = " +
                 (angle ? num(start[c] * 180 / M_PI, "%.4g") + " deg" : num(start[c], "%.4g") + " " +
                                                                         m.generated().coordinate_units[c]);
      }
    std::string script = sweep ? "" : map_script("workspace.png", "forward conditioning" + where, "σ_{min} / σ_{max} of J_p",
                                    xl, yl, "column(4)", x0, x1, y0, y1, orientation_map ? &locus : nullptr, 5.0, marks);
    // What the efforts hold: gravity, and the force elements at rest (t = 0) where the model has them.
    const std::string held = m.has_forces() ? " (static, gravity and force elements)" : " (static, gravity)";
    const std::string what = (orientation_map ? "largest slider force holding the platform"
                              : every_motor   ? "largest actuator effort holding the mechanism"
                                              : "largest loop actuator effort holding the mechanism") +
                             held;
    // No motor, no efforts to map; efforts all zero, all the same (gravity
    // held by a vertical slider alone) or within a decade: a linear scale.
    // A sweep's plot of efforts needs one finite value (gnuplot refuses an
    // empty plot; a pendulum's passive elbow has no static equilibrium).
    const bool force_map = !act_cols.empty() && (!sweep || any_finite_effort),
               log_colour = largest_effort > 10 * smallest_effort;
    if (sweep) {
      // N m for motors on angles, N on lengths.
      int angles = 0;
      for (int c : act_cols) angles += m.generated().coordinate_is_angle[c] ? 1 : 0;
      const std::string unit = angles == static_cast<int>(act_cols.size()) ? "N m" : angles == 0 ? "N" : "N or N m";
      script = sweep_script(" along " + n1 + where, xl, x0, x1, roles.loop_actuated.size() > 1 && !output,
                            force_map ? 5 + static_cast<int>(act_cols.size()) : 0, what, unit,
                            output ? 6 + static_cast<int>(act_cols.size()) : 0);
    } else if (force_map)
      script += map_script("force_map.png", what + where,
                           orientation_map ? (log_colour ? "max_k |F_k| (N), log scale: unbounded at the forward locus"
                                                         : "max_k |F_k| (N)")
                           : log_colour ? "max |effort| (log scale)"
                                        : "max |effort|",
                           xl, yl, "column(" + std::to_string(6 + act_cols.size()) + ")", x0, x1, y0, y1,
                           orientation_map ? &locus : nullptr, 5.0, marks, log_colour);
    write_file_atomically(dir / "maps.gp", script);
    const ProcessResult pr = run_process({"gnuplot", "maps.gp"}, (dir / "gnuplot.log").string(), dir.string(), false);
    std::vector<std::string> made = {"workspace.png"};
    if (force_map) made.push_back(sweep ? "efforts.png" : "force_map.png");
    if (!pr.succeeded()) {
      for (const auto& f : made) fs::remove(dir / (f + ".tmp"));  // no half-written images left behind
      throw std::runtime_error(pr.spawn_error ? "gnuplot could not be started (install gnuplot-nox)"
                                              : "gnuplot failed (see " + (dir / "gnuplot.log").string() + ")");
    }
    for (const std::string& f : made) {
      fs::rename(dir / (std::string(f) + ".tmp"), dir / f);
      pngs.push_back(f);
    }
    fs::remove(dir / "gnuplot.log");
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  if (sweep) {
    // The reachable stretches of the axis, and where J_p is nearest singular.
    std::string stretches;
    int lowest = -1;
    for (int i = 0; i < a1.count; ++i) {
      if (!g.reachable[i]) continue;
      if (lowest < 0 || g.forward_ratio[i] < g.forward_ratio[lowest]) lowest = i;
      if (i > 0 && g.reachable[i - 1]) continue;
      int e = i;
      while (e + 1 < a1.count && g.reachable[e + 1]) ++e;
      stretches += (stretches.empty() ? "" : "; ") + num(a1.value(i) * u1.per_si, "%.8g") + " to " +
                   num(a1.value(e) * u1.per_si, "%.8g") + " " + u1.unit;
    }
    std::printf("wrote %s/workspace.csv: %d samples of %s, %d reachable (%s)", r.out_dir.c_str(), a1.count, n1.c_str(),
                reachable, stretches.empty() ? "none" : ("from " + stretches).c_str());
    for (const auto& p : pngs) std::printf("; %s", p.c_str());
    if (lowest >= 0 && m.nc() > 0)
      std::printf("\nsmallest sigma_min/sigma_max of J_p: %.3g at %s = %s %s", g.forward_ratio[lowest], n1.c_str(),
                  num(a1.value(lowest) * u1.per_si, "%.8g").c_str(), u1.unit.c_str());
    int nearest = -1;  // where the tool is nearest standing still while a motor moves
    for (int i = 0; output && i < a1.count; ++i)
      if (g.reachable[i] && !std::isnan(g.output_ratio[i]) &&
          (nearest < 0 || g.output_ratio[i] < g.output_ratio[nearest]))
        nearest = i;
    if (nearest >= 0)
      std::printf("\nsmallest %s of [J; J_tool] (the inverse test of the tool frame '%s'%s): %.3g at %s = %s %s",
                  g.output_nullity > 0 ? "sigma/sigma_1" : "sigma_min/sigma_max",
                  m.generated().jacobian_frames[m.generated().tool_jacobian],
                  r.tool_position_only ? ", its origin" : "", g.output_ratio[nearest], n1.c_str(),
                  num(a1.value(nearest) * u1.per_si, "%.8g").c_str(), u1.unit.c_str());
    std::printf("\n%.2f s on %d thread%s\n", secs, pool.size(), pool.size() == 1 ? "" : "s");
    return;
  }
  std::printf("wrote %s/workspace.csv: %d x %d samples of (%s, %s), %d reachable", r.out_dir.c_str(), a1.count,
              a2.count, n1.c_str(), n2.c_str(), reachable);
  if (orientation_map) std::printf("; singular_locus.csv: %zu points on %d rays", locus.size(), 72);
  for (const auto& p : pngs) std::printf("; %s", p.c_str());
  std::printf("\n%.2f s on %d thread%s\n", secs, pool.size(), pool.size() == 1 ? "" : "s");
  for (const Mark& mk : marks)
    if (mk.singular)
      std::printf("%s: forward singular point at %.6f deg\n", mk.title.c_str(), std::hypot(mk.x_end, mk.y_end));
}

}  // namespace hybridyn::cli
