// The one explicit list of physics modules built into this executable: one line each.
// A module whose folder is left out of the build is simply not listed here.
#include "physics/registry.hpp"

#include "physics/diffusion/diffusion_module.hpp"
#include "physics/poisson/poisson_module.hpp"

namespace ispg {

const ModuleRegistry& module_registry() {
  static const ModuleRegistry modules = {
      {"poisson", "Manufactured-solution Poisson problem on the particle cloud (verifies the discretization)",
       &PoissonModule::valid_parameters, &create_module<PoissonModule>},
      {"diffusion", "Transient diffusion of a periodic temperature mode (backward Euler, MLS collocation)",
       &DiffusionModule::valid_parameters, &create_module<DiffusionModule>},
  };
  return modules;
}

}  // namespace ispg
