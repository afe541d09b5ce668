// The one explicit list of physics modules built into this executable: one line each.
// A module whose folder is left out of the build is simply not listed here.
#include "physics/registry.hpp"

#include "physics/poisson/poisson_module.hpp"

namespace ispg {

const ModuleRegistry& module_registry() {
  static const ModuleRegistry modules = {
      {"poisson", "Manufactured-solution Poisson problem on the particle cloud (verifies the discretization)",
       &PoissonModule::valid_parameters, &create_module<PoissonModule>},
  };
  return modules;
}

}  // namespace ispg
