# Verification cases of the flow solver against analytic and published solutions. Each
# test `verification.<name>` runs tests/verification/<name>.py, which runs the case file
# <name>.yaml at several resolutions, asserts the limits, and writes its summary.json
# (errors, orders, particle counts, steps, wall seconds) to build/verification/<name>/.
# Debian's interpreter, which has the numpy and h5py that scripts/install_dependencies.sh
# installs (cube_to_sphere.py reads its snapshots with them), unless one is given; another
# python3 earlier on the PATH (a user's virtual environment) may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
function(ispg_verification name)
  add_test(NAME verification.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py --ispg $<TARGET_FILE:ispg>
                   --case ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml --out ${PROJECT_BINARY_DIR}/verification/${name})
  set_tests_properties(verification.${name} PROPERTIES LABELS verification TIMEOUT 900)
endfunction()

# Pending: registered so that `ctest -N` and every run list them, but disabled (reported
# as "Not Run (Disabled)") until the solver passes them. Configure with
# -DISPG_RUN_PENDING_VERIFICATION=ON to run them. Why each one is pending: README.
function(ispg_verification_pending name)
  ispg_verification(${name})
  set_property(TEST verification.${name} APPEND PROPERTY LABELS pending)
  if(NOT ISPG_RUN_PENDING_VERIFICATION)
    set_tests_properties(verification.${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()
option(ISPG_RUN_PENDING_VERIFICATION "Enable the verification tests the solver does not pass yet" OFF)

ispg_verification(hydrostatic)
ispg_verification(poiseuille)
ispg_verification(taylor_green)
ispg_verification_pending(dam_break)     # front 10-16% ahead of the table
ispg_verification(static_drop)
ispg_verification(cube_to_sphere)
# The straining cube of benchmarks/cube_strain.yaml (no surface tension): the free-surface
# rows' volume against the formula (strain_box.py; 20 s).
add_test(NAME verification.strain_box
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/strain_box.py --ispg $<TARGET_FILE:ispg>
                 --case ${PROJECT_SOURCE_DIR}/benchmarks/cube_strain.yaml --out ${PROJECT_BINARY_DIR}/verification/strain_box)
set_tests_properties(verification.strain_box PROPERTIES LABELS verification TIMEOUT 900)
# The volume measure of its volume check against exact values (numpy only, 2 s).
add_test(NAME unit.surface_particle_volume
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_surface_particle_volume.py)
set_tests_properties(unit.surface_particle_volume PROPERTIES LABELS unit)
ispg_verification(oscillating_drop)
# A relaxation run and the case at 14 and 20 per diameter: about 8 minutes here.
set_tests_properties(verification.oscillating_drop PROPERTIES TIMEOUT 1800)
# ctest -j runs the tests in descending COST; on a fresh build it has no timings of its own,
# and it would start these last in the order above, leaving one core idle while the longest
# runs alone. The costs are their wall seconds in CI here (README: Set-up).
set_tests_properties(verification.oscillating_drop PROPERTIES COST 660)
set_tests_properties(verification.cube_to_sphere PROPERTIES COST 380)
set_tests_properties(verification.static_drop PROPERTIES COST 290)
set_tests_properties(verification.hydrostatic verification.taylor_green PROPERTIES COST 90)

# The solder cube of tutorial 01 on a pad at five contact angles (cap.py), pending. With the
# case's volume set-point (11 per edge): 60 degrees passes height, width, angle and volume and
# holds 1.0003e-3 of its peak kinetic energy over the last millisecond (1e-3 asked); 90 degrees
# misses the width (-1.51%) and rest (1.3e-3); 120 degrees rest (1.3e-3); 30 degrees does not
# spread to its angle and 150 degrees stops near 135 (and burst at 7.6 ms) (README: Wall adhesion).
foreach(angle 30 60 90 120 150)
  add_test(NAME verification.cap_${angle}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cap.py --ispg $<TARGET_FILE:ispg>
                   --case ${PROJECT_SOURCE_DIR}/tutorials/01_solder_cube_to_cap/case.yaml --angle ${angle}
                   --out ${PROJECT_BINARY_DIR}/verification/cap_${angle})
  set_tests_properties(verification.cap_${angle} PROPERTIES LABELS "verification;pending" TIMEOUT 900)
  if(NOT ISPG_RUN_PENDING_VERIFICATION)
    set_tests_properties(verification.cap_${angle} PROPERTIES DISABLED TRUE)
  endif()
endforeach()

# Curvature estimators of the free surface on sampled shapes of known curvature (C++:
# the estimators are library code, no case file).
add_executable(verify_curvature verify_curvature.cpp curvature_samples.cpp)
target_link_libraries(verify_curvature PRIVATE ispg_geometry ispg_framework ispg_warnings)
target_include_directories(verify_curvature PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME verification.curvature
         COMMAND verify_curvature --out ${PROJECT_BINARY_DIR}/verification/curvature)
set_tests_properties(verification.curvature PROPERTIES LABELS verification TIMEOUT 900)
