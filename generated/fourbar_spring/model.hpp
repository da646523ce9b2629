// Generated from fourbar_spring.yaml (sha256 9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// Sizes, names and parameter order of model 'fourbar_spring' (planar four-bar with a spring-damper to the ground and a crank torque).
// Every function has the one signature
//   void f(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// q, qd, qdd: coordinates, rates, accelerations (nq each, SI units, coordinate order below);
// p: parameters (np, parameter order below) followed by the nparameter_terms values parameter_terms computes from them
// (evaluation_parameters() below; parameter_checks and parameter_terms read the np alone);
// out: caller-owned, filled completely, overlapping no input. Matrices are row-major. No allocation, no exceptions.
#pragma once

#include <limits>

#include "../hybridyn_generated_model.hpp"

namespace hybridyn_fourbar_spring {

inline constexpr const char* model_name = "fourbar_spring";
inline constexpr const char* model_file = "fourbar_spring.yaml";
inline constexpr const char* model_sha256 = "9ae50f91707e0f851466c42825dd91122c26fe549a0a2c6386e52bd5c628f22b";
inline constexpr bool parameters_baked = false;
inline constexpr int nq = 3;  // generalized coordinates
inline constexpr int nc = 2;  // holonomic constraint equations
inline constexpr int np = 19;  // parameters
inline constexpr int nu = 1;  // actuated coordinates
inline constexpr int npoints = 4;
inline constexpr int nframes = 3;
inline constexpr int nderived = 0;
inline constexpr int njacobians = 0;  // frames with generated Jacobians

inline constexpr const char* coordinate_names[] = {"theta1", "theta2", "theta3"};
inline constexpr const char* coordinate_units[] = {"rad", "rad", "rad"};
// Indices into q of the actuated coordinates, and the effort acting on each.
inline constexpr int actuated_coordinates[] = {0};
inline constexpr const char* effort_names[] = {"T1"};
inline constexpr const char* parameter_names[] = {"l0", "l1", "l2", "l3", "m1", "m2", "m3", "g", "xa", "ya", "ks", "ls", "cs", "T0", "Ta", "w", "Fx", "Fy", "Tr"};
inline constexpr const char* parameter_units[] = {"m", "m", "m", "m", "kg", "kg", "kg", "m/s^2", "m", "m", "N/m", "m", "N*s/m", "N*m", "N*m", "rad/s", "N", "N", "N*m"};
// Values from the model file (SI), in parameter order.
inline constexpr double parameter_defaults[] = {0.29999999999999999, 0.10000000000000001, 0.34999999999999998, 0.20000000000000001, 0.5, 1.0, 0.80000000000000004, 9.8100000000000005, 0.14999999999999999, 0.34999999999999998, 200.0, 0.14999999999999999, 2.0, 0.5, 0.0, 2.0, 0.0, 0.0, 0.0};
// The values each parameter may take (the model file's range; infinite bounds where none is given),
// and whether each bound is excluded.
inline constexpr double parameter_lower[] = {0.0, 0.0, 0.0, 0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double parameter_upper[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr bool parameter_lower_open[] = {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr bool parameter_upper_open[] = {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr const char* parameter_ranges[] = {"(0, inf)", "(0, inf)", "(0, inf)", "(0, inf)", "", "", "", "", "", "", "", "", "", "", "", "", "", "", ""};
// The model's reference pose projected onto the constraints (Gauss-Newton), an assembled pose.
inline constexpr double reference_pose[] = {1.5708, -1.2909853804466258, 1.3878425878277036};
inline constexpr const char* constraint_names[] = {"loop_x", "loop_y"};
inline constexpr const char* point_names[] = {"coupler_end", "rocker_end", "coupler_mid", "anchor"};
inline constexpr const char* frame_names[] = {"crank", "coupler", "rocker"};
inline constexpr const char* derived_names[] = {nullptr};
inline constexpr const char* jacobian_frames[] = {nullptr};
// The force elements (forces:), whose generalized forces applied_forces sums.
inline constexpr int nforces = 4;
inline constexpr const char* force_names[] = {"spring", "drive", "tip_load", "rocker_torque"};
// The tool frame (outputs.tool): its index among the frames and among the Jacobian frames, -1 if none.
inline constexpr int tool_frame = -1;
inline constexpr int tool_jacobian = -1;
// Whether each coordinate is an angle (unit rad): it wraps, 2 pi apart is the same pose.
inline constexpr bool coordinate_is_angle[] = {true, true, true};
// The model file's limits of each coordinate (limits:, a URDF joint's <limit>), infinite where none is
// given: lower and upper bound, largest |rate|, largest |effort|.
inline constexpr double coordinate_lower[] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double coordinate_upper[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double velocity_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double effort_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
// The frame tree: each frame's parent among the frames (-1: world), where its elementary transforms
// start in transform_amounts (nframes + 1 offsets), and their kinds: 0 rot_x, 1 rot_y, 2 rot_z,
// 3 trans_x, 4 trans_y, 5 trans_z, applied left to right (T = T_parent T_1 T_2 ...); each point's frame.
inline constexpr int ntransforms = 9;
inline constexpr int frame_parents[] = {-1, 0, -1};
inline constexpr int frame_transform_offsets[] = {0, 1, 5, 9};
inline constexpr int transform_kinds[] = {2, 0, 3, 2, 5, 0, 3, 2, 5};
inline constexpr int point_frames[] = {1, 2, 1, -1};
// Whether the constraints depend on each coordinate (the closed loops' coordinates).
inline constexpr bool loop_coordinates[] = {true, true, true};
// Whether constraint i depends on coordinate j, nc x nq row-major.
inline constexpr bool constraint_dependence[] = {true, true, true, true, true, true};
// The coordinates' reference values in the model file, before the projection onto the constraints
// (the runtime projects them again when a parameter the constraints depend on changes).
inline constexpr double coordinate_references[] = {1.5708, -1.27, 1.3999999999999999};
// Whether the constraints depend on each parameter, in parameter order.
inline constexpr bool constraint_parameters[] = {true, true, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false};
// The model file's rules on parameter values (as hybridyn-gen applies them), for the runtime to apply to
// the values in use: kind, subject, offset and size into parameter_checks' out, then the first entry and
// the count in parameter_check_parameters of the parameters those values depend on.
inline constexpr int nparameter_checks = 7;
inline constexpr int nparameter_check_values = 33;  // parameter_checks' out
// Parameter-only values the functions read as p[np + k] (parameter_terms' out), computed once per parameter set.
inline constexpr int nparameter_terms = 7;
inline constexpr int nevaluation_parameters = np + nparameter_terms;  // the p the functions read
inline constexpr int parameter_check_parameters[] = {4, 1, 4, 5, 2, 5, 6, 3, 6, 10, 11, 12};
inline constexpr hybridyn::ParameterCheck parameter_check_table[] = {
    {hybridyn::ParameterCheckKind::Mass, "crank_link", 0, 1, 0, 1},
    {hybridyn::ParameterCheckKind::Inertia, "crank_link", 1, 9, 1, 2},
    {hybridyn::ParameterCheckKind::Mass, "coupler_link", 10, 1, 3, 1},
    {hybridyn::ParameterCheckKind::Inertia, "coupler_link", 11, 9, 4, 2},
    {hybridyn::ParameterCheckKind::Mass, "rocker_link", 20, 1, 6, 1},
    {hybridyn::ParameterCheckKind::Inertia, "rocker_link", 21, 9, 7, 2},
    {hybridyn::ParameterCheckKind::SpringCoefficients, "spring", 30, 3, 9, 3}};

// Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// out: 2 x 1.
void constraints(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// out: 2 x 3.
void constraint_jacobian(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// out: 2 x 1.
void constraint_bias(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// out: 3 x 3.
void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// out: 3 x 1.
void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// out: 3 x 1.
void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// out: 3 x 1.
void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// out: 9 x 1.
void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// out: 23 x 1.
void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// out: 1 x 1.
void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// out: 1 x 1.
void potential_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// out: 4 x 3.
void points(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// out: 3 x 12.
void frames(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// out: 0 x 1.
void derived(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// out: 0 x 1.
void derived_rates(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// World Jacobians of the model's Jacobian frames, (nj*6) x nq, row-major: rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of the origin, of frame k, in world. Reads q only (qd, qdd may be null).
// out: 0 x 3.
void frame_jacobians(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Acceleration biases Jdot qd of the Jacobian frames, nj x 6: angular then linear, world. Reads q, qd.
// out: 0 x 6.
void frame_biases(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// out: 9 x 1.
void transform_amounts(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// out: 4 x 3.
void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.
// out: 3 x 1.
void friction_forces(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Generalized forces Q(q, qd, t) of all force elements together (springs -dU/dq - c ldot dl/dq, generalized forces, point forces (dp/dq)^T F, body torques J_w^T tau). out[j]. Reads q, qd, t.
// out: 3 x 1.
void applied_forces(const double* q, const double* qd, double t, const double* p, double* out) noexcept;
// The springs' and their dampers' part of applied_forces, -(k (l - l0) + c ldot) dl/dq, N or N m. out[j]. Reads q, qd (t unused).
// out: 3 x 1.
void spring_forces(const double* q, const double* qd, double t, const double* p, double* out) noexcept;
// Potential energy of the springs, sum 1/2 k (l - l0)^2, J. out[0]. Reads q only (qd may be null).
// out: 1 x 1.
void spring_energy(const double* q, const double* qd, double t, const double* p, double* out) noexcept;
// Power dissipated by the springs' dampers, sum c ldot^2 >= 0, W. out[0]. Reads q, qd.
// out: 1 x 1.
void damping_power(const double* q, const double* qd, double t, const double* p, double* out) noexcept;
// Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// out: 33 x 1.
void parameter_checks(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// out: 7 x 1.
void parameter_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// inverse_dynamics_terms for hybridyn::kLanes samples at once, arrays interleaved by lane (x[i * kLanes + l]).
void inverse_dynamics_terms_lanes(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// dynamics_terms for hybridyn::kLanes samples at once, arrays interleaved by lane (x[i * kLanes + l]).
void dynamics_terms_lanes(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Forward dynamics' KKT factorization, solve and refinement for this model's sparsity
// (hybridyn::GeneratedKktFunction), one sample and kLanes samples.
unsigned kkt_factor_and_solve(const double* A, const double* B, const double* rhs, double* Q, double* Lt, double* inverse_pivot, double* x) noexcept;
unsigned kkt_factor_and_solve_lanes(const double* A, const double* B, const double* rhs, double* Q, double* Lt, double* inverse_pivot, double* x) noexcept;

// The p the functions read (nevaluation_parameters): the np parameters, then their parameter terms.
// Call it once per parameter set, not per sample.
inline void evaluation_parameters(const double* parameters, double* p) noexcept {
  for (int i = 0; i < np; ++i) p[i] = parameters[i];
  parameter_terms(nullptr, nullptr, nullptr, parameters, p + np);
}

// Everything above, for the runtime.
extern const hybridyn::GeneratedModel model;

}  // namespace hybridyn_fourbar_spring
