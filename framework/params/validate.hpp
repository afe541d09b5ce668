#pragma once
// Checks user input against a valid-parameter list declared with declare.hpp, before any
// work is done: an unknown or misspelt key, a wrong type, an out-of-range value, a bad
// choice or a missing file is reported with the key's full path, the case file and what
// would be valid. All problems are reported together. Defaults are filled in.
#include <Teuchos_ParameterList.hpp>

#include <string>

namespace ispg::params {

struct InputSource {
  std::string file;      ///< the case file (for messages); may be empty for built-in input
  std::string base_dir;  ///< folder against which relative file paths are resolved
};

/// Validates `input` against `valid` (recursively), converts integer literals where reals
/// are declared and single values where arrays are declared, makes file paths absolute,
/// and fills in the defaults of keys the input does not give. Throws ispg::Error.
void validate_and_fill(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid,
                       const InputSource& source);

/// Edit distance, for "did you mean" hints.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace ispg::params
