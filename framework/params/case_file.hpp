#pragma once
// Reading a case file (YAML) into a Teuchos::ParameterList, and command-line overrides.
#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace ispg::params {

/// Reads the YAML case file. Its top-level keys become the top-level sections of the
/// returned list. A missing file or a YAML syntax error throws ispg::Error naming the file
/// and line.
Teuchos::ParameterList read_case_file(const std::string& path);
/// The same from a string (tests, built-in cases); `name` is used in messages.
Teuchos::ParameterList read_case_string(const std::string& yaml, const std::string& name);

/// Applies `key.path=value` overrides (from --set) to `input`. The value is converted to the
/// type that `valid` declares for that key; an unknown key or an unconvertible value throws
/// ispg::Error naming the key and the valid keys or type.
void apply_overrides(Teuchos::ParameterList& input, const Teuchos::ParameterList& valid,
                     const std::vector<std::string>& overrides);

}  // namespace ispg::params
