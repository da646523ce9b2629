// Generated from stewart_distances.yaml (sha256 c1c40540097370a08485685dfc9b533152d5480ee863de812a51b23a62884504) by hybridyn-gen 0.5.0. Do not edit: change the model file or the generator and regenerate.
#include "model.hpp"

namespace hybridyn_stewart_distances {

const hybridyn::GeneratedModel model = {
    model_name, model_file, model_sha256, "0.5.0", parameters_baked,
    nq, nc, np, nu, npoints, nframes, nderived, njacobians,
    coordinate_names, coordinate_units, actuated_coordinates, effort_names,
    parameter_names, parameter_units, parameter_defaults, reference_pose,
    constraint_names, point_names, frame_names, derived_names, jacobian_frames, loop_coordinates,
    constraint_dependence,
    coordinate_references, constraint_parameters, nparameter_checks, nparameter_check_values, nparameter_terms,
    parameter_check_table, parameter_check_parameters,
    parameter_lower, parameter_upper, parameter_lower_open, parameter_upper_open, parameter_ranges,
    tool_frame, tool_jacobian, coordinate_is_angle,
    coordinate_lower, coordinate_upper, velocity_limits, effort_limits,
    ntransforms, frame_parents, frame_transform_offsets, transform_kinds, point_frames,
    constraints, constraint_jacobian, constraint_bias, mass_matrix, velocity_product, gravity, inverse_dynamics, inverse_dynamics_terms, dynamics_terms, kinetic_energy, potential_energy, points, frames, derived, derived_rates, frame_jacobians, frame_biases, transform_amounts, point_offsets, friction_forces, parameter_checks, parameter_terms,
    0, nullptr, nullptr, nullptr, nullptr, nullptr,  // no force elements
    inverse_dynamics_terms_lanes, dynamics_terms_lanes,
    hybridyn::kLanes,
    kkt_factor_and_solve, kkt_factor_and_solve_lanes,
};

}  // namespace hybridyn_stewart_distances
