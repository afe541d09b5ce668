# The particle-discretization layer. Every .cpp below framework/ is part of one library;
# each folder is one concept (see README "Code map").
file(GLOB_RECURSE ISPG_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ispg_framework ${ISPG_FRAMEWORK_SOURCES})
target_include_directories(ispg_framework PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
add_dependencies(ispg_framework ispg_build_info)
target_link_libraries(ispg_framework
  PUBLIC Eigen3::Eigen ispg_trilinos MPI::MPI_CXX OpenMP::OpenMP_CXX
  PRIVATE ispg_warnings ispg_hdf5)
