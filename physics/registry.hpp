#pragma once
// The physics modules built into this library (see registry.cpp).
#include "framework/modules/module.hpp"

namespace ispg {

/// Every physics module of this build, in registration order.
const ModuleRegistry& module_registry();

}  // namespace ispg
