# Warning flags for the project's own code. Third-party headers are SYSTEM includes.
add_library(ispg_warnings INTERFACE)
target_compile_options(ispg_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)

# The git commit and version go into summary.json and `ispg --version`. Refreshed at every
# configure (the bootstrap script configures before each build).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE ISPG_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE ISPG_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ISPG_GIT_COMMIT)
  set(ISPG_GIT_COMMIT "unknown")
elseif(ISPG_GIT_DIRTY)
  set(ISPG_GIT_COMMIT "${ISPG_GIT_COMMIT}-modified")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_info.hpp.in
               ${PROJECT_BINARY_DIR}/generated/ispg_build_info.hpp @ONLY)
