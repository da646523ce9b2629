#include "hybridyn/trajectory.hpp"

#include "hybridyn/assembly.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hybridyn {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string c;
  while (std::getline(ss, c, ',')) {
    while (!c.empty() && (c.back() == '\r' || c.back() == ' ')) c.pop_back();
    while (!c.empty() && c.front() == ' ') c.erase(0, 1);
    cells.push_back(c);
  }
  return cells;
}
}  // namespace

ActuatorTrajectory::ActuatorTrajectory(const Model& m, const std::string& path, double smoothing) {
  if (!(smoothing >= 0) || !std::isfinite(smoothing))
    throw std::invalid_argument("trajectory smoothing: expected a finite lambda >= 0, got " + std::to_string(smoothing));
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trajectory file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty trajectory file");
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark (a spreadsheet's "CSV UTF-8")
  const std::vector<std::string> header = split(line);
  if (header.empty() || header[0] != "t") {
    std::string got = header.empty() ? std::string() : header[0];
    if (got.size() > 40) got = got.substr(0, 40) + "...";
    const bool semicolons = line.find(';') != std::string::npos && line.find(',') == std::string::npos;
    throw std::runtime_error(path + ":1: the first column must be 't', got '" + got + "'" +
                             (semicolons ? " (the columns are separated by ';': expected ',', with '.' as the decimal point)" : ""));
  }
  for (std::size_t k = 0; k < header.size(); ++k)
    for (std::size_t j = 0; j < k; ++j)
      if (header[j] == header[k] && !header[k].empty())
        throw std::runtime_error(path + ":1: the column '" + header[k] + "' appears twice (columns " +
                                 std::to_string(j + 1) + " and " + std::to_string(k + 1) + ")");
  const GeneratedModel& g = m.generated();
  auto find = [&](const std::string& n) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == n) return static_cast<int>(k);
    return -1;
  };
  // The header's columns that name no actuated coordinate (nor its rate or
  // acceleration): a misspelt name is among them.
  std::string others;
  for (std::size_t k = 1; k < header.size(); ++k) {
    bool known = false;
    for (int b = 0; b < g.nu && !known; ++b) {
      const std::string c = g.coordinate_names[g.actuated_coordinates[b]];
      known = header[k] == c || header[k] == c + "_dot" || header[k] == c + "_ddot";
    }
    if (!known) others += (others.empty() ? "" : ", ") + ("'" + header[k] + "'");
  }
  std::vector<int> col(g.nu), dcol(g.nu), ddcol(g.nu);
  int with_rates = 0, with_accelerations = 0;
  for (int a = 0; a < g.nu; ++a) {
    const std::string n = g.coordinate_names[g.actuated_coordinates[a]];
    col[a] = find(n);
    if (col[a] < 0) {
      throw std::runtime_error(path + ":1: no column for the actuated coordinate '" + n + "'" +
                               (others.empty() ? std::string() : " (columns that name no actuated coordinate: " + others + ")"));
    }
    dcol[a] = find(n + "_dot");
    ddcol[a] = find(n + "_ddot");
    with_rates += dcol[a] >= 0;
    with_accelerations += ddcol[a] >= 0;
  }
  if ((with_rates != 0 && with_rates != g.nu) || (with_accelerations != 0 && with_accelerations != g.nu))
    throw std::runtime_error(path + ":1: give _dot (and _ddot) columns for every actuated coordinate or for none");
  given_rates_ = with_rates == g.nu;
  given_accelerations_ = with_accelerations == g.nu;
  std::vector<std::vector<double>> rows;
  std::vector<int> line_of;  // each row's line in the file (blank lines skipped)
  std::string previous_t;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                               " values, expected " + std::to_string(header.size()));
    std::vector<double> v;
    for (const auto& c : cells) {
      char* end = nullptr;
      const double x = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || !std::isfinite(x))
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + c + "' is not a finite number");
      v.push_back(x);
    }
    if (!t_.empty() && !(v[0] > t_.back()))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": t must increase (" + cells[0] + " after " +
                               previous_t + ")");
    previous_t = cells[0];  // as written, to quote it as written
    t_.push_back(v[0]);
    rows.push_back(v);
    line_of.push_back(number);
  }
  const int n = static_cast<int>(t_.size());
  if (n < 2) throw std::runtime_error(path + ": at least two rows are needed, got " + std::to_string(n));
  value_.resize(n, g.nu);
  rate_.setZero(n, g.nu);
  acceleration_.setZero(n, g.nu);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < g.nu; ++a) {
      value_(i, a) = rows[i][col[a]];
      if (given_rates_) rate_(i, a) = rows[i][dcol[a]];
      if (given_accelerations_) acceleration_(i, a) = rows[i][ddcol[a]];
    }
  if (!others.empty())
    notes_.push_back("columns not read (they name no actuated coordinate, nor its _dot or _ddot): " + others);
  char b[320];
  double shortest = INFINITY;  // time step
  for (int i = 1; i < n; ++i) shortest = std::min(shortest, t_[i] - t_[i - 1]);
  // Times in milliseconds (a logger's t = 0, 10, 20, ...) read as seconds give
  // rates a thousand times too small, and efforts of a motion at rest.
  {
    bool whole = true;
    for (int i = 0; i < n && whole; ++i) whole = t_[i] == std::round(t_[i]);
    if (whole && shortest >= 1 && t_.back() - t_.front() >= 100) {
      std::snprintf(b, sizeof b,
                    "t: the times run from %.10g to %.10g in whole steps of %.10g or more; t is read in seconds: if "
                    "these are milliseconds, divide them by 1000",
                    t_.front(), t_.back(), shortest);
      notes_.push_back(b);
    }
  }
  for (int a = 0; a < g.nu; ++a) {
    const int c = g.actuated_coordinates[a];
    const std::string name = g.coordinate_names[c];
    // An angle read modulo 2 pi (an encoder's, or atan2's): a step of more
    // than pi between rows is taken as a wrap, and the column unwrapped; the
    // spline through the jump would give rates and accelerations of 1e5.
    // With rates given, a step is a wrap where it is more than pi from what
    // the rates say (a fast crank sampled coarsely steps by more than pi).
    if (g.coordinate_is_angle[c]) {
      // Beyond kLargestAngle a double no longer holds an angle to 2.4e-7 rad
      // (1e300 was "unwrapped" into some angle, and efforts of 2000 N m came out).
      for (int i = 0; i < n; ++i)
        if (!(std::fabs(rows[i][col[a]]) <= kLargestAngle)) {
          std::snprintf(b, sizeof b,
                        ": %s = %.12g rad is too large for an angle (beyond 2^30 = 1.07e9 rad a double is spaced "
                        "2.4e-7 rad or more apart); expected the angle within a few turns",
                        name.c_str(), rows[i][col[a]]);
          throw std::runtime_error(path + ":" + std::to_string(line_of[i]) + b);
        }
      int wraps = 0, first = -1;
      double turns = 0;
      for (int i = 1; i < n; ++i) {
        const double expected = given_rates_ ? 0.5 * (rate_(i - 1, a) + rate_(i, a)) * (t_[i] - t_[i - 1]) : 0.0;
        const double step = rows[i][col[a]] - rows[i - 1][col[a]];
        const double k = std::round((step - expected) / (2 * M_PI));
        if (std::fabs(step - expected) > M_PI && k != 0) {
          if (first < 0) first = i;
          ++wraps;
          turns -= k;
        }
        value_(i, a) = rows[i][col[a]] + 2 * M_PI * turns;
      }
      if (wraps) {
        std::snprintf(b, sizeof b,
                      "%s: the angle jumps by %.4g rad from line %d to line %d (t = %.10g to %.10g s), more than pi: "
                      "taken as read modulo 2 pi, and unwrapped (%d such step%s)",
                      name.c_str(), rows[first][col[a]] - rows[first - 1][col[a]], line_of[first - 1], line_of[first],
                      t_[first - 1], t_[first],
                      wraps, wraps == 1 ? "" : "s");
        notes_.push_back(b);
      }
    }
    // Given rates against the samples' differences: the mean of the two
    // rows' rates is the difference quotient up to O(h^2) for a smooth
    // motion, far from it for a sign or unit slip.
    // Not with smoothing: noisy samples' differences are noisier still.
    if (given_rates_ && smoothing == 0) {
      double worst = 0, scale = 0;
      int at = 1;
      for (int i = 1; i < n; ++i) {
        const double h = t_[i] - t_[i - 1], quotient = (value_(i, a) - value_(i - 1, a)) / h;
        const double off = std::fabs(quotient - 0.5 * (rate_(i - 1, a) + rate_(i, a)));
        scale = std::max({scale, std::fabs(quotient), std::fabs(rate_(i, a)), std::fabs(rate_(i - 1, a))});
        if (off > worst) worst = off, at = i;
      }
      if (worst > 0.1 * scale) {
        std::snprintf(b, sizeof b,
                      "%s_dot: the given rates disagree with the samples: from line %d to line %d (t = %.10g to %.10g "
                      "s) the values change at %.4g per s, the rates given there average %.4g; the given rates are "
                      "used",
                      name.c_str(), line_of[at - 1], line_of[at], t_[at - 1], t_[at],
                      (value_(at, a) - value_(at - 1, a)) / (t_[at] - t_[at - 1]),
                      0.5 * (rate_(at - 1, a) + rate_(at, a)));
        notes_.push_back(b);
      }
    }
  }
  // Natural cubic (smoothing) spline, Reinsch's form: with h_i = t_{i+1} - t_i,
  // Q (n x n-2) the second differences, R (n-2 x n-2) tridiagonal,
  //   (R + lambda Q^T Q) gamma = Q^T y,   f = y - lambda Q gamma,
  // gamma the second derivatives at the interior samples (zero at the ends).
  // lambda = 0 is the interpolating spline. The matrix is symmetric positive
  // definite and banded (5 diagonals): a sparse LDL^T costs O(n).
  curvature_.setZero(n, g.nu);
  if (n > 2) {
    const int k = n - 2;
    std::vector<double> h(n - 1);
    for (int i = 0; i + 1 < n; ++i) h[i] = t_[i + 1] - t_[i];
    Eigen::SparseMatrix<double> Q(n, k), R(k, k);
    std::vector<Eigen::Triplet<double>> tq, tr;
    for (int j = 0; j < k; ++j) {  // column j belongs to the interior sample i = j + 1
      const int i = j + 1;
      tq.emplace_back(i - 1, j, 1 / h[i - 1]);
      tq.emplace_back(i, j, -1 / h[i - 1] - 1 / h[i]);
      tq.emplace_back(i + 1, j, 1 / h[i]);
      tr.emplace_back(j, j, (h[i - 1] + h[i]) / 3);
      if (j + 1 < k) {
        tr.emplace_back(j, j + 1, h[i] / 6);
        tr.emplace_back(j + 1, j, h[i] / 6);
      }
    }
    Q.setFromTriplets(tq.begin(), tq.end());
    R.setFromTriplets(tr.begin(), tr.end());
    const Eigen::SparseMatrix<double> A = R + smoothing * Eigen::SparseMatrix<double>(Q.transpose() * Q);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success) throw std::runtime_error(path + ": the spline system could not be factorized");
    const Eigen::MatrixXd gamma = ldlt.solve(Eigen::MatrixXd(Q.transpose() * value_));
    if (smoothing > 0) {
      const Eigen::MatrixXd f = value_ - smoothing * (Q * gamma);
      smoothing_residual_ = (f - value_).cwiseAbs().maxCoeff();
      value_ = f;
    }
    curvature_.middleRows(1, k) = gamma;
  }
  // Finite samples can still give a spline whose rates or accelerations
  // overflow (times 1e-300 s apart, or values near 1e308): said here, with
  // the line, rather than as a coordinate that is "not finite" later.
  Eigen::VectorXd a, ad, add;
  for (int i = 0; i < n; ++i) {
    sample(t_[i], a, ad, add);
    if (a.allFinite() && ad.allFinite() && add.allFinite()) continue;
    std::snprintf(b, sizeof b,
                  ": the spline through the samples is not finite at t = %.6g s (its %s; the shortest time step is "
                  "%.3g s): the samples are too close in time or too large for double precision",
                  t_[i], !curvature_.row(i).allFinite() ? "second derivatives" : !ad.allFinite() ? "rates" : "values",
                  shortest);
    throw std::runtime_error(path + ":" + std::to_string(line_of[i]) + b);
  }
}

Eigen::VectorXd ActuatorTrajectory::value(double t) const {
  Eigen::VectorXd a, ad, add;
  sample(t, a, ad, add);
  return a;
}

void ActuatorTrajectory::sample(double t, Eigen::VectorXd& a, Eigen::VectorXd& ad, Eigen::VectorXd& add) const {
  if (!(t >= t_.front() - 1e-12 && t <= t_.back() + 1e-12))
    throw std::invalid_argument("trajectory: t = " + std::to_string(t) + " is outside [" + std::to_string(t_.front()) +
                                ", " + std::to_string(t_.back()) + "]");
  // The segment [t_{k-1}, t_k] holding t: the first k >= 1 with t_k >= t
  // (the last segment past the end), by bisection: a row-by-row scan made a
  // 160000-row file take 12 s.
  const std::size_t k = static_cast<std::size_t>(std::lower_bound(t_.begin() + 1, t_.end() - 1, t) - t_.begin());
  const double h = t_[k] - t_[k - 1], A = (t_[k] - t) / h, B = 1 - A;
  const int nu = static_cast<int>(value_.cols());
  a.resize(nu);
  ad.resize(nu);
  add.resize(nu);
  for (int j = 0; j < nu; ++j) {
    const double y0 = value_(k - 1, j), y1 = value_(k, j), m0 = curvature_(k - 1, j), m1 = curvature_(k, j);
    a[j] = A * y0 + B * y1 + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6;
    ad[j] = (y1 - y0) / h - (3 * A * A - 1) / 6 * h * m0 + (3 * B * B - 1) / 6 * h * m1;
    add[j] = A * m0 + B * m1;
    // Given derivatives win; between samples they are interpolated linearly.
    if (given_rates_) ad[j] = A * rate_(k - 1, j) + B * rate_(k, j);
    if (given_accelerations_) add[j] = A * acceleration_(k - 1, j) + B * acceleration_(k, j);
  }
}

}  // namespace hybridyn
