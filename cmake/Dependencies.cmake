# Third-party packages, all from Debian 12. See README "Dependencies".
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Trilinos REQUIRED COMPONENTS Teuchos Tpetra Belos MueLu Ifpack2 Zoltan2)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "ISPG needs the MPI flavour of HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(CGAL REQUIRED)
# Threads within a rank for the loops that run on one rank only (framework/parallel/
# threads.hpp); GCC's libgomp comes with the compiler.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
if(ISPG_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# Trilinos' imported targets carry no include directories: one interface target
# carries them (as SYSTEM, so their warnings stay out of ours) together with MPI.
add_library(ispg_trilinos INTERFACE)
target_include_directories(ispg_trilinos SYSTEM INTERFACE
  ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(ispg_trilinos INTERFACE
  ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)

add_library(ispg_hdf5 INTERFACE)
target_include_directories(ispg_hdf5 SYSTEM INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(ispg_hdf5 INTERFACE ${HDF5_C_LIBRARIES} MPI::MPI_C)
target_compile_definitions(ispg_hdf5 INTERFACE ${HDF5_DEFINITIONS})

add_library(ispg_gmsh INTERFACE)
target_include_directories(ispg_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(ispg_gmsh INTERFACE ${GMSH_LIBRARY})
