#pragma once
// Version and source commit of this build (for summary.json and `ispg --version`).
namespace ispg {
const char* version_string();
const char* git_commit();
const char* build_type();
}  // namespace ispg
