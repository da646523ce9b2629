#pragma once
// Levenberg-Marquardt on a system of equations e(q) = 0 in some of a model's
// coordinates (the tool inverse kinematics of any model, and the 3PRS-RRP's
// inverse kinematics on its own unknowns): Gauss-Newton steps where the
// Jacobian A = de/dz of the unknowns z is regular, damped ones where it is not
// (a singular pose, a seed far away). Each step solves
//   (A^T A + mu I) dz = A^T e,
// scaled down to 0.2 (m or rad) in its largest entry, and is taken only if
// it lowers max |e|; mu falls tenfold after a step taken (not below 1e-15)
// and grows tenfold for each step refused, 30 times at the most. It stops at
// rounding level (max |e| <= 1e-15: the coordinates are then as good as the
// conditioning allows), after max_iterations, or when no step lowers the
// error; the caller compares the error with its tolerance.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace hybridyn {

struct LevenbergMarquardtResult {
  int iterations = 0;
  double error = 0;  // max |e(q)| at the returned q
};

// q: the coordinates, from the seed to the solution (in place). e: the
// residual (its size is the number of equations). A: e's Jacobian in the
// unknowns (equations x unknowns). residual(q, out) writes e(q) to out and
// returns max |out|; jacobian(q) fills A at q; step(q, dz, out) writes q with
// the step dz taken off its unknowns to out.
template <class Residual, class Jacobian, class Step>
LevenbergMarquardtResult levenberg_marquardt(Eigen::VectorXd& q, Eigen::VectorXd& e, Eigen::MatrixXd& A,
                                             int max_iterations, Residual&& residual, Jacobian&& jacobian,
                                             Step&& step) {
  const Eigen::Index n = A.cols();
  LevenbergMarquardtResult r;
  Eigen::VectorXd trial(e.size()), qn(q.size());
  double mu = 1e-6;
  r.error = residual(q, e);
  for (r.iterations = 0; r.iterations < max_iterations && std::isfinite(r.error) && r.error > 1e-15; ++r.iterations) {
    jacobian(q);
    const Eigen::MatrixXd H = A.transpose() * A;
    const Eigen::VectorXd g = A.transpose() * e;
    bool improved = false;
    for (int k = 0; k < 30 && !improved; ++k) {
      Eigen::VectorXd dz = (H + mu * Eigen::MatrixXd::Identity(n, n)).ldlt().solve(g);
      const double big = dz.cwiseAbs().maxCoeff();
      if (big > 0.2) dz *= 0.2 / big;
      step(q, dz, qn);
      const double en = residual(qn, trial);
      if (std::isfinite(en) && en < r.error) {
        q = qn;
        e = trial;
        r.error = en;
        mu = std::max(mu / 10, 1e-15);
        improved = true;
      } else {
        mu *= 10;
      }
    }
    if (!improved) break;
  }
  return r;
}

}  // namespace hybridyn
