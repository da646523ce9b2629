// Generated from puma560.yaml (sha256 f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// Sizes, names and parameter order of model 'puma560' (PUMA 560 serial 6R arm (Armstrong, Khatib & Burdick 1986 link data)).
// Every function has the one signature
//   void f(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// q, qd, qdd: coordinates, rates, accelerations (nq each, SI units, coordinate order below);
// p: parameters (np, parameter order below) followed by the nparameter_terms values parameter_terms computes from them
// (evaluation_parameters() below; parameter_checks and parameter_terms read the np alone);
// out: caller-owned, filled completely, overlapping no input. Matrices are row-major. No allocation, no exceptions.
#pragma once

#include <limits>

#include "../hybridyn_generated_model.hpp"

namespace hybridyn_puma560 {

inline constexpr const char* model_name = "puma560";
inline constexpr const char* model_file = "puma560.yaml";
inline constexpr const char* model_sha256 = "f673d2525ee22602f6983d52f9bede481705b69ee40add1b1597e611adb2187f";
inline constexpr bool parameters_baked = false;
inline constexpr int nq = 6;  // generalized coordinates
inline constexpr int nc = 0;  // holonomic constraint equations
inline constexpr int np = 37;  // parameters
inline constexpr int nu = 6;  // actuated coordinates
inline constexpr int npoints = 0;
inline constexpr int nframes = 6;
inline constexpr int nderived = 0;
inline constexpr int njacobians = 1;  // frames with generated Jacobians

inline constexpr const char* coordinate_names[] = {"q1", "q2", "q3", "q4", "q5", "q6"};
inline constexpr const char* coordinate_units[] = {"rad", "rad", "rad", "rad", "rad", "rad"};
// Indices into q of the actuated coordinates, and the effort acting on each.
inline constexpr int actuated_coordinates[] = {0, 1, 2, 3, 4, 5};
inline constexpr const char* effort_names[] = {"T1", "T2", "T3", "T4", "T5", "T6"};
inline constexpr const char* parameter_names[] = {"d2", "a2", "d3", "a3", "d4", "m1", "m2", "m3", "m4", "m5", "m6", "r2x", "r2y", "r2z", "r3y", "r3z", "r4z", "r6z", "I1xx", "I1yy", "I1zz", "I2xx", "I2yy", "I2zz", "I3xx", "I3yy", "I3zz", "I4xx", "I4yy", "I4zz", "I5xx", "I5yy", "I5zz", "I6xx", "I6yy", "I6zz", "g"};
inline constexpr const char* parameter_units[] = {"m", "m", "m", "m", "m", "kg", "kg", "kg", "kg", "kg", "kg", "m", "m", "m", "m", "m", "m", "m", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "kg*m^2", "m/s^2"};
// Values from the model file (SI), in parameter order.
inline constexpr double parameter_defaults[] = {0.24349999999999999, 0.43180000000000002, -0.093399999999999997, -0.020299999999999999, 0.43309999999999998, 0.0, 17.399999999999999, 4.7999999999999998, 0.81999999999999995, 0.34000000000000002, 0.089999999999999997, 0.068000000000000005, 0.0060000000000000001, -0.016, -0.070000000000000007, 0.014, -0.019, 0.032000000000000001, 0.17499999999999999, 0.17499999999999999, 0.34999999999999998, 0.13, 0.52400000000000002, 0.53900000000000003, 0.066000000000000003, 0.012500000000000001, 0.066000000000000003, 0.0018, 0.0018, 0.0012999999999999999, 0.00029999999999999997, 0.00029999999999999997, 0.00040000000000000002, 0.00014999999999999999, 0.00014999999999999999, 4.0000000000000003e-05, 9.8100000000000005};
// The values each parameter may take (the model file's range; infinite bounds where none is given),
// and whether each bound is excluded.
inline constexpr double parameter_lower[] = {-std::numeric_limits<double>::infinity(), 0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double parameter_upper[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr bool parameter_lower_open[] = {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr bool parameter_upper_open[] = {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr const char* parameter_ranges[] = {"", "(0, inf)", "", "", "(0, inf)", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", ""};
// The model's reference pose projected onto the constraints (Gauss-Newton), an assembled pose.
inline constexpr double reference_pose[] = {0.29999999999999999, -0.59999999999999998, 0.90000000000000002, 0.40000000000000002, 0.69999999999999996, -0.5};
inline constexpr const char* constraint_names[] = {nullptr};
inline constexpr const char* point_names[] = {nullptr};
inline constexpr const char* frame_names[] = {"link1", "link2", "link3", "link4", "link5", "link6"};
inline constexpr const char* derived_names[] = {nullptr};
inline constexpr const char* jacobian_frames[] = {"link6"};
// The tool frame (outputs.tool): its index among the frames and among the Jacobian frames, -1 if none.
inline constexpr int tool_frame = 5;
inline constexpr int tool_jacobian = 0;
// Whether each coordinate is an angle (unit rad): it wraps, 2 pi apart is the same pose.
inline constexpr bool coordinate_is_angle[] = {true, true, true, true, true, true};
// The model file's limits of each coordinate (limits:, a URDF joint's <limit>), infinite where none is
// given: lower and upper bound, largest |rate|, largest |effort|.
inline constexpr double coordinate_lower[] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double coordinate_upper[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double velocity_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double effort_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
// The frame tree: each frame's parent among the frames (-1: world), where its elementary transforms
// start in transform_amounts (nframes + 1 offsets), and their kinds: 0 rot_x, 1 rot_y, 2 rot_z,
// 3 trans_x, 4 trans_y, 5 trans_z, applied left to right (T = T_parent T_1 T_2 ...); each point's frame.
inline constexpr int ntransforms = 24;
inline constexpr int frame_parents[] = {-1, 0, 1, 2, 3, 4};
inline constexpr int frame_transform_offsets[] = {0, 4, 8, 12, 16, 20, 24};
inline constexpr int transform_kinds[] = {0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5};
inline constexpr int point_frames[] = {-1};
// Whether the constraints depend on each coordinate (the closed loops' coordinates).
inline constexpr bool loop_coordinates[] = {false, false, false, false, false, false};
// Whether constraint i depends on coordinate j, nc x nq row-major.
inline constexpr bool constraint_dependence[] = {false};
// The coordinates' reference values in the model file, before the projection onto the constraints
// (the runtime projects them again when a parameter the constraints depend on changes).
inline constexpr double coordinate_references[] = {0.29999999999999999, -0.59999999999999998, 0.90000000000000002, 0.40000000000000002, 0.69999999999999996, -0.5};
// Whether the constraints depend on each parameter, in parameter order.
inline constexpr bool constraint_parameters[] = {false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false};
// The model file's rules on parameter values (as hybridyn-gen applies them), for the runtime to apply to
// the values in use: kind, subject, offset and size into parameter_checks' out, then the first entry and
// the count in parameter_check_parameters of the parameters those values depend on.
inline constexpr int nparameter_checks = 12;
inline constexpr int nparameter_check_values = 60;  // parameter_checks' out
// Parameter-only values the functions read as p[np + k] (parameter_terms' out), computed once per parameter set.
inline constexpr int nparameter_terms = 27;
inline constexpr int nevaluation_parameters = np + nparameter_terms;  // the p the functions read
inline constexpr int parameter_check_parameters[] = {5, 18, 19, 20, 6, 21, 22, 23, 7, 24, 25, 26, 8, 27, 28, 29, 9, 30, 31, 32, 10, 33, 34, 35};
inline constexpr hybridyn::ParameterCheck parameter_check_table[] = {
    {hybridyn::ParameterCheckKind::Mass, "link1_body", 0, 1, 0, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link1_body", 1, 9, 1, 3},
    {hybridyn::ParameterCheckKind::Mass, "link2_body", 10, 1, 4, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link2_body", 11, 9, 5, 3},
    {hybridyn::ParameterCheckKind::Mass, "link3_body", 20, 1, 8, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link3_body", 21, 9, 9, 3},
    {hybridyn::ParameterCheckKind::Mass, "link4_body", 30, 1, 12, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link4_body", 31, 9, 13, 3},
    {hybridyn::ParameterCheckKind::Mass, "link5_body", 40, 1, 16, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link5_body", 41, 9, 17, 3},
    {hybridyn::ParameterCheckKind::Mass, "link6_body", 50, 1, 20, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link6_body", 51, 9, 21, 3}};

// Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// out: 0 x 1.
void constraints(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// out: 0 x 6.
void constraint_jacobian(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// out: 0 x 1.
void constraint_bias(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// out: 6 x 6.
void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// out: 6 x 1.
void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// out: 6 x 1.
void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// out: 6 x 1.
void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// out: 6 x 1.
void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// out: 48 x 1.
void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// out: 1 x 1.
void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// out: 1 x 1.
void potential_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// out: 0 x 3.
void points(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// out: 6 x 12.
void frames(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// out: 0 x 1.
void derived(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// out: 0 x 1.
void derived_rates(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// World Jacobians of the model's Jacobian frames, (nj*6) x nq, row-major: rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of the origin, of frame k, in world. Reads q only (qd, qdd may be null).
// out: 6 x 6.
void frame_jacobians(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Acceleration biases Jdot qd of the Jacobian frames, nj x 6: angular then linear, world. Reads q, qd.
// out: 1 x 6.
void frame_biases(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// out: 24 x 1.
void transform_amounts(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// out: 0 x 3.
void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.
// out: 6 x 1.
void friction_forces(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// out: 60 x 1.
void parameter_checks(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// out: 27 x 1.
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

}  // namespace hybridyn_puma560
