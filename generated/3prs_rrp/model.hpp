// Generated from 3prs_rrp.yaml (sha256 f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
// Sizes, names and parameter order of model '3prs_rrp' (3PRS-RRP hybrid robot (3PRS parallel platform carrying an RRP arm)).
// Every function has the one signature
//   void f(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// q, qd, qdd: coordinates, rates, accelerations (nq each, SI units, coordinate order below);
// p: parameters (np, parameter order below) followed by the nparameter_terms values parameter_terms computes from them
// (evaluation_parameters() below; parameter_checks and parameter_terms read the np alone);
// out: caller-owned, filled completely, overlapping no input. Matrices are row-major. No allocation, no exceptions.
#pragma once

#include <limits>

#include "../hybridyn_generated_model.hpp"

namespace hybridyn_3prs_rrp {

inline constexpr const char* model_name = "3prs_rrp";
inline constexpr const char* model_file = "3prs_rrp.yaml";
inline constexpr const char* model_sha256 = "f53250a88d3348130415d8dafaf9157f272053bf575ff97871c813b0a34c8076";
inline constexpr bool parameters_baked = false;
inline constexpr int nq = 12;  // generalized coordinates
inline constexpr int nc = 6;  // holonomic constraint equations
inline constexpr int np = 26;  // parameters
inline constexpr int nu = 6;  // actuated coordinates
inline constexpr int npoints = 8;
inline constexpr int nframes = 53;
inline constexpr int nderived = 12;
inline constexpr int njacobians = 2;  // frames with generated Jacobians

inline constexpr const char* coordinate_names[] = {"d15", "d25", "d35", "alpha", "beta", "gamma", "qx", "qy", "qz", "theta13", "theta14", "s15"};
inline constexpr const char* coordinate_units[] = {"m", "m", "m", "rad", "rad", "rad", "m", "m", "m", "rad", "rad", "m"};
// Indices into q of the actuated coordinates, and the effort acting on each.
inline constexpr int actuated_coordinates[] = {0, 1, 2, 9, 10, 11};
inline constexpr const char* effort_names[] = {"F1", "F2", "F3", "T4", "T5", "F6"};
inline constexpr const char* parameter_names[] = {"psi", "r1", "r2", "a5", "a6", "d13", "d14", "r3", "m1", "G1", "m2", "G2", "m3", "m4", "G4", "m5", "G5", "m6", "G6", "g", "c_P", "c_R", "c_S", "c_13", "c_14", "c_15"};
inline constexpr const char* parameter_units[] = {"rad", "m", "m", "m", "m", "m", "m", "m", "kg", "m", "kg", "m", "kg", "kg", "m", "kg", "m", "kg", "m", "m/s^2", "N*s/m", "N*m*s", "N*m*s", "N*m*s", "N*m*s", "N*s/m"};
// Values from the model file (SI), in parameter order.
inline constexpr double parameter_defaults[] = {0.52359877559829882, 0.40000000000000002, 0.20000000000000001, 0.050000000000000003, 0.55000000000000004, 0.050000000000000003, 0.0, 0.029999999999999999, 1.1459999999999999, 0.034000000000000002, 1.034, 0.28999999999999998, 26.513999999999999, 1.464, 0.050000000000000003, 0.01, 0.012999999999999999, 0.01, 0.052999999999999999, 9.8000000000000007, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
// The values each parameter may take (the model file's range; infinite bounds where none is given),
// and whether each bound is excluded.
inline constexpr double parameter_lower[] = {0.0, 0.0, 0.0, 0.0, -std::numeric_limits<double>::infinity(), 0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double parameter_upper[] = {1.5707963267948966, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr bool parameter_lower_open[] = {true, true, true, false, true, false, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr bool parameter_upper_open[] = {true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true, true};
inline constexpr const char* parameter_ranges[] = {"(0, 1.5707963267948966)", "(0, inf)", "(0, inf)", "[0, inf)", "", "[0, inf)", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", "", ""};
// The model's reference pose projected onto the constraints (Gauss-Newton), an assembled pose.
inline constexpr double reference_pose[] = {0.064082, 0.064082, 0.064082, 0.0, 0.0, 0.0, 0.0, 0.0, 0.52559999741386687, 0.0, 0.0, 0.0};
inline constexpr const char* constraint_names[] = {"rod_length1", "rod_length2", "rod_length3", "leg_plane1", "leg_plane2", "leg_plane3"};
inline constexpr const char* point_names[] = {"B1", "C1", "B2", "C2", "B3", "C3", "q", "e"};
inline constexpr const char* frame_names[] = {"leg1_1", "leg1_2", "leg1_3", "leg1_4", "leg1_5", "leg1_6z", "leg1_6", "leg1_7z", "leg1_7", "leg1_8z", "leg1_8", "leg1_9z", "leg1_9", "leg1_10", "leg1_11", "leg1_12", "leg2_1", "leg2_2", "leg2_3", "leg2_4", "leg2_5", "leg2_6z", "leg2_6", "leg2_7z", "leg2_7", "leg2_8z", "leg2_8", "leg2_9z", "leg2_9", "leg2_10", "leg2_11", "leg2_12", "leg3_1", "leg3_2", "leg3_3", "leg3_4", "leg3_5", "leg3_6z", "leg3_6", "leg3_7z", "leg3_7", "leg3_8z", "leg3_8", "leg3_9z", "leg3_9", "leg3_10", "leg3_11", "leg3_12", "platform", "arm_13", "arm_14", "arm_15", "tool"};
inline constexpr const char* derived_names[] = {"theta16", "theta17", "theta18", "theta19", "theta26", "theta27", "theta28", "theta29", "theta36", "theta37", "theta38", "theta39"};
inline constexpr const char* jacobian_frames[] = {"tool", "platform"};
// The tool frame (outputs.tool): its index among the frames and among the Jacobian frames, -1 if none.
inline constexpr int tool_frame = 52;
inline constexpr int tool_jacobian = 0;
// Whether each coordinate is an angle (unit rad): it wraps, 2 pi apart is the same pose.
inline constexpr bool coordinate_is_angle[] = {false, false, false, true, true, true, false, false, false, true, true, false};
// The model file's limits of each coordinate (limits:, a URDF joint's <limit>), infinite where none is
// given: lower and upper bound, largest |rate|, largest |effort|.
inline constexpr double coordinate_lower[] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
inline constexpr double coordinate_upper[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double velocity_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
inline constexpr double effort_limits[] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
// The frame tree: each frame's parent among the frames (-1: world), where its elementary transforms
// start in transform_amounts (nframes + 1 offsets), and their kinds: 0 rot_x, 1 rot_y, 2 rot_z,
// 3 trans_x, 4 trans_y, 5 trans_z, applied left to right (T = T_parent T_1 T_2 ...); each point's frame.
inline constexpr int ntransforms = 178;
inline constexpr int frame_parents[] = {-1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, -1, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, -1, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, -1, 48, 49, 50, 51};
inline constexpr int frame_transform_offsets[] = {0, 4, 8, 12, 16, 20, 24, 25, 29, 30, 34, 35, 39, 40, 44, 48, 52, 56, 60, 64, 68, 72, 76, 77, 81, 82, 86, 87, 91, 92, 96, 100, 104, 108, 112, 116, 120, 124, 128, 129, 133, 134, 138, 139, 143, 144, 148, 152, 156, 162, 166, 170, 174, 178};
inline constexpr int transform_kinds[] = {0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 2, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 3, 4, 5, 1, 0, 2, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5, 0, 3, 2, 5};
inline constexpr int point_frames[] = {4, 48, 20, 48, 36, 48, 48, 52};
// Whether the constraints depend on each coordinate (the closed loops' coordinates).
inline constexpr bool loop_coordinates[] = {true, true, true, true, true, true, true, true, true, false, false, false};
// Whether constraint i depends on coordinate j, nc x nq row-major.
inline constexpr bool constraint_dependence[] = {true, false, false, true, true, true, true, true, true, false, false, false, false, true, false, true, true, true, true, true, true, false, false, false, false, false, true, true, true, true, true, true, true, false, false, false, false, false, false, false, true, true, false, true, false, false, false, false, false, false, false, true, true, true, true, true, false, false, false, false, false, false, false, true, true, true, true, true, false, false, false, false};
// The coordinates' reference values in the model file, before the projection onto the constraints
// (the runtime projects them again when a parameter the constraints depend on changes).
inline constexpr double coordinate_references[] = {0.064082, 0.064082, 0.064082, 0.0, 0.0, 0.0, 0.0, 0.0, 0.52559999999999996, 0.0, 0.0, 0.0};
// Whether the constraints depend on each parameter, in parameter order.
inline constexpr bool constraint_parameters[] = {true, true, true, true, true, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false, false};
// The model file's rules on parameter values (as hybridyn-gen applies them), for the runtime to apply to
// the values in use: kind, subject, offset and size into parameter_checks' out, then the first entry and
// the count in parameter_check_parameters of the parameters those values depend on.
inline constexpr int nparameter_checks = 44;
inline constexpr int nparameter_check_values = 100;  // parameter_checks' out
// Parameter-only values the functions read as p[np + k] (parameter_terms' out), computed once per parameter set.
inline constexpr int nparameter_terms = 47;
inline constexpr int nevaluation_parameters = np + nparameter_terms;  // the p the functions read
inline constexpr int parameter_check_parameters[] = {4, 4, 4, 8, 10, 4, 4, 10, 8, 10, 4, 4, 10, 8, 10, 4, 4, 10, 12, 2, 12, 13, 5, 13, 15, 17, 20, 21, 22, 22, 22, 20, 21, 22, 22, 22, 20, 21, 22, 22, 22, 23, 24, 25};
inline constexpr hybridyn::ParameterCheck parameter_check_table[] = {
    {hybridyn::ParameterCheckKind::Distance, "rod_length1", 0, 1, 0, 1},
    {hybridyn::ParameterCheckKind::Distance, "rod_length2", 1, 1, 1, 1},
    {hybridyn::ParameterCheckKind::Distance, "rod_length3", 2, 1, 2, 1},
    {hybridyn::ParameterCheckKind::Mass, "slider1", 3, 1, 3, 1},
    {hybridyn::ParameterCheckKind::Inertia, "slider1", 4, 9, 4, 0},
    {hybridyn::ParameterCheckKind::Mass, "rod1", 13, 1, 4, 1},
    {hybridyn::ParameterCheckKind::RodLength, "rod1", 14, 1, 5, 1},
    {hybridyn::ParameterCheckKind::RodInertia, "rod1", 15, 1, 6, 2},
    {hybridyn::ParameterCheckKind::Mass, "slider2", 16, 1, 8, 1},
    {hybridyn::ParameterCheckKind::Inertia, "slider2", 17, 9, 9, 0},
    {hybridyn::ParameterCheckKind::Mass, "rod2", 26, 1, 9, 1},
    {hybridyn::ParameterCheckKind::RodLength, "rod2", 27, 1, 10, 1},
    {hybridyn::ParameterCheckKind::RodInertia, "rod2", 28, 1, 11, 2},
    {hybridyn::ParameterCheckKind::Mass, "slider3", 29, 1, 13, 1},
    {hybridyn::ParameterCheckKind::Inertia, "slider3", 30, 9, 14, 0},
    {hybridyn::ParameterCheckKind::Mass, "rod3", 39, 1, 14, 1},
    {hybridyn::ParameterCheckKind::RodLength, "rod3", 40, 1, 15, 1},
    {hybridyn::ParameterCheckKind::RodInertia, "rod3", 41, 1, 16, 2},
    {hybridyn::ParameterCheckKind::Mass, "platform_disc", 42, 1, 18, 1},
    {hybridyn::ParameterCheckKind::Inertia, "platform_disc", 43, 9, 19, 2},
    {hybridyn::ParameterCheckKind::Mass, "link4", 52, 1, 21, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link4", 53, 9, 22, 2},
    {hybridyn::ParameterCheckKind::Mass, "link5", 62, 1, 24, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link5", 63, 9, 25, 0},
    {hybridyn::ParameterCheckKind::Mass, "link6", 72, 1, 25, 1},
    {hybridyn::ParameterCheckKind::Inertia, "link6", 73, 9, 26, 0},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "d15", 82, 1, 26, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta16", 83, 1, 27, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta17", 84, 1, 28, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta18", 85, 1, 29, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta19", 86, 1, 30, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "d25", 87, 1, 31, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta26", 88, 1, 32, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta27", 89, 1, 33, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta28", 90, 1, 34, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta29", 91, 1, 35, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "d35", 92, 1, 36, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta36", 93, 1, 37, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta37", 94, 1, 38, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta38", 95, 1, 39, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta39", 96, 1, 40, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta13", 97, 1, 41, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "theta14", 98, 1, 42, 1},
    {hybridyn::ParameterCheckKind::FrictionCoefficient, "s15", 99, 1, 43, 1}};

// Holonomic constraints Gamma(q), zero on the assembled mechanism. out[i], i in constraint order. Reads q only (qd, qdd may be null).
// out: 6 x 1.
void constraints(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint Jacobian J = dGamma/dq, nc x nq, row-major: out[i*nq + j] = dGamma_i/dq_j. Reads q only (qd, qdd may be null).
// out: 6 x 12.
void constraint_jacobian(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Constraint bias Jdot(q, qd) * qd, so that d2Gamma/dt2 = J qdd + bias. out[i]. Reads q, qd.
// out: 6 x 1.
void constraint_bias(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Mass matrix M(q) = d2K/dqd2, nq x nq, symmetric, row-major: out[i*nq + j]. Reads q only (qd, qdd may be null).
// out: 12 x 12.
void mass_matrix(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Coriolis and centrifugal vector h(q, qd) (the part of tau quadratic in qd). out[j]. Reads q, qd.
// out: 12 x 1.
void velocity_product(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Gravity vector g(q) = dU/dq. out[j]. Reads q only (qd, qdd may be null).
// out: 12 x 1.
void gravity(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Inverse-dynamics residual tau(q, qd, qdd) = M qdd + h + g (d/dt dK/dqd - dK/dq + dU/dq), generated directly. out[j]. Reads q, qd, qdd.
// out: 12 x 1.
void inverse_dynamics(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// inverse_dynamics then constraint_jacobian in one: out[j] = tau_j (nq), out[nq + i*nq + j] = J_ij (nc x nq, row-major). Reads q, qd, qdd.
// out: 84 x 1.
void inverse_dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// mass_matrix, velocity_product, gravity, constraint_jacobian and constraint_bias in one, one after the other: M at out[0] (nq x nq, row-major), h at out[nq*nq], g at out[nq*nq + nq], J at out[nq*nq + 2*nq] (nc x nq, row-major), Jdot qd at out[nq*nq + 2*nq + nc*nq] (nc). Reads q, qd.
// out: 246 x 1.
void dynamics_terms(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Kinetic energy K(q, qd) (paper eq. 52), J. out[0]. Reads q, qd.
// out: 1 x 1.
void kinetic_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Potential energy U(q) = -sum m g . r_G (paper eqs. 53-54), J. out[0]. Reads q only (qd, qdd may be null).
// out: 1 x 1.
void potential_energy(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Named points in world coordinates, npoints x 3, row-major: out[3*k + i], k in point order. Reads q only (qd, qdd may be null).
// out: 8 x 3.
void points(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Frame poses in world, nframes x 12: out[12*k + 3*i + j] = R_ij (i, j < 3, row-major), out[12*k + 9 + i] = origin_i. Reads q only (qd, qdd may be null).
// out: 53 x 12.
void frames(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Derived angles (passive joint angles), rad. out[k], k in derived order. Reads q only (qd, qdd may be null).
// out: 12 x 1.
void derived(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Time derivatives of the derived angles, rad/s. out[k]. Reads q, qd.
// out: 12 x 1.
void derived_rates(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// World Jacobians of the model's Jacobian frames, (nj*6) x nq, row-major: rows 6k..6k+2 angular velocity, 6k+3..6k+5 velocity of the origin, of frame k, in world. Reads q only (qd, qdd may be null).
// out: 12 x 12.
void frame_jacobians(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Acceleration biases Jdot qd of the Jacobian frames, nj x 6: angular then linear, world. Reads q, qd.
// out: 2 x 6.
void frame_biases(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The amount of every elementary transform of every frame (rad or m), frames in frame order, each frame's transforms in the model file's order (a DH row as rot_x(alpha) trans_x(a) rot_z(theta) trans_z(d)): out[descriptor frame_transform_offsets[k] + i]. Reads q only (qd, qdd may be null).
// out: 178 x 1.
void transform_amounts(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Each named point's coordinates in its frame (descriptor point_frames), npoints x 3: out[3*k + i]. Reads q only (qd, qdd may be null).
// out: 8 x 3.
void point_offsets(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Generalized viscous friction forces Q_f = -dF/dqd of the Rayleigh function F (paper eqs. 55, 57). out[j]. Reads q, qd.
// out: 12 x 1.
void friction_forces(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// Parameter-only values the model's rules apply to (masses >= 0; inertia tensors, 9 entries row-major, symmetric, positive semi-definite, triangle inequality; distances and rod lengths > 0; rod inertias and friction coefficients >= 0), in the order of the descriptor's parameter_check_table. Reads p only (q, qd, qdd may be null).
// out: 100 x 1.
void parameter_checks(const double* q, const double* qd, const double* qdd, const double* p, double* out) noexcept;
// The parameter terms: values that depend on the parameters only and that the other functions (but parameter_checks) read as p[np + k] instead of computing them on every call; evaluate once per parameter set. Reads p only (q, qd, qdd may be null).
// out: 47 x 1.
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

}  // namespace hybridyn_3prs_rrp
