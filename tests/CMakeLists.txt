find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# The runtime's tests need only the checked-in generated code: they build
# and run without GiNaC (HYBRIDYN_GENERATOR=OFF, scripts/no_generator.sh).
# The general runtime's, on every shipped model, without the 3PRS module:
add_executable(hybridyn_tests test_generated_terms.cpp test_conditioning.cpp test_parameters.cpp
  test_general_runtime.cpp test_serial_arms.cpp test_parallel_robots.cpp test_stewart.cpp test_force_elements.cpp
  test_batch_dynamics.cpp)
target_link_libraries(hybridyn_tests PRIVATE hybridyn_models hybridyn_parameter_files GTest::gtest_main)
target_compile_definitions(hybridyn_tests PRIVATE HYBRIDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hybridyn_tests DISCOVERY_TIMEOUT 60)
if(TARGET hybridyn_prs3)
  get_target_property(libs hybridyn_tests LINK_LIBRARIES)
  if("hybridyn_prs3" IN_LIST libs OR "hybridyn_cases" IN_LIST libs)
    message(FATAL_ERROR "hybridyn_tests must test the general runtime without the 3PRS module")
  endif()
endif()
# The 3PRS-RRP module's: its kinematics, the paper's case studies, Newton-Euler.
add_executable(hybridyn_prs3_tests test_3prs_rrp.cpp test_kinematics.cpp test_dynamics.cpp test_cases.cpp test_workspace.cpp
  test_independent_checks.cpp)
target_link_libraries(hybridyn_prs3_tests PRIVATE hybridyn_cases hybridyn_models hybridyn_parameter_files nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(hybridyn_prs3_tests PRIVATE HYBRIDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hybridyn_prs3_tests DISCOVERY_TIMEOUT 60)

if(HYBRIDYN_HAVE_GENERATOR)
  # The generator's own tests, and the frames against DH products read by its model reader.
  add_executable(hybridyn_generator_tests test_generator.cpp test_frames_dh.cpp)
  target_link_libraries(hybridyn_generator_tests PRIVATE hybridyn_models hybridyn_genlib GTest::gtest_main)
  target_compile_definitions(hybridyn_generator_tests PRIVATE HYBRIDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(hybridyn_generator_tests DISCOVERY_TIMEOUT 60)

  # The benchmark scripts that compile generated code themselves still build and
  # agree with their own checks on a small case (the numbers are not asserted:
  # timings are for the README, not for tests).
  find_program(HYBRIDYN_PYTHON3 python3)
  if(HYBRIDYN_PYTHON3)
    add_test(NAME bench.chain_scaling_runs
             COMMAND ${HYBRIDYN_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/chain_scaling.py --n 2
                     --gen $<TARGET_FILE:hybridyn-gen> --out ${CMAKE_CURRENT_BINARY_DIR}/chain_scaling)
    set_tests_properties(bench.chain_scaling_runs PROPERTIES PASS_REGULAR_EXPRESSION "\\| 2 \\| [0-9]+ \\|.*\\| [0-9.]+ \\| [0-9.]+ \\|")
    add_test(NAME bench.formulation_compare_runs
             COMMAND ${HYBRIDYN_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/formulation_compare.py ${PROJECT_SOURCE_DIR}/models/fourbar.yaml
                     --gen $<TARGET_FILE:hybridyn-gen> --out ${CMAKE_CURRENT_BINARY_DIR}/formulation_compare)
  endif()

  # The checked-in generated/ must equal a fresh generation, and the build (which
  # regenerates in place) must not have had to change what git holds.
  foreach(m IN LISTS HYBRIDYN_MODELS)
    add_test(NAME generated_is_fresh.${m}
             COMMAND hybridyn-gen ${PROJECT_SOURCE_DIR}/models/${m}.yaml --out ${PROJECT_SOURCE_DIR}/generated --check --quiet)
  endforeach()
  if(HYBRIDYN_HAVE_URDF)
    # URDF imports against the native models of the same robots (compiled at run time, cached here).
    add_executable(hybridyn_urdf_tests test_urdf.cpp)
    target_link_libraries(hybridyn_urdf_tests PRIVATE hybridyn_models GTest::gtest_main)
    add_dependencies(hybridyn_urdf_tests hybridyn-gen)
    target_compile_definitions(hybridyn_urdf_tests PRIVATE HYBRIDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      HYBRIDYN_GEN="$<TARGET_FILE:hybridyn-gen>" HYBRIDYN_URDF_CACHE="${CMAKE_CURRENT_BINARY_DIR}/urdf-cache")
    gtest_discover_tests(hybridyn_urdf_tests DISCOVERY_TIMEOUT 60)
  endif()
  find_package(Git QUIET)
  if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
    add_test(NAME generated_is_committed
             COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} diff --exit-code --stat -- generated)
  endif()
endif()

# The generated code holds no FMA instruction when compiled for an instruction
# set that has them, nor does a model library of this build
# (CMakeLists.txt: HYBRIDYN_GENERATED_CODE_OPTIONS).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v4 HYBRIDYN_HAVE_X86_64_V4)
if(HYBRIDYN_GENERATED_CODE_OPTIONS AND HYBRIDYN_HAVE_X86_64_V4 AND CMAKE_OBJDUMP)
  add_test(NAME generated_code_has_no_fma
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DSOURCE=${PROJECT_SOURCE_DIR}/generated/stewart_distances/inverse_dynamics_terms.cpp
                   "-DINCLUDES=${PROJECT_SOURCE_DIR}/generated;${PROJECT_SOURCE_DIR}/generated/stewart_distances"
                   "-DGENERATED_OPTIONS=${HYBRIDYN_GENERATED_CODE_OPTIONS}" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/no-fma
                   -DLIBRARY=$<TARGET_FILE:hybridyn_model_stewart_distances>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/generated_code_has_no_fma.cmake)
endif()

# Zero heap allocations in the per-sample calls (its own program: malloc is
# interposed, which the sanitizers' own allocator does not allow).
if(NOT HYBRIDYN_SANITIZE)
  add_executable(hybridyn_alloc_test test_no_allocation.cpp)
  target_link_libraries(hybridyn_alloc_test PRIVATE hybridyn_prs3 hybridyn_models)
  add_test(NAME no_allocation_per_sample COMMAND hybridyn_alloc_test)
endif()

# The command line. Each test checks the exit status AND the output
# (PASS_REGULAR_EXPRESSION alone ignores the exit status): a result must be
# there, a refusal must say why. The command is a target (run as its file) or
# a program, then its arguments; arguments may hold commas and semicolons
# (percent-encoded for expect_run.cmake).
function(hybridyn_cli_test kind name regex command)
  # The tools' refusals exit with status 2 (verify's failed checks with 1):
  # the status is part of what is checked.
  set(status "")
  if(command STREQUAL "hybridyn" OR command STREQUAL "hybridyn-gen")
    set(status -DSTATUS=2)
  elseif(command MATCHES "^verify_fault_")
    set(status -DSTATUS=1)
  endif()
  if(TARGET ${command})
    set(command "$<TARGET_FILE:${command}>")
  endif()
  set(cmd "")
  # ARGV<i>, not ARGN: a list would split an argument at its semicolons.
  math(EXPR last "${ARGC} - 1")
  foreach(i RANGE 3 ${last})
    if(i EQUAL 3)
      set(arg "${command}")
    else()
      set(arg "${ARGV${i}}")
    endif()
    string(REPLACE "%" "%25" arg "${arg}")
    string(REPLACE ";" "%3B" arg "${arg}")
    list(APPEND cmd "${arg}")
  endforeach()
  string(REPLACE "%" "%25" regex "${regex}")
  string(REPLACE ";" "%3B" regex "${regex}")
  # ERROR: a refusal, a non-zero exit status and the message; OUTPUT: a result, exit status 0 and the output.
  if(kind STREQUAL "ERROR")
    add_test(NAME expect_error.${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DREGEX=${regex}" ${status} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
    set(test expect_error.${name})
  elseif(kind STREQUAL "OUTPUT")
    add_test(NAME cli.${name}
             COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" "-DREGEX=${regex}" -DSUCCESS=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
    set(test cli.${name})
  else()
    message(FATAL_ERROR "hybridyn_cli_test: kind must be ERROR or OUTPUT, got ${kind}")
  endif()
  # Model files given on the command line are cached here, not in the user's home.
  set_tests_properties(${test} PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cli-cache")
endfunction()

hybridyn_cli_test(OUTPUT fk "tool point e: \\(-?0\\.0[0-9]+, -?0\\.0+, 0\\.6[0-9]+\\) m"
  hybridyn fk --strokes 0.064082,0.064082,0.064082 --arm 0,0.3,0.01)
# theta1 = pi - 1e-6, theta2 = 1e-6: the proximal links 1e-6 rad off the
# base line, the elbows 0.2 + 0.4 cos(1e-6) m apart, 2e-13 m short of 2 l2
# (distal links in line): a forward singularity's neighbourhood.
hybridyn_cli_test(OUTPUT fk_near_singular
  "max \\|Gamma\\| = [^\n]*\nNOTE: sigma_min/sigma_max of J_p is [0-9.]+e-0[7-9] here: next to a forward \\(type II\\) singularity"
  hybridyn fk --model fivebar --actuated 3.141591653589793,1e-06)
# The count is checked independently (IndependentChecks.AssemblyModeCountByNewtonFromDenseSeeds).
hybridyn_cli_test(OUTPUT fk_modes "16 real assembly modes" hybridyn fk --strokes 0.064082,0.064082,0.064082 --all-modes)
# The tool pose of fk --strokes 0.06,0.07,0.05 --arm 0.1,0.3,0.02: ik must give those strokes back.
hybridyn_cli_test(OUTPUT ik "d15=0\\.0(599999|600000)[0-9]* d25=0\\.0(699999|700000)[0-9]* d35=0\\.0(499999|500000)"
  hybridyn ik --position 0.011628469,-0.001212596,0.610933354
  --rotation 0.936419524,-0.198677877,0.289215451,0.201561949,0.979269550,0.020097997,-0.287212912,0.039474673,0.957053025)
hybridyn_cli_test(OUTPUT id_inconsistent_allowed
  "NOTE: the state is not a possible motion: qdd violates the acceleration constraints \\(max \\|J qdd \\+ Jdot qd\\| = [0-9.e+-]+, tolerance 1e-09\\).*efforts \\(Lagrange\\)"
  hybridyn id --allow-inconsistent
  --state 0.0640820005,0.0640820005,0.0640820005,0,0,0,0,0,0.525599998,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0)

# With friction, both methods include it and still agree (the difference printed is below 1e-9).
hybridyn_cli_test(OUTPUT id_friction
  "viscous friction of the model included in both methods.*largest difference Lagrange - Newton-Euler: [0-9.]+e-(09|1[0-9])"
  hybridyn id --case alpha --time 30 --set c_P=10 --set c_15=3 --set c_S=0.1)

# Workspace maps (hybridyn workspace): coarse steps, so that the tests stay short.
hybridyn_cli_test(OUTPUT workspace
  "wrote [^ ]*/workspace.csv: 29 x 29 samples of \\(alpha, beta\\), [0-9]+ reachable; singular_locus.csv: [0-9]+ points on 72 rays; workspace.png; force_map.png\n.*alpha case study: forward singular point at 52\\.3912[0-9]* deg\nbeta case study: forward singular point at 59\\.8040[0-9]* deg"
  hybridyn workspace --qz 0.5256 --step-deg 5 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_cli)
# One worker: "on 1 thread" (before, "on 1 threads").
hybridyn_cli_test(OUTPUT workspace_any_model "wrote [^ ]*/workspace.csv: 11 x 11 samples of \\(theta1, theta2\\), 121 reachable; workspace.png; force_map.png\n[0-9.]+ s on 1 thread\n"
  hybridyn workspace --model fivebar --axes theta1,theta2 --range-deg 20 --step-deg 4 --threads 1 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_fivebar)
# A serial arm: no loop actuators, the force map of all its motors' static
# efforts (before, a map of zeros on a log scale, and gnuplot failed).
hybridyn_cli_test(OUTPUT workspace_serial_arm "wrote [^ ]*/workspace.csv: 7 x 7 samples of \\(q2, q3\\), 49 reachable; workspace.png; force_map.png\n[0-9.]+ s on 2 threads\n"
  hybridyn workspace --model puma560 --axes q2,q3 --range-deg 30 --step-deg 10 --threads 2 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_puma)
add_test(NAME cli.workspace_images COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn>
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/workspace_images -P ${CMAKE_CURRENT_SOURCE_DIR}/workspace_images.cmake)
# A parameter value that makes a point's coordinate NaN (as a circle
# intersection whose circles do not meet): the rocker end at sqrt(2 l3^2 -
# 0.04), which is l3 = 0.2 at the file's value and NaN at l3 = 0.1; the
# constraint named.
if(HYBRIDYN_HAVE_GENERATOR)
  file(READ ${PROJECT_SOURCE_DIR}/models/fourbar.yaml fourbar_text)
  string(REPLACE "at: [l3, 0, 0]}" "at: [\"sqrt(2*l3^2 - 0.04)\", 0, 0]}" fourbar_sqrt "${fourbar_text}")
  if(fourbar_sqrt STREQUAL fourbar_text)
    message(FATAL_ERROR "tests: models/fourbar.yaml no longer has the rocker_end line this test rewrites")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar_sqrt.yaml "${fourbar_sqrt}")
  hybridyn_cli_test(ERROR not_finite_constraint_named
    "hybridyn: error: parameter l3 = 0\\.1: the constraint loop_x is not finite at the model file's reference pose for these values: an expression of a point or frame in it is not finite"
    hybridyn info --model ${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar_sqrt.yaml --set l3=0.1)
  set_tests_properties(expect_error.not_finite_constraint_named PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/sqrt-cache")
endif()
# A sweep along one axis: the four-bar with a 0.2 m crank reaches theta1
# where cos(theta1) <= 0.1075 / 0.12 (theta1 >= 26.38 deg): of the grid
# 90.0002 +- 180 deg every 0.5, from 26.5002 to the grid's end 270.0002, 488
# samples; the fold at its first sample is the nearest singular.
hybridyn_cli_test(OUTPUT workspace_sweep
  "^wrote [^ ]*/workspace.csv: 721 samples of theta1, 488 reachable \\(from 26\\.50021 to 270\\.00021 deg\\); workspace.png; efforts.png\nsmallest sigma_min/sigma_max of J_p: 0\\.0[0-9]+ at theta1 = 26\\.50021 deg\n"
  hybridyn workspace --model fourbar --set l1=0.2 --axes theta1 --range-deg 180 --step-deg 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_sweep)
hybridyn_cli_test(ERROR workspace_sweep_needs_fix
  "hybridyn: error: workspace: a sweep along theta1 holds 1 loop coordinate \\(the axis, --fix\\), expected 2: model fivebar's loops have 4 coordinates and 2 constraint equations \\(fix 1 more with --fix name=value\\)"
  hybridyn workspace --model fivebar --axes theta1 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_mobility_one
  "hybridyn: error: workspace: a map over two axes needs two degrees of freedom in the loops; model fourbar's loops have 3 coordinates and 2 constraint equations: mobility 1"
  hybridyn workspace --model fourbar --axes theta1,theta2 --out ${CMAKE_CURRENT_BINARY_DIR}/none.png)
hybridyn_cli_test(ERROR workspace_bad_axis
  "hybridyn: error: --axes: no coordinate 'alfa' in model 3prs_rrp \\(expected one of d15, d25, d35, alpha, beta, gamma, qx, qy, qz, theta13, theta14, s15\\)"
  hybridyn workspace --axes alfa,beta --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_length_axis_without_grid
  "hybridyn: error: --axes: 'd15' is a length \\(m\\): give its grid with --range and --step \\(m\\)"
  hybridyn workspace --axes d15,beta --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_step_without_range
  "hybridyn: error: workspace: --step given without --range \\(both set the grid of a length axis\\)"
  hybridyn workspace --axes qz,alpha --fix beta=0 --step 0.01 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
# A length and an angle axis: the height q_z about --qz in metres, alpha in degrees.
hybridyn_cli_test(OUTPUT workspace_length_axis
  "wrote [^ ]*/workspace.csv: 11 x 7 samples of \\(qz, alpha\\), 77 reachable; workspace.png; force_map.png"
  hybridyn workspace --axes qz,alpha --fix beta=0 --range 0.05 --step 0.01 --range-deg 30 --step-deg 10
  --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_length)
hybridyn_cli_test(ERROR workspace_negative_step "hybridyn: error: --step-deg: expected a positive number of degrees, got -1"
  hybridyn workspace --step-deg -1 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_uneven_step
  "hybridyn: error: --step-deg: expected a step dividing 2 x --range-deg = 140 deg into a whole number of steps, got 3"
  hybridyn workspace --step-deg 3 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_unreachable
  "hybridyn: error: workspace: out of reach: sample_grid: the start pose does not assemble with the fixed coordinates' values \\(qz = 0\\.9\\)"
  hybridyn workspace --qz 0.9 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)
hybridyn_cli_test(ERROR workspace_not_square
  "hybridyn: error: workspace: a map over phi1, phi2 holds 3 loop coordinates \\(the axes, --fix\\), expected 2: model fivebar's loops have 4 coordinates and 2 constraint equations \\(fix 1 fewer\\)"
  hybridyn workspace --model fivebar --axes phi1,phi2 --fix theta1=2.4 --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_none)

# hybridyn draw: a 3D line drawing at a pose.
hybridyn_cli_test(OUTPUT draw "wrote [^ ]*/robot.png: 53 frames, 8 points, [0-9]+ links, the platform, the base, the tool frame"
  hybridyn draw --case beta --time 20 --out ${CMAKE_CURRENT_BINARY_DIR}/draw_cli/robot.png)
add_test(NAME cli.draw_images COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn>
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/draw_images -P ${CMAKE_CURRENT_SOURCE_DIR}/draw_images.cmake)
# The links drawn: the Stewart platform's six legs (cylinder to piston) and
# six platform points from its origin: 12; its base frames are fixed offsets
# from the world, which the base plate shows (no spokes from the origin),
# and the platform floats (no link to the world).
hybridyn_cli_test(OUTPUT draw_stewart_links "stewart.png: 19 frames, 18 points, 12 links, the platform, the base, the tool frame"
  hybridyn draw --model stewart_ups --out ${CMAKE_CURRENT_BINARY_DIR}/draw_cli/stewart.png)
# A planar platform (x, y, phi) floats too: the three legs and the three
# platform points: 6 links (the world points A_k are ground, on the plate).
# A model file is compiled on first use, which needs the generator.
if(HYBRIDYN_HAVE_GENERATOR)
  hybridyn_cli_test(OUTPUT draw_planar_platform "rpr3.png: 7 frames, 9 points, 6 links, the platform, the base, the tool frame"
    hybridyn draw --model ${CMAKE_CURRENT_SOURCE_DIR}/data/rpr3_planar.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/draw_cli/rpr3.png)
endif()
# A tan of an angle whose sin and cos the code also has: the lane-wise form
# compiles (only sin and cos are evaluated together) and is bit for bit the
# one-sample function.
if(HYBRIDYN_HAVE_GENERATOR)
  hybridyn_cli_test(OUTPUT verify_tan_beside_sincos "lane_terms +4 +0\\.000e\\+00 +0\\.0e\\+00  pass.*all [0-9]+ checks passed"
    hybridyn verify --model ${CMAKE_CURRENT_SOURCE_DIR}/data/pendulum_tan.yaml --samples 4)
endif()
# Parameter values for which a body's centre of mass is 0/0 (a lumped body of
# mass zero): the rules pass, the mass matrix would be NaN, and before, info
# printed NaN and verify passed every check (NaN against NaN).
if(HYBRIDYN_HAVE_GENERATOR)
  hybridyn_cli_test(ERROR nan_dynamics_refused
    "hybridyn: error: parameters m2 = 0, mp = 0: the mass matrix is not finite at the reference pose \\(M\\(theta1, theta1\\) = nan\\): an expression of a body's mass, centre of mass or inertia \\(or the gravity\\) divides by zero or overflows for these parameter values \\(model file pendulum_lumped.yaml\\)"
    hybridyn verify --model ${CMAKE_CURRENT_SOURCE_DIR}/data/pendulum_lumped.yaml --set m2=0 --set mp=0)
  # The --set values are judged together: a path through 0/0 to valid values is not refused on the way.
  hybridyn_cli_test(OUTPUT nan_dynamics_on_the_way "all [0-9]+ checks passed"
    hybridyn verify --model ${CMAKE_CURRENT_SOURCE_DIR}/data/pendulum_lumped.yaml --set mp=0 --set m2=0 --set m2=0.7 --samples 2)
endif()
hybridyn_cli_test(ERROR draw_unassembled
  "hybridyn: error: draw: the pose does not satisfy the constraints \\(max \\|Gamma\\| = [0-9.e-]+, tolerance 1e-9\\); assemble it first"
  hybridyn draw --model fourbar --q 1,1,1 --out ${CMAKE_CURRENT_BINARY_DIR}/draw_none.png)
hybridyn_cli_test(ERROR draw_case_other_model "hybridyn: error: draw: --case needs a 3PRS-RRP model; give --q for fourbar"
  hybridyn draw --model fourbar --case alpha --out ${CMAKE_CURRENT_BINARY_DIR}/draw_none.png)
hybridyn_cli_test(ERROR draw_q_size "hybridyn: error: --q: expected 12 values, got 2"
  hybridyn draw --q 1,2 --out ${CMAKE_CURRENT_BINARY_DIR}/draw_none.png)

add_test(NAME cli.case_animations COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn>
         -DOUT=${CMAKE_CURRENT_BINARY_DIR}/case_animations -P ${CMAKE_CURRENT_SOURCE_DIR}/case_animations.cmake)

# Any model, by name or as a file outside the repository (generated, compiled and cached on first use).
hybridyn_cli_test(OUTPUT fourbar_info_json "\"mobility\": 1,.*\"motors\": 1" hybridyn info --model fourbar --json)
# info gives sigma_min/sigma_max of J_p at the reference pose, with a NOTE only
# where it is below 1e-3: none for the four-bar; for a biglide whose reference
# values assemble on the stretched pose (links along the rail), the NOTE.
# info lists the file's reference values that assembly moved, as
# hybridyn-gen does (cli.gen_reference_moved: the same circle intersection).
hybridyn_cli_test(OUTPUT info_reference_moved
  "  moved onto the constraints from the model file's reference values \\(by more than 1e-6\\): theta2 from -1\\.27 to -1\\.29098538, theta3 from 1\\.4 to 1\\.38784259\n"
  hybridyn info --model fourbar)
hybridyn_cli_test(OUTPUT info_reference_regular
  "there: sigma_min/sigma_max of J_p \\(the passive loop coordinates' block\\) 0\\.[0-9]+\n  point "
  hybridyn info --model fourbar)
if(HYBRIDYN_HAVE_GENERATOR)
  # J_a of a biglide (the carriages' columns of J) is singular at every pose:
  # the NOTE says that its determinant may detect nothing for this model.
  hybridyn_cli_test(OUTPUT singular_ja_singular_everywhere
    "of J_a 0 at t = 0\nNOTE: J_a is singular to rounding at t = 0 \\(sigma_min/sigma_max 0\\) and det J_a does not change sign: the trajectory touches an inverse singularity there, or J_a is singular at every pose of this model"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/biglide_stretched.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/biglide_trajectory.csv)
  hybridyn_cli_test(OUTPUT info_reference_near_singular
    "reference pose: s1=-0\\.39999[0-9]+ a1=-?[0-9.]+e-05 s2=0\\.39999[0-9]+ a2=3\\.1416[0-9]+\n.*  NOTE: the reference pose's a1 = -?[0-9.]+e-05 rad is outside its limits \\[-1\\.5, -0\\.5\\]: the mechanism assembled in another mode than the model file's reference values \\(check the parameter values\\)\n  there: sigma_min/sigma_max of J_p \\(the passive loop coordinates' block\\) [0-9.]+e-05\n  NOTE: the reference pose is within sigma_min/sigma_max [0-9.]+e-05 of a forward \\(type II\\) singularity \\(below 1e-03\\)"
    hybridyn info --model ${CMAKE_CURRENT_SOURCE_DIR}/data/biglide_stretched.yaml)
endif()
hybridyn_cli_test(OUTPUT fourbar_fk "coordinates: theta1=1\\.2 theta2=.*max \\|Gamma\\| = [0-9.e-]+; followed from the reference pose in [0-9]+ steps \\(its assembly mode\\)"
  hybridyn fk --model fourbar --actuated 1.2)
# 2.5 rad from the reference crank angle: followed, the rocker stays on the
# reference pose's side (theta3 = 1.714); one Newton solve from the reference
# pose (--seed) lands in the other mode (theta3 = -1.069).
# An actuated angle beyond pi is printed as given (assembly wraps it).
hybridyn_cli_test(OUTPUT fourbar_fk_whole_turns "coordinates: theta1=7 theta2="
  hybridyn fk --model fourbar --actuated 7)
hybridyn_cli_test(OUTPUT fourbar_fk_followed "theta3=1\\.714[0-9]*\n.*followed from the reference pose in 5[01] steps"
  hybridyn fk --model fourbar --actuated -0.93531571)
hybridyn_cli_test(OUTPUT fourbar_fk_seeded "theta3=-1\\.068[0-9]*\n.*Newton iterations from the seed"
  hybridyn fk --model fourbar --actuated -0.93531571 --seed 1.56468429,-1.28522249,1.38455854)
hybridyn_cli_test(OUTPUT fourbar_id_json "\"efforts\": {\n *\"T1\": [-0-9.e]+\n *},\n *\"multipliers\": {\n *\"loop_x\""
  hybridyn id --model fourbar --json --state 1.5646842925791393,-1.2852224891004762,1.3845585424379894,0,0,0,0,0,0)
hybridyn_cli_test(OUTPUT fivebar_id_trajectory
  "wrote [^ ]*fivebar_efforts.csv: efforts and multipliers at 21 samples from t = 0 to 1 s"
  hybridyn id --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_trajectory.csv
  --out ${CMAKE_CURRENT_BINARY_DIR}/fivebar_efforts.csv)
hybridyn_cli_test(OUTPUT fivebar_id_trajectory_smoothed
  "smoothing spline, lambda = 0\\.001 s\\^3: largest departure from the samples [0-9.e-]+\nwrote [^ ]*fivebar_smoothed.csv: efforts and multipliers at 21 samples"
  hybridyn id --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_trajectory.csv --smoothing 0.001
  --out ${CMAKE_CURRENT_BINARY_DIR}/fivebar_smoothed.csv)
hybridyn_cli_test(ERROR id_trajectory_negative_smoothing "hybridyn: error: trajectory smoothing: expected a finite lambda >= 0, got -1"
  hybridyn id --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_trajectory.csv --smoothing -1
  --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
hybridyn_cli_test(ERROR id_trajectory_missing_column "hybridyn: error: .*fivebar_trajectory.csv:1: no column for the actuated coordinate 'd15'"
  hybridyn id --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_trajectory.csv --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
# A trajectory file's columns: one named twice is refused (which would be
# used?); a file written with ';' says so; given rates whose sign is wrong
# (theta1 rises 0.1 rad per 0.1 s, theta1_dot says -1 rad/s) get a NOTE.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/duplicate.csv "t,theta1,theta1\n0,1.5708,1.5708\n0.1,1.6708,1.7708\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/semicolons.csv "t;theta1\n0;1.5708\n0.1;1.6708\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/rates_sign.csv "t,theta1,theta1_dot\n0,1.5708,-1\n0.1,1.6708,-1\n0.2,1.7708,-1\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/extra_columns.csv "t,theta1,theta1_dd,theta2\n0,1.5708,0,-1.29\n0.1,1.6708,0,-1.3\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/milliseconds.csv "t,theta1\n0,1.5708\n250,1.6708\n500,1.7708\n750,1.8708\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/huge_angle.csv "t,theta1\n0,1.5708\n0.1,1073741824.5\n0.2,1.7708\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/times_too_close.csv "t,theta1\n0,1.5708\n1e-300,1.5709\n2e-300,1.5711\n")
# An angle beyond 2^30 rad (1e300 was "unwrapped" into some angle); times
# 1e-300 s apart (the spline overflows; it said "theta1 is not finite").
hybridyn_cli_test(ERROR id_trajectory_angle_too_large
  "hybridyn: error: .*huge_angle.csv:3: theta1 = 1073741824\\.5 rad is too large for an angle"
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/huge_angle.csv --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
hybridyn_cli_test(ERROR id_trajectory_times_too_close
  "hybridyn: error: .*times_too_close.csv:2: the spline through the samples is not finite at t = 0 s \\(its [a-z ]+; the shortest time step is 1e-300 s\\)"
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/times_too_close.csv --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
# A logger's milliseconds read as seconds: the motion would be 1000 times too slow.
hybridyn_cli_test(OUTPUT id_trajectory_milliseconds
  "NOTE: .*milliseconds.csv: t: the times run from 0 to 750 in whole steps of 250 or more; t is read in seconds: if these are milliseconds, divide them by 1000\nwrote "
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/milliseconds.csv --out ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/milliseconds_out.csv)
# A misspelt acceleration column and a passive coordinate's are not read: said.
hybridyn_cli_test(OUTPUT id_trajectory_columns_not_read
  "NOTE: .*extra_columns.csv: columns not read \\(they name no actuated coordinate, nor its _dot or _ddot\\): 'theta1_dd', 'theta2'\nwrote "
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/extra_columns.csv --out ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/extra_columns_out.csv)
hybridyn_cli_test(ERROR id_trajectory_duplicate_column
  "hybridyn: error: .*duplicate.csv:1: the column 'theta1' appears twice \\(columns 2 and 3\\)"
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/duplicate.csv --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
hybridyn_cli_test(ERROR id_trajectory_semicolons
  "hybridyn: error: .*semicolons.csv:1: the first column must be 't', got 't;theta1' \\(the columns are separated by ';': expected ',', with '\\.' as the decimal point\\)"
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/semicolons.csv --out ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
hybridyn_cli_test(ERROR id_trajectory_out_is_the_input
  "hybridyn: error: --out .*rates_sign.csv is the trajectory file itself: writing the efforts would replace it; give another file"
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/rates_sign.csv --out ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/../csv_checks/rates_sign.csv)
hybridyn_cli_test(OUTPUT id_trajectory_rates_disagree
  "NOTE: .*rates_sign.csv: theta1_dot: the given rates disagree with the samples: from line 2 to line 3 \\(t = 0 to 0\\.1 s\\) the values change at 1 per s, the rates given there average -1; the given rates are used\nwrote "
  hybridyn id --model fourbar --trajectory ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/rates_sign.csv --out ${CMAKE_CURRENT_BINARY_DIR}/csv_checks/rates_sign_out.csv)
# A step budget: efforts of 1e12 N m made a user's run take millions of
# steps of 1e-11 s, silently, for minutes; past --max-steps steps shorter
# than 1e-4 of max_step it stops, naming the time reached and the fastest
# coordinate.
hybridyn_cli_test(ERROR simulate_step_budget
  "hybridyn: error: simulate: 10 steps shorter than 1e-06 s \\(1e-4 of max_step; max_steps 10\\) by t = [0-9.e-]+ s of 1 s; the step size is now [0-9.e-]+ s, the fastest coordinate theta[123] at [0-9.e+-]+ rad/s: efforts or a state far beyond the model's scale, or a stiff motion, make the steps this small; raise max_steps \\(--max-steps\\)"
  hybridyn simulate --model fourbar --efforts 1e12 --to 1 --max-steps 10 --csv ${CMAKE_CURRENT_BINARY_DIR}/none.csv)
hybridyn_cli_test(OUTPUT fourbar_simulate "simulated fourbar from 0 s to 0\\.5 s: .*energy balance"
  hybridyn simulate --model fourbar --to 0.5 --csv ${CMAKE_CURRENT_BINARY_DIR}/fourbar_sim.csv)
hybridyn_cli_test(OUTPUT fourbar_spring_info_json "\"force_elements\": \\[\n *\"spring\",\n *\"drive\",\n *\"tip_load\",\n *\"rocker_torque\"\n *\\]"
  hybridyn info --model fourbar_spring --json)
# With force elements: their work is in the balance, which must close to below 1e-7 J.
hybridyn_cli_test(OUTPUT fourbar_spring_simulate
  "simulated fourbar_spring from 0 s to 0\\.5 s: .*energy balance \\|K \\+ U - E0 - W_in \\+ W_friction - W_forces\\| <= [0-9.]+e-(0[89]|1[0-9]) J"
  hybridyn simulate --model fourbar_spring --to 0.5 --csv ${CMAKE_CURRENT_BINARY_DIR}/fourbar_spring_sim.csv)
# --time with --state: the t the force elements see (the drive Ta sin(w t)).
hybridyn_cli_test(OUTPUT fourbar_spring_id_time
  "the model's 4 force elements included \\(at t = 0\\.3 s\\)"
  hybridyn id --model fourbar_spring --set Ta=0.3 --time 0.3
  --state 1.5646842925791393,-1.2852224891004762,1.3845585424379894,0,0,0,0,0,0)
# hybridyn verify on every shipped model through the command line, and as JSON.
hybridyn_cli_test(OUTPUT verify_fourbar "verify fourbar: 19 checks.*mass_matrix_hessian +4 .* pass.*fused_terms +4 +0\\.000e\\+00 .* pass.*lane_terms +4 +0\\.000e\\+00 +0\\.0e\\+00  pass.*all 19 checks passed"
  hybridyn verify --model fourbar)
hybridyn_cli_test(OUTPUT verify_json "\"name\": \"constraint_jacobian\".*\"passed\": true\n}"
  hybridyn verify --model stewart_distances --samples 2 --json)
# The README's sample is the portable build's output, to the digit; another
# instruction set (FMA) rounds the differences otherwise.
if(NOT HYBRIDYN_ARCH)
  add_test(NAME readme_verify_sample
           COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DSRC=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_verify.cmake)
endif()
hybridyn_cli_test(ERROR verify_zero_samples "hybridyn: error: --samples: expected a whole number from 1 to 1000000, got '0'"
  hybridyn verify --model fourbar --samples 0)
hybridyn_cli_test(ERROR verify_fractional_samples "hybridyn: error: --samples: expected a whole number from 1 to 1000000, got '2\\.5'"
  hybridyn verify --model fourbar --samples 2.5)
hybridyn_cli_test(ERROR verify_negative_seed "hybridyn: error: --seed: expected a whole number from 0 to 4294967295, got '-1'"
  hybridyn verify --model fourbar --seed -1)
# verify fails, naming exactly the check, when the compiled code is wrong: a
# copy of generated/fourbar with one mass-matrix coefficient 1 % off, one
# with the sign of a constraint-Jacobian entry flipped, and the others
# inject_fault.cmake lists (one on generated/delta).
include(${PROJECT_SOURCE_DIR}/cmake/HybridynGenerate.cmake)
set(generated_functions ${HYBRIDYN_GENERATED_FUNCTIONS})
# FAULT:MODEL; the zero-pattern fault on delta, whose L has structural zeros (the four-bar's has none).
foreach(fault_model mass_matrix:fourbar constraint_jacobian:fourbar inverse_dynamics_terms_lanes:fourbar
                    dynamics_terms_lanes:fourbar kkt:fourbar kkt_zero:delta)
  string(REPLACE ":" ";" fault_model ${fault_model})
  list(GET fault_model 0 fault)
  list(GET fault_model 1 model)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/fault_${fault}/${model})
  set(srcs ${dir}/model.cpp)
  # The copy is made again when any file of the generated model changes (a
  # descriptor of an older layout beside the runtime's would crash).
  set(originals ${PROJECT_SOURCE_DIR}/generated/${model}/model.cpp ${PROJECT_SOURCE_DIR}/generated/${model}/model.hpp
                ${PROJECT_SOURCE_DIR}/generated/hybridyn_generated_model.hpp)
  foreach(f IN LISTS generated_functions)
    list(APPEND srcs ${dir}/${f}.cpp)
    list(APPEND originals ${PROJECT_SOURCE_DIR}/generated/${model}/${f}.cpp)
  endforeach()
  add_custom_command(
    OUTPUT ${srcs}
    COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/generated/${model} -DOUT=${dir} -DFAULT=${fault}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/inject_fault.cmake
    DEPENDS ${originals} ${CMAKE_CURRENT_SOURCE_DIR}/inject_fault.cmake hybridyn_generate
    COMMENT "a copy of generated/${model} with the fault ${fault}"
    VERBATIM)
  add_library(fault_${fault} STATIC ${srcs})
  target_include_directories(fault_${fault} PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fault_${fault})
  target_compile_options(fault_${fault} PRIVATE -Wno-unused-variable ${HYBRIDYN_GENERATED_CODE_OPTIONS})
  target_link_libraries(fault_${fault} PUBLIC hybridyn_runtime)
  hybridyn_verification_program(verify_fault_${fault} fault_${fault} ${model})
endforeach()
hybridyn_cli_test(ERROR verify_finds_the_mass_matrix_fault "mass_matrix_hessian .*FAIL.*2 of 19 checks FAILED: mass_matrix_hessian fused_terms\n"
  verify_fault_mass_matrix --samples 4)
hybridyn_cli_test(ERROR verify_finds_the_jacobian_fault "constraint_jacobian .*FAIL.*2 of 19 checks FAILED: constraint_jacobian fused_terms\n"
  verify_fault_constraint_jacobian --samples 4)
# The lane-wise forms alone 1e-7 off: only their bit-for-bit check fails.
hybridyn_cli_test(ERROR verify_finds_the_lanes_fault "lane_terms .*FAIL.*1 of 19 checks FAILED: lane_terms\n"
  verify_fault_inverse_dynamics_terms_lanes --samples 4)
hybridyn_cli_test(ERROR verify_finds_the_dynamics_lanes_fault "lane_terms .*FAIL.*1 of 19 checks FAILED: lane_terms\n"
  verify_fault_dynamics_terms_lanes --samples 4)
# The written KKT factorization's first pivot 1 % off: its refinement step
# brings the accelerations back near the loops', but not to rounding.
hybridyn_cli_test(ERROR verify_finds_the_written_kkt_fault "written_kkt .*FAIL.*1 of 19 checks FAILED: written_kkt\n"
  verify_fault_kkt --samples 4)
# Delta's written factorization leaves L(3, 0) zero where it is not (as a
# generator that dropped a fill-in would): the zero-pattern comparison names it.
hybridyn_cli_test(ERROR verify_finds_the_written_kkt_zero_fault
  "written_kkt .*FAIL.*sample 1: L is not zero at 1 of the written code's structural zeros.*1 of 19 checks FAILED: written_kkt\n"
  verify_fault_kkt_zero --samples 4)
foreach(m fourbar fivebar delta stewart_ups stewart_distances puma560 pendulum fourbar_spring spring_mass)
  add_test(NAME cli.any_model.${m}
           COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DMODEL=${m} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/any-${m}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_any_model.cmake)
endforeach()
if(HYBRIDYN_HAVE_GENERATOR)
  file(COPY ${PROJECT_SOURCE_DIR}/models/fourbar.yaml ${PROJECT_SOURCE_DIR}/models/fivebar.yaml
       ${PROJECT_SOURCE_DIR}/models/fourbar_spring.yaml DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/outside)
  # A model file outside the repository, through the same subcommands (compiled on first use).
  add_test(NAME cli.any_model.file
           COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DMODEL=${CMAKE_CURRENT_BINARY_DIR}/outside/fivebar.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/any-file -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_any_model.cmake)
  set_tests_properties(cli.any_model.file PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/any-file-cache")
  # The same for a model file with force elements (their functions compiled into the cached library).
  add_test(NAME cli.any_model.file_forces
           COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DMODEL=${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar_spring.yaml
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/any-file-forces -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_any_model.cmake)
  set_tests_properties(cli.any_model.file_forces PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/any-file-forces-cache")
  # verify's spring_forces check on a spring whose stiffness and damping are
  # literals, not parameters (the shipped four-bar with its spring written so).
  file(READ ${PROJECT_SOURCE_DIR}/models/fourbar_spring.yaml spring_model)
  string(REPLACE "stiffness: ks, rest_length: ls, damping: cs" "stiffness: 200, rest_length: ls, damping: 2"
         literal_spring "${spring_model}")
  string(REPLACE "name: fourbar_spring" "name: fourbar_literal_spring" literal_spring "${literal_spring}")
  if(literal_spring STREQUAL spring_model OR NOT literal_spring MATCHES "damping: 2}")
    message(FATAL_ERROR "tests: models/fourbar_spring.yaml no longer has the spring line this test rewrites")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar_literal_spring.yaml "${literal_spring}")
  hybridyn_cli_test(OUTPUT verify_literal_spring "spring_forces +[0-9]+ +[0-9.e+-]+ +1\\.0e-07  pass.*all [0-9]+ checks passed"
    hybridyn verify --model ${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar_literal_spring.yaml --samples 3)
  set_tests_properties(cli.verify_literal_spring PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/literal-spring-cache")
  # The four-bar's file gives theta1 = 1.5708, theta2 = -1.27, theta3 = 1.4
  # rad. The crank (the motor) is held at 1.5708 and the loop closed by the
  # passive angles: the rocker end on the circles of radius l2 = 0.35 round
  # the crank end and l3 = 0.2 round the rocker pivot (l0 = 0.3, l1 = 0.1)
  # gives theta2 = -1.2909853804, theta3 = 1.3878425878 on the file's branch.
  # The report lists each move, the largest first; the crank does not move.
  hybridyn_cli_test(OUTPUT gen_reference_moved
    "reference pose: brought onto the constraints; moved by more than 1e-6: theta2 from -1\\.27 to -1\\.29098538, theta3 from 1\\.4 to 1\\.38784259\n"
    hybridyn-gen ${PROJECT_SOURCE_DIR}/models/fourbar.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/gen-reference-moved)
  if(HYBRIDYN_HAVE_URDF)
    # URDF import: the generation report (closures reduced, mobility against the motors), the
    # command line on an imported robot, and the file-and-reason refusals of bad input.
    set(urdf ${PROJECT_SOURCE_DIR}/tests/data/urdf)
    set(urdf_out ${CMAKE_CURRENT_BINARY_DIR}/urdf-gen)
    hybridyn_cli_test(OUTPUT urdf_report_6d
      "closures: 6 equations, 3 independent .*dropped as dependent: loop_tip1_tip2_z loop_tip1_tip2_rot_x loop_tip1_tip2_rot_y\n  mobility: 2 = 5 coordinates - rank 3 of J.*; 2 motors \\(fully actuated\\)"
      hybridyn-gen ${urdf}/fivebar_pin.urdf --closures ${urdf}/fivebar_6d.yaml --out ${urdf_out})
    hybridyn_cli_test(OUTPUT urdf_print_model "name: fivebar\n.*- \\{name: theta1, unit: rad, reference: 0, actuated: \\{effort: tau_theta1, unit: N\\*m\\}"
      hybridyn-gen ${urdf}/fivebar.urdf --closures ${urdf}/fivebar_3d.yaml --print-model)
    hybridyn_cli_test(OUTPUT urdf_info "4 coordinates, 2 constraint equations, 2 actuated, 1 parameters; mobility 2"
      hybridyn info --model ${urdf}/fivebar.urdf --closures ${urdf}/fivebar_3d.yaml)
    hybridyn_cli_test(OUTPUT urdf_verify "all [0-9]+ checks passed"
      hybridyn verify --model ${urdf}/fivebar_6d_model.yaml --samples 4)
    hybridyn_cli_test(OUTPUT urdf_verify_tilted "all [0-9]+ checks passed"
      hybridyn verify --model ${urdf}/fourbar_tilted_model.yaml --samples 4)
    hybridyn_cli_test(OUTPUT urdf_simulate "."
      hybridyn simulate --model ${urdf}/fivebar.urdf --closures ${urdf}/fivebar_3d.yaml --from 0 --to 0.2 --csv ${urdf_out}/sim.csv)
    # The spatial RSSR: one motor for mobility 2, the rod's spin passive; the joints' <limit>s.
    hybridyn_cli_test(OUTPUT urdf_info_rssr
      "8 coordinates, 6 constraint equations, 1 actuated, 1 parameters; mobility 2 [^\n]*, 1 motors\n.*passive modes at the reference pose \\(motions with every motor still\\): mode 1: [a-z]+.*\n    theta1: position \\[-1.2, 1.5\\] rad, speed 6.5 rad/s, effort 12 N m\n    theta3: position \\[-2.5, 0.5\\] rad, speed 4 rad/s, effort 0 N m\n    ball2_x: position \\[-inf, inf\\] rad, speed 20 rad/s, effort 0 N m\n"
      hybridyn info --model ${urdf}/rssr_model.yaml)
    hybridyn_cli_test(OUTPUT urdf_verify_rssr "all [0-9]+ checks passed"
      hybridyn verify --model ${urdf}/rssr_model.yaml --samples 4)
    # At rest at the design pose: gravity exerts nothing on the spin, so the holding torque is determined.
    set(rssr_q "0.6,0.3,-0.4,0.5,-1.0,0.3,-0.4,0.5")
    set(rssr_zero "0,0,0,0,0,0,0,0")
    hybridyn_cli_test(OUTPUT urdf_id_passive_modes
      "efforts    : tau_theta1=[-0-9.e]+\n.*passive modes \\(1 motors for mobility 2; the motion is consistent with these modes' own dynamics\\): mode 1: "
      hybridyn id --model ${urdf}/rssr_model.yaml --state ${rssr_q},${rssr_zero},${rssr_zero})
    # A spin acceleration (the passive mode at the design pose: J qdd = 0) that no torque gives.
    set(rssr_spin "0,1.0,0.5031779143217724,0.3894183423086503,0,1.0,0.5031779143217724,0.3894183423086499")
    hybridyn_cli_test(ERROR urdf_id_inconsistent_spin
      "hybridyn: error: inverse dynamics: the motion is not consistent with the dynamics of the passive modes \\(7 constraint forces and efforts for 8 coordinates\\): residual [0-9.e-]+ \\(tolerance [0-9.e-]+\\); largest on .*; the passive modes \\(motions with every motor still\\): mode 1: "
      hybridyn id --model ${urdf}/rssr_model.yaml --state ${rssr_q},${rssr_zero},${rssr_spin})
    # A joint origin's roll of 0 comes back as 0: no rot_x (it came back as 3e-17 once).
    hybridyn_cli_test(OUTPUT urdf_zero_roll_kept
      "  - name: l5\n    parent: l4\n    transforms:\n      - \\{trans_x: 0.1\\}\n      - \\{rot_z: 0.5[0-9]*\\}\n      - \\{rot_y: 0.5[0-9]*\\}\n      - \\{rot_z: j5\\}\n"
      hybridyn-gen ${urdf}/gimbal_chain.urdf --closures ${urdf}/gimbal_chain.yaml --print-model)
    hybridyn_cli_test(ERROR urdf_needs_closures "fivebar.urdf: a URDF needs its closure file \\(--closures CLOSURES.yaml with closed_loop, type and name_mot; an open tree: name_mot alone"
      hybridyn info --model ${urdf}/fivebar.urdf)
    # The same URDF with an empty closure file: an open tree without motors or
    # constraints (nothing acts). Inverse dynamics crashed there (an SVD of the
    # empty [J^T B]). The links move in the horizontal plane: at rest nothing
    # acts and the motion is consistent; turning, qdd = 0 is not the free motion.
    hybridyn_cli_test(OUTPUT urdf_passive_tree "4 coordinates, 0 constraint equations, 0 actuated"
      hybridyn info --model ${urdf}/fivebar.urdf --closures ${urdf}/open_tree_passive.yaml)
    hybridyn_cli_test(OUTPUT urdf_passive_tree_id_at_rest
      "efforts    : *\nmultipliers: *\ncondition number: 1\npassive modes \\(0 motors for mobility 4; the motion is consistent with these modes' own dynamics\\)"
      hybridyn id --model ${urdf}/fivebar.urdf --closures ${urdf}/open_tree_passive.yaml --state 0.3,0.2,0.1,0.4,0,0,0,0,0,0,0,0)
    hybridyn_cli_test(ERROR urdf_passive_tree_id
      "hybridyn: error: inverse dynamics: the motion is not consistent with the dynamics of the passive modes \\(0 constraint forces and efforts for 4 coordinates\\): residual [0-9.e+-]+ .*mode 4: "
      hybridyn id --model ${urdf}/fivebar.urdf --closures ${urdf}/open_tree_passive.yaml --state 0.3,0.2,0.1,0.4,1,1,1,1,0,0,0,0)
    hybridyn_cli_test(ERROR urdf_malformed "bad_malformed.urdf: not a valid URDF \\(urdfdom: "
      hybridyn-gen ${urdf}/bad_malformed.urdf --closures ${urdf}/fivebar_3d.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_unknown_frame "bad_unknown_frame.yaml: closed_loop\\[0\\]: unknown frame 'tip3' \\(neither a link nor a joint of "
      hybridyn-gen ${urdf}/fivebar.urdf --closures ${urdf}/bad_unknown_frame.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_motor_fixed "bad_motor_fixed.yaml: name_mot\\[1\\]: 'tip2_frame' is a fixed joint, not a movable one"
      hybridyn-gen ${urdf}/fivebar.urdf --closures ${urdf}/bad_motor_fixed.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_inertia "bad_inertia.urdf: link 'distal1': the inertia tensor violates the triangle inequality"
      hybridyn-gen ${urdf}/bad_inertia.urdf --closures ${urdf}/fivebar_3d.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_mimic "bad_mimic.urdf: joint 'theta2' is a mimic joint \\(of 'theta1'\\): not supported"
      hybridyn-gen ${urdf}/bad_mimic.urdf --closures ${urdf}/fivebar_3d.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_not_assembled "bad_far.urdf: the closures cannot be assembled: .*closure 'loop_tip1_tip2' stays open"
      hybridyn-gen ${urdf}/bad_far.urdf --closures ${urdf}/fivebar_3d.yaml --out ${urdf_out})
    hybridyn_cli_test(ERROR urdf_error_through_cli "bad_inertia.urdf: link 'distal1': the inertia tensor violates"
      hybridyn info --model ${urdf}/bad_inertia.urdf --closures ${urdf}/fivebar_3d.yaml)
    add_test(NAME cli.any_model.urdf
             COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DMODEL=${urdf}/fivebar_3d_model.yaml
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/any-urdf -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_any_model.cmake)
    set_tests_properties(cli.any_model.urdf PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/any-urdf-cache")
  endif()
  add_test(NAME cli.model_file_cache
           COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -DMODEL=${CMAKE_CURRENT_BINARY_DIR}/outside/fourbar.yaml
                   -DCACHE=${CMAKE_CURRENT_BINARY_DIR}/model-cache -P ${CMAKE_CURRENT_SOURCE_DIR}/model_file_cache.cmake)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/outside/broken.yaml "format: hybridyn-model 1\nname: broken\nparameters: [1, 2]\n")
  hybridyn_cli_test(ERROR model_file_malformed "hybridyn: error: [^ ]*/outside/broken.yaml:1:1: missing required key 'bodies'"
    hybridyn info --model ${CMAKE_CURRENT_BINARY_DIR}/outside/broken.yaml)
  hybridyn_cli_test(ERROR model_file_missing "hybridyn: error: /nonexistent/robot.yaml: no such model file"
    hybridyn info --model /nonexistent/robot.yaml)
endif()

# Bad input: a clear error naming the problem, a non-zero exit, never a crash.
hybridyn_cli_test(ERROR unknown_subcommand "A subcommand is required" hybridyn)
hybridyn_cli_test(ERROR cache_no_such_folder "hybridyn: error: cache: --folder [^ ]*/no_such_cache: no such folder"
  hybridyn cache --folder ${CMAKE_CURRENT_BINARY_DIR}/no_such_cache)
hybridyn_cli_test(ERROR misspelt_subcommand
  "hybridyn: error: unknown subcommand 'simulte' \\(expected one of info, fk, ik, singular, id, simulate, cases, verify, workspace, draw, cache\\)"
  hybridyn simulte --to 1)
hybridyn_cli_test(ERROR unknown_flag "The following arguments were not expected: red --colour"
  hybridyn fk --strokes 0,0,0 --colour red)
hybridyn_cli_test(ERROR missing_value "--strokes: 1 required FLOAT missing" hybridyn fk --strokes)
hybridyn_cli_test(ERROR nan_strokes "hybridyn: error: --strokes: values must be finite, got nan as value 1 of 3" hybridyn fk --strokes nan,0.06,0.06)
hybridyn_cli_test(ERROR nan_middle_stroke "hybridyn: error: --strokes: values must be finite, got nan as value 2 of 3" hybridyn fk --strokes 0.9,nan,0.1)
hybridyn_cli_test(ERROR inf_position "hybridyn: error: --position: values must be finite, got inf as value 1 of 3" hybridyn ik --position inf,0,0.6)
hybridyn_cli_test(ERROR wrong_count "--strokes: At least 3 required but received 2" hybridyn fk --strokes 0.06,0.06)
# An empty value (a script's --actuated "$THETA" with THETA unset) was read as 0.
hybridyn_cli_test(ERROR empty_value "hybridyn: error: --actuated: an empty value \\(expected a value between each two commas; an unset shell variable\\?\\)"
  hybridyn fk --model fourbar --actuated " ")
# An empty field ("$A,$B" with one unset): CLI11 drops it while splitting.
hybridyn_cli_test(ERROR empty_field "hybridyn: error: --seed: an empty value in '1\\.5708,,1\\.39' \\(expected a value between each two commas"
  hybridyn fk --model fourbar --actuated 1.2 --seed 1.5708,,1.39)
hybridyn_cli_test(ERROR empty_last_field "hybridyn: error: --actuated: an empty value in '1\\.2,'"
  hybridyn fk --model fourbar --actuated=1.2,)
# Out of reach both ways: followed from the reference crank angle 1.5708 in 32
# steps, step 23's 1.5708 (1 - 23/32) = 0.4417875 is the first below the loop's
# limit acos(0.1075/0.12) = 0.4605 (step 22's is 0.4909); then one solve fails too.
hybridyn_cli_test(ERROR fk_out_of_reach_followed
  "hybridyn: error: assembly did not converge in 50 iterations \\(max \\|Gamma\\| = [0-9.]+\\) for theta1 = 0: .* \\(one solve from the start pose, after following the actuated values from it had stopped at step 23 of 32: assembly did not converge .* for theta1 = 0\\.4417875: "
  hybridyn fk --model fourbar --set l1=0.2 --actuated 0)
# A span that cannot be recorded: --to 1e308 grew memory without end.
hybridyn_cli_test(ERROR simulate_span_too_long
  "hybridyn: error: simulate: 1e\\+06 s recorded every 0\\.01 s is 1e\\+08 samples, more than 1e\\+07 \\(0\\.48 GB of q and qd\\): shorten the span or record less often"
  hybridyn simulate --model fourbar --from 0 --to 1e6)
hybridyn_cli_test(ERROR simulate_span_overflows "hybridyn: error: simulate: 1e\\+308 s recorded every 0\\.01 s is over 1\\.8e\\+308 samples"
  hybridyn simulate --model fourbar --from 0 --to 1e308)
# A blank value among an option's separate values (--actuated 2.4 "", also
# after --actuated=2.4) was read as 0.
hybridyn_cli_test(ERROR empty_value_after_equals
  "hybridyn: error: --actuated: an empty value \\(expected a value between each two commas"
  hybridyn fk --model fivebar --actuated=2.4 "")
# A force element outside its domain at a stage of a step: named with the time.
hybridyn_cli_test(ERROR simulate_force_domain
  "hybridyn: error: simulate: at t = 0 s \\(a stage of a step\\): forward dynamics: the force elements' generalized forces are not numbers \\(NaN\\) .*; the state there: max \\|q\\| = 0, max \\|qd\\| = 0"
  hybridyn simulate --model spring_mass --q0 0 --to 0.01)
hybridyn_cli_test(ERROR empty_separate_value
  "hybridyn: error: --actuated: an empty value \\(expected a value between each two commas"
  hybridyn fk --model fivebar --actuated 2.4 "")
hybridyn_cli_test(ERROR blank_field "hybridyn: error: --efforts: an empty value in '1, ,2' \\(expected a value"
  hybridyn simulate --model fivebar --efforts "1, ,2" --to 0.01)
# Consistent rates of 1e160 (the four-bar's crank at 1e160 rad/s): Jdot qd
# overflows; it said "max |J qdd + Jdot qd| = nan, tolerance inf".
hybridyn_cli_test(ERROR id_state_overflow
  "hybridyn: error: --state: qd or qdd is too large for double precision: J qdd \\+ Jdot qd overflows \\(max \\|qd\\| = 1e\\+160, max \\|qdd\\| = 0\\)"
  hybridyn id --model fourbar --state 1.5708,-1.2909853804466258,1.3878425878277036,1e+160,-9.41907420874474e+159,5.3703963081929044e+159,0,0,0)
hybridyn_cli_test(ERROR out_of_reach "hybridyn: error: forward kinematics did not converge in 50 iterations \\(max \\|Gamma\\| = [0-9.e+-]+\\) for d15 = 3"
  hybridyn fk --strokes 3,3,3)
hybridyn_cli_test(ERROR ik_unreachable "hybridyn: error: inverse kinematics did not converge .*the pose is out of the platform's and arm's reach"
  hybridyn ik --position 0.5,0,0.6)
# A planar tool pose (beta = theta13 = 0, theta14 = 0.48 from fk --arm 0,0.48,0): alpha and theta14 move the tool alike.
# The four-bar with l1 = 0.2 is no crank-rocker: the crank cannot go below
# 0.4603 rad (|crank end - rocker pivot| = l2 - l3 there), which this sweep
# from 1.5647 rad down at 0.78 rad/s passes at t* = (1.56468429 - 0.46049343)
# / 0.78 = 1.415629314 s (|crank end - rocker pivot|^2 = 0.13 - 0.12 cos theta1
# = 0.15^2). The end of the poses is bisected to 1e-10 s: that last pose, with
# J_p next to singular there, is the singular point where the trajectory
# leaves the workspace; then the refusal to call the rest searched.
hybridyn_cli_test(ERROR singular_trajectory_out_of_reach
  "^1 singular points along .*\n  t = 1\\.415629314: forward \\(type II\\); sigma_min/sigma_max of J_p [0-9.]+e-0[5-9], \\|J_a\\| \\(one column\\) [0-9.]+\n    the trajectory's last pose: none at t = 1\\.4156293140[0-9]*, just after \\(the trajectory leaves the workspace at its edge there, or the assembly cannot follow it through the singular pose, where branches meet\\)\nsmallest sigma_min/sigma_max met: of J_p [0-9.]+e-0[5-9] at t = 1\\.415629314\n.*hybridyn: error: .*fourbar_crank_out_of_reach.csv: the search stopped at the forward singular point t = 1\\.415629314 s, short of the trajectory's end 2 s: assembly did not converge"
  hybridyn singular --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_out_of_reach.csv)
# A start that is no motion is assembled, and the run says so (theta2 = -1.27
# is the four-bar file's unassembled value; the loop closes near -1.285).
hybridyn_cli_test(OUTPUT simulate_assembles_q0
  "NOTE: --q0 was assembled from its actuated values \\(the loops did not close\\): the largest change theta2 from -1\\.27 to -1\\.285[0-9]*\n.*NOTE: --qd0 was made consistent .*simulated fourbar"
  hybridyn simulate --model fourbar --q0 1.56468429,-1.27,1.38455854 --qd0 0,1,0 --to 0.01)
# A closed start whose crank is a whole turn on (1.5708 + 2 pi): no NOTE (it
# said the loops did not close, the angle only wrapped).
hybridyn_cli_test(OUTPUT simulate_q0_whole_turns "^simulated fourbar from 0 s to 0\\.01 s"
  hybridyn simulate --model fourbar --q0 7.853985307179586,-1.2909853804466258,1.3878425878277036 --to 0.01 --csv ${CMAKE_CURRENT_BINARY_DIR}/whole_turns.csv)
# The same four-bar from 0.3 rad, below the crank's limit: nothing searched.
hybridyn_cli_test(ERROR singular_trajectory_out_of_reach_at_start
  "hybridyn: error: .*fourbar_crank_out_of_reach_at_start.csv: no pose at the trajectory's start t = 0 s: assembly did not converge"
  hybridyn singular --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_out_of_reach_at_start.csv)
# The five-bar's crank at pi rad/s for 2 s (a whole turn), the other motor
# still. With steps of 0.25 s (pi/4 of crank) each pose is still followed
# from the last through sub-steps of span / 2000: one working mode, no jump
# (assembled straight from the pose at 1.25, t = 1.5 lands in another mode;
# det J_p and det J_a change sign there; GeneralRuntime.JumpsOfAFixedSeedPath*
# and the Python test show how such a jump is reported).
hybridyn_cli_test(OUTPUT singular_trajectory_coarse_step_follows_one_mode
  "^0 singular points along .*fivebar_crank_turn.csv \\(t from 0 to 2\\)\nsmallest sigma_min/sigma_max met"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --step 0.25)
# The same crank trajectory out of reach after t = 1.41 (see
# singular_trajectory_out_of_reach), walked in steps of 0.5 s: the sub-steps
# find the gap that a step from 1 to 1.5 would jump over, and the bisection
# between 1 and 1.5 the same edge.
hybridyn_cli_test(ERROR singular_trajectory_out_of_reach_coarse_step
  "the search stopped at the forward singular point t = 1\\.415629314 s, short of the trajectory's end 2 s: assembly did not converge"
  hybridyn singular --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_out_of_reach.csv --step 0.5)
# The four-bar with a 0.2 m crank, its crank at theta* + (t - 1)^2 / 2 with
# theta* = acos(0.1075 / 0.12) = 0.46049 rad, where the crank end is
# l2 - l3 = 0.15 m from the rocker pivot (|C - R|^2 = 0.13 - 0.12 cos theta):
# the trajectory touches the fold at t = 1 and turns back, crossing nothing.
# The ratio's minimum is searched between the walk's samples (it is about
# 1e-6 of t from 1: the assembly's own resolution at a singular J_p).
hybridyn_cli_test(OUTPUT singular_trajectory_touches_fold
  "^0 singular points along .*\nsmallest sigma_min/sigma_max met: of J_p [0-9.]+e-0[6-9] at t = (0\\.99999[0-9]+|1(\\.00000[0-9]+)?)\nNOTE: J_p came within sigma_min/sigma_max [0-9.]+e-0[6-9] of singular at t = (0\\.99999[0-9]+|1(\\.00000[0-9]+)?), where det J_p does not change sign: the trajectory touches a forward singularity there or folds back at it"
  hybridyn singular --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_touches_fold.csv)
# The same with the walk's samples at 0.9 and 1.2 s: there sigma_min/sigma_max
# is 0.027 and more (it falls linearly to the fold), and the search between
# them still finds the fold.
hybridyn_cli_test(OUTPUT singular_trajectory_touches_fold_between_steps
  "smallest sigma_min/sigma_max met: of J_p [0-9.]+e-0[6-9] at t = (0\\.99999[0-9]+|1(\\.00000[0-9]+)?)\nNOTE: J_p came within sigma_min/sigma_max [0-9.]+e-0[6-9] of singular at t = (0\\.99999[0-9]+|1(\\.00000[0-9]+)?), where det J_p does not change sign"
  hybridyn singular --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_touches_fold.csv --step 0.3)
# id along it: the efforts are computed, and a NOTE says where J_p's
# condition number is largest.
hybridyn_cli_test(OUTPUT id_trajectory_touches_fold
  "largest condition number [0-9.]+e\\+0[5-7]\\)\nNOTE: the condition number of J_p reached [0-9.]+e\\+0[5-7] at t = 1: the trajectory passes near a forward \\(type II\\) singularity there, or reaches it and folds back .*'singular --trajectory .*fourbar_crank_touches_fold.csv' locates it"
  hybridyn id --model fourbar --set l1=0.2 --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_touches_fold.csv --out ${CMAKE_CURRENT_BINARY_DIR}/touches_fold_efforts.csv)
# Compiled on first use: a build with the generator only.
if(HYBRIDYN_HAVE_GENERATOR)
  # A 3-RRR with a wrist, written by a new user (tests/data/rrr3_wrist.yaml),
  # along a platform motion planned through a forward singularity: followed from
  # the actuated coordinates, the assembly folds back at t = 0.4675, which the
  # walk's steps (1/200 of the span) saw as sigma_min/sigma_max 2.4e-4 and the
  # search between them finds; verify passes on that model.
  hybridyn_cli_test(OUTPUT singular_rrr3_wrist_folds_back
    "^0 singular points along .*\nsmallest sigma_min/sigma_max met: of J_p [0-9.]+e-0[6-9] at t = 0\\.4674[0-9]*, .*\nNOTE: J_p came within sigma_min/sigma_max [0-9.]+e-0[6-9] of singular at t = 0\\.4674[0-9]*, where det J_p does not change sign"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist_type_ii.csv)
  # The output's inverse (type I) test (the model names its tool frame):
  # rrr3_wrist_stretched_leg.csv turns theta1 linearly through -pi/2 at
  # t = 0.37 with theta2, theta3 at their values for the platform at
  # (0, -0.2, 0), where leg 1 reaches it stretched (|A1 C1| = 0.6 m = l1 + l2;
  # the other two by the elbows' law of cosines, elbows down): the elbow psi1
  # passes through 0 there while the platform and the wrist stand still. J_a
  # (6 x 4) keeps its rank; [J; J_tool] has one null direction at generic
  # poses (the planar tool leaves the wrist against the platform's turn) and a
  # second there.
  hybridyn_cli_test(OUTPUT singular_rrr3_wrist_stretched_leg
    "^1 singular points along .*\n  t = 0\\.3(7|69999[0-9]*|700000[0-9]*): inverse \\(type I\\); sigma_min/sigma_max of J_p [0-9.]+, sigma/sigma_1 of \\[J; J_tool\\] [0-9.]+e-(0[7-9]|1[0-9])\n.*\ninverse \\(type I\\) test: the tool frame 'tool' still while a motor moves, where \\[J; J_tool\\] gains a null direction beyond the 1 it has at generic poses"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist_stretched_leg.csv)
  # The five-bar with its end point as the tool (tests/data/fivebar_tool.yaml),
  # the crank turning: the end point stands still where leg 1 is folded
  # (t = 0.5531374110) and stretched (t = 1.5515108893), the times where the
  # circle of P about B2 meets the line of A1 B1 at |A1 P| = l1 - l2 and
  # l1 + l2 (computed by hand from the geometry, on this assembly branch).
  # With the tool's turn as an output too (pose, the default), the end point
  # still with the distal link turning is no standstill: none.
  hybridyn_cli_test(OUTPUT singular_fivebar_tool_position
    "^2 singular points along .*\n  t = 0\\.55313741[0-9]*: inverse \\(type I\\); [^\n]*\n  t = 1\\.551510889[0-9]*: inverse \\(type I\\); .*inverse \\(type I\\) test: the origin of the tool frame 'end' \\(--tool-output position\\) still while a motor moves"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_tool.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --tool-output position)
  hybridyn_cli_test(OUTPUT singular_fivebar_tool_pose
    "^0 singular points along .*\nsmallest sigma_min/sigma_max met: of J_p [0-9.]+ at t = [0-9.]+, sigma_min/sigma_max of \\[J; J_tool\\] 0\\.0[1-9][0-9]* at t = [0-9.]+\ninverse \\(type I\\) test: the tool frame 'end' still while a motor moves, where \\[J; J_tool\\] gains a null direction\n"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_tool.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv)
  # The same five-bar swept along theta1 (theta2 fixed): workspace.csv's
  # output_sigma_ratio, nearest 0 at the grid value next to the folded leg's
  # theta1 = 2.4134643 + pi 0.5531374110 rad = 237.846 deg (above), 237.78132.
  hybridyn_cli_test(OUTPUT workspace_sweep_tool_output
    "smallest sigma_min/sigma_max of \\[J; J_tool\\] \\(the inverse test of the tool frame 'end', its origin\\): 0\\.000[0-9]+ at theta1 = 237\\.78132 deg\n"
    hybridyn workspace --model ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_tool.yaml --axes theta1 --fix theta2=0.7281283350809726 --range-deg 180 --step-deg 0.5 --tool-output position --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_tool_output)
  # A 2R arm with a passive link hanging beyond its tool (tests/data/arm2r_pend.yaml,
  # a reviewer's): the tool does not see q3, a generic null direction that
  # moves no motor; the elbow q2 = t - 0.4123 stretches at t = 0.4123, an
  # inverse point all the same (before, the passive direction hid it).
  hybridyn_cli_test(OUTPUT singular_passive_joint_beyond_the_tool
    "^1 singular points along .*\n  t = 0\\.4123(0000[0-9]*)?: inverse \\(type I\\); .*beyond the 1 it has at generic poses"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/arm2r_pend.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/arm2r_pend_stretch.csv --tool-output position)
  # The elbow stretched at t = 1.997, within half a step (0.01 s) of the
  # trajectory's end: not searched, and said so.
  hybridyn_cli_test(OUTPUT singular_output_crossing_at_the_end
    "^0 singular points along .*\nNOTE: \\[J; J_tool\\] is smallest \\(sigma/sigma_1 0\\.000[0-9]+\\) at the trajectory's end, t = 2: a crossing within half a step of it is not searched"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/arm2r_pend.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/arm2r_pend_edge.csv --tool-output position)
  hybridyn_cli_test(ERROR singular_tool_output_unknown
    "hybridyn: error: --tool-output: expected pose or position, got 'orientation'"
    hybridyn singular --model ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_tool.yaml --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --tool-output orientation)
  hybridyn_cli_test(OUTPUT verify_rrr3_wrist "all 21 checks passed"
    hybridyn verify --model ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist.yaml)
  # From rest at a type II pose of it (every elbow at 90 degrees; the singular
  # values of J_p are 1.7 ... 5e-17, of J 1.8 ... 0.20: J has full rank): the
  # rates at rest close the loops and are kept, and forward dynamics is defined
  # there (before, simulate refused: "consistent rates: ... rank 5 of 6").
  hybridyn_cli_test(OUTPUT simulate_rrr3_wrist_from_a_type_ii_pose
    "simulated rrr3_wrist from 0 s to 0.05 s: [0-9]+ steps accepted"
    hybridyn simulate --model ${CMAKE_CURRENT_SOURCE_DIR}/data/rrr3_wrist.yaml --to 0.05
    --q0 0.0,0.0,0.6435011087932843,-2.498091544796509,1.5707963267948966,-0.4036964424033136,1.5707963267948957,1.6906986599898817,1.5707963267948966,0.0)
endif()
# The 3PRS-RRP with its sliders level all the way (0.064082 + 0.02 t each, the
# arm turning): its tool frame is singular at every such pose (the platform
# tilts about theta14's axis while theta14 turns back; Python
# test_the_3prs_rrp_tool_is_singular_with_its_sliders_level), which singular
# says, keeping det J_a's test.
hybridyn_cli_test(OUTPUT singular_prs3_sliders_level
  "^0 singular points along .*\nsmallest sigma_min/sigma_max met: of J_p [0-9.]+ at t = [0-9.]+, of J_a [0-9.]+ at t = [0-9.]+\nNOTE: \\[J; J_tool\\] \\(the tool frame 'tool'\\) was singular at every pose visited \\(sigma_min/sigma_max at most [0-9.]+e-(1[6-9]|2[0-9]), with 0 null directions at generic poses near the start\\): the trajectory keeps to an inverse \\(type I\\) singularity of the tool all the way"
  hybridyn singular --model 3prs_rrp --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/prs3_sliders_level.csv)
hybridyn_cli_test(ERROR singular_tool_output_without_tool
  "hybridyn: error: singular --tool-output: model 'fivebar' has no tool frame \\(add outputs: \\{tool: FRAME\\} to its model file\\)"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --tool-output position)
# An --out that cannot be created is refused before the rows are solved.
hybridyn_cli_test(ERROR id_trajectory_unwritable_out
  "hybridyn: error: cannot write /proc/hybridyn_efforts\\.csv: cannot create /proc/hybridyn_efforts\\.csv\\.tmp \\("
  hybridyn id --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --out /proc/hybridyn_efforts.csv)
hybridyn_cli_test(ERROR workspace_fix_qz_on_prs3
  "hybridyn: error: --fix qz=0\\.55: the 3PRS-RRP's platform height is held by --qz \\(give --qz 0\\.55\\)"
  hybridyn workspace --fix qz=0.55 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_fix_qz)
hybridyn_cli_test(ERROR workspace_tool_output_without_tool
  "hybridyn: error: workspace --tool-output: model 'fivebar' has no tool frame"
  hybridyn workspace --model fivebar --axes theta1 --fix theta2=0.7 --tool-output position --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/workspace_no_tool)
hybridyn_cli_test(ERROR singular_tool_output_without_trajectory
  "hybridyn: error: --tool-output: only with --trajectory"
  hybridyn singular --model fivebar --tool-output position)
# theta1 = pi - s, theta2 = s, s = (t - 1.0123) / 2: at t = 1.0123 both
# proximal links lie along the base line, the elbows 0.2 + 0.4 cos s = 0.6 m
# = 2 l2 apart, the distal links in line (a forward singularity; the end
# point, at the origin, is on the motors' line, where J_a loses rank too).
# The assembly hops between the two branches that meet there; the point is
# found all the same, within the square-root sensitivity of the fold.
hybridyn_cli_test(OUTPUT singular_trajectory_distal_links_in_line
  "^2 singular points along .*\n  t = 1\\.012(29|30)[0-9]*: forward \\(type II\\); sigma_min/sigma_max of J_p [0-9.]+e-(09|1[0-9])"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_distal_links_in_line.csv)
# The same 1.7e9 s later: t's resolution there (2.4e-7 s) is coarser than
# the bisection's tolerance; the point is as located as t allows, not "only
# bracketed", and its t keeps its fractions.
hybridyn_cli_test(OUTPUT singular_trajectory_late
  "^2 singular points along .* \\(t from 1700000000 to 1700000002\\)\n  t = 1700000001\\.012[0-9]*: forward \\(type II\\)[^\n]*\n    located to \\[1700000001\\.012[0-9]*, 1700000001\\.012[0-9]*\\], as closely as t's own resolution there allows"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_distal_links_in_line_late.csv)
# The crank turn at the default step: nothing singular, no NOTE.
hybridyn_cli_test(OUTPUT singular_trajectory_no_jump
  "^0 singular points along .*fivebar_crank_turn.csv \\(t from 0 to 2\\)\nsmallest sigma_min/sigma_max met: [^\n]*\nNOTE: no inverse \\(type I\\) point: J_a, the motors' columns of J, kept its rank[^\n]*\n$"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv)
hybridyn_cli_test(ERROR singular_trajectory_negative_step "hybridyn: error: --step: expected a positive number of seconds, got '-1'"
  hybridyn singular --model fourbar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fourbar_crank_out_of_reach.csv --step -1)
# 9e13 steps overflowed the 3PRS-RRP walk's count, which then walked none and
# reported "0 singular points" (it is now the general walk, which refuses it).
hybridyn_cli_test(ERROR singular_case_tiny_step
  "hybridyn: error: locate_singularities: \\(t1 - t0\\) / dt = 9e\\+13 steps, more than 1e\\+07; expected a larger step"
  hybridyn singular --case alpha --step 1e-12)
hybridyn_cli_test(ERROR singular_trajectory_step_beyond_span
  "hybridyn: error: --step: expected at most the trajectory's span 2 s, got 5"
  hybridyn singular --model fivebar --trajectory ${CMAKE_CURRENT_SOURCE_DIR}/data/fivebar_crank_turn.csv --step 5)
hybridyn_cli_test(ERROR singular_case_nan_step "hybridyn: error: --step: expected a positive number of seconds, got 'nan'"
  hybridyn singular --case alpha --step nan)
hybridyn_cli_test(ERROR ik_singular
  "hybridyn: error: inverse kinematics: the tool pose is a singular configuration .*these move together without moving the tool: alpha \\(-?0\\.7[0-9]*\\).*theta14 \\(-?0\\.7"
  hybridyn ik --position 0.013853375,0,0.602209845 --rotation 0.886994923,0,0.461779176,0,1,0,-0.461779176,0,0.886994923)
# A relative output folder (as the Quick start gives it): gnuplot runs inside
# it and its log is opened where the caller means, so all 12 figures are drawn.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases-relative)
hybridyn_cli_test(OUTPUT cases_relative_out "wrote out/alpha.csv, beta.csv, summary.json, report.md and 12 figures"
  hybridyn cases --step 1 --out out)
set_tests_properties(cli.cases_relative_out PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cases-relative)
hybridyn_cli_test(ERROR cases_bad_step "hybridyn: error: case studies: the step must be in \\(0, 10\\] s, got -1"
  hybridyn cases --step -1 --out ${CMAKE_CURRENT_BINARY_DIR}/cases-bad)
# At the located singular point, found by hybridyn singular in the same test (no literal time).
add_test(NAME expect_error.singular_id
         COMMAND ${CMAKE_COMMAND} -DHYBRIDYN=$<TARGET_FILE:hybridyn> -P ${CMAKE_CURRENT_SOURCE_DIR}/singular_id.cmake)
# The case studies' options on another model: refused by name, not ignored.
hybridyn_cli_test(ERROR case_on_another_model
  "hybridyn: error: id: --case is for the 3PRS-RRP's case studies, not for model 'fourbar'; give --state q,qd,qdd or --trajectory"
  hybridyn id --model fourbar --case beta --state 1.5708,0.5,0.9,0,0,0,0,0,0)
hybridyn_cli_test(ERROR passive_on_another_model
  "hybridyn: error: simulate: --passive is for the 3PRS-RRP's case studies, not for model 'fourbar'; without --efforts its efforts are zero"
  hybridyn simulate --model fourbar --passive)
hybridyn_cli_test(ERROR cases_of_another_model
  "hybridyn: error: cases: the paper's case studies are of the 3PRS-RRP \\(models/3prs_rrp.yaml and its variants\\), not of model 'fourbar'"
  hybridyn cases --model fourbar --out ${CMAKE_CURRENT_BINARY_DIR}/cases_none)
hybridyn_cli_test(ERROR model_is_a_folder "hybridyn: error: [^\n]*/models: a folder, not a model file"
  hybridyn info --model ${CMAKE_SOURCE_DIR}/models)
# The spring-mass's slider on its anchor: a spring of zero length, its force NaN.
hybridyn_cli_test(ERROR zero_length_spring_id
  "hybridyn: error: inverse dynamics: the force elements' generalized forces are not numbers \\(NaN\\) on x at this state: a spring of zero length"
  hybridyn id --model spring_mass --state 0,0,0)
# The five-bar's forward (type II) singularity (theta1 = pi, theta2 = 0): the
# loop's x constraint no longer sees the passive coordinates; refused by
# kappa_1 of J_p in the model's units (equilibration alone read about 4 and
# gave 3e16 N).
hybridyn_cli_test(ERROR fivebar_type_ii_id
  "hybridyn: error: inverse dynamics: singular configuration, the condition number \\(kappa_1\\) of the block J_p of the constraint Jacobian for the passive coordinates is [0-9.]+e\\+1[5-7] \\(limit 1e\\+10\\)"
  hybridyn id --model fivebar --state 3.141592653589793,0,-3.141592653589793,3.141592653589793,0,0,0,0,0,0,0,0)
# A seed whose passive coordinates make J_p singular with the new actuated
# values (the five-bar's distal links parallel, theta1 + phi1 = theta2 + phi2):
# the message says that it is the starting guess, not a pose.
hybridyn_cli_test(ERROR fk_singular_seed
  "hybridyn: error: assembly: the constraint Jacobian's block of the passive loop coordinates is singular \\(condition number [0-9.e+]+, limit 1e\\+10\\) at iteration 0 \\(phi1 = 0, phi2 = 1.5\\): a forward \\(type II\\) singularity of the starting guess \\(the seed's passive coordinates with these actuated values, not yet a pose\\); a seed with other passive coordinates may assemble"
  hybridyn fk --model fivebar --actuated 2.0,0.5 --seed 2.4,0.7,0,1.5)
# An actuated angle too large to mean an angle (it was reduced modulo 2 pi to some value).
hybridyn_cli_test(ERROR fk_angle_too_large
  "hybridyn: error: assembly: T1's coordinate theta1 = 1e\\+300 rad is too large for an angle \\(beyond 2\\^30 = 1.07e9 rad a double is spaced 2.4e-7 rad or more apart\\); expected the angle within a few turns"
  hybridyn fk --model fourbar --actuated 1e300)
# An output file whose folder cannot be made is refused before the run (a
# simulation that would have been thrown away), naming the folder; a missing
# folder is made (simulate_into_new_folder).
hybridyn_cli_test(ERROR simulate_csv_folder_refused
  "hybridyn: error: cannot write [^\n]*/CMakeLists.txt/out.csv: cannot make its folder [^\n]*/CMakeLists.txt \\("
  hybridyn simulate --model fivebar --to 0.01 --csv ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/out.csv)
hybridyn_cli_test(ERROR simulate_csv_is_a_folder
  "hybridyn: error: cannot write [^\n]*: it is a folder \\(expected a file name\\)"
  hybridyn simulate --model fivebar --to 0.01 --csv ${CMAKE_CURRENT_BINARY_DIR})
hybridyn_cli_test(ERROR workspace_out_folder_refused
  "hybridyn: error: cannot write into [^\n]*/CMakeLists.txt/sub: cannot make it \\("
  hybridyn workspace --model fivebar --axes theta1,theta2 --out ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt/sub)
hybridyn_cli_test(OUTPUT simulate_into_new_folder "simulated fivebar from 0 s to 0.01 s"
  hybridyn simulate --model fivebar --to 0.01 --csv ${CMAKE_CURRENT_BINARY_DIR}/new-folder/deeper/out.csv)
# A run that fails after making its output's folders (the five-bar started at
# its type II pose) leaves none of them behind.
add_test(NAME expect_error.simulate_failed_leaves_no_folder
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:hybridyn>;simulate;--model;fivebar;--q0;3.141592653589793,0,-3.141592653589793,3.141592653589793;--to;0.1;--csv;${CMAKE_CURRENT_BINARY_DIR}/failed-run/deeper/out.csv"
                 "-DREGEX=hybridyn: error: forward dynamics: singular configuration" -DSTATUS=2
                 -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/failed-run -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
hybridyn_cli_test(ERROR bad_case "hybridyn: error: unknown case study 'gamma' \\(expected alpha or beta\\)" hybridyn id --case gamma)
hybridyn_cli_test(ERROR nan_time "hybridyn: error: --time: expected a finite number" hybridyn id --time nan)
hybridyn_cli_test(ERROR bad_state "hybridyn: error: --state: q does not satisfy the constraints \\(max \\|Gamma\\| = [0-9.e+-]+, tolerance 1e-09\\)"
  hybridyn id --state 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0)
# The platform at rest while slider 1 accelerates, and a slider moving alone: no such motion exists.
hybridyn_cli_test(ERROR inconsistent_acceleration
  "hybridyn: error: --state: qdd violates the acceleration constraints \\(max \\|J qdd \\+ Jdot qd\\| = [0-9.e+-]+, tolerance 1e-09\\); no motion of the mechanism"
  hybridyn id --state 0.0640820005,0.0640820005,0.0640820005,0,0,0,0,0,0.525599998,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0)
hybridyn_cli_test(ERROR inconsistent_velocity
  "hybridyn: error: --state: qd violates the velocity constraints \\(max \\|J qd\\| = [0-9.e+-]+, tolerance 1e-09\\)"
  hybridyn id --state 0.0640820005,0.0640820005,0.0640820005,0,0,0,0,0,0.525599998,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0)
# A NaN, negative or useless tolerance is refused, by any model's path and the case study's alike.
hybridyn_cli_test(ERROR simulate_nan_tolerance
  "hybridyn: error: simulate: the error tolerances must be relative in \\[0, 1\\) and absolute finite and >= 0, not both 0, got relative nan, absolute 1e-10"
  hybridyn simulate --model fivebar --to 0.1 --rtol=nan)
hybridyn_cli_test(ERROR simulate_case_negative_tolerance
  "hybridyn: error: simulate: the error tolerances must be relative in \\[0, 1\\) and absolute finite and >= 0, not both 0, got relative 1e-10, absolute -1"
  hybridyn simulate --from 10 --to 10.1 --atol=-1)
hybridyn_cli_test(ERROR simulate_relative_tolerance_one
  "got relative 1, absolute 1e-10" hybridyn simulate --model fivebar --to 0.1 --rtol=1)
hybridyn_cli_test(ERROR simulate_both_tolerances_zero
  "not both 0, got relative 0, absolute 0" hybridyn simulate --model fivebar --to 0.1 --rtol=0 --atol=0)
# rtol = 0: pure absolute error control, accepted.
hybridyn_cli_test(OUTPUT simulate_absolute_control_only "steps" hybridyn simulate --model fivebar --to 0.05 --rtol=0 --atol=1e-8)
# A value CLI11 cannot convert: the one-line format of every other error.
hybridyn_cli_test(ERROR malformed_number "hybridyn: error: .*--state.*x"
  hybridyn id --model fivebar --state=1,2,x)
hybridyn_cli_test(ERROR bad_stabilization "hybridyn: error: --stabilization: expected projection, baumgarte or none, got 'magic'"
  hybridyn simulate --stabilization magic)
hybridyn_cli_test(ERROR bad_model "hybridyn: error: unknown model 'robot9' \\(shipped: 3prs_rrp, 3prs_rrp_extended, fourbar.*; or the path of a model file\\)"
  hybridyn info --model robot9)
hybridyn_cli_test(ERROR bad_parameters_file "hybridyn: error: /nonexistent.yaml: cannot read the parameter file"
  hybridyn info --parameters /nonexistent.yaml)
hybridyn_cli_test(ERROR cases_negative_mass
  "error: parameter m3 = -5: body 'platform_disc' needs a mass >= 0 \\(got -5\\)"
  hybridyn cases --set m3=-5 --out ${CMAKE_CURRENT_BINARY_DIR}/cases-negative-mass)
hybridyn_cli_test(ERROR info_zero_rod
  "error: parameter a6 = 0: constraint 'rod_length1' needs a distance > 0 \\(got 0\\)"
  hybridyn info --set a6=0)
# A semicolon inside one argument stays in that argument.
hybridyn_cli_test(ERROR semicolon_argument "unknown parameter 'a;b'" hybridyn info "--set" "a;b=1")
# An instruction set the compiler does not know is refused when the project is configured.
hybridyn_cli_test(ERROR configure_unknown_arch
  "HYBRIDYN_ARCH=no-such-cpu: the compiler [^;]*does not[^;]*accept[^;]*-march=no-such-cpu;"
  ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/configure-unknown-arch -G ${CMAKE_GENERATOR}
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DHYBRIDYN_ARCH=no-such-cpu -DHYBRIDYN_BUILD_TESTS=OFF)
# The generator: a broken model gets one message and leaves no file behind.
if(HYBRIDYN_HAVE_GENERATOR)
  hybridyn_cli_test(ERROR gen_missing_file "hybridyn-gen: error: /nonexistent.yaml: cannot open the model file for reading"
    hybridyn-gen /nonexistent.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/gen-none)
  add_test(NAME gen_check_stale_force_files
           COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:hybridyn-gen> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gen-stale
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_check_stale.cmake)
  add_test(NAME gen_no_partial_output
           COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:hybridyn-gen> -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/gen-partial
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/gen_no_partial_output.cmake)
endif()

# Install into a temporary prefix, then build and run the example and the README sample against it.
if(NOT HYBRIDYN_SANITIZE AND HYBRIDYN_HAVE_GENERATOR)  # the example project generates its own model
  add_test(NAME install_and_consume
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
  set_tests_properties(install_and_consume PROPERTIES TIMEOUT 900)
endif()


# The benchmark program's standard flags (no timing is asserted).
if(TARGET hybridyn_bench)
  add_test(NAME bench_json_format COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:hybridyn_bench>
                                          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_json.cmake)
  add_test(NAME bench_compare_script COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:hybridyn_bench>
                                             -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/bench_compare.sh
                                             -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_compare.cmake)
endif()
