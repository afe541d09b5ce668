#include "framework/modules/module.hpp"

namespace ispg {

const ModuleFactory* find_module(const std::string& name) {
  for (const auto& m : module_registry())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace ispg
