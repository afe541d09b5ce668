#pragma once
// The valid-parameter list of a whole case file: the framework's sections, one optional
// section per registered physics module under `modules:`, and named linear-solver sections
// under `solvers:`. validate_and_fill() checks a case against it before any work.
#include <Teuchos_ParameterList.hpp>

#include "framework/modules/module.hpp"

namespace ispg {

/// Sections owned by the framework (case, scene, material, discretization, time, output,
/// stability, solvers), without the modules.
Teuchos::ParameterList framework_valid_parameters();
/// The full case schema: framework sections plus every module of the registry.
Teuchos::ParameterList case_valid_parameters(const ModuleRegistry& registry);

}  // namespace ispg
