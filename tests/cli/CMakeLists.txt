# Command-line tests: the executable's help, describe, and its refusal of bad input with
# a non-zero status and a message that names the problem.
set(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
function(ispg_cli_test name regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -E env ${env} $<TARGET_FILE:ispg> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
function(ispg_cli_failure name pattern)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${env} bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh
                   "${pattern}" $<TARGET_FILE:ispg> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

ispg_cli_test(help "Physics modules built into this executable.*poisson" --help)
ispg_cli_test(version "ispg [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit" --version)
ispg_cli_test(describe_all "kernel: cubic_box.*one of: cubic_box" describe)
ispg_cli_test(describe_module "modules:.*poisson:.*wavenumber" describe poisson)
ispg_cli_test(describe_section "end_time: 1.*Simulated time at which the run stops" describe time)
ispg_cli_test(check_valid "valid" check ${PROJECT_SOURCE_DIR}/tutorials/00_particle_poisson/case.yaml)
ispg_cli_failure(misspelt_override "unknown key 'end_tme'"
  check ${PROJECT_SOURCE_DIR}/tutorials/00_particle_poisson/case.yaml --set time.end_tme=1)
ispg_cli_failure(missing_case "cannot open case file" run /nonexistent/case.yaml)
ispg_cli_failure(unknown_command "unknown command 'rnu'" rnu case.yaml)
ispg_cli_failure(unknown_describe "no module or section named 'nosuch'" describe nosuch)
ispg_cli_failure(surface_tension_without_gamma "surface_tension > 0"
  run ${PROJECT_SOURCE_DIR}/tests/verification/static_drop.yaml --set material.surface_tension=0 --no-output --max-steps 1)
ispg_cli_failure(layer_curvature_without_colour "layer_curvature works on the colour estimator"
  run ${PROJECT_SOURCE_DIR}/tests/verification/static_drop.yaml --set modules.surface_tension.estimator=jet
  --set modules.surface_tension.layer_curvature=0.1 --no-output --max-steps 1)
ispg_cli_failure(volume_constraint_with_walls "volume_constraint: surface_mesh is for a free body"
  run ${PROJECT_SOURCE_DIR}/tutorials/01_solder_cube_to_cap/case.yaml
  --set modules.incompressible.volume_constraint=surface_mesh --no-output --max-steps 1)
ispg_cli_failure(ghost_nodes_with_closed_shift_projection "ghost_nodes leaves no free-surface rows"
  run ${PROJECT_SOURCE_DIR}/tests/verification/cube_to_sphere.yaml
  --set modules.incompressible.free_surface_rows=ghost_nodes
  --set modules.incompressible.shift_projection_surface=closed --no-output --max-steps 1)
# The gradient wall rows with the checkerboard term (pressure_poisson.hpp) keep the column
# at rest exact: the term vanishes for the linear hydrostatic pressure.
ispg_cli_test(hydrostatic_stabilized_wall_rows "pressure_error_l2 +[0-9.]+e-(09|1[0-9])"
  run ${PROJECT_SOURCE_DIR}/tests/verification/hydrostatic.yaml --no-output --progress none
  --set scene.blocks.column.spacing=0.1 --set modules.incompressible.wall_rows=neumann
  --set modules.incompressible.wall_row_stabilization=1)
ispg_cli_failure(volume_setpoint_without_density_relaxation "set density_relaxation > 0 too"
  run ${PROJECT_SOURCE_DIR}/tutorials/01_solder_cube_to_cap/case.yaml --set modules.incompressible.density_relaxation=0
  --set modules.incompressible.volume_setpoint_gain=0.02 --no-output --max-steps 1)
ispg_cli_failure(wall_row_stabilization_without_gradient_rows "works on the gradient rows of wall_rows: neumann"
  run ${PROJECT_SOURCE_DIR}/tests/verification/hydrostatic.yaml --set modules.incompressible.wall_row_stabilization=1
  --no-output --max-steps 1)
