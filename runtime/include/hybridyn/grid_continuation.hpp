// Sampling a model over a grid of two of its coordinates by continuation: the
// two axis coordinates and a set of fixed coordinates are prescribed, the
// remaining loop coordinates (as many as constraints) are solved from
// Gamma(q) = 0 by Newton, each sample seeded with its neighbour's solution so
// that the whole grid stays in the assembly mode of the start pose. At each
// reachable sample: sigma_min/sigma_max of the forward (J_p) and inverse (J_a)
// blocks of J and the efforts that hold the mechanism still (inverse dynamics
// at zero rates, with gravity).
//
// Order, and why the result does not depend on the number of threads: first
// the "spine", the column of samples with axis 2 nearest the start pose,
// walked outward from the start pose on one thread; then every row (one value
// of axis 1) walked outward from its spine sample, the rows spread over a
// WorkerPool. Each sample's seed is fixed by this order alone.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <functional>
#include <vector>

#include "assembly.hpp"
#include "conditioning.hpp"
#include "generated_terms.hpp"
#include "inverse_dynamics.hpp"
#include "model.hpp"
#include "worker_pool.hpp"

namespace hybridyn {

// Which coordinates a prescribed-pose solve holds and which it solves.
struct PrescribedPose {
  std::vector<int> prescribed;  // held at their values in q (the axes and the fixed coordinates)
  std::vector<int> unknowns;    // the other coordinates the constraints depend on: nc of them
};
// Throws std::invalid_argument naming the coordinates when the unknowns are
// not exactly nc (the solve must be square to have isolated solutions).
PrescribedPose prescribed_pose(const Model& m, const std::vector<int>& prescribed);

struct PrescribedPoseWorkspace {
  explicit PrescribedPoseWorkspace(const Model& m);
  Eigen::VectorXd G;
  RowMatrix J;
  SmallMatrix A;
  SmallVector dq, x, y, z;
  Eigen::PartialPivLU<SmallMatrix> lu;
};

struct PrescribedPoseOptions {
  double tolerance = 1e-13;  // on max |Gamma_i|
  int max_iterations = 40;
  double max_step = 0.2;     // largest change of one unknown per iteration: stays in the seed's mode
  double max_condition = kMaxCondition;  // the unknowns' block of J beyond this: no isolated solution
};

// Damped Newton on the unknowns of p, from the seed q (its prescribed entries
// are the prescribed values). Returns true and the solution in q, or false
// (q is then unspecified) where it does not converge: the prescribed values
// are out of reach, or at a singularity of the unknowns' block. Allocates nothing.
bool solve_prescribed_pose(const Model& m, const PrescribedPose& p, Eigen::Ref<Eigen::VectorXd> q,
                           PrescribedPoseWorkspace& ws, const PrescribedPoseOptions& options = {},
                           double* residual = nullptr);

// One grid axis: count values from first to last (count 1: first only). An
// axis 2 of coordinate -1 and count 1 makes the grid a sweep along axis 1
// alone (a mechanism of one degree of freedom in its loops).
struct GridAxis {
  int coordinate = -1;
  double first = 0, last = 0;
  int count = 1;
  double value(int i) const { return count > 1 ? first + (last - first) * i / (count - 1) : first; }
};

struct GridSamplingOptions {
  PrescribedPoseOptions solve;
  bool static_efforts = true;  // inverse dynamics at zero rates at every reachable sample
  // Optional: called with each converged solution and the worker's index; may
  // move it to another solution of the same prescribed values (a robot's own
  // branch, e.g. the 3PRS-RRP's smaller stroke roots, which a continuation
  // across an unreachable gap can miss) and returns false to reject it.
  // Must not allocate.
  std::function<bool(Eigen::Ref<Eigen::VectorXd> q, int worker)> complete;
  // Called after each row, from the worker that finished it (serialized).
  std::function<void(int rows_done, int rows)> progress;
  // The output's inverse test at each sample (singularity_analysis.hpp,
  // OutputConditioning::ratio) for a model with a tool frame: on its origin
  // alone with tool_position_only. sample_grid counts the generic null
  // directions at the start pose (output_generic_nullity);
  // evaluate_grid_sample takes them from output_nullity (-1: not computed).
  bool tool_position_only = false;
  int output_nullity = -1;
};

// Sample (i, j) is axis 1's value i and axis 2's value j, at index i * axis2.count + j.
struct GridSamples {
  GridAxis axis1, axis2;
  std::vector<int> fixed;               // the other prescribed coordinates
  std::vector<unsigned char> reachable;  // 1 where the solve converged
  Eigen::MatrixXd q;                    // nq x samples (NaN where unreachable)
  std::vector<double> forward_ratio, inverse_ratio;  // sigma_min/sigma_max of J_p, J_a (NaN where unreachable)
  // The output's ratio (NaN where unreachable or without a tool frame), and
  // the generic null directions it assumes (-1 without a tool frame).
  std::vector<double> output_ratio;
  int output_nullity = -1;
  std::vector<double> residual;         // max |Gamma| at the solution
  Eigen::MatrixXd efforts;              // nu x samples: static efforts (NaN where unreachable or singular)
  int samples() const { return axis1.count * axis2.count; }
  int index(int i, int j) const { return i * axis2.count + j; }
};

// start: a complete, assembled pose whose fixed and seed values are used (the
// axis values are replaced). Throws std::invalid_argument for bad axes (the
// same coordinate twice, a coordinate both an axis and fixed, non-square solve)
// and KinematicsError when the start pose itself does not assemble.
GridSamples sample_grid(const Model& m, const Eigen::Ref<const Eigen::VectorXd>& start, const GridAxis& axis1,
                        const GridAxis& axis2, const std::vector<int>& fixed, WorkerPool& pool,
                        const GridSamplingOptions& options = {});

// What one worker needs for a sample, allocated once per worker.
struct GridSampleWorkspace {
  explicit GridSampleWorkspace(const Model& m);
  PrescribedPoseWorkspace solve;
  CoordinateRoles roles;
  SmallMatrix block;
  Eigen::JacobiSVD<SmallMatrix> svd;
  Eigen::VectorXd zero;
  InverseDynamicsWorkspace dynamics;
  InverseDynamicsResult held;
  int worker = 0;  // its index in the pool, passed to GridSamplingOptions::complete
  // The output's test (a model with a tool frame): the frame Jacobians, S
  // for the whole twist and for the origin alone, and their SVDs (values only).
  RowMatrix frames;
  Eigen::MatrixXd output_pose, output_position;
  Eigen::JacobiSVD<Eigen::MatrixXd> output_pose_svd, output_position_svd;
};
// sigma_min/sigma_max of the columns cols of J (1 for no columns). Allocates nothing.
double block_sigma_ratio(const RowMatrix& J, const std::vector<int>& cols, GridSampleWorkspace& ws);
// One sample: solves q in place from its seed, then the measures (and, with
// output_ratio and options.output_nullity >= 0 on a model with a tool frame,
// the output's ratio; else NaN). Returns false where unreachable. Allocates
// nothing (apart from a refusal of the inverse dynamics at an exactly
// singular sample, reported as NaN efforts).
bool evaluate_grid_sample(const Model& m, const PrescribedPose& p, Eigen::Ref<Eigen::VectorXd> q,
                          GridSampleWorkspace& ws, const GridSamplingOptions& options, double& forward_ratio,
                          double& inverse_ratio, double& residual, Eigen::Ref<Eigen::VectorXd> efforts,
                          double* output_ratio = nullptr);

}  // namespace hybridyn
