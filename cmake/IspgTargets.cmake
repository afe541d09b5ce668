# Warning flags for the project's own code. Third-party headers are SYSTEM includes.
add_library(ispg_warnings INTERFACE)
target_compile_options(ispg_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)

# The git commit and version go into summary.json and `ispg --version`. The header is
# written at configure and refreshed at every build (cmake/WriteBuildInfo.cmake says why);
# ispg_framework depends on the refresh.
set(ISPG_BUILD_INFO_ARGS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PROJECT_BINARY_DIR}/generated/ispg_build_info.hpp
    -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE})
execute_process(COMMAND ${CMAKE_COMMAND} ${ISPG_BUILD_INFO_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake)
add_custom_target(ispg_build_info
                  COMMAND ${CMAKE_COMMAND} ${ISPG_BUILD_INFO_ARGS} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
                  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/ispg_build_info.hpp
                  COMMENT "Build info: git commit")
