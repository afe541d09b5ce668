# Every tests/unit/test_<name>.cpp is one GoogleTest executable and one CTest test
# unit.<name>. Every tests/mpi/test_<name>.cpp is run at 1 and 2 ranks as
# mpi.<name>.np1 and mpi.<name>.np2 (label mpi). One file per executable keeps a broken
# test from hiding the others.
set(ISPG_MPIEXEC ${MPIEXEC_EXECUTABLE})
set(ISPG_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl_vader_single_copy_mechanism=none)

function(ispg_test_executable name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ispg_physics ispg_geometry ispg_framework ispg_warnings
                        GTest::gtest MPI::MPI_CXX)
  target_compile_definitions(${name} PRIVATE ISPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ISPG_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()

file(GLOB ISPG_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${ISPG_UNIT_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "test_" "" short ${stem})
  ispg_test_executable(${stem} ${src})
  target_sources(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_mpi_main.cpp)
  add_test(NAME unit.${short} COMMAND ${stem})
  set_tests_properties(unit.${short} PROPERTIES LABELS unit ENVIRONMENT "${ISPG_MPI_ENV}")
endforeach()

file(GLOB ISPG_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_*.cpp)
foreach(src ${ISPG_MPI_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "test_" "" short ${stem})
  ispg_test_executable(${stem} ${src})
  target_sources(${stem} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_mpi_main.cpp)
  foreach(np 1 2)
    add_test(NAME mpi.${short}.np${np}
             COMMAND ${ISPG_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:${stem}>)
    set_tests_properties(mpi.${short}.np${np} PROPERTIES LABELS mpi PROCESSORS ${np}
                         ENVIRONMENT "${ISPG_MPI_ENV}")
  endforeach()
endforeach()

add_subdirectory(cli)
add_subdirectory(verification)
