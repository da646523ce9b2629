// A trajectory of the actuated coordinates read from a CSV file: a column
// `t` (s, increasing), one column per actuated coordinate named as in the
// model, and optionally `<name>_dot` and `<name>_ddot` columns with their
// rates and accelerations. Where those are absent they come from a natural
// cubic spline (C2, zero acceleration at the ends): with smoothing = 0 it
// interpolates the samples (exact for cubic motions with zero end
// accelerations); with smoothing = lambda > 0 it is the smoothing spline
// (Reinsch) minimizing, per coordinate,
//   sum_i (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt,
// which filters measurement noise. lambda has units of s^3 (with y in the
// coordinate's units); lambda -> inf gives the least-squares straight line.
// How far the smoothed curve departs from the samples is given by
// smoothing_residual(): choose lambda so that it matches the noise level.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model.hpp"

namespace hybridyn {

class ActuatorTrajectory {
 public:
  // Throws std::runtime_error naming the file, the line and what was
  // expected (a missing column, a value that is not a finite number, t not
  // increasing, fewer than 2 rows).
  // smoothing: lambda >= 0 (see above; 0 interpolates), std::invalid_argument otherwise.
  ActuatorTrajectory(const Model& m, const std::string& csv_path, double smoothing = 0.0);

  const std::vector<double>& times() const { return t_; }
  double start() const { return t_.front(); }
  double end() const { return t_.back(); }
  // Values, rates and accelerations (nu each, effort order) at t in [start, end].
  void sample(double t, Eigen::VectorXd& a, Eigen::VectorXd& ad, Eigen::VectorXd& add) const;
  // Only the values (nu) at t.
  Eigen::VectorXd value(double t) const;
  // The largest |y_i - f(t_i)| over samples and coordinates (0 when interpolating).
  double smoothing_residual() const { return smoothing_residual_; }
  // What the reader changed or doubts, one sentence each (the command line
  // prints them as NOTEs): an angle column unwrapped where it stepped by more
  // than pi between rows (read modulo 2 pi), given rates that disagree with
  // the samples' differences by more than a tenth of their scale, the
  // columns not read (a misspelt theta1_ddot, a passive coordinate's).
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  std::vector<double> t_;
  Eigen::MatrixXd value_, rate_, acceleration_;  // rows: samples, columns: actuated coordinates
  Eigen::MatrixXd curvature_;                    // the spline's second derivatives at the samples
  bool given_rates_ = false, given_accelerations_ = false;
  double smoothing_residual_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace hybridyn
