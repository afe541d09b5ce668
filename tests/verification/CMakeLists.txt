# Verification cases of the flow solver against analytic and published solutions. Each
# test `verification.<name>` runs tests/verification/<name>.py, which runs the case file
# <name>.yaml at several resolutions, asserts the limits, and writes its summary.json
# (errors, orders, particle counts, steps, wall seconds) to build/verification/<name>/.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
function(ispg_verification name)
  add_test(NAME verification.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py --ispg $<TARGET_FILE:ispg>
                   --case ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml --out ${PROJECT_BINARY_DIR}/verification/${name})
  set_tests_properties(verification.${name} PROPERTIES LABELS verification TIMEOUT 900)
endfunction()

ispg_verification(hydrostatic)
ispg_verification(poiseuille)
ispg_verification(taylor_green)
ispg_verification(dam_break)
