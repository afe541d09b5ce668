#pragma once
// One exception type for every user-facing failure. The message must say what was
// wrong, where (file, key, particle, step) and what would have been valid.
#include <stdexcept>
#include <string>

namespace ispg {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A problem in the user's input (case file, command line, geometry file), found
/// identically on every rank before any parallel work.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
};

/// Thrown when a run becomes numerically unstable (NaN, blow-up); the time loop saves
/// the last good state before it reports this.
class InstabilityError : public Error {
 public:
  explicit InstabilityError(const std::string& what) : Error(what) {}
};

}  // namespace ispg
