#include "cli_draw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "hybridyn/generated_terms.hpp"
#include "hybridyn/output_files.hpp"
#include "hybridyn/process.hpp"

namespace hybridyn::cli {

namespace fs = std::filesystem;

namespace {

std::string xyz(const Eigen::Vector3d& p) {
  char b[96];
  std::snprintf(b, sizeof b, "%.9g %.9g %.9g", p.x(), p.y(), p.z());
  return b;
}

// Which elementary transforms the coordinates drive: their amounts change
// when every coordinate moves (the parameters' stay).
std::vector<bool> driven_transforms(const Model& m, const Eigen::VectorXd& q) {
  const GeneratedModel& g = m.generated();
  std::vector<bool> driven(std::max(0, g.ntransforms), false);
  if (g.ntransforms == 0 || g.transform_amounts == nullptr) return driven;
  const std::vector<double>& p = m.evaluation_parameters();
  Eigen::VectorXd a(g.ntransforms), b(g.ntransforms);
  const Eigen::VectorXd moved = q + Eigen::VectorXd::Constant(m.nq(), 1e-2);
  g.transform_amounts(q.data(), nullptr, nullptr, p.data(), a.data());
  g.transform_amounts(moved.data(), nullptr, nullptr, p.data(), b.data());
  for (int k = 0; k < g.ntransforms; ++k) driven[k] = std::fabs(a[k] - b[k]) > 1e-12 * (1 + std::fabs(a[k]));
  return driven;
}

// A frame moved from its parent by coordinates along two or more axes (a
// platform's x, y, z or a planar one's x, y, with or without rotations) is a
// floating body: no link joins it to its parent.
bool floating(const GeneratedModel& g, const std::vector<bool>& driven, int f) {
  bool t[3] = {false, false, false};
  for (int k = g.frame_transform_offsets[f]; k < g.frame_transform_offsets[f + 1]; ++k)
    if (g.transform_kinds[k] >= 3 && driven[k]) t[g.transform_kinds[k] - 3] = true;
  return t[0] + t[1] + t[2] >= 2;
}

// Points around their centroid in the frame's own x-y plane: a convex outline.
std::vector<Eigen::Vector3d> outline(std::vector<Eigen::Vector3d> pts, const Eigen::Matrix3d& R) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  std::sort(pts.begin(), pts.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d la = R.transpose() * (a - c), lb = R.transpose() * (b - c);
    return std::atan2(la.y(), la.x()) < std::atan2(lb.y(), lb.x());
  });
  return pts;
}

// The datablocks and the splot command of the model at q (no terminal,
// output or title). size_hint: the drawing's extent for the tool axes' length
// (0: from this pose).
struct Scene {
  std::string script;
  Eigen::Vector3d lo, hi;  // bounds of the frame origins and points
  bool platform = false, base = false, tool = false;
  int links = 0;  // line segments drawn as links
  std::vector<Eigen::Vector3d> markers;  // the frame origins and named points drawn
  std::vector<std::pair<Eigen::Vector3d, std::string>> named;  // the named points and their names
};

Scene scene(const Model& m, const Eigen::VectorXd& q, double size_hint, int highlight_from = -1,
            int highlight_to = -1, const std::string& highlight_title = "") {
  const GeneratedModel& g = m.generated();
  const RowMatrix F = frames(m, q), P = points(m, q);
  auto origin = [&](int f) { return Eigen::Vector3d(F(f, 9), F(f, 10), F(f, 11)); };
  auto rotation = [&](int f) {
    Eigen::Matrix3d R;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = F(f, i);
    return R;
  };
  auto point = [&](int k) { return Eigen::Vector3d(P(k, 0), P(k, 1), P(k, 2)); };
  std::ostringstream links, joints, named, platform, base, tool;
  // Links: each frame's origin to its parent's (world: the origin), each point to its frame's origin.
  // Each segment is a data block of its own (two blank lines after it): with
  // one, splot reads the segments as the scans of a grid and also joins
  // their first and their second points across scans.
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  const std::vector<bool> driven = driven_transforms(m, q);
  int link_count = 0;
  for (int f = 0; f < g.nframes; ++f) grow(origin(f));
  for (int k = 0; k < g.npoints; ++k) grow(point(k));
  const double size = size_hint > 0 ? size_hint : std::max(1e-3, (hi - lo).maxCoeff());
  // The base: the distinct origins of the fixed frames (those that stay put
  // when every coordinate moves), when they span a polygon.
  const Eigen::VectorXd moved = q + Eigen::VectorXd::Constant(m.nq(), 1e-2);
  const RowMatrix F2 = frames(m, moved);
  std::vector<Eigen::Vector3d> fixed;
  for (int f = 0; f < g.nframes; ++f) {
    const Eigen::Vector3d o = origin(f), o2(F2(f, 9), F2(f, 10), F2(f, 11));
    // In the world's x-y plane: the base plate (a fixed rail's upper frames are not).
    if ((o - o2).norm() > 1e-12 * size || o.norm() < 1e-6 * size || std::fabs(o.z()) > 1e-6 * size) continue;
    bool seen = false;
    for (const auto& p : fixed) seen = seen || (p - o).norm() < 1e-6 * size;
    if (!seen) fixed.push_back(o);
  }
  const bool have_base = fixed.size() >= 3;
  if (have_base)
    for (const auto& p : outline(fixed, Eigen::Matrix3d::Identity())) base << xyz(p) << "\n";
  for (int f = 0; f < g.nframes; ++f) {
    const Eigen::Vector3d o = origin(f), from = g.frame_parents[f] >= 0 ? origin(g.frame_parents[f]) : Eigen::Vector3d::Zero();
    joints << xyz(o) << "\n";
    // A fixed offset from the world is ground, which the base plate shows
    // where there is one (no spokes from the world origin to its corners).
    const bool ground = have_base && g.frame_parents[f] < 0 &&
                        (o - Eigen::Vector3d(F2(f, 9), F2(f, 10), F2(f, 11))).norm() <= 1e-12 * size;
    if (!ground && !floating(g, driven, f) && (o - from).norm() > 1e-12)
      links << xyz(from) << "\n" << xyz(o) << "\n\n\n", ++link_count;
  }
  for (int k = 0; k < g.npoints; ++k) {
    const Eigen::Vector3d p = point(k), o = g.point_frames[k] >= 0 ? origin(g.point_frames[k]) : Eigen::Vector3d::Zero();
    named << xyz(p) << " " << g.point_names[k] << "\n";
    const bool ground = have_base && g.point_frames[k] < 0;  // a point of the world, as a fixed frame
    if (!ground && (p - o).norm() > 1e-12) links << xyz(o) << "\n" << xyz(p) << "\n\n\n", ++link_count;
  }
  // The platform: a frame named "platform" with three or more points away from its origin.
  bool have_platform = false;
  for (int f = 0; f < g.nframes; ++f) {
    if (std::string(g.frame_names[f]) != "platform") continue;
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k < g.npoints; ++k)
      if (g.point_frames[k] == f && (point(k) - origin(f)).norm() > 1e-6 * size) pts.push_back(point(k));
    if (pts.size() >= 3) {
      for (const auto& p : outline(pts, rotation(f))) platform << xyz(p) << "\n";
      have_platform = true;
    }
  }
  const bool have_tool = g.tool_frame >= 0;
  if (have_tool) {
    const Eigen::Vector3d o = origin(g.tool_frame);
    const Eigen::Matrix3d R = rotation(g.tool_frame);
    for (int a = 0; a < 3; ++a) tool << xyz(o) << " " << a << "\n" << xyz(o + 0.15 * size * R.col(a)) << " " << a << "\n\n\n";
  }
  std::ostringstream gp;
  gp << "$links << EOD\n" << links.str() << "EOD\n$joints << EOD\n" << joints.str() << "EOD\n$points << EOD\n"
     << named.str() << "EOD\n";
  if (have_platform) gp << "$platform << EOD\n" << platform.str() << "EOD\n";
  if (have_base) gp << "$base << EOD\n" << base.str() << "EOD\n";
  if (have_tool) gp << "$tool << EOD\n" << tool.str() << "EOD\n";
  if (highlight_from >= 0 && highlight_to >= 0 && highlight_from < g.npoints && highlight_to < g.npoints)
    gp << "$highlight << EOD\n" << xyz(point(highlight_from)) << "\n" << xyz(point(highlight_to)) << "\nEOD\n";
  gp << "splot ";
  if (have_base) gp << "$base with polygons fs transparent solid 0.35 fc rgb '#999999' notitle, "
                   "keyentry with boxes fs solid 0.35 fc rgb '#999999' lc rgb '#999999' title 'base', ";
  if (have_platform) gp << "$platform with polygons fs transparent solid 0.5 fc rgb '#4477aa' notitle, "
                       "keyentry with boxes fs solid 0.5 fc rgb '#4477aa' lc rgb '#4477aa' title 'platform', ";
  gp << "$links with lines lw 2.5 lc rgb '#222222' title 'links', "
     << "$joints with points pt 7 ps 0.7 lc rgb '#cc6600' title 'joints (frame origins)', "
     << "$points using 1:2:3 with points pt 6 ps 1.3 lw 1.5 lc rgb '#aa0000' title 'named points'";
  if (highlight_from >= 0 && highlight_to >= 0 && highlight_from < g.npoints && highlight_to < g.npoints)
    gp << ", $highlight with lines lw 6 lc rgb '#e31a1c' title \"" << highlight_title << "\" noenhanced";
  if (have_tool)
    gp << ", $tool using 1:2:3:($4 + 11) with lines lw 3 lc variable notitle"
       << ", keyentry with lines lw 3 lt 11 title 'tool x', keyentry with lines lw 3 lt 12 title 'tool y'"
       << ", keyentry with lines lw 3 lt 13 title 'tool z'";
  gp << "\n";
  Scene sc;
  for (int f = 0; f < g.nframes; ++f) sc.markers.push_back(origin(f));
  for (int k = 0; k < g.npoints; ++k) {
    sc.markers.push_back(point(k));
    sc.named.emplace_back(point(k), g.point_names[k]);
  }
  sc.script = gp.str();
  sc.lo = lo;
  sc.hi = hi;
  sc.platform = have_platform;
  sc.links = link_count;
  sc.base = have_base;
  sc.tool = have_tool;
  return sc;
}

// The named points' labels (--labels), each put beside its point where it
// covers no other label and no drawn point: one "set label" per point, at the
// first free place of eight around it (right above, right below, left above,
// left below, right, left, above, below), else the one overlapping least.
// Overlaps are judged on the picture: the points projected as gnuplot's
// "set view 90 - elevation, azimuth" does (about z by the azimuth, then
// about the new x by 90 - elevation; "view equal xyz": one scale for all
// axes), in pixels of the 900 x 900 drawing, with the scale and the font's
// size measured on it (about 440 pixels for the larger of the x and y
// ranges gnuplot chooses; a 9 pt character about 7 x 12 pixels; offsets in the terminal's
// characters, about 9 x 17 pixels).
std::string placed_labels(const Scene& sc, double azimuth, double elevation) {
  const double rz = azimuth * M_PI / 180, rx = (90 - elevation) * M_PI / 180;
  const auto screen = [&](const Eigen::Vector3d& p) {
    const double y1 = -p.x() * std::sin(rz) + p.y() * std::cos(rz);
    return Eigen::Vector2d(p.x() * std::cos(rz) + p.y() * std::sin(rz), y1 * std::cos(rx) + p.z() * std::sin(rx));
  };
  // gnuplot's autoscaled range of an axis: the data's, widened to whole tic
  // steps (its quantize_normal_tics, 20 tics as guide).
  const auto autoscaled = [](double lo, double hi) {
    const double range = hi - lo;
    if (!(range > 0)) return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(range))), norm = range / power, per = 20 / norm;
    const double tic = power * (per > 40 ? 0.05 : per > 20 ? 0.1 : per > 10 ? 0.2 : per > 4 ? 0.5 : per > 2 ? 1 : per > 0.5 ? 2 : std::ceil(norm));
    return tic * (std::ceil(hi / tic - 1e-9) - std::floor(lo / tic + 1e-9));
  };
  const double extent = std::max({1e-3, autoscaled(sc.lo.x(), sc.hi.x()), autoscaled(sc.lo.y(), sc.hi.y())});
  const double px = 440 / extent;  // pixels per metre
  const double char_w = 7, char_h = 12, offset_w = 9, offset_h = 17, marker = 6;
  struct Box {
    double x0, y0, x1, y1;
  };
  const auto overlap = [](const Box& a, const Box& b) {
    const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  };
  std::vector<Box> taken;
  for (const auto& p : sc.markers) {
    const Eigen::Vector2d s = px * screen(p);
    taken.push_back({s.x() - marker, s.y() - marker, s.x() + marker, s.y() + marker});
  }
  std::ostringstream gp;
  int tag = 100;  // clear of any label a user's restyled script adds
  for (const auto& [p, name] : sc.named) {
    const Eigen::Vector2d s = px * screen(p);
    const double w = char_w * static_cast<double>(name.size()), left = -1 - w / offset_w;
    const double places[8][2] = {{1, 1}, {1, -1}, {left, 1}, {left, -1}, {1, 0}, {left, 0}, {-0.5 * w / offset_w, 1.2},
                                 {-0.5 * w / offset_w, -1.2}};
    int best = 0;
    double least = INFINITY;
    for (int c = 0; c < 8 && least > 0; ++c) {
      const double x0 = s.x() + places[c][0] * offset_w, yc = s.y() + places[c][1] * offset_h;
      const Box b{x0, yc - 0.5 * char_h, x0 + w, yc + 0.5 * char_h};
      double covered = 0;
      for (const Box& t : taken) covered += overlap(b, t);
      if (covered < least) least = covered, best = c;
    }
    const double x0 = s.x() + places[best][0] * offset_w, yc = s.y() + places[best][1] * offset_h;
    taken.push_back({x0, yc - 0.5 * char_h, x0 + w, yc + 0.5 * char_h});
    char b[96];
    std::snprintf(b, sizeof b, " at %.9g,%.9g,%.9g offset %.3g,%.3g", p.x(), p.y(), p.z(), places[best][0], places[best][1]);
    std::string quoted;  // a name in a gnuplot string: its quotes and backslashes escaped
    for (char ch : name) quoted += ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
    gp << "set label " << tag++ << " \"" << quoted << "\"" << b << " font ',9' noenhanced front\n";
  }
  return gp.str();
}

std::string header(double azimuth, double elevation) {
  std::ostringstream gp;
  gp << "set view " << 90 - elevation << "," << std::fmod(std::fmod(azimuth, 360) + 360, 360) << "\nset view equal xyz\n"
     << "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset zlabel 'z (m)' rotate parallel\nset ticslevel 0\n"
     << "set key outside bottom center horizontal maxcols 3 samplen 2 Left reverse width 1\nset grid\n"
     << "set linetype 11 lc rgb '#d62728'\nset linetype 12 lc rgb '#2ca02c'\nset linetype 13 lc rgb '#1f77b4'\n";
  return gp.str();
}

// keep: leave the script beside the PNG (OUT.gp), writing OUT itself, for a
// user to restyle the drawing and run gnuplot on it again.
void run_script(const fs::path& out, const std::string& text, bool keep = false) {
  const fs::path dir = out.parent_path();
  fs::path script = out;
  script += ".gp";
  {
    std::ofstream f(script, std::ios::binary | std::ios::trunc);
    if (!f || !(f << text).flush()) throw std::runtime_error("cannot write " + script.string());
  }
  fs::path log = out;
  log += ".log";
  const ProcessResult pr = run_process({"gnuplot", script.filename().string()}, log.string(), dir.string(), false);
  if (!pr.succeeded())
    throw std::runtime_error(pr.spawn_error ? "gnuplot could not be started (install gnuplot-nox)"
                                            : "gnuplot failed (see " + log.string() + ")");
  fs::path tmp = out;
  tmp += ".tmp";
  fs::rename(tmp, out);
  fs::remove(log);
  if (!keep) {
    fs::remove(script);
    return;
  }
  std::string kept = text;
  const std::string temporary = "set output '" + out.filename().string() + ".tmp'";
  const std::size_t at = kept.find(temporary);
  if (at != std::string::npos) kept.replace(at, temporary.size(), "set output '" + out.filename().string() + "'");
  std::ofstream f(script, std::ios::binary | std::ios::trunc);
  if (!f || !(f << kept).flush()) throw std::runtime_error("cannot write " + script.string());
}

}  // namespace

void draw(const Model& m, const DrawRequest& r) {
  const GeneratedModel& g = m.generated();
  if (r.q.size() != m.nq())
    throw std::invalid_argument("draw: expected a pose of " + std::to_string(m.nq()) + " values, got " +
                                std::to_string(r.q.size()));
  if (m.nc() > 0) {
    const double res = constraints(m, r.q).cwiseAbs().maxCoeff();
    if (!(res <= 1e-9))
      throw std::invalid_argument("draw: the pose does not satisfy the constraints (max |Gamma| = " +
                                  std::to_string(res) + ", tolerance 1e-9); assemble it first (hybridyn fk)");
  }
  if (!std::isfinite(r.azimuth) || !std::isfinite(r.elevation) || r.elevation < -90 || r.elevation > 90)
    throw std::invalid_argument("--view: expected azimuth,elevation in deg with elevation in [-90, 90]");
  const Scene sc = scene(m, r.q, 0, r.highlight_from, r.highlight_to, r.highlight_title);
  const fs::path out = fs::absolute(r.out);
  prepare_output_file(out);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,900 font 'DejaVu Sans,11'\nset output '" << out.filename().string() << ".tmp'\n"
     << "set title \"" << (r.title.empty() ? "model " + m.name() : r.title) << "\" noenhanced\n"
     << header(r.azimuth, r.elevation) << (r.labels ? placed_labels(sc, r.azimuth, r.elevation) : "") << sc.script
     << "unset output\n";
  run_script(out, gp.str(), r.keep_script);
  if (!r.quiet) std::printf("wrote %s: %d frames, %d points, %d links%s%s%s\n", r.out.c_str(), g.nframes, g.npoints, sc.links,
              sc.platform ? ", the platform" : "", sc.base ? ", the base" : "", sc.tool ? ", the tool frame" : "");
}

void animate(const Model& m, const std::vector<Eigen::VectorXd>& poses, const std::vector<std::string>& titles,
             const std::string& gif, double azimuth, double elevation, int delay_cs) {
  if (poses.empty() || poses.size() != titles.size()) throw std::invalid_argument("animate: one title per pose expected");
  // Fixed axes over the whole motion, so that the robot moves and the frame does not.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& q : poses) {
    const Scene sc = scene(m, q, 1);
    lo = lo.cwiseMin(sc.lo);
    hi = hi.cwiseMax(sc.hi);
  }
  const double size = std::max(1e-3, (hi - lo).maxCoeff()), pad = 0.05 * size;
  const fs::path out = fs::absolute(gif);
  prepare_output_file(out);
  std::ostringstream gp;
  gp << "set terminal gif animate delay " << delay_cs << " size 640,640 font 'DejaVu Sans,10'\nset output '"
     << out.filename().string() << ".tmp'\n" << header(azimuth, elevation);
  gp << "set xrange [" << lo.x() - pad << ":" << hi.x() + pad << "]\nset yrange [" << lo.y() - pad << ":" << hi.y() + pad
     << "]\nset zrange [" << lo.z() - pad << ":" << hi.z() + pad << "]\n";
  for (std::size_t i = 0; i < poses.size(); ++i)
    gp << "set title \"" << titles[i] << "\" noenhanced\n" << scene(m, poses[i], size).script;
  gp << "unset output\n";
  run_script(out, gp.str());
}

}  // namespace hybridyn::cli
