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

/// Thrown when a run becomes numerically unstable (NaN, blow-up); the time loop saves
/// the last good state before it reports this.
class InstabilityError : public Error {
 public:
  explicit InstabilityError(const std::string& what) : Error(what) {}
};

}  // namespace ispg
