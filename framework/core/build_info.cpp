#include "framework/core/build_info.hpp"

#include "ispg_build_info.hpp"

namespace ispg {
const char* version_string() { return ISPG_VERSION; }
const char* git_commit() { return ISPG_GIT_COMMIT; }
const char* build_type() { return ISPG_BUILD_TYPE; }
}  // namespace ispg
