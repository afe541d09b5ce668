# Writes the build-info header (cmake/build_info.hpp.in) with the source tree's current git
# commit. Run as a script at every build (cmake/IspgTargets.cmake: target ispg_build_info),
# not only at configure: a build without a new configure would otherwise stamp its
# summary.json with the commit of the last configure. configure_file leaves the header
# untouched when nothing changed, so an unchanged tree rebuilds nothing.
# Inputs: SOURCE_DIR, OUTPUT, VERSION, BUILD_TYPE.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE ISPG_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                OUTPUT_VARIABLE ISPG_GIT_DIRTY OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ISPG_GIT_COMMIT)
  set(ISPG_GIT_COMMIT "unknown")
elseif(ISPG_GIT_DIRTY)
  set(ISPG_GIT_COMMIT "${ISPG_GIT_COMMIT}-modified")
endif()
set(PROJECT_VERSION ${VERSION})
set(CMAKE_BUILD_TYPE ${BUILD_TYPE})
configure_file(${SOURCE_DIR}/cmake/build_info.hpp.in ${OUTPUT} @ONLY)
