#pragma once
// Names of per-step files, <prefix>_<step>.h5 with the step zero-padded to six digits
// (more when needed), and finding them again in a directory by their step number.
#include <string>
#include <vector>

namespace ispg {

/// "<prefix>_<step, at least 6 digits>.h5", e.g. step_file_name("step", 123) = "step_000123.h5".
std::string step_file_name(const std::string& prefix, long long step);

/// The step of a file named by step_file_name(prefix, step), or -1 for any other name.
long long step_of_file_name(const std::string& file_name, const std::string& prefix);

/// The steps of the regular files in `directory` named by step_file_name(prefix, ...),
/// in increasing order; empty if the directory does not exist. Not collective.
std::vector<long long> steps_in_directory(const std::string& directory, const std::string& prefix);

}  // namespace ispg
