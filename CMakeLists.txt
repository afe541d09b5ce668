# ISPG: incompressible smoothed particle Galerkin framework for free-surface flow
# with surface tension and wall adhesion.
cmake_minimum_required(VERSION 3.20)
# C is enabled because the parallel HDF5 package's try_compile needs it.
project(ispg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL and the MLS kernels are unusably slow without optimisation.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Physics modules can be left out of the build; a module that is not built is not
# registered, and a case that names it is rejected with the list of built modules.
option(ISPG_BUILD_TESTS "Build the test suite" ON)
option(ISPG_BUILD_BENCHMARKS "Build the benchmarks" ON)

include(cmake/Dependencies.cmake)
include(cmake/IspgTargets.cmake)

enable_testing()
add_subdirectory(framework)
add_subdirectory(geometry)
add_subdirectory(physics)
add_subdirectory(app)
if(ISPG_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tutorials)
endif()
if(ISPG_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
