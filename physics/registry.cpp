// The one explicit list of physics modules built into this executable: one line each.
// A module whose folder is left out of the build is simply not listed here.
#include "physics/registry.hpp"

namespace ispg {

const ModuleRegistry& module_registry() {
  static const ModuleRegistry modules = {
  };
  return modules;
}

}  // namespace ispg
